// Reading baked environment images back to the CPU (for `salamander ibl` output and for tests).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/resources.h"

namespace salamander::passes {

// The state every Environment image is left in: SHADER_READ_ONLY_OPTIMAL, last accessed by sampled reads
// in fragment or compute shaders, with every earlier write already made visible to those reads.
frame::AccessState environmentReadState();

// One mip of some layers of an image as floats: values[((layer * height) + y) * width + x) * channels + c].
struct ImageReadback {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::uint32_t layers = 0;
  std::uint32_t channels = 0;
  std::vector<float> values;

  [[nodiscard]] float at(std::uint32_t layer, std::uint32_t x, std::uint32_t y, std::uint32_t channel) const {
    return values[((static_cast<std::size_t>(layer) * height + y) * width + x) * channels + channel];
  }
  // Layer `layer` expanded to RGBA (missing channels: 0, alpha 1), e.g. for scene::writeHdr.
  [[nodiscard]] std::vector<float> layerRgba(std::uint32_t layer) const;
};

// Copies mip `mip`, layers [baseLayer, baseLayer + layerCount) of `image` into a host buffer and converts
// it to floats. Contract: the image is in environmentReadState() and is left in it. Supported formats:
// R16G16B16A16_SFLOAT, R16G16_SFLOAT, R32G32B32A32_SFLOAT (anything else is an error). Blocks until done.
Result<ImageReadback> readImage(gpu::GpuContext& context, const gpu::Image& image, std::uint32_t mip,
                                std::uint32_t baseLayer, std::uint32_t layerCount);

}  // namespace salamander::passes
