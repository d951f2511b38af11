// Alpha-BLEND materials: forward-shaded after the deferred lighting, sorted back to front, depth-tested
// (read-only) against the opaque depth, blended over the HDR image with the same lights and IBL. Those
// whose material has a KHR_materials_* shading extension are drawn, in their place in that order, with a
// second pipeline that evaluates the layered material (forward_layered.frag, lib/layered_material.glsl).
#pragma once

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/pipelines.h"
#include "passes/common/frame_targets.h"
#include "passes/common/pass_frame.h"

namespace salamander::passes {

class ForwardBlendPass {
 public:
  static Result<ForwardBlendPass> create(gpu::GpuContext& context, const SharedLayouts& layouts);
  void addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame) const;

 private:
  gpu::UniquePipelineLayout layout_;
  gpu::UniquePipeline pipeline_;
  gpu::UniquePipelineLayout layeredLayout_;  // layout_'s sets + set 3 (upload/material_extensions.h)
  gpu::UniquePipeline layeredPipeline_;
};

}  // namespace salamander::passes
