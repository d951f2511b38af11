// Deferred lighting: reads the G-buffer and depth, writes the lit HDR image. Two paths producing the
// same image: the seed's full-screen fragment shader, and (see lighting_compute) tiled compute.
// The pass owns its G-buffer descriptor sets; bindTargets() must be called whenever the targets change
// (no frame may be in flight then).
#pragma once

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/descriptors.h"
#include "gpu/pipelines.h"
#include "passes/common/frame_targets.h"
#include "passes/common/pass_frame.h"

namespace salamander::passes {

class LightingPass {
 public:
  static Result<LightingPass> create(gpu::GpuContext& context, const SharedLayouts& layouts);
  void bindTargets(const FrameTargets& targets);
  void addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame) const;

 private:
  gpu::UniqueSampler sampler_;
  gpu::DescriptorTable gbufferTable_;
  VkDescriptorSet gbufferSet_ = VK_NULL_HANDLE;
  gpu::UniquePipelineLayout layout_;
  gpu::UniquePipeline pipeline_;
};

}  // namespace salamander::passes
