#include "renderer/culling.h"

namespace salamander::renderer {

Frustum frustumFrom(const glm::mat4& viewProjection, bool dropFarPlane) {
  const glm::mat4 m = glm::transpose(viewProjection);  // rows of the matrix as columns
  Frustum frustum;
  frustum.planes[0] = m[3] + m[0];  // x >= -w
  frustum.planes[1] = m[3] - m[0];  // x <= w
  frustum.planes[2] = m[3] + m[1];  // y >= -w
  frustum.planes[3] = m[3] - m[1];  // y <= w
  // Reverse Z (renderer/camera.h): depth 1 is the near plane and depth 0 the far plane, so z <= w culls
  // what lies before the near plane and z >= 0 what lies beyond the far plane. The near plane is always
  // kept; an infinite projection's z >= 0 holds everywhere anyway, dropping it only skips the test.
  frustum.planes[4] = dropFarPlane ? glm::vec4(0, 0, 0, 1) : m[2];  // z >= 0: far
  frustum.planes[5] = m[3] - m[2];                                  // z <= w: near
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
