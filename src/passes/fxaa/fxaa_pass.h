// FXAA 3.11, quality preset 39 (fxaa.comp), on the final linear HDR image after bloom, with edges found in
// perceptual space (the tone-mapped luma; see fxaa.comp). It writes a second R16G16B16A16_SFLOAT image
// (allocated on first use and after a resize), which the tone map then reads instead of the HDR image.
// Parameters: FXAA 3.11's defaults, subpix 0.75, edge threshold 0.166, edge threshold minimum 0.0833.
//
// Graph pass: "fxaa" (hdr sampled in compute, the anti-aliased image storage-written).
#pragma once

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/descriptors.h"
#include "gpu/pipelines.h"
#include "gpu/resources.h"
#include "passes/common/frame_targets.h"
#include "passes/common/pass_frame.h"

namespace salamander::passes {

class FxaaPass {
 public:
  // `exposureState`: the ExposureState buffer (passes/exposure), read with kFlagAutoExposure; it must
  // outlive the pass.
  static Result<FxaaPass> create(gpu::GpuContext& context, const SharedLayouts& layouts, VkBuffer exposureState);

  // Frees the output (no frame in flight, e.g. on resize); the next addTo() allocates it for its extent.
  void release();
  // Adds the pass reading `hdr` (`extent`) and returns the anti-aliased image, for the tone map to read.
  // `exposure`: this graph's ExposureState handle when automatic exposure ran (invalid: not read).
  // Fails only when the allocation fails.
  Result<TargetImage> addTo(frame::RenderGraph& graph, const TargetImage& hdr, VkExtent2D extent,
                            const PassFrame& frame, frame::BufferHandle exposure = {});
  void finishFrame(const frame::RenderGraph& graph);
  [[nodiscard]] VkDeviceSize bytes() const { return output_.handle() != VK_NULL_HANDLE ? output_.sizeInMemory() : 0; }

 private:
  gpu::GpuContext* context_ = nullptr;
  gpu::UniqueSampler sampler_;  // bilinear, clamp to edge (FXAA's taps between texels)
  VkBuffer exposureState_ = VK_NULL_HANDLE;
  gpu::DescriptorTable table_;
  gpu::UniquePipelineLayout layout_;
  gpu::UniquePipeline pipeline_;
  gpu::Image output_;
  VkExtent2D extent_{};
  VkImageView hdrView_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  frame::AccessState lastState_{};
  frame::ImageHandle handle_{};
};

}  // namespace salamander::passes
