// Automatic exposure, all on the GPU (no readback): "exposure histogram" bins the log2 luminance of the
// final HDR image (256 bins over a fixed 32 EV range, shared-memory atomics: luminance_histogram.comp),
// "exposure adapt" averages the pixels between the 10th and 90th percentiles, moves the adapted
// luminance towards it exponentially with a time constant, and writes the multiplier that maps it to
// middle grey (0.18) into ExposureState (exposure_adapt.comp), which the tone map reads in the same frame
// (kFlagAutoExposure). The state persists from frame to frame; it starts at the luminance that middle
// grey exposes to itself (multiplier 1 without compensation: today's fixed default). NaN, infinite and
// non-positive luminances are not counted.
#pragma once

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/descriptors.h"
#include "gpu/pipelines.h"
#include "gpu/resources.h"
#include "passes/common/frame_targets.h"
#include "shared/exposure_types.h"

namespace salamander::passes {

struct ExposureSettings {
  float frameSeconds = 1.0f / 60.0f;  // the time this frame advances the adaptation
  float timeConstantSeconds = 1.0f;   // tau: the remaining difference shrinks by exp(-dt / tau) a frame
  float compensationEv = 0.0f;        // multiplier *= 2^compensationEv
};

class ExposurePass {
 public:
  static constexpr float kMiddleGrey = 0.18f;
  static constexpr float kLowPercentile = 0.1f;
  static constexpr float kHighPercentile = 0.9f;

  static Result<ExposurePass> create(gpu::GpuContext& context);

  // The ExposureState buffer (storage), for the tone map's descriptor sets: valid for the pass's lifetime.
  [[nodiscard]] VkBuffer stateBuffer() const { return state_.handle(); }
  // Imports the state buffer into `graph` (every frame the tone map binds it) and returns its handle.
  frame::BufferHandle importState(frame::RenderGraph& graph);
  // Adds "exposure histogram" of `hdr` and "exposure adapt" (and, on the first use, "exposure reset").
  // importState() must have been called on this graph first.
  void addTo(frame::RenderGraph& graph, const TargetImage& hdr, VkExtent2D extent, const ExposureSettings& settings);
  // The targets changed (no frame in flight): the next addTo() rewrites the set for its hdr view.
  void forgetTargets() { hdrView_ = VK_NULL_HANDLE; }
  // Starts the adaptation over from the initial state on the next addTo().
  void reset() { initialized_ = false; }
  // After the graph ran: remembers the buffers' final states for the next frame's imports.
  void finishFrame(const frame::RenderGraph& graph);

 private:
  gpu::UniqueSampler sampler_;
  gpu::DescriptorTable table_;
  gpu::UniquePipelineLayout layout_;
  gpu::UniquePipeline histogramPipeline_, adaptPipeline_;
  gpu::Buffer histogram_, state_;
  frame::AccessState histogramState_, stateState_;
  frame::BufferHandle histogramHandle_, stateHandle_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  VkImageView hdrView_ = VK_NULL_HANDLE;  // the hdr view the set holds
  bool initialized_ = false;  // the buffers hold a state (the reset ran)
  shared::ExposurePushConstants push_{};
};

}  // namespace salamander::passes
