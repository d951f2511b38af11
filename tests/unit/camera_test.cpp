// Camera math (src/renderer/camera.h), CPU only: the reverse-Z projection (depth 1 at the near plane, 0
// at the far plane or at infinity, y down in clip space), the view looking down -Z, automatic framing,
// glTF cameras, and --camera parsing with its error messages.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "renderer/camera.h"
#include "renderer/render_settings.h"

namespace salamander::renderer {
namespace {

// Depth (z / w) of the point `distance` in front of the camera on its axis.
float depthAt(const glm::mat4& projection, float distance) {
  const glm::vec4 clip = projection * glm::vec4(0.0f, 0.0f, -distance, 1.0f);
  return clip.z / clip.w;
}

TEST(CameraTest, ReverseZMapsNearToOneAndFarToZero) {
  const glm::mat4 projection = reverseZPerspective(glm::radians(60.0f), 1.5f, 0.1f, 100.0f);
  EXPECT_NEAR(depthAt(projection, 0.1f), 1.0f, 1e-6f);
  EXPECT_NEAR(depthAt(projection, 100.0f), 0.0f, 1e-6f);
  float previous = 1.0f;
  for (float distance = 0.2f; distance < 100.0f; distance *= 1.7f) {
    const float depth = depthAt(projection, distance);
    EXPECT_LT(depth, previous) << "depth must fall monotonically with distance";
    EXPECT_GT(depth, 0.0f);
    previous = depth;
  }
}

TEST(CameraTest, InfiniteFarPlaneGivesDepthNearOverDistance) {
  const float znear = 0.05f;
  const glm::mat4 projection = reverseZPerspective(glm::radians(45.0f), 1.0f, znear, 0.0f);
  EXPECT_NEAR(depthAt(projection, znear), 1.0f, 1e-6f);
  for (const float distance : {0.5f, 10.0f, 1e4f, 1e7f}) {
    EXPECT_NEAR(depthAt(projection, distance), znear / distance, 1e-6f * znear / distance + 1e-12f);
  }
  EXPECT_GT(depthAt(projection, 1e20f), 0.0f) << "never reaches the cleared background depth 0";
}

TEST(CameraTest, ClipSpaceHasYDownAndTheFieldOfViewAtTheEdges) {
  const float yfov = glm::radians(50.0f);
  const float aspect = 2.0f;
  const glm::mat4 projection = reverseZPerspective(yfov, aspect, 0.1f, 0.0f);
  const float distance = 3.0f;
  const float top = std::tan(yfov * 0.5f) * distance;
  const glm::vec4 up = projection * glm::vec4(0.0f, top, -distance, 1.0f);
  EXPECT_NEAR(up.y / up.w, -1.0f, 1e-5f) << "a point at the top of the field of view is at NDC y = -1 (Vulkan)";
  const glm::vec4 right = projection * glm::vec4(top * aspect, 0.0f, -distance, 1.0f);
  EXPECT_NEAR(right.x / right.w, 1.0f, 1e-5f);
}

TEST(CameraTest, ViewLooksFromTheEyeTowardsTheTarget) {
  CameraState camera;
  camera.eye = {1.0f, 2.0f, 3.0f};
  camera.target = {1.0f, 2.0f, -7.0f};
  const glm::vec4 target = camera.view() * glm::vec4(camera.target, 1.0f);
  EXPECT_NEAR(target.x, 0.0f, 1e-5f);
  EXPECT_NEAR(target.y, 0.0f, 1e-5f);
  EXPECT_NEAR(target.z, -10.0f, 1e-5f) << "the view looks down -Z";
  const glm::vec4 above = camera.view() * glm::vec4(1.0f, 3.0f, 0.0f, 1.0f);
  EXPECT_GT(above.y, 0.0f);
}

TEST(CameraTest, FrameBoundsFitsTheBoundingSphere) {
  scene::Bounds bounds;
  bounds.extend(glm::vec3(-1.0f, 0.0f, -2.0f));
  bounds.extend(glm::vec3(3.0f, 2.0f, 2.0f));
  const float yfov = glm::radians(45.0f);
  const CameraState camera = frameBounds(bounds, yfov);
  EXPECT_EQ(camera.target, bounds.center());
  const float distance = glm::length(camera.eye - camera.target);
  // The sphere is tangent to the field of view's cone: radius / distance = sin(fov / 2).
  EXPECT_NEAR(bounds.radius() / distance, std::sin(yfov * 0.5f), 1e-5f);
  EXPECT_NEAR(camera.eye.x, camera.target.x, 1e-6f);
  EXPECT_GT(camera.eye.z, camera.target.z) << "the Sample Viewer frames from +Z";
  EXPECT_LT(camera.znear, distance - bounds.radius());
  EXPECT_GT(camera.zfar, distance + bounds.radius());
}

TEST(CameraTest, SceneCameraLooksDownItsLocalMinusZ) {
  scene::Camera sceneCamera;
  sceneCamera.yfov = 0.6f;
  sceneCamera.znear = 0.2f;
  sceneCamera.zfar = 50.0f;
  // At (0, 5, 0), turned to look straight down (-Z rotated onto -Y): local +Y becomes world -Z.
  sceneCamera.world = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 5.0f, 0.0f)) *
                      glm::rotate(glm::mat4(1.0f), glm::radians(-90.0f), glm::vec3(1.0f, 0.0f, 0.0f));
  scene::Bounds bounds;
  bounds.extend(glm::vec3(-1.0f));
  bounds.extend(glm::vec3(1.0f));
  const CameraState camera = fromSceneCamera(sceneCamera, bounds);
  EXPECT_NEAR(glm::length(camera.eye - glm::vec3(0.0f, 5.0f, 0.0f)), 0.0f, 1e-5f);
  const glm::vec3 forward = glm::normalize(camera.target - camera.eye);
  EXPECT_NEAR(forward.y, -1.0f, 1e-5f);
  EXPECT_NEAR(camera.up.z, -1.0f, 1e-5f);
  EXPECT_FLOAT_EQ(camera.yfov, 0.6f);
  EXPECT_FLOAT_EQ(camera.znear, 0.2f);
  EXPECT_FLOAT_EQ(camera.zfar, 50.0f);
}

scene::CpuScene sceneWithCameras() {
  scene::CpuScene scene;
  scene.bounds.extend(glm::vec3(-1.0f));
  scene.bounds.extend(glm::vec3(1.0f));
  scene::Camera first;
  first.name = "Front";
  first.world = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, 4.0f));
  scene::Camera second;
  second.name = "Side";
  second.world = glm::translate(glm::mat4(1.0f), glm::vec3(4.0f, 0.0f, 0.0f)) *
                 glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0.0f, 1.0f, 0.0f));
  scene.cameras = {first, second};
  return scene;
}

TEST(CameraTest, ParsesNamedAndIndexedSceneCameras) {
  const scene::CpuScene scene = sceneWithCameras();
  auto byName = parseCamera("Side", scene);
  ASSERT_TRUE(byName.ok()) << byName.error().message;
  EXPECT_NEAR(byName->eye.x, 4.0f, 1e-5f);
  auto byIndex = parseCamera("0", scene);
  ASSERT_TRUE(byIndex.ok()) << byIndex.error().message;
  EXPECT_NEAR(byIndex->eye.z, 4.0f, 1e-5f);
}

TEST(CameraTest, ParsesAnExplicitCamera) {
  const scene::CpuScene scene = sceneWithCameras();
  auto camera = parseCamera("eye=1,2,3;target=0,0.5,-1;fov=60;near=0.25;far=80", scene);
  ASSERT_TRUE(camera.ok()) << camera.error().message;
  EXPECT_EQ(camera->eye, glm::vec3(1.0f, 2.0f, 3.0f));
  EXPECT_EQ(camera->target, glm::vec3(0.0f, 0.5f, -1.0f));
  EXPECT_NEAR(camera->yfov, glm::radians(60.0f), 1e-6f);
  EXPECT_FLOAT_EQ(camera->znear, 0.25f);
  EXPECT_FLOAT_EQ(camera->zfar, 80.0f);
  auto infinite = parseCamera("eye=0,0,5;target=0,0,0;far=0", scene);
  ASSERT_TRUE(infinite.ok()) << infinite.error().message;
  EXPECT_EQ(infinite->zfar, 0.0f) << "far=0 asks for an infinite far plane";
}

TEST(CameraTest, RejectsMalformedCamerasWithAReason) {
  const scene::CpuScene scene = sceneWithCameras();
  const struct {
    const char* text;
    const char* mentions;
  } cases[] = {
      {"Missing", "no camera"},
      {"7", "no camera"},
      {"-1", "no camera"},
      {"eye=1,2,3", "needs both"},
      {"target=0,0,0", "needs both"},
      {"eye=1,2;target=0,0,0", "eye"},
      {"eye=1,2,3,4;target=0,0,0", "eye"},
      {"eye=1,x,3;target=0,0,0", "eye"},
      {"eye=1,2,3;target=0,0,nan", "target"},
      {"eye=1,2,3;target=0,0,0;fov=0", "fov"},
      {"eye=1,2,3;target=0,0,0;fov=180", "fov"},
      {"eye=1,2,3;target=0,0,0;near=0", "near"},
      {"eye=1,2,3;target=0,0,0;near=-1", "near"},
      {"eye=1,2,3;target=0,0,0;far=-2", "far"},
      {"eye=1,2,3;target=0,0,0;near=1;far=0.5", "far must exceed near"},
      {"eye=1,2,3;target=1,2,3", "coincide"},
      {"eye=1,2,3;target=0,0,0;zoom=2", "unknown key"},
      {"eye=1,2,3;target", "key=value"},
  };
  for (const auto& item : cases) {
    auto camera = parseCamera(item.text, scene);
    ASSERT_FALSE(camera.ok()) << "accepted: " << item.text;
    EXPECT_NE(camera.error().message.find(item.mentions), std::string::npos)
        << item.text << " -> " << camera.error().message;
  }
}

// Jitter (issue 16): the projection's image moves by the NDC offset at every depth, depth unchanged.
TEST(CameraTest, JitteredProjectionMovesTheImageByTheOffset) {
  const glm::mat4 projection = reverseZPerspective(0.8f, 16.0f / 9.0f, 0.1f, 0.0f);
  const glm::vec2 offset{0.01f, -0.02f};
  const glm::mat4 jittered = jitteredProjection(projection, offset);
  for (const glm::vec3 point : {glm::vec3(0.3f, -0.2f, -1.0f), glm::vec3(-2.0f, 1.0f, -40.0f)}) {
    const glm::vec4 a = projection * glm::vec4(point, 1.0f);
    const glm::vec4 b = jittered * glm::vec4(point, 1.0f);
    EXPECT_NEAR(b.x / b.w - a.x / a.w, offset.x, 1e-6f);
    EXPECT_NEAR(b.y / b.w - a.y / a.w, offset.y, 1e-6f);
    EXPECT_FLOAT_EQ(b.z / b.w, a.z / a.w);
  }
  EXPECT_EQ(jitteredProjection(projection, glm::vec2(0.0f)), projection);
}

// Halton(2, 3) from its point 1, minus 0.5: (0, -1/6), (-1/4, 1/6), (1/4, -7/18), ...; all in [-0.5, 0.5),
// and the first 64 average to the pixel centre within 1/64.
TEST(CameraTest, HaltonJitterIsTheHaltonSequenceCentred) {
  EXPECT_FLOAT_EQ(haltonJitter(0).x, 0.0f);
  EXPECT_FLOAT_EQ(haltonJitter(0).y, 1.0f / 3.0f - 0.5f);
  EXPECT_FLOAT_EQ(haltonJitter(1).x, -0.25f);
  EXPECT_FLOAT_EQ(haltonJitter(1).y, 2.0f / 3.0f - 0.5f);
  EXPECT_FLOAT_EQ(haltonJitter(2).x, 0.25f);
  EXPECT_FLOAT_EQ(haltonJitter(2).y, 1.0f / 9.0f - 0.5f);
  glm::vec2 sum{0.0f};
  for (std::uint32_t index = 0; index < 64; ++index) {
    const glm::vec2 jitter = haltonJitter(index);
    EXPECT_GE(jitter.x, -0.5f);
    EXPECT_LT(jitter.x, 0.5f);
    EXPECT_GE(jitter.y, -0.5f);
    EXPECT_LT(jitter.y, 0.5f);
    sum += jitter;
  }
  EXPECT_LT(std::abs(sum.x / 64.0f), 1.0f / 64.0f);
  EXPECT_LT(std::abs(sum.y / 64.0f), 1.0f / 64.0f);
}

}  // namespace
}  // namespace salamander::renderer
