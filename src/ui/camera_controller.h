// Interactive cameras for the window: a fly camera (WASD + Q/E down/up, right mouse to look, wheel to
// change speed, Shift to go faster) and an orbit camera around the scene's bounds (drag with the right
// mouse to rotate, wheel or W/S to zoom, A/D to circle). Input arrives as one CameraInput per frame plus
// the frame's duration: movement is speed * seconds, so it is the same at any frame rate; mouse look is
// a displacement and needs no time scaling. No GLFW here: tests drive the controllers directly.
#pragma once

#include <glm/glm.hpp>

#include "renderer/camera.h"
#include "scene/cpu_scene.h"

namespace salamander::ui {

struct CameraInput {
  bool forward = false, backward = false, left = false, right = false, up = false, down = false;
  bool fast = false;            // Shift: 4x speed
  bool rotating = false;        // right mouse button held: cursor motion turns the camera
  glm::vec2 cursorDelta{0.0f};  // pixels since the previous frame (+x right, +y down)
  float wheel = 0.0f;           // wheel steps since the previous frame
};

enum class CameraMode { Fly, Orbit };
const char* cameraModeName(CameraMode mode);

// Yaw/pitch convention shared by both controllers: forward = (sin(yaw) cos(pitch), sin(pitch),
// cos(yaw) cos(pitch)), so yaw 0 looks down +Z and pitch > 0 looks up.
glm::vec3 forwardFrom(float yaw, float pitch);

class FlyController {
 public:
  // Takes the camera's position and view direction; the base speed crosses the scene in about 4 seconds.
  void reset(const renderer::CameraState& camera, const scene::Bounds& bounds);
  renderer::CameraState update(const CameraInput& input, float seconds);
  [[nodiscard]] float speed() const { return speed_; }  // metres per second, before Shift
  [[nodiscard]] const renderer::CameraState& camera() const { return camera_; }

 private:
  renderer::CameraState camera_;
  float yaw_ = 0.0f;
  float pitch_ = 0.0f;
  float speed_ = 1.0f;
};

class OrbitController {
 public:
  // Orbits the bounds' centre at the camera's current distance from it.
  void reset(const renderer::CameraState& camera, const scene::Bounds& bounds);
  renderer::CameraState update(const CameraInput& input, float seconds);
  [[nodiscard]] float distance() const { return distance_; }
  [[nodiscard]] const renderer::CameraState& camera() const { return camera_; }

 private:
  void place();
  renderer::CameraState camera_;
  glm::vec3 centre_{0.0f};
  float radius_ = 1.0f;
  float yaw_ = 0.0f;
  float pitch_ = 0.0f;
  float distance_ = 1.0f;
};

// Both controllers and the active mode; switching hands the current camera over, so the view doesn't jump.
class CameraRig {
 public:
  void reset(const renderer::CameraState& camera, const scene::Bounds& bounds);
  void setMode(CameraMode mode);
  [[nodiscard]] CameraMode mode() const { return mode_; }
  renderer::CameraState update(const CameraInput& input, float seconds);
  [[nodiscard]] const renderer::CameraState& camera() const;
  [[nodiscard]] float flySpeed() const { return fly_.speed(); }
  // Back to the camera given to reset().
  void home();

 private:
  CameraMode mode_ = CameraMode::Fly;
  FlyController fly_;
  OrbitController orbit_;
  scene::Bounds bounds_;
  renderer::CameraState home_;
};

}  // namespace salamander::ui
