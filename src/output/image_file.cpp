#include "output/image_file.h"

#include <cmath>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>
#include <stb_image.h>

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
  int width = 0;
  int height = 0;
  int channels = 0;
  stbi_uc* pixels = stbi_load(path.c_str(), &width, &height, &channels, 4);
  if (!pixels) return makeError("{}: cannot read image: {}", path.string(), stbi_failure_reason());
  ReadbackImage image{.width = static_cast<std::uint32_t>(width), .height = static_cast<std::uint32_t>(height)};
  image.rgba8.assign(pixels, pixels + static_cast<std::size_t>(width) * height * 4);
  stbi_image_free(pixels);
  return image;
}

float srgbToLinear(float encoded) {
  return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

float linearToSrgb(float linear) {
  return linear <= 0.0031308f ? linear * 12.92f : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

}  // namespace salamander::output
