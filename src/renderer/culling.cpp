#include "renderer/culling.h"

namespace salamander::renderer {

Frustum frustumFrom(const glm::mat4& viewProjection, bool dropFarPlane) {
  const glm::mat4 m = glm::transpose(viewProjection);  // rows of the matrix as columns
  Frustum frustum;
  frustum.planes[0] = m[3] + m[0];  // x >= -w
  frustum.planes[1] = m[3] - m[0];  // x <= w
  frustum.planes[2] = m[3] + m[1];  // y >= -w
  frustum.planes[3] = m[3] - m[1];  // y <= w
  frustum.planes[4] = m[2];         // z >= 0
  frustum.planes[5] = dropFarPlane ? glm::vec4(0, 0, 0, 1) : m[3] - m[2];  // z <= w
  return frustum;
}

bool intersects(const Frustum& frustum, const scene::Bounds& bounds) {
  if (!bounds.valid()) return false;
  for (const glm::vec4& plane : frustum.planes) {
    // The box corner furthest along the plane normal.
    const glm::vec3 positive{plane.x >= 0 ? bounds.maximum.x : bounds.minimum.x,
                             plane.y >= 0 ? bounds.maximum.y : bounds.minimum.y,
                             plane.z >= 0 ? bounds.maximum.z : bounds.minimum.z};
    if (glm::dot(glm::vec3(plane), positive) + plane.w < 0.0f) return false;
  }
  return true;
}

}  // namespace salamander::renderer
