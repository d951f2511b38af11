// 4 OUTPUT (headless): the renderer's output image without a surface, and its readback. The frame graph
// copies the output into a host-visible buffer at the end of the frame; after that frame's submission has
// completed, read() returns the pixels. Used by `--headless`, tests and the benchmark.
#pragma once

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/resources.h"
#include "output/image_file.h"
#include "passes/common/frame_targets.h"

namespace salamander::output {

class OffscreenTarget {
 public:
  // format: R8G8B8A8_SRGB (default output), R8G8B8A8_UNORM (gamma output), or R32G32B32A32_SFLOAT (linear
  // values for tests).
  static Result<OffscreenTarget> create(gpu::GpuContext& context, VkExtent2D extent, VkFormat format);

  // Imports the output image (contents discarded) for this frame.
  passes::TargetImage import(frame::RenderGraph& graph);
  // Adds the copy into the readback buffer; call after the renderer's passes. `enabled` false skips it
  // (frames whose pixels nobody reads).
  void addReadback(frame::RenderGraph& graph, bool enabled);
  void finishFrame(const frame::RenderGraph& graph);

  // The pixels of the last frame that had a readback; that frame's submission must have completed.
  [[nodiscard]] ReadbackImage read() const;
  [[nodiscard]] VkExtent2D extent() const { return image_.extent(); }
  [[nodiscard]] VkFormat format() const { return image_.format(); }

 private:
  gpu::Image image_;
  gpu::Buffer readback_;
  frame::AccessState lastState_;
  frame::ImageHandle handle_;
  frame::BufferHandle readbackHandle_;
  frame::AccessState readbackState_;
};

}  // namespace salamander::output
