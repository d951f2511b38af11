// View-frustum culling (src/renderer/culling.h), CPU only, with the renderer's reverse-Z projections
// (finite and infinite far) and an orthographic cascade box: boxes inside, straddling, behind, beside,
// before the near plane and beyond the far plane.
#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "renderer/camera.h"
#include "renderer/culling.h"

namespace salamander::renderer {
namespace {

scene::Bounds box(glm::vec3 centre, glm::vec3 halfExtent) {
  scene::Bounds bounds;
  bounds.extend(centre - halfExtent);
  bounds.extend(centre + halfExtent);
  return bounds;
}

// A camera at the origin looking down -Z, 90 degrees vertical field of view, square aspect.
glm::mat4 viewProjection(float znear, float zfar) {
  CameraState camera;
  camera.eye = {0.0f, 0.0f, 0.0f};
  camera.target = {0.0f, 0.0f, -1.0f};
  camera.yfov = glm::radians(90.0f);
  camera.znear = znear;
  camera.zfar = zfar;
  return camera.projection(1.0f) * camera.view();
}

TEST(CullingTest, KeepsBoxesInsideOrStraddlingTheFrustum) {
  for (const float zfar : {100.0f, 0.0f}) {
    const Frustum frustum = frustumFrom(viewProjection(0.1f, zfar), zfar <= 0.0f);
    EXPECT_TRUE(intersects(frustum, box({0.0f, 0.0f, -10.0f}, glm::vec3(1.0f))));
    EXPECT_TRUE(intersects(frustum, box({10.5f, 0.0f, -10.0f}, glm::vec3(1.0f)))) << "straddles the right plane";
    EXPECT_TRUE(intersects(frustum, box({0.0f, -10.5f, -10.0f}, glm::vec3(1.0f)))) << "straddles the bottom plane";
    EXPECT_TRUE(intersects(frustum, box({0.0f, 0.0f, 0.0f}, glm::vec3(50.0f)))) << "encloses the camera";
  }
}

TEST(CullingTest, CullsBoxesBehindOrBesideTheCamera) {
  for (const float zfar : {100.0f, 0.0f}) {
    const Frustum frustum = frustumFrom(viewProjection(0.1f, zfar), zfar <= 0.0f);
    EXPECT_FALSE(intersects(frustum, box({0.0f, 0.0f, 10.0f}, glm::vec3(1.0f)))) << "behind";
    EXPECT_FALSE(intersects(frustum, box({14.0f, 0.0f, -10.0f}, glm::vec3(1.0f)))) << "right";
    EXPECT_FALSE(intersects(frustum, box({-14.0f, 0.0f, -10.0f}, glm::vec3(1.0f)))) << "left";
    EXPECT_FALSE(intersects(frustum, box({0.0f, 14.0f, -10.0f}, glm::vec3(1.0f)))) << "above";
    EXPECT_FALSE(intersects(frustum, box({0.0f, -14.0f, -10.0f}, glm::vec3(1.0f)))) << "below";
    EXPECT_FALSE(intersects(frustum, scene::Bounds{})) << "empty bounds";
  }
}

TEST(CullingTest, FarPlaneCullsOnlyWhenFinite) {
  const scene::Bounds distant = box({0.0f, 0.0f, -500.0f}, glm::vec3(1.0f));
  EXPECT_FALSE(intersects(frustumFrom(viewProjection(0.1f, 100.0f), false), distant));
  EXPECT_TRUE(intersects(frustumFrom(viewProjection(0.1f, 0.0f), true), distant)) << "infinite far plane";
  EXPECT_TRUE(intersects(frustumFrom(viewProjection(0.1f, 0.0f), true), box({0.0f, 0.0f, -1e6f}, glm::vec3(1e3f))));
  EXPECT_TRUE(intersects(frustumFrom(viewProjection(0.1f, 100.0f), false), box({0.0f, 0.0f, -100.5f}, glm::vec3(1.0f))))
      << "straddles the far plane";
}

// Under reverse Z the near plane is clip z <= w (depth 1): a box wholly between the eye and the near plane
// is clipped away entirely, with a finite or an infinite far plane.
TEST(CullingTest, NearPlaneCullsBoxesBetweenTheEyeAndIt) {
  for (const float zfar : {100.0f, 0.0f}) {
    const Frustum frustum = frustumFrom(viewProjection(1.0f, zfar), zfar <= 0.0f);
    EXPECT_FALSE(intersects(frustum, box({0.0f, 0.0f, -0.5f}, glm::vec3(0.2f)))) << "zfar " << zfar;
    EXPECT_TRUE(intersects(frustum, box({0.0f, 0.0f, -1.0f}, glm::vec3(0.2f)))) << "straddles the near plane";
  }
}

TEST(CullingTest, OrthographicCascadeBoxCullsOnAllSixSides) {
  const glm::mat4 light = glm::lookAt(glm::vec3(0.0f), glm::vec3(0.0f, -1.0f, 0.0f), glm::vec3(0.0f, 0.0f, 1.0f));
  const glm::mat4 box10 = glm::orthoRH_ZO(-10.0f, 10.0f, -10.0f, 10.0f, -20.0f, 20.0f) * light;
  const Frustum frustum = frustumFrom(box10, false);
  EXPECT_TRUE(intersects(frustum, box({0.0f, 0.0f, 0.0f}, glm::vec3(1.0f))));
  EXPECT_TRUE(intersects(frustum, box({0.0f, 19.5f, 0.0f}, glm::vec3(1.0f))));
  EXPECT_FALSE(intersects(frustum, box({0.0f, 30.0f, 0.0f}, glm::vec3(1.0f)))) << "above the box (towards the light)";
  EXPECT_FALSE(intersects(frustum, box({0.0f, -30.0f, 0.0f}, glm::vec3(1.0f)))) << "below the box";
  EXPECT_FALSE(intersects(frustum, box({15.0f, 0.0f, 0.0f}, glm::vec3(1.0f))));
  EXPECT_FALSE(intersects(frustum, box({0.0f, 0.0f, -15.0f}, glm::vec3(1.0f))));
}

}  // namespace
}  // namespace salamander::renderer
