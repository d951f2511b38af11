// Meshlets (issue 17, GPU-driven geometry, first layer): every primitive's triangles cut into clusters of at
// most kMeshletMaximumVertices vertices and kMeshletMaximumTriangles triangles by libmeshoptimizer
// (meshopt_buildMeshlets, with its bounding sphere and normal cone from meshopt_computeMeshletBounds), made
// at load on the CPU (no Vulkan) and stored in the geometry cache with the rest of the geometry.
//
// Nothing draws by meshlet yet: the index buffer keeps the file's triangle order, and `triangleMeshlets`
// says which meshlet each of its triangles went into (what `--view meshlets` colours). Later layers
// (meshlet culling, mesh shaders) read `meshlets`, `vertices` and `triangles`.
//
// Sizes follow from the triangle counts: a primitive of T triangles has at most
// meshopt_buildMeshletsBound(3T, 64, 124) meshlets, each at most 64 vertices and 124 triangles.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace salamander::scene {

inline constexpr std::uint32_t kMeshletMaximumVertices = 64;
inline constexpr std::uint32_t kMeshletMaximumTriangles = 124;

struct Meshlet {
  std::uint32_t vertexOffset = 0;    // into SceneMeshlets::vertices
  std::uint32_t triangleOffset = 0;  // into SceneMeshlets::triangles (bytes: 3 per triangle)
  std::uint32_t vertexCount = 0;     // 1..64
  std::uint32_t triangleCount = 0;   // 1..124
  glm::vec3 center{0.0f};            // bounding sphere, object space
  float radius = 0.0f;
  glm::vec3 coneAxis{0.0f, 0.0f, 1.0f};  // normal cone: back-facing from every view with
  float coneCutoff = 1.0f;               // dot(normalize(center - eye), coneAxis) >= coneCutoff (1: never)
};
static_assert(sizeof(Meshlet) == 48, "the geometry cache stores Meshlet as bytes");

struct SceneMeshlets {
  std::vector<Meshlet> meshlets;          // Primitive::firstMeshlet .. + meshletCount for each primitive
  std::vector<std::uint32_t> vertices;    // per meshlet: its vertices, relative to the primitive's vertexOffset
  std::vector<std::uint8_t> triangles;    // per meshlet: 3 corners per triangle, indices into its vertices
  // One per triangle of CpuScene::indices (triangle t = indices[3t..3t+2]): the scene-wide meshlet it is in.
  std::vector<std::uint32_t> triangleMeshlets;

  [[nodiscard]] bool empty() const { return meshlets.empty() && triangleMeshlets.empty(); }
  // Mean triangles per meshlet (0 without meshlets).
  [[nodiscard]] double trianglesPerMeshlet() const;
};

struct CpuScene;
struct Mesh;

// Builds the meshlets of every primitive of `scene` (replacing any it had) and sets every primitive's
// firstMeshlet / meshletCount. Deterministic.
void buildMeshlets(CpuScene& scene);

// buildMeshlets unless the scene already has meshlets for every triangle.
void ensureMeshlets(CpuScene& scene);

// True when the meshlets are consistent with the scene's primitives and indices (every range in bounds,
// counts within the limits, one meshlet id per triangle, each inside its primitive's meshlets). An empty
// SceneMeshlets with every primitive's meshletCount 0 is consistent.
[[nodiscard]] bool validateMeshlets(const std::vector<Mesh>& meshes, std::size_t indexCount,
                                    const SceneMeshlets& meshlets, std::string* problem);

}  // namespace salamander::scene
