// Physically based bloom (Jimenez 2014, "Next Generation Post Processing in Call of Duty: Advanced
// Warfare"): the HDR image is filtered down a chain of up to kBloomMaxLevels half-size levels
// (R16G16B16A16_SFLOAT, level 0 at half resolution) with a 13-tap filter, then back up with a 3x3 tent,
// each level adding the upsampled sum of the levels below it; finally hdr = mix(hdr, bloom, strength) with
// bloom = tent(level 0) / level count. Every filter's weights sum to one, so bloom has the image's mean and
// the mix keeps the image's total radiance (exactly for even level sizes: see sampler_; odd sizes
// lose or gain a little at the borders).
//
// Graph passes, in order: "bloom downsample N" (N = 0 .. levels-1), "bloom upsample N" (N = levels-2 .. 0),
// "bloom composite" (hdr read-write as a storage image). At strength <= 0 nothing is added and no level is
// allocated: the pass costs nothing.
#pragma once

#include <array>
#include <vector>

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/descriptors.h"
#include "gpu/pipelines.h"
#include "gpu/resources.h"
#include "passes/common/frame_targets.h"
#include "shared/bloom_types.h"

namespace salamander::passes {

class BloomPass {
 public:
  static Result<BloomPass> create(gpu::GpuContext& context);

  // Frees the levels (the caller guarantees no frame is in flight, e.g. on resize); the next addTo() with
  // a strength above zero allocates them for its extent.
  void releaseLevels();
  // Adds the bloom passes on `hdr` (extent `extent`; an R16G16B16A16_SFLOAT storage image) when
  // strength > 0, allocating the levels on first use. Fails only when an allocation fails.
  Status addTo(frame::RenderGraph& graph, const TargetImage& hdr, VkExtent2D extent, float strength);
  // After the graph ran: remembers the levels' final states for the next frame's imports.
  void finishFrame(const frame::RenderGraph& graph);

  // The number of levels for a full-resolution extent: halve until a side would fall below 1, at most
  // kBloomMaxLevels.
  static std::uint32_t levelCountFor(VkExtent2D extent);
  [[nodiscard]] VkDeviceSize bytes() const;

 private:
  Status allocateLevels(VkExtent2D extent);
  void dispatch(VkCommandBuffer commandBuffer, VkPipeline pipeline, VkDescriptorSet set, VkExtent2D source,
                VkExtent2D target, float strength) const;

  gpu::GpuContext* context_ = nullptr;
  // Bilinear, mirrored repeat: with even level sizes the mirrored image is periodic and every filter's
  // weights split evenly over the texels it decimates, so the chain keeps the mean exactly (clamp to edge
  // lost 3.5% of a centred block's energy on a 128x128 image).
  gpu::UniqueSampler sampler_;
  gpu::DescriptorTable table_;
  gpu::UniquePipelineLayout layout_;
  gpu::UniquePipeline downsample_, upsample_, composite_;

  VkExtent2D extent_{};  // the full-resolution extent the levels were allocated for ({0,0}: none)
  VkImageView hdrView_ = VK_NULL_HANDLE;  // the hdr view the composite set holds
  std::vector<gpu::Image> levels_;
  std::vector<frame::AccessState> lastStates_;        // per level
  std::vector<frame::ImageHandle> handles_;           // per level, this frame's graph
  // Sets: downsample N reads level N-1 (the hdr for N = 0) and writes level N; upsample N reads level N+1
  // and adds into level N; the composite reads level 0 and writes the hdr.
  std::array<VkDescriptorSet, shared::kBloomMaxLevels> downsampleSets_{};
  std::array<VkDescriptorSet, shared::kBloomMaxLevels> upsampleSets_{};
  VkDescriptorSet compositeSet_ = VK_NULL_HANDLE;
};

}  // namespace salamander::passes
