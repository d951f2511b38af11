// G-buffer pass: albedo(+occlusion) / normal / roughness-metallic / emissive targets, depth read-only with
// an EQUAL test against the prepass (no overdraw shading, no depth writes). With --view meshlets the albedo is
// each triangle's meshlet colour instead (gbuffer_meshlets.frag).
#pragma once

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/pipelines.h"
#include "passes/common/frame_targets.h"
#include "passes/common/pass_frame.h"

namespace salamander::passes {

class GBufferPass {
 public:
  static Result<GBufferPass> create(gpu::GpuContext& context, const SharedLayouts& layouts);
  void addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame) const;

 private:
  gpu::UniquePipelineLayout layout_;
  gpu::UniquePipeline pipeline_;
  // gbuffer_meshlets.frag for --view meshlets; null where fragments cannot read gl_PrimitiveID (the view then
  // shows the albedo).
  gpu::UniquePipeline meshletPipeline_;
};

}  // namespace salamander::passes
