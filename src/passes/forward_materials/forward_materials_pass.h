// The materials with a KHR_materials_* shading extension (unlit, ior, specular, clearcoat, sheen): after the
// deferred lighting and the skybox, their opaque and alpha-mask draws are redrawn with the depth test EQUAL
// (read-only) against the depth their geometry already wrote in the prepass or the visibility pass, and
// each covered pixel of the HDR image is overwritten with the layered material (lib/layered_material.glsl),
// lit by the same sun, shadows, punctual lights and IBL. Draws of other materials are not touched, so a
// scene without extensions records nothing here. Runs for the final view and the extension debug views.
#pragma once

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/pipelines.h"
#include "passes/common/frame_targets.h"
#include "passes/common/pass_frame.h"

namespace salamander::passes {

class ForwardMaterialsPass {
 public:
  static Result<ForwardMaterialsPass> create(gpu::GpuContext& context, const SharedLayouts& layouts);
  // Adds nothing when no visible draw has an extension material, or for a debug view the extensions
  // do not change.
  void addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame) const;

 private:
  gpu::UniquePipelineLayout layout_;
  gpu::UniquePipeline pipeline_;
};

}  // namespace salamander::passes
