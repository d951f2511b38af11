#include "renderer/camera_path.h"

#include <algorithm>
#include <cmath>

namespace salamander::renderer {
namespace {
constexpr float kTurn = 6.2831853f;
constexpr float kNaveMargin = 0.1f;  // of the axis's extent, at each end
}  // namespace

const char* cameraPathName(CameraPath path) { return path == CameraPath::Flythrough ? "flythrough" : "sway"; }

bool parseCameraPath(const std::string& name, CameraPath& path) {
  if (name == "sway") path = CameraPath::Sway;
  else if (name == "flythrough") path = CameraPath::Flythrough;
  else return false;
  return true;
}

CameraState swayCamera(const CameraState& base, bool orbit, std::uint32_t frame, std::uint32_t frames) {
  CameraState camera = base;
  const float t = static_cast<float>(frame) / static_cast<float>(std::max(frames, 1u));
  if (orbit) {
    const glm::vec3 offset = base.eye - base.target;
    const float angle = t * kTurn;
    camera.eye = base.target + glm::vec3(offset.x * std::cos(angle) - offset.z * std::sin(angle), offset.y,
                                         offset.x * std::sin(angle) + offset.z * std::cos(angle));
  } else {
    const glm::vec3 forward = base.target - base.eye;
    const float angle = 0.05f * std::sin(t * kTurn);
    camera.target = base.eye + glm::vec3(forward.x * std::cos(angle) - forward.z * std::sin(angle), forward.y,
                                         forward.x * std::sin(angle) + forward.z * std::cos(angle));
  }
  return camera;
}

CameraState flythroughCamera(const CameraState& base, const scene::Bounds& bounds, bool alongNave, std::uint32_t frame) {
  CameraState camera = base;
  const scene::Bounds box = bounds.valid() ? bounds : scene::Bounds{glm::vec3(-1.0f), glm::vec3(1.0f)};
  const glm::vec3 center = box.center();
  const float phase = static_cast<float>(frame % kFlythroughPeriodFrames) / static_cast<float>(kFlythroughPeriodFrames);
  if (!alongNave) {
    glm::vec3 offset = base.eye - center;
    if (glm::length(glm::vec2(offset.x, offset.z)) < 1e-3f) offset += glm::vec3(0.0f, 0.0f, std::max(box.radius(), 1.0f));
    // Twice round per period, looking at the point of the circle a quarter turn ahead: looking at the centre
    // would leave the far cascades, which sit around it, almost still.
    const float angle = 2.0f * phase * kTurn;
    auto onCircle = [&](float at) {
      return glm::vec3(offset.x * std::cos(at) - offset.z * std::sin(at), 0.0f,
                       offset.x * std::sin(at) + offset.z * std::cos(at));
    };
    camera.eye = center + onCircle(angle) + glm::vec3(0.0f, offset.y, 0.0f);
    camera.target = center + onCircle(angle + 0.25f * kTurn);
    return camera;
  }
  const glm::vec3 extent = box.maximum - box.minimum;
  const int axis = extent.x >= extent.z ? 0 : 2;
  const int across = 2 - axis;
  const float start = box.minimum[axis] + kNaveMargin * extent[axis];
  const float end = box.maximum[axis] - kNaveMargin * extent[axis];
  // Out over the first half of the period, back over the second: the eye at frame 0 is `start`.
  const bool outward = phase < 0.5f;
  const float along = outward ? 2.0f * phase : 2.0f - 2.0f * phase;
  camera.eye[axis] = start + (end - start) * along;
  camera.eye[across] = center[across];
  camera.eye.y = base.eye.y;
  glm::vec3 direction(0.0f);
  direction[axis] = outward ? 1.0f : -1.0f;
  camera.target = camera.eye + direction;
  camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
  return camera;
}

}  // namespace salamander::renderer
