// Cascaded shadow map of the directional light: depth-only into one layer per cascade, alpha-MASK
// casters honoured, slope-scaled depth bias. Writes: the layers of PassFrame::cascadesToRender (each
// cleared to 1, LESS_OR_EQUAL); the other layers keep what an earlier frame rendered (ShadowCache). With
// no cascade to render the pass declares no use of the map and records nothing.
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
  // With `enabled` false the requested layers are only cleared (so that sampling them stays valid).
  void addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame, bool enabled) const;

 private:
  gpu::UniquePipelineLayout layout_;
  gpu::UniquePipeline opaquePipeline_;
  gpu::UniquePipeline maskPipeline_;
};

}  // namespace salamander::passes
