// The images one frame renders into, as the passes see them: a graph handle (for declaring uses) and the
// view/format (for attachments and descriptors). Owned by the renderer (RenderTargets); valid for one frame.
#pragma once

#include <vector>

#include <vulkan/vulkan.h>

#include "frame/render_graph.h"

namespace salamander::passes {

struct TargetImage {
  frame::ImageHandle handle;
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkImageView storageView = VK_NULL_HANDLE;  // for storage access (albedo: its RGBA8_UNORM view)
  VkFormat format = VK_FORMAT_UNDEFINED;
};

struct FrameTargets {
  VkExtent2D extent{};
  TargetImage depth;       // D32_SFLOAT, reverse Z (1 near, 0 far/background)
  TargetImage albedo;      // R8G8B8A8_SRGB: rgb base colour, a material occlusion
  TargetImage normal;      // R8G8B8A8_UNORM: world normal, octahedral 2x16 bits or n * 0.5 + 0.5 (lib/packing.glsl)
  TargetImage parameters;  // R8G8_UNORM: r roughness, g metallic
  TargetImage emissive;    // B10G11R11_UFLOAT: emitted radiance
  TargetImage hdr;         // R16G16B16A16_SFLOAT: lit scene
  TargetImage ambientOcclusion;  // R8_UNORM: screen-space ambient occlusion, 1 = unoccluded (passes/ambient_occlusion)
  TargetImage output;      // the tone-mapped image (offscreen or swapchain)
  TargetImage shadowMap;   // D32_SFLOAT array, one layer per cascade
  TargetImage visibility;  // R32_UINT visibility ids (shared/visibility_types.h); no handle without that path
  std::vector<VkImageView> shadowCascadeViews;  // one 2D view per layer, for rendering
  VkExtent2D shadowExtent{};
};

}  // namespace salamander::passes
