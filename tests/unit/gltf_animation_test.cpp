// The glTF loader's animations (issue 14) on small generated files: what a valid file gives, and every
// malformed animation an Error naming the file and the problem (or, where glTF leaves room, the documented
// warning), never a crash or an allocation sized by an unchecked count.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "scene/gltf_loader.h"
#include "scene/scene_animation.h"
#include "support/animated_gltf.h"
#include "support/test_scratch.h"

namespace salamander::scene {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

fs::path scratchDirectory() { return test::scratchDirectory("salamander_gltf_animation"); }

using test::AnimatedFile;

Result<CpuScene> load(const fs::path& path) { return test::loadSmallGltf(path); }

// Loads `file`, expects an error naming the file and containing `part`.
void expectLoadError(const AnimatedFile& file, const std::string& part) {
  test::expectLoadError(file, scratchDirectory(), part);
}

TEST(GltfAnimation, ParsesChannelsSamplersAndTheThreeInterpolations) {
  AnimatedFile file;
  file.addChannel("translation", {0.0f, 2.0f}, {0, 0, 0, 2, 4, 6}, "VEC3");
  file.addChannel("scale", {0.5f, 1.0f, 1.5f}, {1, 1, 1, 2, 2, 2, 3, 3, 3}, "VEC3", "STEP");
  // CUBICSPLINE rotation: in-tangent, value, out-tangent per key.
  file.addChannel("rotation", {0.0f, 3.0f},
                  {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.7071068f, 0, 0.7071068f, 0, 0, 0, 0}, "VEC4",
                  "CUBICSPLINE");
  const fs::path path = file.write(scratchDirectory());
  auto result = load(path);
  ASSERT_TRUE(result.ok()) << result.error().message;
  ASSERT_EQ(result->animations.size(), 1u);
  const Animation& animation = result->animations[0];
  EXPECT_EQ(animation.name, "clip");
  EXPECT_FLOAT_EQ(animation.duration, 3.0f);
  ASSERT_EQ(animation.channels.size(), 3u);
  ASSERT_EQ(animation.samplers.size(), 3u);
  EXPECT_EQ(animation.channels[0].path, AnimationPath::Translation);
  EXPECT_EQ(animation.channels[1].path, AnimationPath::Scale);
  EXPECT_EQ(animation.channels[2].path, AnimationPath::Rotation);
  EXPECT_EQ(animation.samplers[0].interpolation, Interpolation::Linear);
  EXPECT_EQ(animation.samplers[1].interpolation, Interpolation::Step);
  EXPECT_EQ(animation.samplers[2].interpolation, Interpolation::CubicSpline);
  EXPECT_EQ(animation.samplers[2].valuesPerKey, 4u);
  EXPECT_EQ(animation.samplers[2].values.size(), 24u);
  EXPECT_EQ(animation.samplers[1].times, (std::vector<float>{0.5f, 1.0f, 1.5f}));
  EXPECT_TRUE(result->warnings.empty()) << result->warnings.front();
  EXPECT_FALSE(result->nodes[0].hasMatrix);
  EXPECT_EQ(result->nodes[0].parent, -1);

  SceneAnimator animator = SceneAnimator::create(*result, {0});
  animator.apply(*result, 1.0);
  const glm::vec3 moved(result->instances[0].world[3]);
  EXPECT_NEAR(moved.x, 1.0f, 1e-6f);
  EXPECT_NEAR(moved.y, 2.0f, 1e-6f);
  EXPECT_NEAR(moved.z, 3.0f, 1e-6f);
  EXPECT_NEAR(result->instances[0].world[0][0] * result->instances[0].world[0][0] +
                  result->instances[0].world[0][1] * result->instances[0].world[0][1] +
                  result->instances[0].world[0][2] * result->instances[0].world[0][2],
              4.0f, 1e-4f)
      << "scale 2 (STEP at 1.0 s) in the first column";
}

TEST(GltfAnimation, SamplerShapesAreChecked) {
  {
    AnimatedFile file;
    file.addChannel("translation", {0.0f, 1.0f}, {0, 0, 0, 1, 1, 1, 2, 2, 2}, "VEC3");
    expectLoadError(file, "3 output elements for 2 keyframes, expected 2");
  }
  {
    AnimatedFile file;
    file.addChannel("translation", {0.0f, 1.0f}, {0, 0, 0, 1, 1, 1}, "VEC3", "CUBICSPLINE");
    expectLoadError(file, "expected 6 (CUBICSPLINE: in-tangent, value, out-tangent a key)");
  }
  {
    AnimatedFile file;
    file.addChannel("rotation", {0.0f, 1.0f}, {0, 0, 0, 1, 1, 1}, "VEC3");
    expectLoadError(file, "rotation values must be VEC4");
  }
  {
    AnimatedFile file;
    file.addChannel("translation", {0.0f, 1.0f}, {0, 0, 0, 1, 1, 1}, "VEC3", "QUADRATIC");
    expectLoadError(file, "unknown interpolation 'QUADRATIC'");
  }
}

TEST(GltfAnimation, KeyframeTimesMustBeFiniteAndStrictlyIncreasing) {
  {
    AnimatedFile file;
    file.addChannel("translation", {0.0f, 1.0f, 1.0f}, {0, 0, 0, 1, 1, 1, 2, 2, 2}, "VEC3");
    expectLoadError(file, "keyframe times are not strictly increasing (key 1 at 1 s, key 2 at 1 s)");
  }
  {
    AnimatedFile file;
    file.addChannel("translation", {1.0f, 0.5f}, {0, 0, 0, 1, 1, 1}, "VEC3");
    expectLoadError(file, "not strictly increasing");
  }
  {
    AnimatedFile file;
    file.addChannel("translation", {0.0f, std::numeric_limits<float>::quiet_NaN()}, {0, 0, 0, 1, 1, 1}, "VEC3");
    expectLoadError(file, "keyframe time 1 is not finite");
  }
  {
    AnimatedFile file;
    file.addChannel("scale", {0.0f, std::numeric_limits<float>::infinity()}, {0, 0, 0, 1, 1, 1}, "VEC3");
    expectLoadError(file, "keyframe time 1 is not finite");
  }
  {
    AnimatedFile file;
    file.addChannel("translation", {0.0f, 1.0f}, {0, 0, 0, 1, std::numeric_limits<float>::quiet_NaN(), 1}, "VEC3");
    expectLoadError(file, "a keyframe value is not finite");
  }
  {
    AnimatedFile file;
    file.addChannel("translation", {0.0f, 1.0f}, {0, 0, 0, 1, -std::numeric_limits<float>::infinity(), 1}, "VEC3");
    expectLoadError(file, "a keyframe value is not finite");
  }
}

TEST(GltfAnimation, TheInputMustBeScalarFloat) {
  {
    AnimatedFile file;
    Json& channel = file.addChannel("translation", {0.0f, 1.0f}, {0, 0, 0, 1, 1, 1}, "VEC3");
    // Point the sampler's input at the VEC3 output.
    Json& sampler = file.document["animations"][0]["samplers"][channel["sampler"].get<std::size_t>()];
    sampler["input"] = sampler["output"];
    expectLoadError(file, "keyframe times must be SCALAR FLOAT");
  }
  {
    AnimatedFile file;
    Json& channel = file.addChannel("translation", {0.0f, 1.0f}, {0, 0, 0, 1, 1, 1}, "VEC3");
    const int shorts = file.addFloats({0, 1}, "SCALAR", Json::object(), 5123);
    file.document["animations"][0]["samplers"][channel["sampler"].get<std::size_t>()]["input"] = shorts;
    expectLoadError(file, "keyframe times must be SCALAR FLOAT (type 65, componentType 5123)");
  }
  {
    AnimatedFile file;
    file.addChannel("translation", {0.0f, 1.0f}, {0, 0, 0, 1, 1, 1}, "VEC3");
    file.document["accessors"][1]["count"] = 0;  // the input
    expectLoadError(file, "no elements");
  }
}

TEST(GltfAnimation, HugeCountsAreRefusedBeforeAnyAllocation) {
  {
    AnimatedFile file;
    file.addChannel("translation", {0.0f, 1.0f}, {0, 0, 0, 1, 1, 1}, "VEC3");
    file.document["accessors"][1]["count"] = 1u << 30;  // the input
    expectLoadError(file, "more than the 1048576 expected");
  }
  {
    AnimatedFile file;
    file.addChannel("translation", {0.0f, 1.0f}, {0, 0, 0, 1, 1, 1}, "VEC3");
    file.document["accessors"][1]["count"] = 100000;  // within the limit, but the bufferView holds 2
    expectLoadError(file, "100000 elements of 4 bytes");
  }
  {
    AnimatedFile file;
    file.addChannel("translation", {0.0f, 1.0f}, {0, 0, 0, 1, 1, 1}, "VEC3");
    file.document["accessors"][1].erase("bufferView");  // zeros, and far too many of them
    file.document["accessors"][1]["count"] = 1u << 19;
    expectLoadError(file, "elements without a bufferView");
  }
}

TEST(GltfAnimation, ChannelsMustNameAnExistingSamplerNodeAndPath) {
  {
    AnimatedFile file;
    file.addChannel("translation", {0.0f, 1.0f}, {0, 0, 0, 1, 1, 1}, "VEC3", "LINEAR", 5);
    expectLoadError(file, "channel 0: targets node 5, which does not exist (1 nodes)");
  }
  {
    AnimatedFile file;
    file.addChannel("color", {0.0f, 1.0f}, {0, 0, 0, 1, 1, 1}, "VEC3");
    expectLoadError(file, "unknown target path 'color'");
  }
  {
    AnimatedFile file;
    Json& channel = file.addChannel("translation", {0.0f, 1.0f}, {0, 0, 0, 1, 1, 1}, "VEC3");
    channel["sampler"] = 7;
    expectLoadError(file, "sampler 7 does not exist (1 samplers)");
  }
  {
    AnimatedFile file;
    Json& channel = file.addChannel("translation", {0.0f, 1.0f}, {0, 0, 0, 1, 1, 1}, "VEC3");
    file.document["animations"][0]["samplers"][channel["sampler"].get<std::size_t>()]["output"] = 99;
    expectLoadError(file, "accessor 99 does not exist");
  }
}

TEST(GltfAnimation, ChannelsGlTFDoesNotLetUsApplyAreIgnoredWithAWarning) {
  AnimatedFile file;
  file.document["nodes"].push_back({{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}, {"name", "fixed"}});
  file.document["scenes"][0]["nodes"].push_back(1);
  file.addChannel("translation", {0.0f, 1.0f}, {0, 0, 0, 1, 1, 1}, "VEC3");
  file.addChannel("translation", {0.0f, 4.0f}, {0, 0, 0, 1, 1, 1}, "VEC3", "LINEAR", 1);  // on the matrix node
  file.addChannel("weights", {0.0f, 1.0f}, {0, 1}, "SCALAR");  // node 0's mesh has no morph targets
  file.addChannel("pointer", {0.0f, 1.0f}, {0, 0, 0, 1, 1, 1}, "VEC3");
  const fs::path path = file.write(scratchDirectory());
  auto result = load(path);
  ASSERT_TRUE(result.ok()) << result.error().message;
  ASSERT_EQ(result->warnings.size(), 3u);
  EXPECT_CONTAINS(result->warnings[0], "node 1 'fixed' is given by a matrix");
  EXPECT_CONTAINS(result->warnings[1], "whose mesh has no morph targets");
  EXPECT_CONTAINS(result->warnings[2], "KHR_animation_pointer is not supported");
  for (const std::string& warning : result->warnings) EXPECT_CONTAINS(warning, "anim.gltf");
  ASSERT_EQ(result->animations[0].channels.size(), 1u);
  EXPECT_TRUE(result->nodes[1].hasMatrix);
  // The ignored channel still counts for the loop length, as in the Sample Viewer.
  EXPECT_FLOAT_EQ(result->animations[0].duration, 4.0f);
}

TEST(GltfAnimation, WeightsChannelsAreParsedPerMorphTarget) {
  AnimatedFile file;
  const int displacement = file.addFloats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  file.document["meshes"][0]["primitives"][0]["targets"] = {{{"POSITION", displacement}}, {{"POSITION", displacement}}};
  file.addChannel("weights", {0.0f, 1.0f, 2.0f}, {0, 1, 1, 0, 0.5f, 0.5f}, "SCALAR");
  const fs::path path = file.write(scratchDirectory());
  auto result = load(path);
  ASSERT_TRUE(result.ok()) << result.error().message;
  ASSERT_EQ(result->animations[0].samplers.size(), 1u);
  EXPECT_EQ(result->animations[0].samplers[0].valuesPerKey, 2u);
  EXPECT_EQ(result->animations[0].channels[0].path, AnimationPath::Weights);
  EXPECT_TRUE(result->warnings.empty()) << result->warnings[0];
  SceneAnimator animator = SceneAnimator::create(*result, {0});
  EXPECT_EQ(animator.animatedNodeCount(), 0u) << "weights move no node";
  EXPECT_TRUE(animator.moves()) << "but the morphed instance changes shape";
  animator.apply(*result, 0.5);
  ASSERT_EQ(animator.weights()[0].size(), 2u);
  EXPECT_FLOAT_EQ(animator.weights()[0][0], 0.5f);
  EXPECT_FLOAT_EQ(animator.weights()[0][1], 0.5f);

  // Three values a key for two targets.
  AnimatedFile wrong = file;
  wrong.document["accessors"].back()["count"] = 5;
  expectLoadError(wrong, "5 output elements for 3 keyframes, expected 6");
}

}  // namespace
}  // namespace salamander::scene
