// Motion vectors (issue 16, shared/temporal_types.h): per pixel, the unjittered screen-space offset from
// this frame to the previous one, R16G16_SFLOAT in pixels. Two graph passes after either G-buffer path:
//   "camera motion"  compute over every pixel: the depth's surface point through this and the previous
//                    unjittered view-projection (the background: camera rotation only);
//   "object motion"  the draws that moved themselves this frame (a new world matrix, posed vertices),
//                    rasterized over it with depth EQUAL against the depth they wrote (either path: both
//                    vertex stages compute gl_Position identically), from GpuDraw::previousWorld and
//                    GpuDeformation::previousPositions; no pass when no draw moved.
// Static geometry, the bulk, so costs one depth read and one RG16F write a pixel and no change to the
// G-buffer or visibility shaders; frames without TAA (or --view motion) run neither pass nor allocate.
// Forward-blended draws write no depth: their pixels carry the motion of what is behind them.
//
// The pass owns two targets, this frame's and the previous frame's (TAA's velocity test reads both),
// allocated on first use and released on resize (the previous one is then invalid until written again).
#pragma once

#include <array>
#include <span>

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/descriptors.h"
#include "gpu/pipelines.h"
#include "gpu/resources.h"
#include "passes/common/frame_targets.h"
#include "passes/common/pass_frame.h"

namespace salamander::passes {

class MotionVectorsPass {
 public:
  static constexpr VkFormat kFormat = VK_FORMAT_R16G16_SFLOAT;
  static bool supported(gpu::GpuContext& context);  // R16G16_SFLOAT storage + sampled + colour attachment
  static Result<MotionVectorsPass> create(gpu::GpuContext& context, const SharedLayouts& layouts,
                                          const upload::GpuScene& scene);

  // Frees both targets (no frame in flight: a resize); the next addTo() allocates them.
  void release();

  struct Targets {
    TargetImage current;   // this frame's motion vectors
    TargetImage previous;  // the previous frame's, with its contents (valid only when previousValid)
    bool previousValid = false;
    std::uint32_t index = 0;  // which of the pass's two targets is `current` (they alternate every frame)
  };
  // Adds "camera motion" and, when `movedDraws` is not empty, "object motion" (after the G-buffer and
  // the skinning pass: reads depth and the posed vertices). `movedDraws`: the visible opaque draws whose
  // world matrix or posed vertices changed since the previous frame. Fails only when allocation fails.
  Result<Targets> addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame,
                        std::span<const upload::GpuDraw* const> movedDraws);
  // --view motion: overwrites `targets.hdr` with the colour-coded motion of this frame (after addTo()).
  void addView(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame) const;
  void finishFrame(const frame::RenderGraph& graph);
  // The next frame's previous motion is invalid (a camera cut: its history is not used).
  void forgetHistory() { previousValid_ = false; }
  [[nodiscard]] VkDeviceSize bytes() const;

 private:
  Status allocate(const FrameTargets& targets);

  gpu::GpuContext* context_ = nullptr;
  const upload::GpuScene* scene_ = nullptr;
  gpu::UniqueSampler sampler_;  // nearest, clamp (depth)
  gpu::DescriptorTable cameraTable_;
  gpu::DescriptorTable objectTable_;
  gpu::UniquePipelineLayout cameraLayout_;
  gpu::UniquePipelineLayout objectLayout_;
  gpu::UniquePipeline cameraPipeline_;
  gpu::UniquePipeline viewPipeline_;
  gpu::UniquePipeline objectPipeline_;
  gpu::Buffer placeholder_;  // the previous-positions binding of a scene that deforms nothing
  VkDescriptorSet objectSet_ = VK_NULL_HANDLE;
  std::array<gpu::Image, 2> images_;
  std::array<VkDescriptorSet, 2> cameraSets_{};  // set i writes images_[i]
  std::array<frame::AccessState, 2> lastStates_{};
  std::array<frame::ImageHandle, 2> handles_{};
  VkExtent2D extent_{};
  VkImageView depthView_ = VK_NULL_HANDLE;
  VkImageView hdrView_ = VK_NULL_HANDLE;
  std::uint32_t current_ = 0;  // images_[current_] is this frame's target
  bool previousValid_ = false;
  bool ran_ = false;
};

}  // namespace salamander::passes
