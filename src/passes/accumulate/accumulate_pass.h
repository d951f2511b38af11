// Supersampling by accumulation (`--supersample N`): the renderer jitters frame k of a static view by
// renderer::haltonJitter(k), and this pass, after the forward blend and before bloom and tone mapping, keeps
// the running sum of the linear HDR frames in an R32G32B32A32_SFLOAT image (frame 0 restarts it) and
// replaces the HDR image by their mean, so that the tone-mapped output of frame N-1 is the N-sample image
// (a box filter over each pixel). The sum image is allocated on the first frame that accumulates (and
// again after a resize) and carries its contents and state from frame to frame.
//
// Graph pass: "accumulate" (hdr and the sum, both storage read-write).
#pragma once

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/descriptors.h"
#include "gpu/pipelines.h"
#include "gpu/resources.h"
#include "passes/common/frame_targets.h"

namespace salamander::passes {

class AccumulatePass {
 public:
  static Result<AccumulatePass> create(gpu::GpuContext& context);

  // Frees the sum (no frame in flight, e.g. on resize); the next addTo() allocates it for its extent.
  void release();
  // Adds the pass for frame `frameIndex` (0 restarts the sum) on `hdr` (an R16G16B16A16_SFLOAT storage
  // image of `extent`). Fails only when the allocation fails.
  Status addTo(frame::RenderGraph& graph, const TargetImage& hdr, VkExtent2D extent, std::uint32_t frameIndex);
  // After the graph ran: remembers the sum's final state (its contents are kept for the next frame).
  void finishFrame(const frame::RenderGraph& graph);
  [[nodiscard]] VkDeviceSize bytes() const { return sum_.handle() != VK_NULL_HANDLE ? sum_.sizeInMemory() : 0; }

 private:
  gpu::GpuContext* context_ = nullptr;
  gpu::DescriptorTable table_;
  gpu::UniquePipelineLayout layout_;
  gpu::UniquePipeline pipeline_;
  gpu::Image sum_;
  VkExtent2D extent_{};
  VkImageView hdrView_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  frame::AccessState lastState_{};
  frame::ImageHandle handle_{};
};

}  // namespace salamander::passes
