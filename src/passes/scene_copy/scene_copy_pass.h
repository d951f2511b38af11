// The scene copy of KHR_materials_transmission: after the opaque frame is lit (lighting, background,
// forward materials) and before the transmissive draws, the HDR image is copied into an image of the same
// size with a full mip chain (R16G16B16A16_SFLOAT, each level the 2x2 box mean of the one above). The
// transmission pass (passes/transmission) samples it along the refracted ray, the level chosen from
// roughness and ior, as the Khronos Sample Viewer samples its copy of the opaque scene.
//
// Graph passes: "scene copy 0" (hdr sampled -> level 0) then "scene copy N" (level N-1 -> level N), one
// compute dispatch each; every level is its own graph resource, so the graph orders each level's write
// before the next level's read. Added only when a transmissive draw is visible (the renderer checks): a
// frame without one records nothing and allocates nothing. The image is allocated on first use and kept
// for that extent (about 88 MiB at 3840x2160: 8 bytes a texel, 4/3 for the mips).
#pragma once

#include <array>
#include <vector>

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/descriptors.h"
#include "gpu/pipelines.h"
#include "gpu/resources.h"
#include "passes/common/frame_targets.h"
#include "shared/transmission_types.h"

namespace salamander::passes {

// What a reader of the copy declares and binds: every level's handle (declare each SampledFragment) and
// the view over all levels.
struct SceneCopy {
  std::vector<frame::ImageHandle> levels;
  VkImageView view = VK_NULL_HANDLE;
  VkExtent2D extent{};
  std::uint64_t generation = 0;  // advances with every (re)allocation: a set that holds `view` must be rewritten
};

class SceneCopyPass {
 public:
  static Result<SceneCopyPass> create(gpu::GpuContext& context);

  // Frees the image (the caller guarantees no frame is in flight, e.g. on resize).
  void releaseImage();
  // Adds the copy of `hdr` (extent `extent`, sampled), allocating the image on first use or a new extent.
  // Fails only when the allocation fails.
  Result<SceneCopy> addTo(frame::RenderGraph& graph, const TargetImage& hdr, VkExtent2D extent);
  // After the graph ran: remembers the levels' final states for the next frame's imports.
  void finishFrame(const frame::RenderGraph& graph);
  [[nodiscard]] VkDeviceSize bytes() const { return image_ ? image_.sizeInMemory() : 0; }

 private:
  Status allocate(VkExtent2D extent, VkImageView hdrView);

  gpu::GpuContext* context_ = nullptr;
  gpu::UniqueSampler sampler_;  // bilinear, clamp to edge, level 0 of each single-level view
  gpu::DescriptorTable table_;
  gpu::UniquePipelineLayout layout_;
  gpu::UniquePipeline downsample_;

  VkExtent2D extent_{};
  std::uint64_t generation_ = 0;
  VkImageView hdrView_ = VK_NULL_HANDLE;
  gpu::Image image_;
  std::vector<gpu::UniqueImageView> levelViews_;  // one single-level view per level
  std::array<VkDescriptorSet, shared::kSceneCopyMaxMips> sets_{};  // set N: source of level N, level N
  std::vector<frame::AccessState> lastStates_;   // per level
  std::vector<frame::ImageHandle> handles_;      // per level, this frame's graph
};

}  // namespace salamander::passes
