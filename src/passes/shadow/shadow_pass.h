// Cascaded shadow map of the directional light: depth-only into one layer per cascade, alpha-MASK
// casters honoured, slope-scaled depth bias. Writes: the shadow map (cleared to 1, LESS_OR_EQUAL).
#pragma once

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/pipelines.h"
#include "passes/common/frame_targets.h"
#include "passes/common/pass_frame.h"

namespace salamander::passes {

class ShadowPass {
 public:
  static Result<ShadowPass> create(gpu::GpuContext& context, const SharedLayouts& layouts);
  // With `enabled` false the map is only cleared (so that sampling it stays valid).
  void addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame, bool enabled) const;

 private:
  gpu::UniquePipelineLayout layout_;
  gpu::UniquePipeline opaquePipeline_;
  gpu::UniquePipeline maskPipeline_;
};

}  // namespace salamander::passes
