// What every pass gets for one frame: the scene, the frame's descriptor sets and the CPU copy of its
// uniforms. Passes read these; they never reach into another pass or into the renderer.
#pragma once

#include <vector>

#include <vulkan/vulkan.h>

#include "frame/render_graph.h"
#include "shared/frame_types.h"
#include "upload/gpu_scene.h"

namespace salamander::passes {

// Set layouts shared by several passes, created once by the renderer.
struct SharedLayouts {
  VkDescriptorSetLayout frame = VK_NULL_HANDLE;        // set 0: uniforms, lights, materials
  VkDescriptorSetLayout material = VK_NULL_HANDLE;     // set 1 of geometry passes
  VkDescriptorSetLayout environment = VK_NULL_HANDLE;  // set 2: shadow map + IBL
  VkDescriptorSetLayout extensions = VK_NULL_HANDLE;   // set 3 of the layered material: KHR_materials_*
};

struct PassFrame {
  const upload::GpuScene* scene = nullptr;
  std::uint32_t slot = 0;  // the frame-in-flight index: per-slot objects of this slot are free to rewrite
  VkDescriptorSet frameSet = VK_NULL_HANDLE;
  VkDescriptorSet environmentSet = VK_NULL_HANDLE;
  const shared::FrameUniforms* uniforms = nullptr;
  std::vector<const upload::GpuDraw*> opaqueDraws;  // OPAQUE + MASK, frustum-culled, front to back
  std::vector<const upload::GpuDraw*> blendDraws;   // BLEND, back to front
  std::vector<const upload::GpuDraw*> extensionDraws;  // the opaqueDraws with GpuDraw::shadingExtensions
  // GpuScene::transmissionDraws, frustum-culled, front to back: empty = no scene copy this frame.
  std::vector<const upload::GpuDraw*> transmissionDraws;
  std::vector<std::vector<const upload::GpuDraw*>> cascadeDraws;  // shadow casters per cascade
  std::uint32_t cascadesToRender = 0;  // bit i: cascade i is rendered this frame, the others keep their layer
  // The scene's vertex buffer when the skinning pass posed vertices in it this frame (passes/skinning),
  // else invalid; and the previous frame's positions of those vertices.
  frame::BufferHandle vertices;
  frame::BufferHandle previousPositions;
};

// What a pass that reads vertices declares about them: a read of the posed vertex buffer with `use`
// (StorageBufferReadGraphics for vertex pulling, StorageBufferReadCompute for the visibility resolve),
// nothing when no skinning pass wrote it.
inline std::vector<frame::BufferUse> vertexReads(const PassFrame& frame, frame::Use use,
                                                 std::vector<frame::BufferUse> others = {}) {
  if (frame.vertices.valid()) others.push_back({frame.vertices, use});
  return others;
}

}  // namespace salamander::passes
