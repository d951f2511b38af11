// Screen-space ambient occlusion: GTAO (gtao.comp: horizon search in kAmbientOcclusionSlices screen-space
// slices and the closed-form cosine-weighted horizon integral against the projected normal) at half
// resolution (one evaluation a 2x2 pixel block, from the full-resolution reverse-Z depth and G-buffer
// normal) into a raw R16G16_SFLOAT target (visibility, view distance), then a depth-aware 4x4 denoise and
// upsample (ao_denoise.comp) into FrameTargets::ambientOcclusion (R8_UNORM, 1 = unoccluded) at full
// resolution. Both G-buffer paths write the same depth and normal, so the visibility and raster paths feed
// it the same inputs.
//
// The lighting (both paths: lib/gbuffer_read.glsl) multiplies the result into the material's occlusion
// (glTF occlusion texture), which scales only the image-based (indirect) light: sun and punctual lights
// are shadowed, not occluded.
//
// Graph passes: "ambient occlusion" (GTAO into the pass's raw target), "ambient occlusion denoise". Off
// (RenderSettings::ambientOcclusion false), no pass runs and the lighting does not read the target
// (kFlagAmbientOcclusion clear), so the image is bit-identical to a renderer without the pass.
#pragma once

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/descriptors.h"
#include "gpu/pipelines.h"
#include "gpu/resources.h"
#include "passes/common/frame_targets.h"
#include "passes/common/pass_frame.h"
#include "shared/ambient_occlusion_types.h"

namespace salamander::passes {

struct AmbientOcclusionSettings {
  float radius = 1.0f;    // world-space search radius, metres
  float strength = 1.0f;  // the factor is visibility^strength (1: physical)
};

class AmbientOcclusionPass {
 public:
  // The format of FrameTargets::ambientOcclusion, and of the raw target (shared/ambient_occlusion_types.h);
  // both are storage images.
  static constexpr VkFormat kFormat = VK_FORMAT_R8_UNORM;
  static constexpr VkFormat kRawFormat = VK_FORMAT_R16G16_SFLOAT;
  // The raw target's extent: one texel a 2x2 block of `extent`'s pixels.
  static constexpr VkExtent2D rawExtent(VkExtent2D extent) { return {(extent.width + 1) / 2, (extent.height + 1) / 2}; }
  // Whether the device can write kFormat and kRawFormat as storage images (the pass cannot run otherwise).
  static bool supported(gpu::GpuContext& context);
  // Fails where supported() is false.
  static Result<AmbientOcclusionPass> create(gpu::GpuContext& context, const SharedLayouts& layouts);

  // (Re)allocates the raw target for targets.extent and writes the sets. No frame may be in flight.
  Status bindTargets(const FrameTargets& targets);
  // Adds the two passes, writing targets.ambientOcclusion.
  void addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame,
             const AmbientOcclusionSettings& settings);
  // After the graph ran: remembers the raw target's final state for the next frame's import.
  void finishFrame(const frame::RenderGraph& graph);
  [[nodiscard]] VkDeviceSize bytes() const { return raw_ ? raw_.sizeInMemory() : 0; }

 private:
  void dispatch(VkCommandBuffer commandBuffer, VkPipeline pipeline, VkDescriptorSet set, const PassFrame& frame,
                VkExtent2D extent) const;

  gpu::UniqueSampler sampler_;  // nearest, clamp: every read is a texelFetch
  gpu::DescriptorTable table_;
  gpu::UniquePipelineLayout layout_;
  gpu::UniquePipeline gtao_, denoise_;
  gpu::GpuContext* context_ = nullptr;
  gpu::Image raw_;  // GTAO's undenoised visibility and view distance, kRawFormat at rawExtent(target extent)
  frame::AccessState rawState_;
  frame::ImageHandle rawHandle_;
  VkDescriptorSet gtaoSet_ = VK_NULL_HANDLE;
  VkDescriptorSet denoiseSet_ = VK_NULL_HANDLE;
  shared::AmbientOcclusionPushConstants push_{};  // this frame's, recorded by both passes
};

}  // namespace salamander::passes
