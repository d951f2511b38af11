#include "output/image_file.h"

#include <cmath>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

#include "core/files.h"
#include "scene/image_decoding.h"

namespace salamander::output {

Status writePng(const std::filesystem::path& path, std::uint32_t width, std::uint32_t height,
                const std::vector<std::uint8_t>& rgba8) {
  if (rgba8.size() != static_cast<std::size_t>(width) * height * 4) {
    return makeError("{}: image data does not match {}x{}", path.string(), width, height);
  }
  if (path.has_parent_path()) {
    std::error_code code;
    std::filesystem::create_directories(path.parent_path(), code);
  }
  if (!stbi_write_png(path.c_str(), static_cast<int>(width), static_cast<int>(height), 4, rgba8.data(),
                      static_cast<int>(width * 4))) {
    return makeError("{}: cannot write PNG", path.string());
  }
  return success();
}

Result<ReadbackImage> readPng(const std::filesystem::path& path) {
  auto bytes = readBinaryFile(path);
  if (!bytes) return bytes.error();
  // The same hardened decoder as glTF textures (libspng for PNG; JPEG and WebP read too).
  auto decoded = scene::decodeImage(*bytes);
  if (!decoded) return makeError("{}: cannot read image: {}", path.string(), decoded.error().message);
  return ReadbackImage{.width = decoded->width, .height = decoded->height, .rgba8 = std::move(decoded->rgba8)};
}

float srgbToLinear(float encoded) {
  return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

float linearToSrgb(float linear) {
  return linear <= 0.0031308f ? linear * 12.92f : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

}  // namespace salamander::output
