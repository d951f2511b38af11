// The bench's camera paths (src/renderer/camera_path.h): the sway is what bench always did; the flythrough
// of a known box goes where the header says (10% in from the ends of the longest horizontal axis, at the
// camera's height, on the other axis's centre line, looking along the way), is a function of the frame
// index only, and moves Sponza's BenchCamera so that every one of the four cached cascades (64-texel
// snapping, 2048 texels, the renderer's fitted shadow distance) changes on every frame.
#include "renderer/camera_path.h"

#include <cmath>

#include <gtest/gtest.h>

#include "passes/shadow/cascades.h"

namespace salamander::renderer {
namespace {

// Sponza (scale 0.008) and its BenchCamera (bench/gpu_bench_common.sh's draco_camera).
const scene::Bounds kSponzaBounds{glm::vec3(-15.37f, -1.01f, -9.46f), glm::vec3(14.40f, 11.44f, 8.84f)};

CameraState benchCamera() {
  CameraState camera;
  camera.eye = glm::vec3(-11.0f, 2.0f, -0.3f);
  camera.target = glm::vec3(-10.0f, 2.0f, -0.3f);
  camera.yfov = glm::radians(57.29578f);
  camera.znear = 0.1f;
  camera.zfar = 100.0f;
  return camera;
}

TEST(CameraPath, NamesAndTheSwayIsUnchanged) {
  CameraPath path = CameraPath::Sway;
  EXPECT_TRUE(parseCameraPath("flythrough", path));
  EXPECT_EQ(path, CameraPath::Flythrough);
  EXPECT_TRUE(parseCameraPath("sway", path));
  EXPECT_EQ(path, CameraPath::Sway);
  EXPECT_FALSE(parseCameraPath("orbit", path));
  EXPECT_STREQ(cameraPathName(CameraPath::Flythrough), "flythrough");
  const CameraState base = benchCamera();
  const CameraState quarter = swayCamera(base, false, 50, 200);  // sin = 1: +0.05 rad about +Y
  EXPECT_EQ(quarter.eye, base.eye);
  EXPECT_NEAR(quarter.target.x, base.eye.x + std::cos(0.05f), 1e-5f);
  EXPECT_NEAR(quarter.target.z, base.eye.z + std::sin(0.05f), 1e-5f);
}

TEST(CameraPath, FlythroughFollowsTheLongestHorizontalAxis) {
  const scene::Bounds box{glm::vec3(-10.0f, 0.0f, -2.0f), glm::vec3(30.0f, 8.0f, 4.0f)};  // x: 40, z: 6
  CameraState base = benchCamera();
  const CameraState first = flythroughCamera(base, box, true, 0);
  EXPECT_NEAR(first.eye.x, -6.0f, 1e-5f);  // 10% of 40 in from -10
  EXPECT_NEAR(first.eye.y, 2.0f, 1e-5f);   // the camera's height
  EXPECT_NEAR(first.eye.z, 1.0f, 1e-5f);   // z's centre line
  EXPECT_NEAR(glm::dot(glm::normalize(first.target - first.eye), glm::vec3(1, 0, 0)), 1.0f, 1e-5f);
  const CameraState far = flythroughCamera(base, box, true, kFlythroughPeriodFrames / 2);
  EXPECT_NEAR(far.eye.x, 26.0f, 1e-4f);  // 10% in from 30, turned back
  EXPECT_NEAR(glm::dot(glm::normalize(far.target - far.eye), glm::vec3(-1, 0, 0)), 1.0f, 1e-5f);
  const CameraState quarter = flythroughCamera(base, box, true, kFlythroughPeriodFrames / 4);
  EXPECT_NEAR(quarter.eye.x, 10.0f, 1e-4f);
  const CameraState again = flythroughCamera(base, box, true, kFlythroughPeriodFrames);
  EXPECT_EQ(again.eye, first.eye) << "one round trip per period";
  EXPECT_EQ(flythroughCamera(base, box, true, 7).eye, flythroughCamera(base, box, true, 7).eye);
  EXPECT_EQ(first.yfov, base.yfov);

  const scene::Bounds deep{glm::vec3(-1.0f, 0.0f, -20.0f), glm::vec3(1.0f, 1.0f, 0.0f)};  // z is longest
  const CameraState alongZ = flythroughCamera(base, deep, true, 0);
  EXPECT_NEAR(alongZ.eye.z, -18.0f, 1e-5f);
  EXPECT_NEAR(alongZ.eye.x, 0.0f, 1e-5f);

  // The orbit keeps its distance and height from the centre and looks at the circle a quarter turn ahead.
  base.eye = glm::vec3(30.0f, 5.0f, 1.0f);
  const glm::vec3 center = box.center();  // (10, 4, 1): the eye starts 20 m out along +x
  for (std::uint32_t frame : {0u, 5u, 40u}) {
    const CameraState orbit = flythroughCamera(base, box, false, frame);
    EXPECT_NEAR(glm::length(orbit.eye - center), glm::length(base.eye - center), 1e-3f);
    EXPECT_NEAR(orbit.eye.y, 5.0f, 1e-5f);
    EXPECT_NEAR(glm::length(orbit.target - center), 20.0f, 1e-3f);
    EXPECT_NEAR(glm::dot(orbit.target - center, glm::vec3(orbit.eye.x - center.x, 0.0f, orbit.eye.z - center.z)), 0.0f,
                1e-2f);
  }
  const CameraState quarterTurn = flythroughCamera(base, box, false, kFlythroughPeriodFrames / 8);
  EXPECT_NEAR(quarterTurn.eye.x, 10.0f, 1e-3f);
  EXPECT_NEAR(quarterTurn.eye.z, 21.0f, 1e-3f);
}

// The renderer's cascade inputs (renderer.cpp) with the shadow cache on.
passes::Cascades cascadesAt(const CameraState& camera, const scene::Bounds& bounds) {
  const float shadowDistance = std::min(camera.zfar, glm::length(camera.eye - bounds.center()) + bounds.radius());
  const float azimuth = glm::radians(35.0f);
  const float elevation = glm::radians(40.0f);
  const glm::vec3 towardsSun(std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
                             std::cos(elevation) * std::cos(azimuth));
  return passes::fitCascades({.view = camera.view(),
                              .yfov = camera.yfov,
                              .aspect = 16.0f / 9.0f,
                              .znear = camera.znear,
                              .shadowDistance = shadowDistance,
                              .towardsSun = towardsSun,
                              .sceneBounds = bounds,
                              .resolution = 2048,
                              .cacheSnapTexels = 64});
}

TEST(CameraPath, FlythroughChangesEveryCascadeEveryFrame) {
  const CameraState base = benchCamera();
  passes::Cascades previous = cascadesAt(flythroughCamera(base, kSponzaBounds, true, 0), kSponzaBounds);
  int unchanged = 0;
  for (std::uint32_t frame = 1; frame <= 2 * kFlythroughPeriodFrames; ++frame) {
    const passes::Cascades current = cascadesAt(flythroughCamera(base, kSponzaBounds, true, frame), kSponzaBounds);
    for (std::uint32_t cascade = 0; cascade < shared::kCascadeCount; ++cascade) {
      if (current.viewProjection[cascade] == previous.viewProjection[cascade]) {
        ++unchanged;
        ADD_FAILURE() << "frame " << frame << " keeps cascade " << cascade;
      }
    }
    previous = current;
  }
  EXPECT_EQ(unchanged, 0);
}

}  // namespace
}  // namespace salamander::renderer
