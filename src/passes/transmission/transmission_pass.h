// KHR_materials_transmission: the draws of GpuScene::transmissionDraws (opaque and alpha-mask materials
// with transmission, absent from the G-buffer and the depth), after the scene copy (passes/scene_copy) and
// before the forward blend pass: front to back, depth-tested (GREATER_OR_EQUAL, reverse Z) and depth-written
// against the opaque depth, each covered pixel of the HDR image replaced by the layered material
// (lib/layered_material.glsl) with the refracted view of the copy in its diffuse lobe (lib/transmission.glsl).
// A transmissive surface behind another is not seen through it (both sample the copy, which holds neither),
// as in the Sample Viewer. Set 4 holds the copy; it is rewritten only when the copy's view changes (first
// use, resize: no frame in flight).
#pragma once

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/descriptors.h"
#include "gpu/pipelines.h"
#include "passes/common/frame_targets.h"
#include "passes/common/pass_frame.h"
#include "passes/scene_copy/scene_copy_pass.h"

namespace salamander::passes {

class TransmissionPass {
 public:
  static Result<TransmissionPass> create(gpu::GpuContext& context, const SharedLayouts& layouts);
  // Adds nothing without a visible transmissive draw. `copy`: this frame's scene copy.
  void addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame, const SceneCopy& copy);

 private:
  gpu::UniqueSampler sampler_;  // trilinear, clamp to edge, every level of the copy
  gpu::DescriptorTable table_;  // set 4
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  std::uint64_t boundGeneration_ = 0;  // SceneCopy::generation the set holds (0: none)
  gpu::UniquePipelineLayout layout_;
  gpu::UniquePipeline pipeline_;
};

}  // namespace salamander::passes
