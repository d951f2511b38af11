// Node animation on the CPU (issue 14): sampling and evaluation on hand-built animations whose values are
// known in closed form, the --animation selection, the SceneAnimator on a small hierarchy, and the sample
// models InterpolationTest, AnimatedCube and BoxAnimated against a reference evaluation written here from
// the spec's formulas over the file's own accessors (read by this test from the raw .glb/.gltf bytes, not by
// the loader).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "scene/animation.h"
#include "scene/gltf_loader.h"
#include "scene/scene_animation.h"
#include "support/test_paths.h"

namespace salamander::scene {
namespace {

using Json = nlohmann::json;

AnimationSampler makeSampler(Interpolation interpolation, std::uint32_t width, std::vector<float> times,
                             std::vector<float> values) {
  return {.interpolation = interpolation, .valuesPerKey = width, .times = std::move(times), .values = std::move(values)};
}

// One animation of one channel on node 0.
Animation singleChannel(AnimationPath path, AnimationSampler sampler) {
  Animation animation;
  animation.name = "test";
  animation.duration = sampler.lastTime();
  animation.samplers.push_back(std::move(sampler));
  animation.channels.push_back({.sampler = 0, .node = 0, .path = path});
  return animation;
}

NodeTransform evaluateOne(const Animation& animation, double seconds) {
  std::vector<NodeTransform> locals(1);
  std::vector<NodeWeights> weights(1);
  const std::vector<Animation> animations{animation};
  const std::uint32_t active[] = {0};
  evaluateAnimations(animations, active, seconds, locals, weights);
  return locals[0];
}

void expectNear(const glm::vec3& actual, const glm::vec3& expected, float tolerance, const std::string& what) {
  for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(actual[axis], expected[axis], tolerance) << what << " axis " << axis;
}

// Same rotation (q and -q are one rotation).
void expectSameRotation(const glm::quat& actual, const glm::quat& expected, float tolerance, const std::string& what) {
  EXPECT_NEAR(std::abs(glm::dot(actual, expected)), 1.0f, tolerance) << what;
  EXPECT_NEAR(glm::length(actual), 1.0f, 1e-5f) << what << ": not unit length";
}

TEST(AnimationSampling, LinearTranslationIsTheMidpointHalfwayAndClampsOutsideTheKeys) {
  const Animation animation = singleChannel(
      AnimationPath::Translation, makeSampler(Interpolation::Linear, 3, {1.0f, 3.0f}, {0, 0, 0, 2, 4, 6}));
  expectNear(evaluateOne(animation, 2.0).translation, {1, 2, 3}, 1e-6f, "midpoint");
  expectNear(evaluateOne(animation, 1.5).translation, {0.5f, 1, 1.5f}, 1e-6f, "quarter");
  // Before the first key: the first value (the loop never reaches past the last key of its longest channel).
  expectNear(evaluateOne(animation, 0.25).translation, {0, 0, 0}, 0.0f, "before the first key");
  expectNear(evaluateOne(animation, -0.5).translation, {0, 0, 0}, 0.0f, "negative time");
  // Looping at the duration (3 s): 5 s is 2 s.
  expectNear(evaluateOne(animation, 5.0).translation, {1, 2, 3}, 1e-6f, "second loop");
}

TEST(AnimationSampling, StepHoldsEachKeyUntilTheNext) {
  const Animation animation = singleChannel(
      AnimationPath::Scale, makeSampler(Interpolation::Step, 3, {0.0f, 1.0f, 2.0f, 3.0f}, {1, 1, 1, 2, 2, 2, 3, 3, 3, 4, 4, 4}));
  EXPECT_EQ(evaluateOne(animation, 0.0).scale.x, 1.0f);
  EXPECT_EQ(evaluateOne(animation, 0.999).scale.x, 1.0f);
  EXPECT_EQ(evaluateOne(animation, 1.0).scale.x, 2.0f);  // the key's own value at its exact time (the spec)
  EXPECT_EQ(evaluateOne(animation, 1.5).scale.y, 2.0f);
  EXPECT_EQ(evaluateOne(animation, 2.75).scale.z, 3.0f);
}

TEST(AnimationSampling, LinearRotationSlerpsAlongTheShorterArc) {
  const glm::quat identity(1, 0, 0, 0);
  const glm::quat quarterTurn = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0));
  // The second key stored as -q: the same rotation, the far way round for a naive interpolation.
  const Animation animation = singleChannel(
      AnimationPath::Rotation,
      makeSampler(Interpolation::Linear, 4, {0.0f, 1.0f},
                  {0, 0, 0, 1, -quarterTurn.x, -quarterTurn.y, -quarterTurn.z, -quarterTurn.w}));
  expectSameRotation(evaluateOne(animation, 0.5).rotation, glm::angleAxis(glm::radians(45.0f), glm::vec3(0, 1, 0)),
                     1e-6f, "halfway is 45 degrees");
  expectSameRotation(evaluateOne(animation, 0.25).rotation, glm::angleAxis(glm::radians(22.5f), glm::vec3(0, 1, 0)),
                     1e-6f, "a quarter is 22.5 degrees (slerp is uniform in angle)");
  expectSameRotation(evaluateOne(animation, 0.0).rotation, identity, 1e-7f, "first key");
  // Unnormalized keys are normalized first.
  const Animation scaled = singleChannel(
      AnimationPath::Rotation, makeSampler(Interpolation::Linear, 4, {0.0f, 1.0f},
                                           {0, 0, 0, 3, 2 * quarterTurn.x, 2 * quarterTurn.y, 2 * quarterTurn.z,
                                            2 * quarterTurn.w}));
  expectSameRotation(evaluateOne(scaled, 0.5).rotation, glm::angleAxis(glm::radians(45.0f), glm::vec3(0, 1, 0)), 1e-6f,
                     "unnormalized keys");
}

TEST(AnimationSampling, CubicSplineScalesTheTangentsByTheKeyInterval) {
  // Values 0 -> 1 over 2 s, out-tangent of the first key 2 per second, in-tangent of the second 0.
  // Hermite at u = 1/2: 0.5 p0 + 0.125 dt m0 + 0.5 p1 - 0.125 dt m1 = 0 + 0.5 + 0.5 - 0 = 1.
  // Each key: in-tangent (3), value (3), out-tangent (3).
  const Animation animation = singleChannel(
      AnimationPath::Translation,
      makeSampler(Interpolation::CubicSpline, 3, {0.0f, 2.0f},
                  {9, 9, 9, 0, 0, 0, 2, 0, -2,  // key 0: the in-tangent is never used
                   0, 0, 0, 1, 1, 1, 9, 9, 9}));  // key 1: the out-tangent is never used
  expectNear(evaluateOne(animation, 1.0).translation, {1.0f, 0.5f, 0.0f}, 1e-6f, "u = 1/2");
  // u = 1/4: h00 = 27/32, h10 = 9/64, h01 = 5/32, h11 = -3/64 -> x = 9/64 * 2 * 2 + 5/32 = 0.71875.
  expectNear(evaluateOne(animation, 0.5).translation, {0.71875f, 0.15625f, -0.40625f}, 1e-6f, "u = 1/4");
  expectNear(evaluateOne(animation, 2.0 - 1e-9).translation, {1, 1, 1}, 1e-5f, "at the last key");
}

TEST(AnimationSampling, CubicSplineRotationIsNormalized) {
  const glm::quat half = glm::angleAxis(glm::radians(90.0f), glm::vec3(1, 0, 0));
  const Animation animation = singleChannel(
      AnimationPath::Rotation, makeSampler(Interpolation::CubicSpline, 4, {0.0f, 1.0f},
                                           {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0,  //
                                            0, 0, 0, 0, half.x, half.y, half.z, half.w, 0, 0, 0, 0}));
  const glm::quat middle = evaluateOne(animation, 0.5).rotation;
  EXPECT_NEAR(glm::length(middle), 1.0f, 1e-6f);
  // Zero tangents: the Hermite weights are 1/2 and 1/2, so the direction is (identity + half) normalized.
  expectSameRotation(middle, glm::normalize(glm::quat(1, 0, 0, 0) + half), 1e-6f, "zero tangents");
}

TEST(AnimationSampling, SeveralAnimationsLoopEachAtItsOwnDurationAndChannelsClampToTheirKeys) {
  // Animation 0 (1 s) moves node 0; animation 1 (4 s) scales node 1 over [0, 4] and translates it over
  // [1, 2] only.
  std::vector<Animation> animations(2);
  animations[0].duration = 1.0f;
  animations[0].samplers.push_back(makeSampler(Interpolation::Linear, 3, {0.0f, 1.0f}, {0, 0, 0, 1, 0, 0}));
  animations[0].channels.push_back({.sampler = 0, .node = 0, .path = AnimationPath::Translation});
  animations[1].duration = 4.0f;
  animations[1].samplers.push_back(makeSampler(Interpolation::Linear, 3, {0.0f, 4.0f}, {1, 1, 1, 5, 5, 5}));
  animations[1].samplers.push_back(makeSampler(Interpolation::Linear, 3, {1.0f, 2.0f}, {0, 10, 0, 0, 20, 0}));
  animations[1].channels.push_back({.sampler = 0, .node = 1, .path = AnimationPath::Scale});
  animations[1].channels.push_back({.sampler = 1, .node = 1, .path = AnimationPath::Translation});
  std::string problem;
  ASSERT_TRUE(validateAnimations(animations, 2, &problem)) << problem;

  const std::uint32_t both[] = {0, 1};
  auto at = [&](double seconds) {
    std::vector<NodeTransform> locals(2);
    std::vector<NodeWeights> weights(2);
    evaluateAnimations(animations, both, seconds, locals, weights);
    return locals;
  };
  auto pose = at(2.5);  // animation 0 at 0.5 s, animation 1 at 2.5 s (its translation past its last key)
  expectNear(pose[0].translation, {0.5f, 0, 0}, 1e-6f, "node 0");
  expectNear(pose[1].scale, {3.5f, 3.5f, 3.5f}, 1e-6f, "node 1 scale");
  expectNear(pose[1].translation, {0, 20, 0}, 0.0f, "node 1 translation after its last key");
  pose = at(4.5);  // animation 1 wraps to 0.5 s: before its translation's first key
  expectNear(pose[1].translation, {0, 10, 0}, 0.0f, "node 1 translation before its first key");
  expectNear(pose[1].scale, {1.5f, 1.5f, 1.5f}, 1e-6f, "node 1 scale after the wrap");
  expectNear(pose[0].translation, {0.5f, 0, 0}, 1e-6f, "node 0 after 4 loops");
}

TEST(AnimationSampling, WeightsAreEvaluatedPerTarget) {
  const Animation animation = singleChannel(
      AnimationPath::Weights, makeSampler(Interpolation::Linear, 2, {0.0f, 1.0f}, {0, 1, 1, 0}));
  std::vector<NodeTransform> locals(1);
  std::vector<NodeWeights> weights(1);
  const std::vector<Animation> animations{animation};
  const std::uint32_t active[] = {0};
  evaluateAnimations(animations, active, 0.25, locals, weights);
  ASSERT_EQ(weights[0].size(), 2u);
  EXPECT_FLOAT_EQ(weights[0][0], 0.25f);
  EXPECT_FLOAT_EQ(weights[0][1], 0.75f);
  expectNear(locals[0].translation, {0, 0, 0}, 0.0f, "weights leave the transform alone");
}

TEST(AnimationSampling, ValidationNamesTheProblem) {
  std::vector<Animation> animations{singleChannel(AnimationPath::Translation,
                                                  makeSampler(Interpolation::Linear, 3, {0.0f, 0.0f}, {0, 0, 0, 1, 1, 1}))};
  std::string problem;
  EXPECT_FALSE(validateAnimations(animations, 1, &problem));
  EXPECT_NE(problem.find("strictly increasing"), std::string::npos) << problem;
  animations[0].samplers[0].times = {0.0f, 1.0f};
  animations[0].samplers[0].values.pop_back();
  EXPECT_FALSE(validateAnimations(animations, 1, &problem));
  EXPECT_NE(problem.find("5 values for 2 keys"), std::string::npos) << problem;
  animations[0].samplers[0].values.push_back(1.0f);
  animations[0].duration = 1.0f;
  EXPECT_TRUE(validateAnimations(animations, 1, &problem)) << problem;
  EXPECT_FALSE(validateAnimations(animations, 0, &problem));
  EXPECT_NE(problem.find("node out of range"), std::string::npos) << problem;
}

TEST(AnimationSelection, AllNoneNamesAndIndices) {
  std::vector<Animation> animations(3);
  animations[0].name = "Walk";
  animations[1].name = "Run";
  animations[2].name = "2";  // a name that looks like an index: names are tried first
  EXPECT_EQ(selectAnimations(animations, "all").value(), (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_TRUE(selectAnimations(animations, "none")->empty());
  EXPECT_EQ(selectAnimations(animations, "Run").value(), (std::vector<std::uint32_t>{1}));
  EXPECT_EQ(selectAnimations(animations, "2").value(), (std::vector<std::uint32_t>{2}));
  EXPECT_EQ(selectAnimations(animations, "1,0,1").value(), (std::vector<std::uint32_t>{1, 0}));
  auto unknown = selectAnimations(animations, "Jump");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("0 'Walk', 1 'Run'"), std::string::npos) << unknown.error().message;
  auto outOfRange = selectAnimations(animations, "0,3");
  ASSERT_FALSE(outOfRange.ok());
  EXPECT_NE(outOfRange.error().message.find("index 3 is out of range"), std::string::npos) << outOfRange.error().message;
  EXPECT_FALSE(selectAnimations(animations, "1,").ok());
  EXPECT_FALSE(selectAnimations(animations, "-1").ok());
  EXPECT_FALSE(selectAnimations({}, "0").ok());
  EXPECT_TRUE(selectAnimations({}, "all")->empty());
}

// A root (node 0, animated) with a child (node 1, static, mirrored by its scale), and a static root
// (node 2); a mesh on each.
CpuScene smallHierarchy() {
  CpuScene scene;
  scene.meshes.push_back({.name = "box", .primitives = {Primitive{.bounds = {glm::vec3(-1.0f), glm::vec3(1.0f)}}}});
  scene.nodes.resize(3);
  scene.nodes[0].children = {1};
  scene.nodes[1].parent = 0;
  scene.nodes[1].transform.translation = glm::vec3(0, 2, 0);
  scene.nodes[1].transform.scale = glm::vec3(-1, 1, 1);
  scene.nodes[2].transform.translation = glm::vec3(10, 0, 0);
  for (Node& node : scene.nodes) node.mesh = 0;
  scene.nodes[0].local = scene.nodes[0].transform.matrix();
  scene.nodes[1].local = scene.nodes[1].transform.matrix();
  scene.nodes[2].local = scene.nodes[2].transform.matrix();
  scene.nodes[0].world = scene.nodes[0].local;
  scene.nodes[1].world = scene.nodes[0].world * scene.nodes[1].local;
  scene.nodes[2].world = scene.nodes[2].local;
  scene.rootNodes = {0, 2};
  for (int node = 0; node < 3; ++node) {
    const glm::mat4& world = scene.nodes[static_cast<std::size_t>(node)].world;
    scene.instances.push_back({.mesh = 0, .node = node, .world = world, .mirrored = glm::determinant(world) < 0.0f});
    scene.bounds.extend(scene.meshes[0].primitives[0].bounds.transformed(world));
  }
  Animation animation = singleChannel(AnimationPath::Translation,
                                      makeSampler(Interpolation::Linear, 3, {0.0f, 1.0f}, {0, 0, 0, 0, 0, -8}));
  scene.animations.push_back(std::move(animation));
  return scene;
}

TEST(SceneAnimator, MovesTheAnimatedSubtreeAndLeavesStaticNodesAlone) {
  CpuScene scene = smallHierarchy();
  std::string problem;
  ASSERT_TRUE(validateScene(scene, &problem)) << problem;
  SceneAnimator animator = SceneAnimator::create(scene, {0});
  EXPECT_TRUE(animator.moves());
  EXPECT_EQ(animator.animatedNodeCount(), 1u);
  EXPECT_EQ(std::vector<std::uint32_t>(animator.movingInstances().begin(), animator.movingInstances().end()),
            (std::vector<std::uint32_t>{0, 1}));
  const glm::mat4 staticWorld = scene.nodes[2].world;

  animator.apply(scene, 0.5);
  expectNear(glm::vec3(scene.nodes[0].world[3]), {0, 0, -4}, 1e-6f, "animated root");
  expectNear(glm::vec3(scene.nodes[1].world[3]), {0, 2, -4}, 1e-6f, "its child follows");
  expectNear(glm::vec3(scene.instances[1].world[3]), {0, 2, -4}, 1e-6f, "the child's instance");
  EXPECT_TRUE(scene.instances[1].mirrored);
  EXPECT_FALSE(scene.instances[0].mirrored);
  EXPECT_EQ(std::memcmp(&scene.nodes[2].world, &staticWorld, sizeof(glm::mat4)), 0) << "the static root changed";
  // Bounds: the static box at x 9..11, the moving ones at z -5..-3.
  expectNear(scene.bounds.minimum, {-1, -1, -5}, 1e-6f, "bounds minimum");
  expectNear(scene.bounds.maximum, {11, 3, 1}, 1e-6f, "bounds maximum (the static box reaches z = 1)");
  ASSERT_TRUE(validateScene(scene, &problem)) << problem;

  SceneAnimator none = SceneAnimator::create(scene, {});
  EXPECT_FALSE(none.moves());
  EXPECT_TRUE(none.movingInstances().empty());
}

// --- the sample models against a reference evaluation over their raw accessors.

struct RawGltf {
  Json document;
  std::vector<std::vector<std::uint8_t>> buffers;
};

std::vector<std::uint8_t> readBytes(const std::filesystem::path& path) {
  std::ifstream stream(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
}

RawGltf readRaw(const std::filesystem::path& path) {
  RawGltf raw;
  const std::vector<std::uint8_t> bytes = readBytes(path);
  if (path.extension() == ".glb") {
    std::uint32_t jsonLength = 0, binLength = 0;
    std::memcpy(&jsonLength, bytes.data() + 12, 4);
    raw.document = Json::parse(bytes.begin() + 20, bytes.begin() + 20 + jsonLength);
    const std::size_t binStart = 20 + jsonLength;
    std::memcpy(&binLength, bytes.data() + binStart, 4);
    raw.buffers.emplace_back(bytes.begin() + static_cast<std::ptrdiff_t>(binStart + 8),
                             bytes.begin() + static_cast<std::ptrdiff_t>(binStart + 8 + binLength));
  } else {
    raw.document = Json::parse(bytes.begin(), bytes.end());
    for (const Json& buffer : raw.document["buffers"]) {
      raw.buffers.push_back(readBytes(path.parent_path() / buffer["uri"].get<std::string>()));
    }
  }
  return raw;
}

// A float accessor's elements (these files have no sparse or integer animation data).
std::vector<std::vector<double>> floats(const RawGltf& raw, int index) {
  const Json& accessor = raw.document["accessors"][static_cast<std::size_t>(index)];
  EXPECT_EQ(accessor["componentType"].get<int>(), 5126);
  const std::map<std::string, int> widths = {{"SCALAR", 1}, {"VEC3", 3}, {"VEC4", 4}};
  const int width = widths.at(accessor["type"].get<std::string>());
  const Json& view = raw.document["bufferViews"][accessor["bufferView"].get<std::size_t>()];
  const std::size_t stride = view.value("byteStride", 0) != 0 ? view["byteStride"].get<std::size_t>() : 4u * width;
  const std::size_t start = view.value("byteOffset", std::size_t{0}) + accessor.value("byteOffset", std::size_t{0});
  const std::vector<std::uint8_t>& buffer = raw.buffers[view["buffer"].get<std::size_t>()];
  std::vector<std::vector<double>> elements;
  for (std::size_t element = 0; element < accessor["count"].get<std::size_t>(); ++element) {
    std::vector<double> value;
    for (int component = 0; component < width; ++component) {
      float number = 0.0f;
      std::memcpy(&number, buffer.data() + start + element * stride + 4 * static_cast<std::size_t>(component), 4);
      value.push_back(number);
    }
    elements.push_back(value);
  }
  return elements;
}

// glTF 2.0 Appendix C evaluated directly, in double: the value of one channel at an animation-local time.
std::vector<double> referenceValue(const std::vector<std::vector<double>>& times,
                                   const std::vector<std::vector<double>>& output, const std::string& interpolation,
                                   bool rotation, double time) {
  const std::size_t keys = times.size();
  const bool cubic = interpolation == "CUBICSPLINE";
  auto value = [&](std::size_t key) { return cubic ? output[3 * key + 1] : output[key]; };
  time = std::clamp(time, times.front()[0], times.back()[0]);
  std::size_t key = 0;
  while (key + 1 < keys && times[key + 1][0] <= time) ++key;  // the last key at or before `time`
  if (key + 1 == keys || interpolation == "STEP") return value(key);
  const double interval = times[key + 1][0] - times[key][0];
  const double u = (time - times[key][0]) / interval;
  std::vector<double> result(value(key).size());
  if (!cubic && rotation) {
    const std::vector<double>& a = value(key);
    const std::vector<double>& b = value(key + 1);
    const glm::dquat from = glm::normalize(glm::dquat(a[3], a[0], a[1], a[2]));
    const glm::dquat to = glm::normalize(glm::dquat(b[3], b[0], b[1], b[2]));
    const glm::dquat mixed = glm::normalize(glm::slerp(from, to, u));  // glm's slerp takes the short arc
    return {mixed.x, mixed.y, mixed.z, mixed.w};
  }
  for (std::size_t component = 0; component < result.size(); ++component) {
    if (!cubic) {
      result[component] = value(key)[component] + u * (value(key + 1)[component] - value(key)[component]);
      continue;
    }
    const double p0 = output[3 * key + 1][component];
    const double m0 = interval * output[3 * key + 2][component];
    const double p1 = output[3 * (key + 1) + 1][component];
    const double m1 = interval * output[3 * (key + 1)][component];
    result[component] = (2 * u * u * u - 3 * u * u + 1) * p0 + (u * u * u - 2 * u * u + u) * m0 +
                        (-2 * u * u * u + 3 * u * u) * p1 + (u * u * u - u * u) * m1;
  }
  if (rotation) {
    double length = 0.0;
    for (const double component : result) length += component * component;
    for (double& component : result) component /= std::sqrt(length);
  }
  return result;
}

// The world matrices of every node of `raw` with all its animations at `seconds` (TRS nodes only).
std::vector<glm::dmat4> referenceWorlds(const RawGltf& raw, double seconds) {
  const Json& nodes = raw.document["nodes"];
  struct Trs {
    glm::dvec3 translation{0.0};
    glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
    glm::dvec3 scale{1.0};
  };
  std::vector<Trs> locals(nodes.size());
  for (std::size_t index = 0; index < nodes.size(); ++index) {
    const Json& node = nodes[index];
    EXPECT_FALSE(node.contains("matrix"));
    if (node.contains("translation")) locals[index].translation = {node["translation"][0], node["translation"][1], node["translation"][2]};
    if (node.contains("rotation")) {
      locals[index].rotation = glm::normalize(glm::dquat(node["rotation"][3], node["rotation"][0], node["rotation"][1],
                                                         node["rotation"][2]));
    }
    if (node.contains("scale")) locals[index].scale = {node["scale"][0], node["scale"][1], node["scale"][2]};
  }
  for (const Json& animation : raw.document.value("animations", Json::array())) {
    double duration = 0.0;
    for (const Json& sampler : animation["samplers"]) duration = std::max(duration, floats(raw, sampler["input"]).back()[0]);
    const double time = std::fmod(seconds, duration);
    for (const Json& channel : animation["channels"]) {
      const Json& sampler = animation["samplers"][channel["sampler"].get<std::size_t>()];
      const std::string path = channel["target"]["path"];
      const std::vector<double> value = referenceValue(floats(raw, sampler["input"]), floats(raw, sampler["output"]),
                                                       sampler.value("interpolation", "LINEAR"), path == "rotation", time);
      Trs& local = locals[channel["target"]["node"].get<std::size_t>()];
      if (path == "translation") local.translation = {value[0], value[1], value[2]};
      if (path == "rotation") local.rotation = glm::dquat(value[3], value[0], value[1], value[2]);
      if (path == "scale") local.scale = {value[0], value[1], value[2]};
    }
  }
  std::vector<glm::dmat4> worlds(nodes.size(), glm::dmat4(1.0));
  std::vector<int> parents(nodes.size(), -1);
  for (std::size_t index = 0; index < nodes.size(); ++index) {
    for (const Json& child : nodes[index].value("children", Json::array())) parents[child.get<std::size_t>()] = static_cast<int>(index);
  }
  auto world = [&](auto&& self, std::size_t index) -> glm::dmat4 {
    const Trs& local = locals[index];
    const glm::dmat4 matrix = glm::translate(glm::dmat4(1.0), local.translation) * glm::mat4_cast(local.rotation) *
                              glm::scale(glm::dmat4(1.0), local.scale);
    return parents[index] < 0 ? matrix : self(self, static_cast<std::size_t>(parents[index])) * matrix;
  };
  for (std::size_t index = 0; index < nodes.size(); ++index) worlds[index] = world(world, index);
  return worlds;
}

struct AnimatedModel {
  const char* path;
  std::size_t animations;
  std::vector<double> times;
};

class AnimatedModels : public ::testing::TestWithParam<AnimatedModel> {};

TEST_P(AnimatedModels, NodesAreWhereTheFilesKeyframesPutThem) {
  const AnimatedModel& model = GetParam();
  const std::filesystem::path path = test::assetPath(model.path);
  SKIP_WITHOUT_ASSET(path);
  auto loaded = loadGltf(path, {.useTextureCache = false, .useGeometryCache = false});
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  CpuScene& scene = *loaded;
  ASSERT_EQ(scene.animations.size(), model.animations);
  const RawGltf raw = readRaw(path);
  auto all = selectAnimations(scene.animations, "all");
  ASSERT_TRUE(all.ok());
  SceneAnimator animator = SceneAnimator::create(scene, *all);
  EXPECT_TRUE(animator.moves());
  for (const double seconds : model.times) {
    animator.apply(scene, seconds);
    const std::vector<glm::dmat4> expected = referenceWorlds(raw, seconds);
    ASSERT_EQ(expected.size(), scene.nodes.size());
    for (std::size_t node = 0; node < expected.size(); ++node) {
      for (int column = 0; column < 4; ++column) {
        for (int row = 0; row < 4; ++row) {
          const double reference = expected[node][column][row];
          EXPECT_NEAR(scene.nodes[node].world[column][row], reference, 2e-5 * std::max(1.0, std::abs(reference)))
              << model.path << " at " << seconds << " s: node " << node << " '" << scene.nodes[node].name
              << "' world[" << column << "][" << row << "]";
        }
      }
    }
    for (const MeshInstance& instance : scene.instances) {
      const glm::mat4& node = scene.nodes[static_cast<std::size_t>(instance.node)].world;
      EXPECT_EQ(std::memcmp(&instance.world, &node, sizeof(glm::mat4)), 0) << "instance of node " << instance.node;
    }
    std::string problem;
    EXPECT_TRUE(validateScene(scene, &problem)) << problem;
  }
}

// Times inside keys, on none of them (STEP differs from the viewer exactly on a key), before the first
// key of the channels that start late, across the loop, and negative.
INSTANTIATE_TEST_SUITE_P(
    Animation, AnimatedModels,
    ::testing::Values(AnimatedModel{"animation/InterpolationTest/glTF-Binary/InterpolationTest.glb", 9,
                                    {0.0, 0.02, 0.3, 0.61, 0.9, 1.2, 1.5, 1.69, 1.7, 2.5, -0.3}},
                      AnimatedModel{"animation/AnimatedCube/glTF/AnimatedCube.gltf", 1, {0.0, 0.7, 1.3, 1.95, 3.1}},
                      AnimatedModel{"animation/BoxAnimated/glTF-Binary/BoxAnimated.glb", 1,
                                    {0.0, 0.6, 1.25, 1.9, 2.6, 3.6, 4.0}},
                      AnimatedModel{"animation/AnimatedTriangle/glTF/AnimatedTriangle.gltf", 1, {0.0, 0.4, 0.9}}),
    [](const ::testing::TestParamInfo<AnimatedModel>& parameter) {
      const std::string path = parameter.param.path;
      const std::size_t slash = path.find_last_of('/');
      const std::size_t dot = path.find_last_of('.');
      return path.substr(slash + 1, dot - slash - 1);
    });

TEST(AnimatedModels, InterpolationTestCubesSpanTheThreeModes) {
  const std::filesystem::path path = test::assetPath("animation/InterpolationTest/glTF-Binary/InterpolationTest.glb");
  SKIP_WITHOUT_ASSET(path);
  auto loaded = loadGltf(path, {.useTextureCache = false, .useGeometryCache = false});
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  std::map<std::pair<AnimationPath, Interpolation>, int> seen;
  for (const Animation& animation : loaded->animations) {
    ASSERT_EQ(animation.channels.size(), 1u) << animation.name;
    const AnimationChannel& channel = animation.channels[0];
    ++seen[{channel.path, animation.samplers[channel.sampler].interpolation}];
  }
  EXPECT_EQ(seen.size(), 9u) << "STEP, LINEAR and CUBICSPLINE for each of translation, rotation and scale";
}

}  // namespace
}  // namespace salamander::scene
