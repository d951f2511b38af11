// The visibility buffer path of the G-buffer: rasterize ids, resolve materials in compute.
//
// On the H100 only a few multiprocessors run fragment work, and the rasterized G-buffer's material
// evaluation (five texture reads, the TBN, the material table) is what its frame waits on (docs/PERF.md).
// This path rasterizes only depth plus a 32-bit id per pixel (visibility.frag: draw index and primitive),
// then does the material work in compute on every multiprocessor:
//
//   visibility draw table  transfer, animated scenes only, on frames whose transforms changed: the draw
//                    table (model matrix, mirrored flag) from this slot's staging copy
//   visibility       raster: depth (replaces the depth prepass) + R32_UINT ids, alpha mask applied here
//   material bins reset  transfer: zero the per-material bins
//   material count   compute, per 8x8 tile: count the tiles each material (and the background) appears in
//   material offsets compute, one workgroup: prefix sum -> each material's tile range + indirect dispatch
//   material scatter compute, per tile: append the tile to each of its materials' ranges
//   material resolve compute, one indirect dispatch per visible material with its texture set bound
//                    (lavapipe has no descriptor indexing): rebuild the triangle, interpolate with
//                    analytic derivatives, write the same G-buffer texels as gbuffer.frag; and one
//                    dispatch of the background bin, zeroing the G-buffer where no surface is
//
// The G-buffer it leaves is the rasterized path's (same formats, same surfaceTexel()); the lighting and
// later passes do not know which path ran. Requires DeviceCapabilities::visibilityBuffer and a scene whose
// ids fit 32 bits (supportsScene()); elsewhere the renderer uses the depth prepass + gbuffer passes.
#pragma once

#include <string>

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/descriptors.h"
#include "gpu/pipelines.h"
#include "passes/common/frame_targets.h"
#include "passes/common/pass_frame.h"

namespace salamander::passes {

// How a scene's ids are split: (drawIndex << primitiveBits) | primitive, never equal to kVisibilityNone.
struct VisibilityIdLayout {
  std::uint32_t primitiveBits = 0;
};
// The split for `scene`, or an error saying why its ids do not fit (too many draws or triangles per draw).
Result<VisibilityIdLayout> visibilityIdLayout(const upload::GpuScene& scene);

class VisibilityPass {
 public:
  // `framesInFlight`: the staging copies of the draw table an animated scene needs (none for a static one).
  static Result<VisibilityPass> create(gpu::GpuContext& context, const SharedLayouts& layouts,
                                       const upload::GpuScene& scene, std::uint32_t framesInFlight);

  // (Re)binds the targets and sizes the tile list for their extent. No frame may be in flight.
  Status bindTargets(const FrameTargets& targets);
  // Declares the passes above. `targets.visibility` must be valid.
  void addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame);
  // After the graph ran: the bins' and tiles' last accesses, for the next frame's first writes to wait on.
  void finishFrame(const frame::RenderGraph& graph);

  [[nodiscard]] VkDeviceSize bufferBytes() const {
    return drawTable_.size() * (1 + tableStaging_.size()) + bins_.size() + tiles_.size();
  }

 private:
  gpu::GpuContext* context_ = nullptr;
  const upload::GpuScene* scene_ = nullptr;
  VisibilityIdLayout ids_;
  std::uint32_t materialCount_ = 0;
  std::uint32_t tileCapacity_ = 0;
  gpu::Buffer drawTable_;  // DrawData per opaque draw; rewritten per frame for animated scenes only
  std::vector<gpu::Buffer> tableStaging_;  // per frame-in-flight slot, host-visible; animated scenes only
  std::uint64_t tableVersion_ = 0;         // the scene's transformVersion() the table holds
  frame::BufferHandle drawTableHandle_;    // imported this frame (animated scenes only)
  frame::AccessState drawTableState_;
  gpu::Buffer bins_;       // MaterialBin per material, then the background bin
  gpu::UniqueSampler idSampler_;  // nearest, for texelFetch of the ids
  gpu::Buffer tiles_;      // packed tile coordinates, sized for the extent
  gpu::DescriptorTable setTable_;  // set 2
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  gpu::UniquePipelineLayout rasterLayout_;
  gpu::UniquePipelineLayout computeLayout_;
  gpu::UniquePipeline opaquePipeline_, maskPipeline_;
  gpu::UniquePipeline countPipeline_, offsetsPipeline_, scatterPipeline_, resolvePipeline_;
  frame::BufferHandle binsHandle_, tilesHandle_;
  frame::AccessState binsState_, tilesState_;
  std::vector<std::uint32_t> visibleMaterials_;  // this frame's, sorted, + the background bin; valid until the graph executed
};

}  // namespace salamander::passes
