#include "renderer/camera.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

namespace salamander::renderer {

glm::mat4 reverseZPerspective(float yfov, float aspect, float znear, float zfar) {
  const float focal = 1.0f / std::tan(yfov * 0.5f);
  glm::mat4 projection(0.0f);
  projection[0][0] = focal / aspect;
  projection[1][1] = -focal;  // Vulkan clip space has y pointing down
  projection[2][3] = -1.0f;   // w_clip = -z_view
  if (zfar <= 0.0f) {
    projection[3][2] = znear;  // depth = near / distance
  } else {
    // depth = A + B / distance with depth(near) = 1 and depth(far) = 0.
    projection[2][2] = znear / (zfar - znear);
    projection[3][2] = znear * zfar / (zfar - znear);
  }
  return projection;
}

glm::mat4 jitteredProjection(const glm::mat4& projection, glm::vec2 ndcOffset) {
  glm::mat4 jittered = projection;
  // x_clip += offset * w_clip with w_clip = -z_view: the z column gains -offset.
  jittered[2][0] -= ndcOffset.x;
  jittered[2][1] -= ndcOffset.y;
  return jittered;
}

glm::mat4 CameraState::view() const { return glm::lookAt(eye, target, up); }

glm::mat4 CameraState::projection(float aspect) const { return reverseZPerspective(yfov, aspect, znear, zfar); }

CameraState frameBounds(const scene::Bounds& bounds, float yfov) {
  CameraState camera;
  camera.yfov = yfov;
  if (!bounds.valid()) return camera;
  const float radius = std::max(bounds.radius(), 1e-3f);
  camera.target = bounds.center();
  const float distance = radius / std::sin(yfov * 0.5f);
  camera.eye = camera.target + glm::vec3(0.0f, 0.0f, 1.0f) * distance;
  camera.znear = std::max(distance - radius, 1e-3f * distance) * 0.5f;
  camera.zfar = (distance + radius) * 2.0f;
  return camera;
}

CameraState fromSceneCamera(const scene::Camera& sceneCamera, const scene::Bounds& bounds) {
  CameraState camera;
  camera.eye = glm::vec3(sceneCamera.world[3]);
  const glm::vec3 forward = glm::normalize(glm::vec3(sceneCamera.world * glm::vec4(0, 0, -1, 0)));
  camera.up = glm::normalize(glm::vec3(sceneCamera.world * glm::vec4(0, 1, 0, 0)));
  const float distance = bounds.valid() ? std::max(glm::length(bounds.center() - camera.eye), 1.0f) : 1.0f;
  camera.target = camera.eye + forward * distance;
  camera.yfov = sceneCamera.yfov;
  camera.znear = sceneCamera.znear > 0.0f ? sceneCamera.znear : 0.05f;
  camera.zfar = sceneCamera.zfar;
  return camera;
}

namespace {

bool parseVector(const std::string& text, glm::vec3& out) {
  std::stringstream stream(text);
  std::string part;
  for (int component = 0; component < 3; ++component) {
    if (!std::getline(stream, part, ',')) return false;
    try {
      std::size_t used = 0;
      out[component] = std::stof(part, &used);
      if (used != part.size() || !std::isfinite(out[component])) return false;
    } catch (...) {
      return false;
    }
  }
  return !std::getline(stream, part, ',');
}

bool parseNumber(const std::string& text, float& out) {
  try {
    std::size_t used = 0;
    out = std::stof(text, &used);
    return used == text.size() && std::isfinite(out);
  } catch (...) {
    return false;
  }
}

}  // namespace

Result<CameraState> parseCamera(const std::string& text, const scene::CpuScene& scene) {
  if (text.find('=') == std::string::npos) {
    for (const scene::Camera& camera : scene.cameras) {
      if (camera.name == text) return fromSceneCamera(camera, scene.bounds);
    }
    int index = -1;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), index);
    if (error == std::errc() && end == text.data() + text.size() && index >= 0 &&
        static_cast<std::size_t>(index) < scene.cameras.size()) {
      return fromSceneCamera(scene.cameras[static_cast<std::size_t>(index)], scene.bounds);
    }
    return makeError("--camera {}: the scene has no camera of that name or index ({} cameras)", text, scene.cameras.size());
  }
  CameraState camera = frameBounds(scene.bounds, 0.7853982f);
  bool hasEye = false;
  bool hasTarget = false;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ';')) {
    const auto equals = item.find('=');
    if (equals == std::string::npos) return makeError("--camera: '{}' is not key=value", item);
    const std::string key = item.substr(0, equals);
    const std::string value = item.substr(equals + 1);
    float number = 0.0f;
    if (key == "eye") {
      if (!parseVector(value, camera.eye)) return makeError("--camera: eye '{}' is not x,y,z", value);
      hasEye = true;
    } else if (key == "target") {
      if (!parseVector(value, camera.target)) return makeError("--camera: target '{}' is not x,y,z", value);
      hasTarget = true;
    } else if (key == "fov") {
      if (!parseNumber(value, number) || number <= 0.0f || number >= 180.0f) {
        return makeError("--camera: fov '{}' must be degrees in (0, 180)", value);
      }
      camera.yfov = glm::radians(number);
    } else if (key == "near") {
      if (!parseNumber(value, number) || number <= 0.0f) return makeError("--camera: near '{}' must be > 0", value);
      camera.znear = number;
    } else if (key == "far") {
      if (!parseNumber(value, number) || number < 0.0f) return makeError("--camera: far '{}' must be >= 0", value);
      camera.zfar = number;
    } else {
      return makeError("--camera: unknown key '{}' (eye, target, fov, near, far)", key);
    }
  }
  if (!hasEye || !hasTarget) return makeError("--camera: needs both eye=x,y,z and target=x,y,z");
  if (glm::length(camera.eye - camera.target) < 1e-6f) return makeError("--camera: eye and target coincide");
  if (camera.zfar > 0.0f && camera.zfar <= camera.znear) return makeError("--camera: far must exceed near");
  return camera;
}

}  // namespace salamander::renderer
