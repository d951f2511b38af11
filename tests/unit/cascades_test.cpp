// Cascaded shadow map fitting (src/passes/shadow/cascades.h), CPU only: the splits, the containment of
// each cascade's slice of the view frustum and of the scene's casters, the texel snapping that keeps
// shadows from shimmering while the camera moves, and sizes that do not change as the camera turns.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "passes/shadow/cascades.h"
#include "passes/shadow/shadow_cache.h"

namespace salamander::passes {
namespace {

scene::Bounds sceneBounds() {
  scene::Bounds bounds;
  bounds.extend(glm::vec3(-15.0f, 0.0f, -15.0f));
  bounds.extend(glm::vec3(15.0f, 8.0f, 15.0f));
  return bounds;
}

CascadeInput inputFor(const glm::vec3& eye, const glm::vec3& target) {
  return {.view = glm::lookAt(eye, target, glm::vec3(0.0f, 1.0f, 0.0f)),
          .yfov = glm::radians(45.0f),
          .aspect = 16.0f / 9.0f,
          .znear = 0.05f,
          .shadowDistance = 40.0f,
          .towardsSun = glm::normalize(glm::vec3(0.4f, 0.6f, 0.5f)),
          .sceneBounds = sceneBounds(),
          .resolution = 1024};
}

// The 8 world-space corners of the view frustum between view distances `from` and `to`.
std::array<glm::vec3, 8> sliceCorners(const CascadeInput& input, float from, float to) {
  const glm::mat4 cameraToWorld = glm::inverse(input.view);
  const float tanY = std::tan(input.yfov * 0.5f);
  const float tanX = tanY * input.aspect;
  std::array<glm::vec3, 8> corners{};
  for (int index = 0; index < 8; ++index) {
    const float distance = index & 4 ? to : from;
    const glm::vec3 view{(index & 1 ? 1.0f : -1.0f) * tanX * distance, (index & 2 ? 1.0f : -1.0f) * tanY * distance,
                         -distance};
    corners[index] = glm::vec3(cameraToWorld * glm::vec4(view, 1.0f));
  }
  return corners;
}

glm::vec3 project(const glm::mat4& viewProjection, const glm::vec3& point) {
  const glm::vec4 clip = viewProjection * glm::vec4(point, 1.0f);
  return glm::vec3(clip) / clip.w;
}

TEST(CascadesTest, SplitsIncreaseAndTheLastEndsAtTheShadowDistance) {
  const CascadeInput input = inputFor({-6.0f, 4.5f, 9.5f}, {0.0f, 3.4f, 0.0f});
  const Cascades cascades = fitCascades(input);
  float previous = input.znear;
  for (std::uint32_t cascade = 0; cascade < shared::kCascadeCount; ++cascade) {
    EXPECT_GT(cascades.splitDistance[cascade], previous) << "cascade " << cascade;
    EXPECT_GT(cascades.texelWorldSize[cascade], 0.0f);
    if (cascade > 0) {
      EXPECT_GT(cascades.texelWorldSize[cascade], cascades.texelWorldSize[cascade - 1]);
    }
    previous = cascades.splitDistance[cascade];
  }
  EXPECT_NEAR(cascades.splitDistance[shared::kCascadeCount - 1], input.shadowDistance, 1e-3f);
}

TEST(CascadesTest, EachCascadeContainsItsSliceOfTheViewFrustumAndTheScenesCasters) {
  // Also with the cache's coarse snapping (CascadeInput::cacheSnapTexels), at camera positions all over a
  // snap step, so that the centre sits anywhere within it.
  for (const std::uint32_t snap : {0u, 64u})
  for (const float nudge : {0.0f, 0.37f, 0.71f})
  for (const glm::vec3 towardsSun : {glm::vec3(0.4f, 0.6f, 0.5f), glm::vec3(0.0f, 1.0f, 0.0f), glm::vec3(-0.9f, 0.2f, 0.1f)}) {
    CascadeInput input = inputFor(glm::vec3(-6.0f, 4.5f, 9.5f) + nudge, glm::vec3(0.0f, 3.4f, 0.0f) + nudge);
    input.towardsSun = glm::normalize(towardsSun);
    input.cacheSnapTexels = snap;
    const Cascades cascades = fitCascades(input);
    float from = input.znear;
    for (std::uint32_t cascade = 0; cascade < shared::kCascadeCount; ++cascade) {
      for (const glm::vec3& corner : sliceCorners(input, from, cascades.splitDistance[cascade])) {
        const glm::vec3 ndc = project(cascades.viewProjection[cascade], corner);
        EXPECT_LE(std::abs(ndc.x), 1.0f + 1e-4f) << "cascade " << cascade;
        EXPECT_LE(std::abs(ndc.y), 1.0f + 1e-4f) << "cascade " << cascade;
        EXPECT_GE(ndc.z, 0.0f) << "cascade " << cascade;
        EXPECT_LE(ndc.z, 1.0f) << "cascade " << cascade;
      }
      // Casters anywhere in the scene land inside the depth range (depth clamp keeps the rest), so that a
      // caster outside the view still shadows what the cascade covers.
      for (int index = 0; index < 8; ++index) {
        const scene::Bounds bounds = input.sceneBounds;
        const glm::vec3 corner{index & 1 ? bounds.maximum.x : bounds.minimum.x, index & 2 ? bounds.maximum.y : bounds.minimum.y,
                               index & 4 ? bounds.maximum.z : bounds.minimum.z};
        const float depth = project(cascades.viewProjection[cascade], corner).z;
        EXPECT_GE(depth, 0.0f);
        EXPECT_LE(depth, 1.0f);
      }
      from = cascades.splitDistance[cascade];
    }
  }
}

TEST(CascadesTest, DepthGrowsAwayFromTheSun) {
  const CascadeInput input = inputFor({-6.0f, 4.5f, 9.5f}, {0.0f, 3.4f, 0.0f});
  const Cascades cascades = fitCascades(input);
  const glm::vec3 point{0.0f, 1.0f, 0.0f};
  const float near = project(cascades.viewProjection[3], point + input.towardsSun).z;
  const float far = project(cascades.viewProjection[3], point).z;
  EXPECT_LT(near, far) << "the shadow pass tests LESS_OR_EQUAL: nearer the sun must be smaller depth";
}

// Moving the camera by arbitrary amounts moves every cascade by whole texels: a fixed world point's
// position in shadow-map texels changes by integers only, so the rasterized shadow does not crawl.
TEST(CascadesTest, TexelSnappingMovesAFixedPointByWholeTexelsWhenTheCameraTranslates) {
  const glm::vec3 eye{-6.0f, 4.5f, 9.5f};
  const glm::vec3 target{0.0f, 3.4f, 0.0f};
  const glm::vec3 point{1.3f, 0.0f, -2.1f};
  const CascadeInput reference = inputFor(eye, target);
  const Cascades start = fitCascades(reference);
  double worstFraction = 0.0;
  int movedTexels = 0;
  for (int step = 1; step <= 20; ++step) {
    const glm::vec3 offset = glm::vec3(0.0137f, 0.0041f, -0.0093f) * static_cast<float>(step);
    const Cascades moved = fitCascades(inputFor(eye + offset, target + offset));
    for (std::uint32_t cascade = 0; cascade < shared::kCascadeCount; ++cascade) {
      ASSERT_EQ(moved.texelWorldSize[cascade], start.texelWorldSize[cascade]) << "texel size changed with translation";
      const float resolution = static_cast<float>(reference.resolution);
      const glm::vec2 before = (glm::vec2(project(start.viewProjection[cascade], point)) * 0.5f + 0.5f) * resolution;
      const glm::vec2 after = (glm::vec2(project(moved.viewProjection[cascade], point)) * 0.5f + 0.5f) * resolution;
      const glm::vec2 shift = after - before;
      for (int axis = 0; axis < 2; ++axis) {
        worstFraction = std::max(worstFraction, std::abs(static_cast<double>(shift[axis]) - std::round(shift[axis])));
        movedTexels = std::max(movedTexels, static_cast<int>(std::abs(std::round(shift[axis]))));
      }
    }
  }
  EXPECT_LT(worstFraction, 0.02) << "a cascade moved by a fraction of a texel";
  EXPECT_GT(movedTexels, 0) << "the camera moved far enough that some cascade must have shifted";
}

// Cached cascades (the shadow pass re-renders only cascades whose matrix changed): with 64-texel snapping,
// a camera creeping 1 mm a step changes each cascade's matrix at most once over 40 steps (it crosses at
// most one snap boundary: every step is far below 64 texels), while exact texel snapping changes the
// nearest cascade many times over the same path.
TEST(CascadesTest, CachedCascadesKeepTheirMatricesWhileTheCameraMovesLessThanTheirSnap) {
  const glm::vec3 eye{-6.0f, 4.5f, 9.5f};
  const glm::vec3 target{0.0f, 3.4f, 0.0f};
  auto changesAlongPath = [&](std::uint32_t snap) {
    std::array<int, shared::kCascadeCount> changes{};
    CascadeInput input = inputFor(eye, target);
    input.cacheSnapTexels = snap;
    Cascades previous = fitCascades(input);
    for (int step = 1; step <= 40; ++step) {
      const glm::vec3 offset = glm::vec3(0.001f, 0.0f, -0.0005f) * static_cast<float>(step);
      input = inputFor(eye + offset, target + offset);
      input.cacheSnapTexels = snap;
      const Cascades moved = fitCascades(input);
      for (std::uint32_t cascade = 0; cascade < shared::kCascadeCount; ++cascade) {
        if (moved.viewProjection[cascade] != previous.viewProjection[cascade]) ++changes[cascade];
      }
      previous = moved;
    }
    return changes;
  };
  const auto cached = changesAlongPath(64);
  const auto exact = changesAlongPath(0);
  for (std::uint32_t cascade = 0; cascade < shared::kCascadeCount; ++cascade) {
    EXPECT_LE(cached[cascade], 1) << "cascade " << cascade;
  }
  EXPECT_GT(exact[0], 5) << "without the coarse snap the nearest cascade follows the camera texel by texel";
}

TEST(CascadesTest, CascadeSizesDoNotChangeWhenTheCameraRotates) {
  const glm::vec3 eye{2.0f, 3.0f, 5.0f};
  const Cascades start = fitCascades(inputFor(eye, eye + glm::vec3(0.0f, -0.2f, -1.0f)));
  for (int step = 1; step < 12; ++step) {
    const float angle = static_cast<float>(step) * 0.5f;
    const glm::vec3 forward{std::sin(angle), -0.2f + 0.05f * static_cast<float>(step), -std::cos(angle)};
    const Cascades turned = fitCascades(inputFor(eye, eye + forward));
    for (std::uint32_t cascade = 0; cascade < shared::kCascadeCount; ++cascade) {
      EXPECT_EQ(turned.texelWorldSize[cascade], start.texelWorldSize[cascade]) << "cascade " << cascade;
      EXPECT_EQ(turned.splitDistance[cascade], start.splitDistance[cascade]);
    }
  }
}

TEST(CascadesTest, TexelWorldSizeMatchesTheProjection) {
  const CascadeInput input = inputFor({-6.0f, 4.5f, 9.5f}, {0.0f, 3.4f, 0.0f});
  const Cascades cascades = fitCascades(input);
  for (std::uint32_t cascade = 0; cascade < shared::kCascadeCount; ++cascade) {
    // One texel is 2 / resolution in NDC; the matrix maps world units to NDC at |row 0| per unit.
    const glm::mat4& m = cascades.viewProjection[cascade];
    const float ndcPerUnit = glm::length(glm::vec3(m[0][0], m[1][0], m[2][0]));
    EXPECT_NEAR(2.0f / static_cast<float>(input.resolution) / ndcPerUnit, cascades.texelWorldSize[cascade],
                1e-5f * cascades.texelWorldSize[cascade] + 1e-7f);
  }
}

TEST(CascadesTest, StraightDownSunAndEmptySceneStayFinite) {
  CascadeInput input = inputFor({0.0f, 2.0f, 5.0f}, {0.0f, 0.0f, 0.0f});
  input.towardsSun = {0.0f, 1.0f, 0.0f};
  input.sceneBounds = scene::Bounds{};
  const Cascades cascades = fitCascades(input);
  for (std::uint32_t cascade = 0; cascade < shared::kCascadeCount; ++cascade) {
    for (int column = 0; column < 4; ++column) {
      for (int row = 0; row < 4; ++row) EXPECT_TRUE(std::isfinite(cascades.viewProjection[cascade][column][row]));
    }
  }
}

}  // namespace
}  // namespace salamander::passes

namespace salamander::passes {
namespace {

std::array<glm::mat4, shared::kCascadeCount> matricesWith(float value) {
  std::array<glm::mat4, shared::kCascadeCount> matrices{};
  for (std::uint32_t cascade = 0; cascade < shared::kCascadeCount; ++cascade) matrices[cascade] = glm::mat4(value + float(cascade));
  return matrices;
}

TEST(ShadowCacheTest, RendersOnlyCascadesWhoseMatrixChanged) {
  ShadowCache cache;
  auto matrices = matricesWith(1.0f);
  EXPECT_EQ(cache.cascadesToRender(matrices, true), ShadowCache::kAllCascades) << "nothing is cached at first";
  EXPECT_TRUE(cache.holdsContents());
  EXPECT_EQ(cache.cascadesToRender(matrices, true), 0u) << "unchanged matrices keep every layer";
  matrices[2][3][0] += 0.5f;
  EXPECT_EQ(cache.cascadesToRender(matrices, true), 1u << 2);
  EXPECT_EQ(cache.cascadesToRender(matrices, true), 0u);
  cache.invalidate();
  EXPECT_FALSE(cache.holdsContents());
  EXPECT_EQ(cache.cascadesToRender(matrices, true), ShadowCache::kAllCascades) << "invalidated: all again";
  EXPECT_EQ(cache.cascadesToRender(matrices, false), ShadowCache::kAllCascades) << "caching off renders all";
  EXPECT_FALSE(cache.holdsContents());
  EXPECT_EQ(cache.cascadesToRender(matrices, true), ShadowCache::kAllCascades) << "caching back on: nothing kept";
}

}  // namespace
}  // namespace salamander::passes
