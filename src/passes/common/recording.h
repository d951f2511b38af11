// Small recording helpers shared by the passes: dynamic-rendering begin/end with viewport and scissor,
// and drawing a list of scene primitives with per-draw push constants (the seed's draw sequence).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

#include "upload/gpu_scene.h"

namespace salamander::passes {

struct ColorAttachment {
  VkImageView view = VK_NULL_HANDLE;
  std::optional<VkClearColorValue> clear;  // nullopt: load existing contents (or don't care when discarding)
  bool discardPrevious = false;            // LOAD_OP_DONT_CARE instead of LOAD
};

struct DepthAttachment {
  VkImageView view = VK_NULL_HANDLE;
  std::optional<float> clear;
  bool readOnly = false;
};

void beginRendering(VkCommandBuffer commandBuffer, VkExtent2D extent, const std::vector<ColorAttachment>& colors,
                    std::optional<DepthAttachment> depth, std::uint32_t layerCount = 1);
void endRendering(VkCommandBuffer commandBuffer);

// Textures: set 1, the material's textures. TexturesAndExtensions: also set 3, its KHR_materials_* set
// (GpuScene::extensionSets).
enum class MaterialBinding : std::uint8_t { None, Textures, TexturesAndExtensions };

// Binds the index buffer and records, per draw: cull mode (none when double-sided), front face (flipped
// when mirrored), the material set (if bound), push constants, vkCmdDrawIndexed.
void drawScene(VkCommandBuffer commandBuffer, VkPipelineLayout layout, const upload::GpuScene& scene,
               std::span<const upload::GpuDraw* const> draws, MaterialBinding materials, std::uint32_t cascadeIndex = 0);

}  // namespace salamander::passes
