// Mip chains of RGBA8 images, made on the CPU once (at decode time, on the image decoder's worker threads)
// so that the texture cache can store them and the uploader copies every level instead of generating it
// on the device (on lavapipe those blits were half of a cold Sponza load: docs/PERF.md, "Scene load").
//
// Sizes: level n+1 is floor(level n / 2) in each dimension, at least 1, down to 1x1: the chain Vulkan's
// blit path made, and the count gpu::mipCountFor gives (the uploader checks the two agree).
//
// Filter: a box filter over each destination texel's footprint in the level above. For an even size that is
// the plain 2x2 average; for an odd one (5 -> 2) each destination texel covers 2.5 source texels, the
// middle one counting half to each side, so no texel is dropped and the mean of the image is kept.
// Colour spaces: sRGB images (base colour, emissive) are averaged in linear light (decoded through a
// 256-entry table, the result encoded back with exact rounding); their alpha, and every channel of linear
// data (normals, metallic-roughness, occlusion), is averaged as stored. Each level is made from the 8-bit
// level above it, as the blits did.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "scene/cpu_scene.h"

namespace salamander::scene {

// Levels of a width x height chain, level 0 included.
std::uint32_t mipLevelCount(std::uint32_t width, std::uint32_t height);

struct MipLevel {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::size_t offset = 0;  // in Image::mipLevels bytes (level 1 at 0)
  [[nodiscard]] std::size_t bytes() const { return std::size_t{width} * height * 4; }
};

// Levels 1.. of a width x height RGBA8 chain, where each starts in the packed bytes of Image::mipLevels.
std::vector<MipLevel> mipLevelsBelowZero(std::uint32_t width, std::uint32_t height);
// Bytes of levels 1.. of a width x height RGBA8 chain (0 for 1x1).
std::size_t mipChainBytes(std::uint32_t width, std::uint32_t height);

// Levels 1.. of `levelZero` (width x height RGBA8, tightly packed), packed one after another.
std::vector<std::uint8_t> generateMipChain(std::uint32_t width, std::uint32_t height,
                                           std::span<const std::uint8_t> levelZero, ColorSpace colorSpace);

// Fills image.mipLevels for every colour space in `colorSpaces` that is still empty there.
void generateMipChains(Image& image, ColorSpaces colorSpaces);

// The colour spaces each of `imageCount` images is sampled in by the materials' texture slots
// (materialTextureSlots, extensionTextureSlots). An image no material uses gets none: nothing will upload it.
std::vector<ColorSpaces> imageColorSpaces(std::span<const Material> materials, std::span<const Texture> textures,
                                          std::size_t imageCount);

// sRGB transfer function through the tables the filter uses; exact to the rounding of the 8-bit code.
float srgbToLinear(std::uint8_t code);
std::uint8_t linearToSrgb(float linear);

}  // namespace salamander::scene
