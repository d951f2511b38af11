// The equirectangular (latitude-longitude) mapping used for every environment in the project. It matches
// the Khronos glTF Sample Viewer at its default environment rotation, so an .hdr lights a model the same
// way there and here. GLSL mirrors these two functions exactly; change them together.
//
// For a world direction r (Y up), with w = (r.z, r.y, -r.x):
//   u = 0.5 + atan2(w.z, w.x) / (2 pi)     u = 0 is the left column, u = 1 the right edge
//   v = acos(w.y) / pi                      v = 0 is the top row (+Y, the zenith), v = 1 the bottom (-Y)
// So the panorama's centre (u = 0.5, v = 0.5) looks along +Z, u = 0.25 along +X and u = 0.75 along -X.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

namespace salamander::scene {

inline constexpr float kEquirectPi = 3.14159265358979323846f;

// uv in [0,1]^2 for any non-zero direction (it need not be normalised).
inline glm::vec2 directionToEquirect(glm::vec3 direction) {
  const glm::vec3 unit = glm::normalize(direction);
  const glm::vec3 rotated{unit.z, unit.y, -unit.x};
  const float u = 0.5f + std::atan2(rotated.z, rotated.x) / (2.0f * kEquirectPi);
  const float v = std::acos(std::clamp(rotated.y, -1.0f, 1.0f)) / kEquirectPi;
  return {u, v};
}

// The unit direction that directionToEquirect maps to uv (its exact inverse away from the poles, where
// every u gives the same direction, and the u = 0 / u = 1 seam, where both give the same direction).
inline glm::vec3 equirectToDirection(glm::vec2 uv) {
  const float azimuth = (uv.x - 0.5f) * 2.0f * kEquirectPi;  // atan2(w.z, w.x)
  const float polar = uv.y * kEquirectPi;                    // acos(w.y)
  const float sinPolar = std::sin(polar);
  const glm::vec3 rotated{sinPolar * std::cos(azimuth), std::cos(polar), sinPolar * std::sin(azimuth)};
  return {-rotated.z, rotated.y, rotated.x};  // undo w = (r.z, r.y, -r.x)
}

// The direction through the centre of texel (x, y) of a width x height panorama.
inline glm::vec3 equirectTexelDirection(std::uint32_t x, std::uint32_t y, std::uint32_t width,
                                        std::uint32_t height) {
  return equirectToDirection({(static_cast<float>(x) + 0.5f) / static_cast<float>(width),
                              (static_cast<float>(y) + 0.5f) / static_cast<float>(height)});
}

}  // namespace salamander::scene
