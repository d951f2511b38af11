#include "ui/camera_controller.h"

#include <algorithm>
#include <cmath>

namespace salamander::ui {

namespace {

constexpr float kLookRadiansPerPixel = 0.003f;
constexpr float kMaximumPitch = 1.55f;  // just short of straight up/down, where yaw is undefined
constexpr float kFastFactor = 4.0f;
constexpr float kWheelSpeedFactor = 1.2f;   // per wheel step (fly speed)
constexpr float kWheelZoomFactor = 0.88f;   // per wheel step (orbit distance)
constexpr float kOrbitRadiansPerSecond = 1.2f;

scene::Bounds usableBounds(const scene::Bounds& bounds) {
  return bounds.valid() ? bounds : scene::Bounds{glm::vec3(-1.0f), glm::vec3(1.0f)};
}

void anglesFrom(glm::vec3 direction, float& yaw, float& pitch) {
  direction = glm::length(direction) > 1e-6f ? glm::normalize(direction) : glm::vec3(0.0f, 0.0f, -1.0f);
  yaw = std::atan2(direction.x, direction.z);
  pitch = std::asin(std::clamp(direction.y, -1.0f, 1.0f));
  pitch = std::clamp(pitch, -kMaximumPitch, kMaximumPitch);
}

void turn(const CameraInput& input, float& yaw, float& pitch) {
  if (!input.rotating) return;
  // Cursor right turns the view right (yaw decreases in this convention); cursor down looks down.
  yaw -= input.cursorDelta.x * kLookRadiansPerPixel;
  pitch = std::clamp(pitch - input.cursorDelta.y * kLookRadiansPerPixel, -kMaximumPitch, kMaximumPitch);
}

}  // namespace

const char* cameraModeName(CameraMode mode) { return mode == CameraMode::Fly ? "fly" : "orbit"; }

glm::vec3 forwardFrom(float yaw, float pitch) {
  return {std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch)};
}

void FlyController::reset(const renderer::CameraState& camera, const scene::Bounds& bounds) {
  camera_ = camera;
  camera_.up = {0.0f, 1.0f, 0.0f};
  anglesFrom(camera.target - camera.eye, yaw_, pitch_);
  const scene::Bounds usable = usableBounds(bounds);
  speed_ = std::max(glm::length(usable.maximum - usable.minimum) * 0.25f, 0.1f);
}

renderer::CameraState FlyController::update(const CameraInput& input, float seconds) {
  turn(input, yaw_, pitch_);
  if (input.wheel != 0.0f) speed_ = std::clamp(speed_ * std::pow(kWheelSpeedFactor, input.wheel), 1e-3f, 1e5f);
  const glm::vec3 forward = forwardFrom(yaw_, pitch_);
  const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0.0f, 1.0f, 0.0f)));
  glm::vec3 motion(0.0f);
  if (input.forward) motion += forward;
  if (input.backward) motion -= forward;
  if (input.right) motion += right;
  if (input.left) motion -= right;
  if (input.up) motion.y += 1.0f;
  if (input.down) motion.y -= 1.0f;
  if (glm::length(motion) > 1e-6f) {
    const float speed = speed_ * (input.fast ? kFastFactor : 1.0f);
    camera_.eye += glm::normalize(motion) * speed * std::max(seconds, 0.0f);
  }
  camera_.target = camera_.eye + forward;
  return camera_;
}

void OrbitController::reset(const renderer::CameraState& camera, const scene::Bounds& bounds) {
  camera_ = camera;
  camera_.up = {0.0f, 1.0f, 0.0f};
  const scene::Bounds usable = usableBounds(bounds);
  centre_ = (usable.minimum + usable.maximum) * 0.5f;
  radius_ = std::max(glm::length(usable.maximum - usable.minimum) * 0.5f, 1e-3f);
  distance_ = std::max(glm::length(camera.eye - centre_), radius_ * 0.1f);
  anglesFrom(centre_ - camera.eye, yaw_, pitch_);
  place();
}

renderer::CameraState OrbitController::update(const CameraInput& input, float seconds) {
  turn(input, yaw_, pitch_);
  const float step = kOrbitRadiansPerSecond * std::max(seconds, 0.0f) * (input.fast ? kFastFactor : 1.0f);
  if (input.left) yaw_ += step;
  if (input.right) yaw_ -= step;
  float zoom = input.wheel;
  // W/S zoom at 1.5 wheel steps per second.
  if (input.forward) zoom += 1.5f * std::max(seconds, 0.0f) * (input.fast ? kFastFactor : 1.0f);
  if (input.backward) zoom -= 1.5f * std::max(seconds, 0.0f) * (input.fast ? kFastFactor : 1.0f);
  distance_ = std::clamp(distance_ * std::pow(kWheelZoomFactor, zoom), radius_ * 0.05f, radius_ * 50.0f);
  place();
  return camera_;
}

void OrbitController::place() {
  camera_.target = centre_;
  camera_.eye = centre_ - forwardFrom(yaw_, pitch_) * distance_;
  // A finite far plane must still contain the whole scene from here.
  if (camera_.zfar > 0.0f) camera_.zfar = std::max(camera_.zfar, distance_ + radius_ * 2.0f);
}

void CameraRig::reset(const renderer::CameraState& camera, const scene::Bounds& bounds) {
  bounds_ = bounds;
  home_ = camera;
  fly_.reset(camera, bounds);
  orbit_.reset(camera, bounds);
}

void CameraRig::setMode(CameraMode mode) {
  if (mode == mode_) return;
  if (mode == CameraMode::Orbit) {
    orbit_.reset(fly_.camera(), bounds_);
  } else {
    fly_.reset(orbit_.camera(), bounds_);
  }
  mode_ = mode;
}

renderer::CameraState CameraRig::update(const CameraInput& input, float seconds) {
  return mode_ == CameraMode::Fly ? fly_.update(input, seconds) : orbit_.update(input, seconds);
}

const renderer::CameraState& CameraRig::camera() const {
  return mode_ == CameraMode::Fly ? fly_.camera() : orbit_.camera();
}

void CameraRig::home() {
  fly_.reset(home_, bounds_);
  orbit_.reset(home_, bounds_);
}

}  // namespace salamander::ui
