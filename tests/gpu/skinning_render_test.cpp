// Skins and morph targets through the real pipeline on lavapipe, validation on (issue 14): the skinning
// pass's output vertices are read back from the GPU and checked against what the file's data says
// (a joint of RiggedSimple rotated 90 degrees carries the vertices it alone moves through exactly that
// rotation about the joint, and leaves the others; a morph weight of 0 writes the base mesh bit for bit;
// the previous-position buffer holds the frame before), and rendered frames are checked: posing a skinned
// model frame by frame renders what a fresh upload of the pose renders, both G-buffer and both lighting
// paths agree, and EXT_mesh_gpu_instancing places its instances where the file's attributes say.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include <glm/gtc/quaternion.hpp>

#include "gpu/upload.h"
#include "renderer/camera.h"
#include "scene/gltf_loader.h"
#include "support/animated_render.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"
#include "support/test_paths.h"

namespace salamander::test {
namespace {

const char* const kRiggedSimple = "animation/RiggedSimple/glTF-Binary/RiggedSimple.glb";
const char* const kCesiumMan = "animation/CesiumMan/glTF-Binary/CesiumMan.glb";
const char* const kMorphCube = "animation/AnimatedMorphCube/glTF-Binary/AnimatedMorphCube.glb";
const char* const kSimpleInstancing = "animation/SimpleInstancing/glTF-Binary/SimpleInstancing.glb";

Result<scene::CpuScene> loadAsset(const std::string& relative) {
  return scene::loadGltf(assetPath(relative), {.useTextureCache = false, .useGeometryCache = false});
}

renderer::RenderSettings settingsFor(renderer::GBufferPath gbuffer, renderer::LightingPath lighting) {
  renderer::RenderSettings settings;
  settings.gbuffer = gbuffer;
  settings.lighting = lighting;
  return settings;
}

// `count` elements of type T from `buffer` (a device-local buffer), starting at element `first`.
template <typename T>
std::vector<T> readBack(gpu::GpuContext& context, const gpu::Buffer& buffer, std::uint32_t first, std::uint32_t count) {
  auto staging = gpu::Buffer::create(context, {.size = std::uint64_t{count} * sizeof(T),
                                               .usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                               .memory = gpu::MemoryUsage::Readback,
                                               .name = "test readback"});
  EXPECT_TRUE(staging.ok());
  if (!staging.ok()) return {};
  context.immediateSubmit(
      [&](VkCommandBuffer commandBuffer) {
        const VkBufferCopy region{.srcOffset = std::uint64_t{first} * sizeof(T), .dstOffset = 0,
                                  .size = std::uint64_t{count} * sizeof(T)};
        vkCmdCopyBuffer(commandBuffer, buffer.handle(), staging->handle(), 1, &region);
      },
      "test readback");
  staging->invalidate();
  std::vector<T> values(count);
  std::memcpy(values.data(), staging->mapped(), std::size_t{count} * sizeof(T));
  return values;
}

// The posed vertices of the first draw of instance `instance` (its vertexOffset points at them).
std::vector<scene::Vertex> posedVertices(gpu::GpuContext& context, const AnimatedRender& render, std::uint32_t instance) {
  for (const upload::GpuDraw& draw : render.gpu->opaqueDraws) {
    if (draw.instance != instance) continue;
    const scene::Mesh& mesh = render.cpu.meshes[static_cast<std::size_t>(render.cpu.instances[instance].mesh)];
    return readBack<scene::Vertex>(context, render.gpu->vertices, static_cast<std::uint32_t>(draw.vertexOffset),
                                   mesh.primitives.front().vertexCount);
  }
  ADD_FAILURE() << "instance " << instance << " has no opaque draw";
  return {};
}

// A one-key STEP animation that sets `node`'s rotation.
scene::Animation holdRotation(std::uint32_t node, const glm::quat& rotation) {
  scene::Animation animation;
  animation.name = "hold";
  animation.samplers.push_back(scene::AnimationSampler{.interpolation = scene::Interpolation::Step,
                                                       .valuesPerKey = 4,
                                                       .times = {0.0f},
                                                       .values = {rotation.x, rotation.y, rotation.z, rotation.w}});
  animation.channels.push_back({.sampler = 0, .node = node, .path = scene::AnimationPath::Rotation});
  return animation;
}

class SkinningRenderTest : public AnimatedSceneTest {};

TEST_F(SkinningRenderTest, AJointRotatedNinetyDegreesCarriesTheVerticesItMovesThroughThatRotation) {
  SKIP_WITHOUT_ASSET(assetPath(kRiggedSimple));
  auto loaded = loadAsset(kRiggedSimple);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_EQ(loaded->skins.size(), 1u);
  ASSERT_EQ(loaded->skins[0].joints.size(), 2u);
  const std::uint32_t bent = loaded->skins[0].joints[1];  // "Bone.001", the upper bone
  const renderer::CameraState camera = renderer::frameBounds(loaded->bounds, glm::radians(45.0f));
  const renderer::RenderSettings settings = settingsFor(renderer::GBufferPath::Raster, renderer::LightingPath::Fragment);

  scene::CpuScene rest = *loaded;
  rest.animations = {holdRotation(bent, rest.nodes[bent].transform.rotation)};
  AnimatedRender& restRender = newRender();
  ASSERT_NO_FATAL_FAILURE(prepare(context(), rest, "all", 0.0, environment(), restRender));
  restRender.session->render(1, camera, settings);
  const std::uint32_t instance = 0;
  ASSERT_TRUE(restRender.cpu.instances[instance].skinned());
  const std::vector<scene::Vertex> before = posedVertices(context(), restRender, instance);

  scene::CpuScene turned = *loaded;
  const glm::quat quarter = glm::angleAxis(glm::radians(90.0f), glm::vec3(1.0f, 0.0f, 0.0f));
  turned.animations = {holdRotation(bent, turned.nodes[bent].transform.rotation * quarter)};
  AnimatedRender& turnedRender = newRender();
  ASSERT_NO_FATAL_FAILURE(prepare(context(), turned, "all", 0.0, environment(), turnedRender));
  const output::ReadbackImage image = turnedRender.session->render(1, camera, settings);
  saveForInspection(image, "skinning_rigged_simple_bent");
  const std::vector<scene::Vertex> after = posedVertices(context(), turnedRender, instance);
  ASSERT_EQ(before.size(), after.size());

  // The bone's motion in world space: D = world_new * inverse(world_rest), a 90-degree rotation about the
  // joint's position.
  const glm::mat4 motion = turnedRender.cpu.nodes[bent].world * glm::inverse(restRender.cpu.nodes[bent].world);
  const glm::mat3 rotation(motion);
  const float angle = std::acos(std::clamp((rotation[0][0] + rotation[1][1] + rotation[2][2] - 1.0f) * 0.5f, -1.0f, 1.0f));
  EXPECT_NEAR(glm::degrees(angle), 90.0f, 0.01f);

  const scene::Primitive& primitive = loaded->meshes[0].primitives[0];
  const float size = loaded->bounds.radius();
  std::size_t carried = 0, kept = 0;
  for (std::size_t vertex = 0; vertex < before.size(); ++vertex) {
    float upper = 0.0f;
    for (std::uint32_t set = 0; set < primitive.influenceSets; ++set) {
      const scene::SkinInfluence& influence =
          loaded->skinInfluences[primitive.influenceOffset + vertex * primitive.influenceSets + set];
      for (int k = 0; k < 4; ++k) upper += influence.joints[static_cast<std::size_t>(k)] == 1 ? influence.weights[k] : 0.0f;
    }
    if (upper > 0.9999f) {
      const glm::vec3 expected(motion * glm::vec4(before[vertex].position, 1.0f));
      EXPECT_LT(glm::length(after[vertex].position - expected), 1e-5f * size) << "vertex " << vertex;
      EXPECT_LT(glm::length(after[vertex].normal - rotation * before[vertex].normal), 1e-4f) << "vertex " << vertex;
      ++carried;
    } else if (upper < 1e-4f) {
      EXPECT_LT(glm::length(after[vertex].position - before[vertex].position), 1e-5f * size) << "vertex " << vertex;
      ++kept;
    }
  }
  EXPECT_GT(carried, 10u);
  EXPECT_GT(kept, 10u);
}

TEST_F(SkinningRenderTest, AMorphWeightOfZeroWritesTheBaseMeshExactly) {
  SKIP_WITHOUT_ASSET(assetPath(kMorphCube));
  auto loaded = loadAsset(kMorphCube);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_GT(loaded->meshes[0].morphTargetCount, 0u);
  std::fill(loaded->meshes[0].weights.begin(), loaded->meshes[0].weights.end(), 0.0f);
  const renderer::CameraState camera = renderer::frameBounds(loaded->bounds, glm::radians(45.0f));
  const renderer::RenderSettings settings = settingsFor(renderer::GBufferPath::Raster, renderer::LightingPath::Fragment);
  AnimatedRender& zero = newRender();
  ASSERT_NO_FATAL_FAILURE(prepare(context(), *loaded, "none", 0.0, environment(), zero));
  ASSERT_TRUE(zero.session->renderer().deforms());
  const output::ReadbackImage morphed = zero.session->render(1, camera, settings);
  const std::vector<scene::Vertex> posed = posedVertices(context(), zero, 0);
  const scene::Primitive& primitive = loaded->meshes[0].primitives[0];
  ASSERT_EQ(posed.size(), primitive.vertexCount);
  EXPECT_EQ(std::memcmp(posed.data(), loaded->vertices.data() + primitive.vertexOffset,
                        posed.size() * sizeof(scene::Vertex)),
            0)
      << "the posed vertices differ from the base mesh";

  // The same mesh without its targets renders the same pixels.
  scene::CpuScene plain = *loaded;
  for (scene::Mesh& mesh : plain.meshes) {
    mesh.morphTargetCount = 0;
    mesh.weights.clear();
    for (scene::Primitive& plainPrimitive : mesh.primitives) {
      plainPrimitive.morphTargetCount = 0;
      plainPrimitive.morphDeltaBounds.clear();
    }
  }
  plain.morphDeltas.clear();
  scene::finishScenePose(plain);
  AnimatedRender& still = newRender();
  ASSERT_NO_FATAL_FAILURE(prepare(context(), plain, "none", 0.0, environment(), still));
  EXPECT_FALSE(still.session->renderer().deforms());
  EXPECT_TRUE(sameBytes(morphed, still.session->render(1, camera, settings)));
}

TEST_F(SkinningRenderTest, PosingASkinFrameByFrameRendersWhatAFreshUploadOfThePoseRendersAndKeepsTheFrameBefore) {
  SKIP_WITHOUT_ASSET(assetPath(kCesiumMan));
  auto loaded = loadAsset(kCesiumMan);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const renderer::CameraState camera = renderer::frameBounds(loaded->bounds, glm::radians(45.0f));
  const renderer::RenderSettings settings = settingsFor(renderer::GBufferPath::Raster, renderer::LightingPath::Fragment);
  AnimatedRender& moving = newRender();
  ASSERT_NO_FATAL_FAILURE(prepare(context(), *loaded, "all", 0.2, environment(), moving));
  // Three frames, two in flight: the pose of each is taken before it is built.
  const double times[] = {0.4, 0.6, 1.1};
  const auto cameraAt = [&](std::uint32_t) { return camera; };
  output::ReadbackImage last =
      moving.session->render(3, cameraAt, settings, [&](std::uint32_t frame) { moving.pose(times[frame]); });
  const std::vector<scene::Vertex> lastPose = posedVertices(context(), moving, 0);
  AnimatedRender& fresh = newRender();
  ASSERT_NO_FATAL_FAILURE(prepare(context(), *loaded, "all", 1.1, environment(), fresh));
  EXPECT_TRUE(sameBytes(last, fresh.session->render(1, camera, settings))) << "frame-by-frame differs from a fresh upload";
  EXPECT_EQ(std::memcmp(lastPose.data(), posedVertices(context(), fresh, 0).data(), lastPose.size() * sizeof(scene::Vertex)), 0);

  // One more frame at 1.3 s: the previous positions are the 1.1 s pose.
  moving.session->render(1, cameraAt, settings, [&](std::uint32_t) { moving.pose(1.3); });
  const std::vector<glm::vec4> previous = readBack<glm::vec4>(context(), moving.gpu->deformation.previousPositions, 0,
                                                              static_cast<std::uint32_t>(lastPose.size()));
  const std::vector<scene::Vertex> newPose = posedVertices(context(), moving, 0);
  std::size_t moved = 0;
  for (std::size_t vertex = 0; vertex < lastPose.size(); ++vertex) {
    EXPECT_EQ(glm::vec3(previous[vertex]), lastPose[vertex].position) << "vertex " << vertex;
    moved += newPose[vertex].position != lastPose[vertex].position ? 1 : 0;
  }
  EXPECT_GT(moved, lastPose.size() / 2) << "the walk moves most vertices in 0.2 s";
}

TEST_F(SkinningRenderTest, BothGBufferAndBothLightingPathsRenderTheSameSkinnedFrame) {
  SKIP_WITHOUT_ASSET(assetPath(kCesiumMan));
  auto loaded = loadAsset(kCesiumMan);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const renderer::CameraState camera = renderer::frameBounds(loaded->bounds, glm::radians(45.0f));
  AnimatedRender& render = newRender();
  ASSERT_NO_FATAL_FAILURE(prepare(context(), *loaded, "all", 0.7, environment(), render));
  ASSERT_TRUE(render.session->renderer().visibilityAvailable());
  const output::ReadbackImage reference =
      render.session->render(1, camera, settingsFor(renderer::GBufferPath::Raster, renderer::LightingPath::Fragment));
  saveForInspection(reference, "skinning_cesium_man_0p7");
  for (const auto& [gbuffer, lighting] :
       {std::pair{renderer::GBufferPath::Visibility, renderer::LightingPath::Fragment},
        std::pair{renderer::GBufferPath::Raster, renderer::LightingPath::Compute},
        std::pair{renderer::GBufferPath::Visibility, renderer::LightingPath::Compute}}) {
    const output::ReadbackImage image = render.session->render(1, camera, settingsFor(gbuffer, lighting));
    EXPECT_LT(meanDifference(reference, image), 1.0)
        << renderer::gbufferPathName(gbuffer) << " G-buffer, "
        << (lighting == renderer::LightingPath::Compute ? "compute" : "fragment") << " lighting";
  }
}

TEST_F(SkinningRenderTest, GpuInstancesAreDrawnWhereTheFilesAttributesPlaceThem) {
  SKIP_WITHOUT_ASSET(assetPath(kSimpleInstancing));
  auto loaded = loadAsset(kSimpleInstancing);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_EQ(loaded->instances.size(), 125u);
  const renderer::CameraState camera = renderer::frameBounds(loaded->bounds, glm::radians(45.0f));
  AnimatedRender& render = newRender();
  ASSERT_NO_FATAL_FAILURE(prepare(context(), *loaded, "none", 0.0, environment(), render, VK_FORMAT_R8G8B8A8_SRGB,
                                  {384, 384}));
  renderer::RenderSettings settings = settingsFor(renderer::GBufferPath::Raster, renderer::LightingPath::Fragment);
  settings.debugView = shared::kViewAlbedo;
  const output::ReadbackImage image = render.session->render(1, camera, settings);
  saveForInspection(image, "simple_instancing");
  // Each instance's centre projects onto a pixel the cube covers there (nearer cubes may hide farther ones,
  // so the check is that every covered centre pixel belongs to some instance, and most centres are seen).
  const glm::mat4 viewProjection = camera.projection(1.0f) * camera.view();
  std::size_t covered = 0;
  for (const scene::MeshInstance& instance : loaded->instances) {
    const glm::vec4 clip = viewProjection * instance.world * glm::vec4(loaded->meshes[0].primitives[0].bounds.center(), 1.0f);
    const auto x = static_cast<std::uint32_t>((clip.x / clip.w * 0.5f + 0.5f) * 384.0f);
    const auto y = static_cast<std::uint32_t>((clip.y / clip.w * 0.5f + 0.5f) * 384.0f);
    ASSERT_LT(x, 384u);
    ASSERT_LT(y, 384u);
    const std::uint8_t* pixel = &image.rgba8[(std::size_t{y} * 384 + x) * 4];
    covered += (pixel[0] + pixel[1] + pixel[2]) > 0 ? 1 : 0;
  }
  EXPECT_GT(covered, 100u) << "of 125 instance centres, on a surface";
}

}  // namespace
}  // namespace salamander::test
