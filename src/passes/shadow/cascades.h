// Cascaded shadow map fitting (CPU only, unit-tested without a GPU). The view frustum up to
// `shadowDistance` is split with the practical split scheme (lambda blend of log and uniform splits);
// each cascade is fitted with a bounding sphere (its size does not change as the camera rotates) and its
// centre snapped to whole shadow-map texels in light space, so shadows do not shimmer when the camera moves
// (or to coarser steps with a margin, so that cached cascades stay valid: CascadeInput::cacheSnapTexels).
// Depth range covers the scene's bounds along the light so that off-screen casters still cast.
#pragma once

#include <array>

#include <glm/glm.hpp>

#include "scene/cpu_scene.h"
#include "shared/frame_types.h"

namespace salamander::passes {

struct CascadeInput {
  glm::mat4 view{1.0f};
  float yfov = 0.785f;
  float aspect = 1.0f;
  float znear = 0.05f;
  float shadowDistance = 50.0f;
  glm::vec3 towardsSun{0.0f, 1.0f, 0.0f};  // unit vector from the surface to the sun
  scene::Bounds sceneBounds;
  std::uint32_t resolution = 1024;
  float splitLambda = 0.75f;
  // Cached cascades (ShadowCache): with P > 0, each cascade keeps P texels of margin on every side and its
  // centre snaps to multiples of P texels instead of 1, so its matrix (and the rendered map) stays exactly
  // the same while the camera moves less than P texels of that cascade; the bounding sphere still fits
  // (it is at most P texels off-centre). Costs 2P / resolution of the resolution (64 of 2048: 6%).
  std::uint32_t cacheSnapTexels = 0;
};

struct Cascades {
  std::array<glm::mat4, shared::kCascadeCount> viewProjection{};
  std::array<float, shared::kCascadeCount> splitDistance{};  // view-space distance where each ends
  std::array<float, shared::kCascadeCount> texelWorldSize{};  // world units per shadow texel
};

Cascades fitCascades(const CascadeInput& input);

}  // namespace salamander::passes
