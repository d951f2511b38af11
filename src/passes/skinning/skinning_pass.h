// Skinning and morph targets on the GPU (issue 14): one compute pass, "skinning", first in the frame, that
// poses every deformed primitive of every instance (upload/gpu_deformation.h: the jobs) into its output
// vertices in the scene's vertex buffer, keeping the positions it overwrites as the previous frame's
// (GpuDeformation::previousPositions, for motion vectors). Every pass that reads vertices afterwards
// (shadow cascades, depth prepass, G-buffer, visibility and its resolve, forward blend) declares its read of
// PassFrame::vertices, so the graph orders it after this write.
//
// Per frame slot: one host-visible buffer of joint matrices (then their normal matrices) and one of morph
// weights, filled from GpuDeformation::frame when the pass is added (the slot's previous frame is complete
// by then: the frame ring waits for it). A scene that deforms nothing gets no pass at all.
#pragma once

#include <optional>
#include <vector>

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/descriptors.h"
#include "gpu/pipelines.h"
#include "gpu/resources.h"
#include "upload/gpu_scene.h"

namespace salamander::passes {

class SkinningPass {
 public:
  // Nothing (no pass) when the scene deforms nothing.
  static Result<std::optional<SkinningPass>> create(gpu::GpuContext& context, const upload::GpuScene& scene,
                                                    std::uint32_t framesInFlight);

  struct Handles {
    frame::BufferHandle vertices;           // the scene's vertex buffer, posed
    frame::BufferHandle previousPositions;  // vec4 per posed vertex: the frame before
  };
  // Uploads this pose into the slot's buffers and adds the pass. The first frame (and the first after
  // resetHistory()) sets the previous positions to the current ones.
  Handles addTo(frame::RenderGraph& graph, std::uint32_t slot);
  // After the graph ran: remembers the buffers' final states for the next frame's imports.
  void finishFrame(const frame::RenderGraph& graph);
  // The next frame has no history: its previous positions are its own (a camera cut, a time jump).
  void resetHistory() { resetHistory_ = true; }

 private:
  struct Slot {
    gpu::Buffer joints;   // mat4[jointMatrixCount] joint matrices, then as many normal matrices
    gpu::Buffer weights;  // float[weightCount]
    VkDescriptorSet set = VK_NULL_HANDLE;
  };
  const upload::GpuScene* scene_ = nullptr;
  gpu::DescriptorTable table_;
  gpu::UniquePipelineLayout layout_;
  gpu::UniquePipeline pipeline_;
  std::vector<Slot> slots_;
  Handles handles_;
  frame::AccessState verticesState_;
  frame::AccessState previousState_;
  bool resetHistory_ = true;
};

}  // namespace salamander::passes
