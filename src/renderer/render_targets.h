// The renderer's own images: depth, G-buffer, HDR, the shadow map and (where the device runs the
// visibility path) the visibility ids; with it, the G-buffer targets are also storage images (written by
// the material resolve). Recreated on resize (only when no
// frame is in flight). Each target's last access is carried from one frame's graph to the next so that
// the next frame's first write waits for the previous frame's reads (the contents are discarded: every
// target is fully rewritten each frame).
#pragma once

#include <vector>

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/resources.h"
#include "passes/common/frame_targets.h"

namespace salamander::renderer {

class RenderTargets {
 public:
  // `ambientOcclusionStorage`: the ambient occlusion target is also a storage image (the pass can run).
  static Result<RenderTargets> create(gpu::GpuContext& context, VkExtent2D extent, std::uint32_t shadowResolution,
                                      bool visibilityBuffer, bool ambientOcclusionStorage);

  // Imports every target into `graph` (layout UNDEFINED: discarded) and fills `targets` (not the output).
  // With `keepShadowMap` the shadow map keeps its layout and contents (cached cascades: ShadowCache).
  void importInto(frame::RenderGraph& graph, passes::FrameTargets& targets, bool keepShadowMap = false) const;
  // Remembers the final states after the graph ran, for the next frame's import.
  void rememberStates(const frame::RenderGraph& graph, const passes::FrameTargets& targets);

  [[nodiscard]] VkExtent2D extent() const { return extent_; }
  [[nodiscard]] const gpu::Image& shadowMap() const { return shadowMap_; }
  [[nodiscard]] VkDeviceSize bytes() const;

 private:
  // Every target with the FrameTargets member that describes it, in one fixed order.
  struct Target {
    const gpu::Image* image;
    passes::TargetImage passes::FrameTargets::*member;
  };
  [[nodiscard]] std::vector<Target> targetList() const;

  VkExtent2D extent_{};
  gpu::Image depth_, albedo_, normal_, parameters_, emissive_, hdr_, shadowMap_;
  gpu::Image visibility_;  // empty without the visibility path
  // R8_UNORM; the lighting samples it every frame (reads it only with AO on), so it keeps its layout and
  // contents from frame to frame; the renderer clears it to 1 once after creation.
  gpu::Image ambientOcclusion_;
  std::vector<gpu::UniqueImageView> cascadeViews_;
  std::vector<frame::AccessState> lastStates_;  // in targetList() order
};

}  // namespace salamander::renderer
