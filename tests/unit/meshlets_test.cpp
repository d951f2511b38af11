// Meshlets (src/scene/meshlets.h): every triangle of every primitive lands in exactly one meshlet of its own
// primitive, within meshopt's limits, the per-triangle ids name a meshlet that holds that triangle, the
// bounds enclose the meshlet, and the scene is deterministic and consistent (validateMeshlets).
#include "scene/meshlets.h"

#include <algorithm>
#include <array>

#include <gtest/gtest.h>

#include "scene/cpu_scene.h"

namespace salamander::scene {
namespace {

// An n x n grid of quads (2 n^2 triangles) in the XY plane, as one primitive appended to `scene`.
void addGrid(CpuScene& scene, std::uint32_t n, float z) {
  Primitive primitive{.firstIndex = static_cast<std::uint32_t>(scene.indices.size()),
                      .vertexOffset = static_cast<std::uint32_t>(scene.vertices.size()),
                      .vertexCount = (n + 1) * (n + 1)};
  for (std::uint32_t y = 0; y <= n; ++y) {
    for (std::uint32_t x = 0; x <= n; ++x) {
      Vertex vertex{};
      vertex.position = glm::vec3(float(x), float(y), z);
      vertex.normal = glm::vec3(0.0f, 0.0f, 1.0f);
      scene.vertices.push_back(vertex);
      primitive.bounds.extend(vertex.position);
    }
  }
  for (std::uint32_t y = 0; y < n; ++y) {
    for (std::uint32_t x = 0; x < n; ++x) {
      const std::uint32_t corner = y * (n + 1) + x;
      for (std::uint32_t index : {corner, corner + 1, corner + n + 2, corner, corner + n + 2, corner + n + 1}) {
        scene.indices.push_back(index);
      }
    }
  }
  primitive.indexCount = static_cast<std::uint32_t>(scene.indices.size()) - primitive.firstIndex;
  scene.meshes.push_back({.name = "grid", .primitives = {primitive}});
}

TEST(Meshlets, EveryTriangleInOneMeshletOfItsPrimitive) {
  CpuScene scene;
  addGrid(scene, 20, 0.0f);  // 800 triangles
  addGrid(scene, 3, 1.0f);   // 18 triangles
  buildMeshlets(scene);
  std::string problem;
  ASSERT_TRUE(validateMeshlets(scene.meshes, scene.indices.size(), scene.meshlets, &problem)) << problem;
  const SceneMeshlets& built = scene.meshlets;
  ASSERT_EQ(built.triangleMeshlets.size(), scene.indices.size() / 3);
  const Primitive& big = scene.meshes[0].primitives[0];
  const Primitive& small = scene.meshes[1].primitives[0];
  EXPECT_GE(big.meshletCount, 800u / kMeshletMaximumTriangles + 1);
  EXPECT_LE(big.meshletCount, 800u / 16);  // a grid packs far better than meshopt's worst case
  EXPECT_EQ(small.meshletCount, 1u);
  EXPECT_EQ(small.firstMeshlet, big.meshletCount);

  std::uint64_t triangleTotal = 0;
  for (const Meshlet& meshlet : built.meshlets) {
    EXPECT_LE(meshlet.vertexCount, kMeshletMaximumVertices);
    EXPECT_LE(meshlet.triangleCount, kMeshletMaximumTriangles);
    triangleTotal += meshlet.triangleCount;
  }
  EXPECT_EQ(triangleTotal, scene.indices.size() / 3) << "each triangle in exactly one meshlet";
  EXPECT_NEAR(built.trianglesPerMeshlet(), double(triangleTotal) / double(built.meshlets.size()), 1e-9);

  // The id of every triangle names a meshlet that holds exactly that triangle, inside its bounding sphere.
  for (const Mesh& mesh : scene.meshes) {
    const Primitive& primitive = mesh.primitives[0];
    for (std::uint32_t triangle = 0; triangle < primitive.indexCount / 3; ++triangle) {
      const std::uint32_t* corners = &scene.indices[primitive.firstIndex + 3 * triangle];
      std::array<std::uint32_t, 3> wanted{corners[0], corners[1], corners[2]};
      std::sort(wanted.begin(), wanted.end());
      const Meshlet& meshlet = built.meshlets[built.triangleMeshlets[primitive.firstIndex / 3 + triangle]];
      bool found = false;
      for (std::uint32_t local = 0; local < meshlet.triangleCount && !found; ++local) {
        std::array<std::uint32_t, 3> have{};
        for (int k = 0; k < 3; ++k) {
          have[k] = built.vertices[meshlet.vertexOffset + built.triangles[meshlet.triangleOffset + 3 * local + k]];
        }
        std::sort(have.begin(), have.end());
        found = have == wanted;
      }
      EXPECT_TRUE(found) << "triangle " << triangle;
      for (std::uint32_t corner : wanted) {
        const glm::vec3 position = scene.vertices[primitive.vertexOffset + corner].position;
        EXPECT_LE(glm::length(position - meshlet.center), meshlet.radius * 1.001f + 1e-4f);
      }
    }
  }

  CpuScene again;
  addGrid(again, 20, 0.0f);
  addGrid(again, 3, 1.0f);
  buildMeshlets(again);
  EXPECT_EQ(again.meshlets.triangleMeshlets, built.triangleMeshlets) << "deterministic";
  EXPECT_EQ(again.meshlets.vertices, built.vertices);
}

TEST(Meshlets, EmptyPrimitivesAndEnsure) {
  CpuScene scene;
  scene.meshes.push_back({.name = "empty", .primitives = {Primitive{}}});
  buildMeshlets(scene);
  EXPECT_TRUE(scene.meshlets.meshlets.empty());
  EXPECT_EQ(scene.meshes[0].primitives[0].meshletCount, 0u);
  EXPECT_TRUE(validateMeshlets(scene.meshes, scene.indices.size(), scene.meshlets, nullptr));
  addGrid(scene, 2, 0.0f);
  ensureMeshlets(scene);
  EXPECT_EQ(scene.meshlets.meshlets.size(), 1u);
  EXPECT_EQ(scene.meshlets.triangleMeshlets, std::vector<std::uint32_t>(8, 0u));
}

}  // namespace
}  // namespace salamander::scene
