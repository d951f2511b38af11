// Temporal anti-aliasing resolve (issue 16, taa.comp): this frame's jittered HDR image against the history
// (the previous resolve) reprojected through the motion vectors (passes/motion_vectors), in linear HDR
// after bloom and automatic exposure and before the tone map, which reads the resolve instead of the HDR
// image (as it reads FXAA's output). Two R16G16B16A16_SFLOAT history images, written in turn (alpha: how
// many frames the history holds); allocated on first use, released on resize. The history is reset (the
// output is this frame's image) on the first frame, after a resize and on a camera cut (resetHistory()).
//
// Graph pass: "taa" (hdr, depth, both motion targets and the previous history sampled; the new history
// storage-written).
#pragma once

#include <array>

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/descriptors.h"
#include "gpu/pipelines.h"
#include "gpu/resources.h"
#include "passes/common/frame_targets.h"
#include "passes/common/pass_frame.h"
#include "passes/motion_vectors/motion_vectors_pass.h"

namespace salamander::passes {

// The resolve's constants (see taa.comp): the least weight of the current frame on a still pixel and on a
// pixel moving 2 pixels or more a frame, and the velocity difference that rejects the history.
struct TaaParameters {
  float stillWeight = 1.0f / 16.0f;
  float movingWeight = 0.25f;
  float velocityRejectionPixels = 1.0f;
};

class TaaPass {
 public:
  static Result<TaaPass> create(gpu::GpuContext& context, const SharedLayouts& layouts);

  // Frees the history (no frame in flight: a resize); the next addTo() allocates it and starts over.
  void release();
  // The next frame ignores the history (a camera cut).
  void resetHistory() { historyValid_ = false; }

  // Adds the resolve and returns its image (the tone map's input): `motion` is this frame's motion vectors.
  // Fails only when allocation fails.
  Result<TargetImage> addTo(frame::RenderGraph& graph, const FrameTargets& targets,
                            const MotionVectorsPass::Targets& motion, const PassFrame& frame,
                            const TaaParameters& parameters = {});
  void finishFrame(const frame::RenderGraph& graph);
  [[nodiscard]] VkDeviceSize bytes() const;
  // Frames since the history was last reset (0 before the first resolve): the renderer's jitter phase.
  [[nodiscard]] std::uint32_t framesSinceReset() const { return historyValid_ ? framesSinceReset_ : 0; }

 private:
  Status allocate(VkExtent2D extent);
  void writeSets(const FrameTargets& targets, const MotionVectorsPass::Targets& motion, std::uint32_t motionCurrent);

  gpu::GpuContext* context_ = nullptr;
  gpu::UniqueSampler nearest_;
  gpu::UniqueSampler linear_;
  gpu::DescriptorTable table_;
  gpu::UniquePipelineLayout layout_;
  gpu::UniquePipeline pipeline_;
  std::array<gpu::Image, 2> history_;
  // sets_[h][m]: writes history_[h] from history_[h ^ 1], with motion target m as this frame's. The views
  // they name are remembered in views_ (per m: hdr, depth, current and previous motion) to rewrite them.
  std::array<std::array<VkDescriptorSet, 2>, 2> sets_{};
  std::array<std::array<VkImageView, 4>, 2> views_{};
  std::array<frame::AccessState, 2> lastStates_{};
  std::array<frame::ImageHandle, 2> handles_{};
  VkExtent2D extent_{};
  std::uint32_t current_ = 0;
  std::uint32_t framesSinceReset_ = 0;
  bool historyValid_ = false;
  bool ran_ = false;
};

}  // namespace salamander::passes
