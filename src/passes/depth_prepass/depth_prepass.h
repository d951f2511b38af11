// Depth prepass: depth-only, vertex pulling, per-primitive push constants + vkCmdDrawIndexed (the seed),
// alpha-MASK geometry through a discarding fragment shader. Writes: depth (cleared to 0, reverse Z).
#pragma once

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/pipelines.h"
#include "passes/common/frame_targets.h"
#include "passes/common/pass_frame.h"

namespace salamander::passes {

class DepthPrepass {
 public:
  static Result<DepthPrepass> create(gpu::GpuContext& context, const SharedLayouts& layouts);
  void addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame) const;

 private:
  gpu::UniquePipelineLayout layout_;
  gpu::UniquePipeline opaquePipeline_;
  gpu::UniquePipeline maskPipeline_;
};

}  // namespace salamander::passes
