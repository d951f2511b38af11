// Tone mapping: exposure + operator (ACES fitted, Khronos PBR Neutral, AgX, Reinhard, none) from the HDR
// image into the output target (offscreen RGBA8 sRGB/UNORM or the swapchain image).
#pragma once

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/descriptors.h"
#include "gpu/pipelines.h"
#include "passes/common/frame_targets.h"
#include "passes/common/pass_frame.h"

namespace salamander::passes {

class TonemapPass {
 public:
  static Result<TonemapPass> create(gpu::GpuContext& context, const SharedLayouts& layouts, VkFormat outputFormat);
  void bindTargets(const FrameTargets& targets);
  void addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame) const;

 private:
  gpu::UniqueSampler sampler_;
  gpu::DescriptorTable table_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  gpu::UniquePipelineLayout layout_;
  gpu::UniquePipeline pipeline_;
};

}  // namespace salamander::passes
