// GPU test support for animated scenes (issue 14): a scene uploaded once and posed frame by frame by its
// SceneAnimator, as the app does (node transforms and the skinning pass's joints and weights), and image
// comparisons. Header-only; ASSERTs report through the caller's ASSERT_NO_FATAL_FAILURE.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "output/headless_session.h"
#include "scene/scene_animation.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"
#include "upload/gpu_scene.h"

namespace salamander::test {

inline constexpr VkExtent2D kAnimatedExtent{256, 192};

// A scene on the GPU that an animator poses frame by frame.
struct AnimatedRender {
  scene::CpuScene cpu;
  scene::SceneAnimator animator;
  std::unique_ptr<upload::GpuScene> gpu;
  std::unique_ptr<output::HeadlessSession> session;

  void pose(double seconds) {
    animator.apply(cpu, seconds);
    gpu->updateTransforms(cpu);
    if (!animator.deformationLayout().empty()) gpu->updateDeformation(animator.deformationFrame());
  }
};

// Uploads `cpu` with the animations `selection` posed at `seconds`.
inline void prepare(gpu::GpuContext& context, scene::CpuScene cpu, const std::string& selection, double seconds,
                    const passes::Environment& environment, AnimatedRender& render,
                    VkFormat format = VK_FORMAT_R8G8B8A8_SRGB, VkExtent2D extent = kAnimatedExtent) {
  render.cpu = std::move(cpu);
  auto selected = scene::selectAnimations(render.cpu.animations, selection);
  ASSERT_TRUE(selected.ok()) << selected.error().message;
  render.animator = scene::SceneAnimator::create(render.cpu, std::move(selected).value());
  render.animator.apply(render.cpu, seconds);
  auto gpuScene = upload::GpuScene::upload(context, render.cpu,
                                           {.movingInstances = render.animator.movingInstances(),
                                            .deformation = &render.animator.deformationFrame()});
  ASSERT_TRUE(gpuScene.ok()) << gpuScene.error().message;
  render.gpu = std::make_unique<upload::GpuScene>(std::move(gpuScene).value());
  auto session = output::HeadlessSession::create(context, *render.gpu, environment,
                                                 {.extent = extent, .format = format, .shadowResolution = 1024});
  ASSERT_TRUE(session.ok()) << session.error().message;
  render.session = std::move(session).value();
}

// A GPU test fixture for animated scenes: one baked test environment, and AnimatedRenders that live until
// the test ends (released before the device, in TearDown).
class AnimatedSceneTest : public GpuTest {
 protected:
  void TearDown() override {
    renders_.clear();
    environment_.reset();
    GpuTest::TearDown();
  }

  const passes::Environment& environment() {
    if (!environment_) {
      auto baked = passes::bakeEnvironment(context(), testSky(), fastEnvironmentSettings());
      EXPECT_TRUE(baked.ok()) << (baked.ok() ? "" : baked.error().message);
      environment_ = std::make_unique<passes::Environment>(std::move(baked).value());
    }
    return *environment_;
  }

  // A new AnimatedRender, kept alive until the test ends.
  AnimatedRender& newRender() { return *renders_.emplace_back(std::make_unique<AnimatedRender>()); }

 private:
  std::unique_ptr<passes::Environment> environment_;
  std::vector<std::unique_ptr<AnimatedRender>> renders_;
};

inline bool sameBytes(const output::ReadbackImage& a, const output::ReadbackImage& b) {
  return a.rgba8 == b.rgba8 && a.rgbaFloat == b.rgbaFloat;
}

// Mean absolute difference per channel in 8-bit code values, the largest over R, G and B.
inline double meanDifference(const output::ReadbackImage& a, const output::ReadbackImage& b) {
  double sums[3] = {0, 0, 0};
  for (std::size_t index = 0; index < a.rgba8.size(); ++index) {
    if (index % 4 == 3) continue;
    sums[index % 4] += std::abs(int(a.rgba8[index]) - int(b.rgba8[index]));
  }
  const double pixels = double(a.width) * a.height;
  return std::max({sums[0], sums[1], sums[2]}) / pixels;
}

}  // namespace salamander::test
