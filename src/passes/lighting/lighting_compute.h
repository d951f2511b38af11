// The compute path of the lighting pass: tiled deferred lighting (lighting.comp, tile constants in
// shared/lighting_types.h). Reads the same G-buffer, depth, lights and environment as the fragment path
// and writes the same HDR image, as a storage image (R16G16B16A16_SFLOAT is a format Vulkan requires to
// support storage, so no feature check is needed). Owned by LightingPass; bindTargets() must be called
// whenever the targets change (no frame may be in flight then).
#pragma once

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/descriptors.h"
#include "gpu/pipelines.h"
#include "passes/common/frame_targets.h"
#include "passes/common/pass_frame.h"

namespace salamander::passes {

class ComputeLighting {
 public:
  static Result<ComputeLighting> create(gpu::GpuContext& context, const SharedLayouts& layouts);
  // `gbufferSampler` reads the G-buffer (texelFetch: its filtering does not matter).
  void bindTargets(const FrameTargets& targets, VkSampler gbufferSampler);
  void addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame) const;

 private:
  gpu::DescriptorTable gbufferTable_;  // set 1: the G-buffer, depth and the HDR storage image
  VkDescriptorSet gbufferSet_ = VK_NULL_HANDLE;
  gpu::UniquePipelineLayout layout_;
  gpu::UniquePipeline pipeline_;
};

}  // namespace salamander::passes
