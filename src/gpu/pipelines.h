// Shader modules, pipeline layouts and pipelines. Graphics pipelines use dynamic rendering (no render
// pass objects); viewport, scissor, cull mode and front face are dynamic state so that one pipeline serves
// single- and double-sided, mirrored and regular geometry.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "core/result.h"
#include "gpu/resources.h"

namespace salamander::gpu {

// Where compiled shaders (*.spv) are read from: SALAMANDER_SHADER_DIR env var, else the build's folder.
std::filesystem::path shaderDirectory();
Result<std::vector<std::uint32_t>> loadSpirv(const std::string& shaderFileName);  // e.g. "gbuffer.frag"

UniquePipelineLayout createPipelineLayout(GpuContext& context, const std::vector<VkDescriptorSetLayout>& setLayouts,
                                          std::uint32_t pushConstantBytes, const std::string& name);

struct GraphicsPipelineDescription {
  std::string name;
  std::string vertexShader;    // file name of the compiled shader, e.g. "fullscreen.vert"
  std::string fragmentShader;  // empty: depth-only pipeline
  VkPipelineLayout layout = VK_NULL_HANDLE;
  std::vector<VkFormat> colorFormats;
  VkFormat depthFormat = VK_FORMAT_UNDEFINED;
  bool depthTest = false;
  bool depthWrite = false;
  VkCompareOp depthCompare = VK_COMPARE_OP_GREATER_OR_EQUAL;  // reverse Z: 1 near, 0 far
  bool alphaBlend = false;  // premultiplied-free "over" blending on colour target 0
  bool depthBias = false;   // dynamic depth bias (shadow maps)
  bool depthClamp = false;  // when supported (shadow casters behind the near plane)
  std::vector<std::uint32_t> specialization;  // constant_id 0..n-1, 32-bit each
};

Result<UniquePipeline> createGraphicsPipeline(GpuContext& context, const GraphicsPipelineDescription& description);
Result<UniquePipeline> createComputePipeline(GpuContext& context, VkPipelineLayout layout,
                                             const std::string& shaderFileName, const std::string& name,
                                             const std::vector<std::uint32_t>& specialization = {});

}  // namespace salamander::gpu
