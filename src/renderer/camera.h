// Camera math: reverse-Z perspective projections (depth 1 at the near plane, 0 at the far plane or at
// infinity), Vulkan clip space (y down), and framing helpers. glTF cameras look down their local -Z.
#pragma once

#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "core/result.h"
#include "scene/cpu_scene.h"

namespace salamander::renderer {

struct CameraState {
  glm::vec3 eye{0.0f, 1.0f, 5.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float yfov = 0.7853982f;  // radians
  float znear = 0.05f;
  float zfar = 0.0f;  // 0: infinite far plane

  [[nodiscard]] glm::mat4 view() const;
  [[nodiscard]] glm::mat4 projection(float aspect) const;
};

// Reverse-Z perspective; zfar == 0 gives an infinite far plane.
glm::mat4 reverseZPerspective(float yfov, float aspect, float znear, float zfar);

// `projection` with its image moved by `ndcOffset` (NDC units, x right, y down in Vulkan clip space):
// x_ndc' = x_ndc + ndcOffset.x, for perspective projections (w_clip = -z_view). A zero offset returns it.
glm::mat4 jitteredProjection(const glm::mat4& projection, glm::vec2 ndcOffset);

// The Sample Viewer's automatic framing: target = bounds centre, eye = target + (0,0,1) * radius / sin(yfov/2),
// near/far around the bounding sphere.
CameraState frameBounds(const scene::Bounds& bounds, float yfov);

// A glTF camera (camera-to-world matrix, yfov, znear/zfar).
CameraState fromSceneCamera(const scene::Camera& camera, const scene::Bounds& bounds);

// Parses --camera: a camera name or index from the scene, or "eye=x,y,z;target=x,y,z;fov=deg[;near=n;far=f]".
Result<CameraState> parseCamera(const std::string& text, const scene::CpuScene& scene);

}  // namespace salamander::renderer
