// Skybox: a full-screen triangle at the far plane, depth-tested EQUAL against the prepass depth (read-only),
// so it shades only background pixels; draws the environment cube over the lighting output.
#pragma once

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/pipelines.h"
#include "passes/common/frame_targets.h"
#include "passes/common/pass_frame.h"

namespace salamander::passes {

class SkyboxPass {
 public:
  static Result<SkyboxPass> create(gpu::GpuContext& context, const SharedLayouts& layouts);
  void addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame) const;

 private:
  gpu::UniquePipelineLayout layout_;
  gpu::UniquePipeline pipeline_;
};

}  // namespace salamander::passes
