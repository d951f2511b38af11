// Tone mapping: exposure + operator (ACES fitted, Khronos PBR Neutral, AgX, Reinhard, none) from the HDR
// image into the output target (offscreen RGBA8 sRGB/UNORM or the swapchain image). Two paths with the
// same arithmetic: the full-screen fragment pass (tonemap.frag), and a compute pass (tonemap.comp) for
// outputs that offer an RGBA8 storage view (the offscreen target; not the swapchain), used when asked for.
#pragma once

#include <vector>

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/descriptors.h"
#include "gpu/pipelines.h"
#include "passes/common/frame_targets.h"
#include "passes/common/pass_frame.h"

namespace salamander::passes {

class TonemapPass {
 public:
  // `exposureState`: the ExposureState buffer (passes/exposure) read instead of the frame's exposure when
  // kFlagAutoExposure is set; it must outlive the pass.
  static Result<TonemapPass> create(gpu::GpuContext& context, const SharedLayouts& layouts, VkFormat outputFormat,
                                    std::uint32_t framesInFlight, VkBuffer exposureState);
  void bindTargets(const FrameTargets& targets);
  // `preferCompute`: the compute path where targets.output has a storage view (else the fragment path).
  // Rewrites this slot's compute set when the output view changed (the slot's last frame has completed).
  // `exposure`: this graph's handle of the ExposureState buffer when automatic exposure runs (invalid:
  // the fixed exposure, the buffer is not read).
  void addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame, bool preferCompute,
             frame::BufferHandle exposure = {});

 private:
  gpu::UniqueSampler sampler_;
  VkBuffer exposureState_ = VK_NULL_HANDLE;
  gpu::DescriptorTable table_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  gpu::UniquePipelineLayout layout_;
  gpu::UniquePipeline pipeline_;
  // The compute path: per frame slot a set of (hdr, output storage view).
  gpu::DescriptorTable computeTable_;
  std::vector<VkDescriptorSet> computeSets_;
  std::vector<VkImageView> computeSetOutputs_;  // the output view each slot's set holds
  VkImageView hdrView_ = VK_NULL_HANDLE;
  gpu::UniquePipelineLayout computeLayout_;
  gpu::UniquePipeline computePipeline_;
};

}  // namespace salamander::passes
