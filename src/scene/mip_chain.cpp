// CPU mip chains (see mip_chain.h for sizes and filter). Two paths: the common one, an even size halved
// (every level of a power-of-two texture but the last ones of a non-square one), averages 2x2 blocks with
// no weights at all; any other step goes through per-axis footprint weights (at most three taps an axis).
#include "scene/mip_chain.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "scene/fresh_memory.h"

namespace salamander::scene {
namespace {

double decodeSrgb(double encoded) {
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

// Decoding is one table read. Encoding rounds exactly (to the code whose decoded value is nearest in the
// encoded domain, as round(encode(x) * 255) does): thresholds[c] is the linear value from which code c + 1
// is chosen, and a table over 4096 buckets of the linear range gives the code at each bucket's start, so an
// encode is one table read plus at most two comparisons (the thresholds are at least 1/3294 apart, the
// steepest slope of the curve, more than a bucket). std::pow per channel would cost ~20x more.
struct SrgbTables {
  static constexpr int kBuckets = 4096;
  std::array<float, 256> toLinear{};
  std::array<float, 255> thresholds{};
  std::array<std::uint8_t, kBuckets + 1> firstCode{};

  SrgbTables() {
    for (int code = 0; code < 256; ++code) {
      toLinear[static_cast<std::size_t>(code)] = static_cast<float>(decodeSrgb(code / 255.0));
    }
    for (int code = 0; code < 255; ++code) {
      thresholds[static_cast<std::size_t>(code)] = static_cast<float>(decodeSrgb((code + 0.5) / 255.0));
    }
    std::size_t code = 0;
    for (int bucket = 0; bucket <= kBuckets; ++bucket) {
      const float start = static_cast<float>(bucket) / kBuckets;
      while (code < thresholds.size() && start >= thresholds[code]) ++code;
      firstCode[static_cast<std::size_t>(bucket)] = static_cast<std::uint8_t>(code);
    }
  }

  [[nodiscard]] std::uint8_t encode(float linear) const {
    if (!(linear > 0.0f)) return 0;  // also NaN
    if (linear >= 1.0f) return 255;
    const auto bucket = static_cast<std::size_t>(linear * kBuckets);
    std::size_t code = firstCode[bucket];
    while (code < thresholds.size() && linear >= thresholds[code]) ++code;
    return static_cast<std::uint8_t>(code);
  }
};

const SrgbTables& srgbTables() {
  static const SrgbTables tables;  // built once, thread-safe (the decoder's workers share it)
  return tables;
}

std::uint8_t roundToByte(float value) {
  return static_cast<std::uint8_t>(std::clamp(std::floor(value + 0.5f), 0.0f, 255.0f));
}

// The even step: every destination texel is the mean of a 2x2 block.
void halveEven(const std::uint8_t* source, std::uint32_t sourceWidth, std::uint8_t* destination,
               std::uint32_t width, std::uint32_t height, ColorSpace colorSpace) {
  const SrgbTables& srgb = srgbTables();
  const std::size_t sourceRow = std::size_t{sourceWidth} * 4;
  for (std::uint32_t y = 0; y < height; ++y) {
    const std::uint8_t* top = source + std::size_t{2} * y * sourceRow;
    const std::uint8_t* bottom = top + sourceRow;
    std::uint8_t* out = destination + std::size_t{y} * width * 4;
    for (std::uint32_t x = 0; x < width; ++x, top += 8, bottom += 8, out += 4) {
      if (colorSpace == ColorSpace::Srgb) {
        for (int channel = 0; channel < 3; ++channel) {
          const float sum = srgb.toLinear[top[channel]] + srgb.toLinear[top[channel + 4]] +
                            srgb.toLinear[bottom[channel]] + srgb.toLinear[bottom[channel + 4]];
          out[channel] = srgb.encode(sum * 0.25f);
        }
      }
      // Bytes as stored (linear data, and the alpha of sRGB images); +2 rounds half up.
      for (int channel = colorSpace == ColorSpace::Srgb ? 3 : 0; channel < 4; ++channel) {
        out[channel] = static_cast<std::uint8_t>((top[channel] + top[channel + 4] + bottom[channel] +
                                                  bottom[channel + 4] + 2u) >> 2);
      }
    }
  }
}

// The source texels a destination texel covers along one axis, with the share of its footprint in each.
struct Taps {
  std::array<std::uint32_t, 3> index{};
  std::array<float, 3> weight{};
  std::uint32_t count = 0;
};

// Destination texel d covers [d * source / destination, (d + 1) * source / destination) of the source;
// scaled by `destination` the bounds are integers, so the overlaps are exact.
std::vector<Taps> tapsAlong(std::uint32_t source, std::uint32_t destination) {
  std::vector<Taps> taps(destination);
  for (std::uint64_t d = 0; d < destination; ++d) {
    const std::uint64_t begin = d * source;
    const std::uint64_t end = (d + 1) * source;
    Taps& tap = taps[d];
    for (std::uint64_t s = begin / destination; s * destination < end && s < source; ++s) {
      const std::uint64_t overlap = std::min(end, (s + 1) * destination) - std::max(begin, s * destination);
      SALAMANDER_CHECK(tap.count < tap.index.size(), "a mip footprint wider than three texels");
      tap.index[tap.count] = static_cast<std::uint32_t>(s);
      tap.weight[tap.count] = static_cast<float>(static_cast<double>(overlap) / static_cast<double>(source));
      ++tap.count;
    }
  }
  return taps;
}

// Any other step (an odd size, or one side already 1): separable footprint weights.
void reduceWeighted(const std::uint8_t* source, std::uint32_t sourceWidth, std::uint32_t sourceHeight,
                    std::uint8_t* destination, std::uint32_t width, std::uint32_t height, ColorSpace colorSpace) {
  const SrgbTables& srgb = srgbTables();
  const std::vector<Taps> columns = tapsAlong(sourceWidth, width);
  const std::vector<Taps> rows = tapsAlong(sourceHeight, height);
  const int encodedChannels = colorSpace == ColorSpace::Srgb ? 3 : 0;
  for (std::uint32_t y = 0; y < height; ++y) {
    const Taps& row = rows[y];
    for (std::uint32_t x = 0; x < width; ++x) {
      const Taps& column = columns[x];
      float sums[4] = {0.0f, 0.0f, 0.0f, 0.0f};
      for (std::uint32_t j = 0; j < row.count; ++j) {
        for (std::uint32_t i = 0; i < column.count; ++i) {
          const float weight = row.weight[j] * column.weight[i];
          const std::uint8_t* texel = source + (std::size_t{row.index[j]} * sourceWidth + column.index[i]) * 4;
          for (int channel = 0; channel < 4; ++channel) {
            const float value = channel < encodedChannels ? srgb.toLinear[texel[channel]] : float(texel[channel]);
            sums[channel] += weight * value;
          }
        }
      }
      std::uint8_t* out = destination + (std::size_t{y} * width + x) * 4;
      for (int channel = 0; channel < 4; ++channel) {
        out[channel] = channel < encodedChannels ? srgb.encode(sums[channel]) : roundToByte(sums[channel]);
      }
    }
  }
}

}  // namespace

std::uint32_t mipLevelCount(std::uint32_t width, std::uint32_t height) {
  std::uint32_t levels = 1;
  for (std::uint32_t size = std::max(width, height); size > 1; size >>= 1) ++levels;
  return levels;
}

std::vector<MipLevel> mipLevelsBelowZero(std::uint32_t width, std::uint32_t height) {
  std::vector<MipLevel> levels;
  std::size_t offset = 0;
  const std::uint32_t count = mipLevelCount(width, height);
  for (std::uint32_t level = 1; level < count; ++level) {
    width = std::max(1u, width / 2);
    height = std::max(1u, height / 2);
    levels.push_back({.width = width, .height = height, .offset = offset});
    offset += levels.back().bytes();
  }
  return levels;
}

std::size_t mipChainBytes(std::uint32_t width, std::uint32_t height) {
  const std::vector<MipLevel> levels = mipLevelsBelowZero(width, height);
  return levels.empty() ? 0 : levels.back().offset + levels.back().bytes();
}

std::vector<std::uint8_t> generateMipChain(std::uint32_t width, std::uint32_t height,
                                           std::span<const std::uint8_t> levelZero, ColorSpace colorSpace) {
  SALAMANDER_CHECK(levelZero.size() == std::size_t{width} * height * 4, "mip level 0 does not match its size");
  const std::vector<MipLevel> levels = mipLevelsBelowZero(width, height);
  std::vector<std::uint8_t> chain = freshBytes(mipChainBytes(width, height));
  const std::uint8_t* source = levelZero.data();
  std::uint32_t sourceWidth = width;
  std::uint32_t sourceHeight = height;
  for (const MipLevel& level : levels) {
    std::uint8_t* destination = chain.data() + level.offset;
    if (sourceWidth == 2 * level.width && sourceHeight == 2 * level.height) {
      halveEven(source, sourceWidth, destination, level.width, level.height, colorSpace);
    } else {
      reduceWeighted(source, sourceWidth, sourceHeight, destination, level.width, level.height, colorSpace);
    }
    source = destination;
    sourceWidth = level.width;
    sourceHeight = level.height;
  }
  return chain;
}

void generateMipChains(Image& image, ColorSpaces colorSpaces) {
  for (const ColorSpace space : {ColorSpace::Srgb, ColorSpace::Linear}) {
    if ((colorSpaces & colorSpaceBit(space)) == 0 || !image.mipChain(space).empty()) continue;
    image.mipChain(space) = generateMipChain(image.width, image.height, image.rgba8, space);
  }
}

std::vector<ColorSpaces> imageColorSpaces(std::span<const Material> materials, std::span<const Texture> textures,
                                          std::size_t imageCount) {
  std::vector<ColorSpaces> spaces(imageCount, 0);
  for (const Material& material : materials) {
    std::vector<MaterialTextureSlot> slots;
    for (const MaterialTextureSlot& slot : materialTextureSlots(material)) slots.push_back(slot);
    for (const MaterialTextureSlot& slot : extensionTextureSlots(material)) slots.push_back(slot);
    for (const MaterialTextureSlot& slot : slots) {
      const int texture = slot.slot->texture;
      if (texture < 0 || static_cast<std::size_t>(texture) >= textures.size()) continue;
      const int image = textures[static_cast<std::size_t>(texture)].image;
      if (image < 0 || static_cast<std::size_t>(image) >= imageCount) continue;
      spaces[static_cast<std::size_t>(image)] |= colorSpaceBit(slot.colorSpace);
    }
  }
  return spaces;
}

float srgbToLinear(std::uint8_t code) { return srgbTables().toLinear[code]; }

std::uint8_t linearToSrgb(float linear) { return srgbTables().encode(linear); }

}  // namespace salamander::scene
