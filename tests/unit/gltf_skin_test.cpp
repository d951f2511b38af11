// The glTF loader's skins, morph targets and EXT_mesh_gpu_instancing (issue 14) on small generated files:
// what a valid file gives (influences, inverse bind matrices, several sets, deltas, instances placed by the
// file's attributes, conservative posed bounds), and each malformed one an Error naming the file and the
// problem or the documented warning, never a crash.
#include <cmath>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "scene/deformation.h"
#include "scene/scene_animation.h"
#include "support/animated_gltf.h"

namespace salamander::scene {
namespace {

using test::AnimatedFile;
using test::Json;
namespace fs = std::filesystem;

fs::path scratchDirectory() { return test::scratchDirectory("salamander_gltf_skin"); }

// The triangle of AnimatedFile on node 0, skinned to joints node 1 and node 2 (children of the root 3).
// Vertex 0 follows joint 0 alone, vertex 1 joint 1 alone, vertex 2 both halves.
struct SkinnedFile : AnimatedFile {
  int joints = -1;
  int weights = -1;
  SkinnedFile(const std::vector<float>& jointValues = {0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0},
              const std::vector<float>& weightValues = {1, 0, 0, 0, 1, 0, 0, 0, 0.5f, 0.5f, 0, 0}) {
    document["scenes"][0]["nodes"] = {0, 3};
    document["nodes"][0]["skin"] = 0;
    document["nodes"].push_back({{"name", "joint 0"}});
    document["nodes"].push_back({{"name", "joint 1"}, {"translation", {0, 0, 0}}});
    document["nodes"].push_back({{"name", "root"}, {"children", {1, 2}}});
    joints = addFloats(jointValues, "VEC4", Json::object(), 5123);
    weights = addFloats(weightValues, "VEC4");
    Json& attributes = document["meshes"][0]["primitives"][0]["attributes"];
    attributes["JOINTS_0"] = joints;
    attributes["WEIGHTS_0"] = weights;
    const glm::mat4 inverseBind = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -1.0f));
    std::vector<float> matrices;
    for (int copy = 0; copy < 2; ++copy) {
      for (int element = 0; element < 16; ++element) matrices.push_back(inverseBind[element / 4][element % 4]);
    }
    const int inverseBindMatrices = addFloats(matrices, "SCALAR");
    document["accessors"][inverseBindMatrices]["type"] = "MAT4";
    document["accessors"][inverseBindMatrices]["count"] = 2;
    document["skins"] = {{{"joints", {1, 2}}, {"inverseBindMatrices", inverseBindMatrices}, {"skeleton", 3}}};
  }
};

void expectLoadError(const AnimatedFile& file, const std::string& part) {
  test::expectLoadError(file, scratchDirectory(), part);
}

TEST(GltfSkin, LoadsJointsInverseBindMatricesAndInfluences) {
  SkinnedFile file;
  auto result = test::loadSmallGltf(file.write(scratchDirectory()));
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_TRUE(result->warnings.empty()) << result->warnings[0];
  ASSERT_EQ(result->skins.size(), 1u);
  const Skin& skin = result->skins[0];
  EXPECT_EQ(skin.joints, (std::vector<std::uint32_t>{1, 2}));
  EXPECT_EQ(skin.skeleton, 3);
  EXPECT_FLOAT_EQ(skin.inverseBindMatrices[1][3][2], -1.0f);
  ASSERT_EQ(result->instances.size(), 1u);
  EXPECT_TRUE(result->instances[0].skinned());
  EXPECT_TRUE(result->instances[0].deformed);
  const Primitive& primitive = result->meshes[0].primitives[0];
  ASSERT_EQ(primitive.influenceSets, 1u);
  ASSERT_EQ(result->skinInfluences.size(), 3u);
  EXPECT_EQ(result->skinInfluences[1].joints[0], 1u);
  EXPECT_FLOAT_EQ(result->skinInfluences[2].weights.y, 0.5f);
  ASSERT_EQ(primitive.jointBounds.size(), 2u);
  EXPECT_EQ(primitive.jointBounds[0].maximum, glm::vec3(0.0f, 1.0f, 0.0f)) << "vertices 0 and 2";
  EXPECT_EQ(primitive.jointBounds[1].minimum, glm::vec3(0.0f, 0.0f, 0.0f)) << "vertices 1 and 2";
  std::string problem;
  EXPECT_TRUE(validateScene(*result, &problem)) << problem;
}

TEST(GltfSkin, APosedSkinIsInsideItsBoundsAndTheNodeTransformIsIgnored) {
  SkinnedFile file;
  file.document["nodes"][0]["translation"] = {100, 0, 0};  // glTF: ignored for a skinned mesh
  file.addChannel("translation", {0.0f}, {0, 2, 1}, "VEC3", "STEP", 2);  // joint 1 to (0, 2, 1)
  auto result = test::loadSmallGltf(file.write(scratchDirectory()));
  ASSERT_TRUE(result.ok()) << result.error().message;
  SceneAnimator animator = SceneAnimator::create(*result, {0});
  ASSERT_TRUE(animator.moves());
  animator.apply(*result, 0.0);
  const DeformationFrame& frame = animator.deformationFrame();
  ASSERT_EQ(frame.jointMatrices.size(), 2u);
  // Joint matrices = world(joint) * inverse bind: joint 0 at the origin moves by (0, 0, -1), joint 1 by (0, 2, 0).
  const glm::vec3 posed[3] = {glm::vec3(frame.jointMatrices[0] * glm::vec4(0, 0, 0, 1)),
                              glm::vec3(frame.jointMatrices[1] * glm::vec4(1, 0, 0, 1)),
                              glm::vec3(0.5f * frame.jointMatrices[0] * glm::vec4(0, 1, 0, 1) +
                                        0.5f * frame.jointMatrices[1] * glm::vec4(0, 1, 0, 1))};
  EXPECT_EQ(posed[0], glm::vec3(0, 0, -1));
  EXPECT_EQ(posed[1], glm::vec3(1, 2, 0));
  const Bounds& bounds = result->instances[0].deformedBounds;
  for (const glm::vec3& point : posed) {
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_GE(point[axis], bounds.minimum[axis] - 1e-6f);
      EXPECT_LE(point[axis], bounds.maximum[axis] + 1e-6f);
    }
  }
  EXPECT_LT(bounds.maximum.x, 2.0f) << "the node's translation by 100 must not place the skinned mesh";
  EXPECT_EQ(result->instances[0].world, glm::mat4(1.0f));
}

TEST(GltfSkin, TwoInfluenceSetsAndNormalizedShortWeightsAreRead) {
  SkinnedFile file({0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0}, {0.5f, 0, 0, 0, 0.5f, 0, 0, 0, 0.25f, 0.25f, 0, 0});
  const int joints1 = file.addFloats({1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0}, "VEC4", Json::object(), 5123);
  const int weights1 = file.addFloats({32767.5f, 0, 0, 0, 32767.5f, 0, 0, 0, 32767.5f, 0, 0, 0}, "VEC4",
                                      {{"normalized", true}}, 5123);
  Json& attributes = file.document["meshes"][0]["primitives"][0]["attributes"];
  attributes["JOINTS_1"] = joints1;
  attributes["WEIGHTS_1"] = weights1;
  auto result = test::loadSmallGltf(file.write(scratchDirectory()));
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_TRUE(result->warnings.empty()) << result->warnings[0];
  const Primitive& primitive = result->meshes[0].primitives[0];
  ASSERT_EQ(primitive.influenceSets, 2u);
  EXPECT_NEAR(result->skinInfluences[1].weights.x, 32767.0f / 65535.0f, 1e-6f) << "vertex 0, set 1";
  EXPECT_EQ(result->skinInfluences[1].joints[0], 1u);
}

TEST(GltfSkin, WeightsThatDoNotSumToOneAreNormalizedWithOneWarning) {
  SkinnedFile file({0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0}, {2, 0, 0, 0, 0, 0, 0, 0, 0.25f, 0.25f, 0, 0});
  auto result = test::loadSmallGltf(file.write(scratchDirectory()));
  ASSERT_TRUE(result.ok()) << result.error().message;
  ASSERT_EQ(result->warnings.size(), 1u);
  EXPECT_CONTAINS(result->warnings[0], "the skin weights of 3 vertices do not sum to 1");
  EXPECT_FLOAT_EQ(result->skinInfluences[0].weights.x, 1.0f);
  EXPECT_FLOAT_EQ(result->skinInfluences[1].weights.x, 1.0f) << "all-zero weights bind to the first joint";
  EXPECT_FLOAT_EQ(result->skinInfluences[2].weights.y, 0.5f);
}

TEST(GltfSkin, MalformedSkinsAreErrorsNamingTheProblem) {
  {
    SkinnedFile file({0, 0, 0, 0, 2, 0, 0, 0, 0, 1, 0, 0});
    expectLoadError(file, "uses joint 2, but skin 0");
  }
  {
    SkinnedFile file;
    file.document["skins"][0]["joints"] = Json::array();
    expectLoadError(file, "skin 0 '': has no joints");
  }
  {
    SkinnedFile file;
    file.document["skins"][0]["joints"] = {1, 7};
    expectLoadError(file, "joint node 7 does not exist");
  }
  {
    SkinnedFile file;
    file.document["nodes"][0]["skin"] = 3;
    expectLoadError(file, "skin 3 does not exist");
  }
  {
    SkinnedFile file({0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0}, {1, 0, 0, 0, 1, 0, 0, 0, -1, 2, 0, 0});
    expectLoadError(file, "weights must be finite and not negative");
  }
  {
    SkinnedFile file;
    file.document["meshes"][0]["primitives"][0]["attributes"].erase("WEIGHTS_0");
    expectLoadError(file, "JOINTS_0 without WEIGHTS_0");
  }
  {
    SkinnedFile file;
    file.document["accessors"][file.joints]["componentType"] = 5126;
    expectLoadError(file, "joints must be VEC4 unsigned byte or unsigned short");
  }
  {
    SkinnedFile file;
    file.document["accessors"][file.document["skins"][0]["inverseBindMatrices"].get<int>()]["count"] = 1;
    expectLoadError(file, "1 matrices for 2 joints");
  }
}

TEST(GltfMorph, TargetsAreReadAndTheirCountsChecked) {
  {
    AnimatedFile file;
    const int displacement = file.addFloats({0, 0, 1, 0, 0, 2, 0, 0, 3}, "VEC3");
    file.document["meshes"][0]["primitives"][0]["targets"] = {{{"POSITION", displacement}}};
    file.document["meshes"][0]["weights"] = {0.5};
    auto result = test::loadSmallGltf(file.write(scratchDirectory()));
    ASSERT_TRUE(result.ok()) << result.error().message;
    const Primitive& primitive = result->meshes[0].primitives[0];
    ASSERT_EQ(primitive.morphTargetCount, 1u);
    EXPECT_EQ(result->meshes[0].weights, (std::vector<float>{0.5f}));
    EXPECT_EQ(result->morphDeltas[2].position, glm::vec3(0, 0, 3));
    EXPECT_EQ(primitive.morphDeltaBounds[0].maximum, glm::vec3(0, 0, 3));
    EXPECT_FLOAT_EQ(result->instances[0].deformedBounds.maximum.z, 1.5f) << "weight 0.5 of a 3-unit displacement";
  }
  {
    AnimatedFile file;
    const int displacement = file.addFloats({0, 0, 1, 0, 0, 2}, "VEC3");
    file.document["meshes"][0]["primitives"][0]["targets"] = {{{"POSITION", displacement}}};
    expectLoadError(file, "morph target 0 POSITION: 2 elements, but the primitive's POSITION has 3");
  }
  {
    AnimatedFile file;
    const float nan = std::nanf("");
    const int displacement = file.addFloats({0, 0, 1, 0, nan, 2, 0, 0, 3}, "VEC3");
    file.document["meshes"][0]["primitives"][0]["targets"] = {{{"NORMAL", displacement}}};
    expectLoadError(file, "the displacement of vertex 1 is not finite");
  }
}

TEST(GltfInstancing, EachInstanceIsPlacedByTheFilesAttributes) {
  AnimatedFile file;
  file.document["extensionsUsed"] = {"EXT_mesh_gpu_instancing"};
  file.document["nodes"][0]["translation"] = {0, 0, -5};
  const int translations = file.addFloats({1, 0, 0, 0, 2, 0, 0, 0, 3}, "VEC3");
  const glm::quat turn = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0));
  const int rotations = file.addFloats({0, 0, 0, 1, turn.x, turn.y, turn.z, turn.w, 0, 0, 0, 1}, "VEC4");
  const int scales = file.addFloats({1, 1, 1, 1, 1, 1, 2, 2, 2}, "VEC3");
  file.document["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"] = {
      {"TRANSLATION", translations}, {"ROTATION", rotations}, {"SCALE", scales}};
  auto result = test::loadSmallGltf(file.write(scratchDirectory()));
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_TRUE(result->warnings.empty()) << result->warnings[0];
  ASSERT_EQ(result->instances.size(), 3u);
  const glm::mat4 node = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -5));
  const glm::mat4 expected[3] = {
      node * glm::translate(glm::mat4(1.0f), glm::vec3(1, 0, 0)),
      node * glm::translate(glm::mat4(1.0f), glm::vec3(0, 2, 0)) * glm::mat4_cast(turn),
      node * glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 3)) * glm::scale(glm::mat4(1.0f), glm::vec3(2.0f))};
  for (int instance = 0; instance < 3; ++instance) {
    for (int column = 0; column < 4; ++column) {
      for (int row = 0; row < 4; ++row) {
        EXPECT_NEAR(result->instances[instance].world[column][row], expected[instance][column][row], 1e-6f)
            << "instance " << instance;
      }
    }
  }
  EXPECT_NEAR(result->bounds.maximum.z, -5.0f + 3.0f + 0.0f, 1e-5f);

  file.document["accessors"][scales]["count"] = 2;
  expectLoadError(file, "SCALE has 2 elements, the other attributes 3");
}

}  // namespace
}  // namespace salamander::scene
