// View-frustum culling of draws by their world bounds (CPU, per frame). Conservative: a box is culled only
// when it lies entirely outside one plane.
#pragma once

#include <array>

#include <glm/glm.hpp>

#include "scene/cpu_scene.h"

namespace salamander::renderer {

struct Frustum {
  std::array<glm::vec4, 6> planes{};  // ax + by + cz + d >= 0 inside
};

// Planes of a clip-space volume x,y in [-w, w], z in [0, w] (Vulkan), from a view-projection matrix:
// reverse-Z perspective (z = w at the near plane, z = 0 at the far plane) or orthographic (cascades).
// With `dropFarPlane` the far plane (z >= 0) is dropped; the near plane (z <= w) always stays.
Frustum frustumFrom(const glm::mat4& viewProjection, bool dropFarPlane);
bool intersects(const Frustum& frustum, const scene::Bounds& bounds);

}  // namespace salamander::renderer
