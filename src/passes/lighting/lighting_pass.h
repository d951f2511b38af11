// Deferred lighting: reads the G-buffer and depth, writes the lit HDR image. Two paths producing the
// same image (tests/gpu/lighting_paths_test.cpp): the seed's full-screen fragment shader, which shades
// every light at every pixel, and tiled compute (lighting_compute.h), which culls lights per 16x16 tile.
// Both pipelines exist from create() on, so the path can change from one frame to the next.
// The pass owns its G-buffer descriptor sets; bindTargets() must be called whenever the targets change
// (no frame may be in flight then).
#pragma once

#include <cstdint>

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/descriptors.h"
#include "gpu/pipelines.h"
#include "passes/common/frame_targets.h"
#include "passes/common/pass_frame.h"
#include "passes/lighting/lighting_compute.h"

namespace salamander::passes {

class LightingPass {
 public:
  enum class Path : std::uint8_t { Fragment, Compute };

  static Result<LightingPass> create(gpu::GpuContext& context, const SharedLayouts& layouts);
  void bindTargets(const FrameTargets& targets);
  // Declares the pass "lighting" (either path: timings and tests find it under one name).
  void addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame, Path path) const;

 private:
  gpu::UniqueSampler sampler_;
  gpu::DescriptorTable gbufferTable_;
  VkDescriptorSet gbufferSet_ = VK_NULL_HANDLE;
  gpu::UniquePipelineLayout layout_;
  gpu::UniquePipeline pipeline_;
  ComputeLighting compute_;
};

}  // namespace salamander::passes
