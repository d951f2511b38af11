// Meshlets of every primitive (see meshlets.h for the contract).
#include "scene/meshlets.h"

#include <algorithm>
#include <array>
#include <limits>

#include <fmt/format.h>
#include <meshoptimizer.h>

#include "scene/cpu_scene.h"

namespace salamander::scene {
namespace {

constexpr float kConeWeight = 0.25f;  // meshopt's suggestion for meshlets that will be cone-culled
// meshopt_computeMeshletBounds squares cross products of edge vectors in float: with every coordinate
// within +-1e9 those stay finite (192 * (1e9)^4 < FLT_MAX); beyond it, its triangle normals turn to NaN and
// its internal assertion fires. Primitives that reach further get conservativeBounds instead.
constexpr float kMeshoptCoordinateLimit = 1.0e9f;

bool withinMeshoptLimit(const CpuScene& scene, const Primitive& primitive) {
  for (std::uint32_t vertex = 0; vertex < primitive.vertexCount; ++vertex) {
    const glm::vec3& position = scene.vertices[primitive.vertexOffset + vertex].position;
    if (!(glm::abs(position.x) <= kMeshoptCoordinateLimit && glm::abs(position.y) <= kMeshoptCoordinateLimit &&
          glm::abs(position.z) <= kMeshoptCoordinateLimit)) {
      return false;
    }
  }
  return true;
}

// A sphere around the meshlet's vertices (box centre, half the box diagonal computed in double) and a normal
// cone that never culls.
meshopt_Bounds conservativeBounds(const CpuScene& scene, const Primitive& primitive, const std::uint32_t* local,
                                  std::size_t vertexCount) {
  glm::dvec3 low(std::numeric_limits<double>::max());
  glm::dvec3 high(std::numeric_limits<double>::lowest());
  for (std::size_t vertex = 0; vertex < vertexCount; ++vertex) {
    const glm::dvec3 position(scene.vertices[primitive.vertexOffset + local[vertex]].position);
    low = glm::min(low, position);
    high = glm::max(high, position);
  }
  meshopt_Bounds bounds{};
  const glm::dvec3 center = (low + high) * 0.5;
  for (int axis = 0; axis < 3; ++axis) bounds.center[axis] = static_cast<float>(center[axis]);
  bounds.radius = static_cast<float>(glm::length(high - low) * 0.5);
  bounds.cone_axis[2] = 1.0f;
  bounds.cone_cutoff = 1.0f;
  return bounds;
}

using TriangleKey = std::array<std::uint32_t, 3>;  // a triangle's corners, sorted

TriangleKey keyOf(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  TriangleKey key{a, b, c};
  std::sort(key.begin(), key.end());
  return key;
}

// The meshlets of one primitive, appended to `out`; its triangles' ids written to out.triangleMeshlets.
void buildPrimitive(const CpuScene& scene, Primitive& primitive, SceneMeshlets& out) {
  primitive.firstMeshlet = static_cast<std::uint32_t>(out.meshlets.size());
  primitive.meshletCount = 0;
  const std::size_t indexCount = primitive.indexCount - primitive.indexCount % 3;
  // (Every producer starts primitives on a triangle boundary; one that did not would have no meshlets.)
  if (indexCount == 0 || primitive.vertexCount == 0 || primitive.firstIndex % 3 != 0) return;
  const std::uint32_t* indices = scene.indices.data() + primitive.firstIndex;
  const float* positions = &scene.vertices[primitive.vertexOffset].position.x;

  const std::size_t bound = meshopt_buildMeshletsBound(indexCount, kMeshletMaximumVertices, kMeshletMaximumTriangles);
  std::vector<meshopt_Meshlet> built(bound);
  std::vector<std::uint32_t> vertices(bound * kMeshletMaximumVertices);
  std::vector<std::uint8_t> triangles(bound * kMeshletMaximumTriangles * 3);
  const std::size_t count = meshopt_buildMeshlets(built.data(), vertices.data(), triangles.data(), indices, indexCount,
                                                  positions, primitive.vertexCount, sizeof(Vertex),
                                                  kMeshletMaximumVertices, kMeshletMaximumTriangles, kConeWeight);

  // Which meshlet each of the primitive's triangles went into: match the meshlets' triangles to the
  // index buffer's by their (sorted) corners. A triangle meshopt left out (none known) keeps meshlet 0.
  const std::size_t triangleCount = indexCount / 3;
  std::vector<std::pair<TriangleKey, std::uint32_t>> original(triangleCount);
  for (std::uint32_t triangle = 0; triangle < triangleCount; ++triangle) {
    original[triangle] = {keyOf(indices[3 * triangle], indices[3 * triangle + 1], indices[3 * triangle + 2]), triangle};
  }
  std::sort(original.begin(), original.end());
  std::vector<bool> assigned(triangleCount, false);
  const std::size_t firstTriangle = primitive.firstIndex / 3;
  std::fill_n(out.triangleMeshlets.begin() + static_cast<std::ptrdiff_t>(firstTriangle), triangleCount,
              primitive.firstMeshlet);

  const bool meshoptBounds = withinMeshoptLimit(scene, primitive);
  for (std::size_t index = 0; index < count; ++index) {
    const meshopt_Meshlet& source = built[index];
    const std::uint32_t* local = vertices.data() + source.vertex_offset;
    const std::uint8_t* corners = triangles.data() + source.triangle_offset;
    const meshopt_Bounds bounds =
        meshoptBounds ? meshopt_computeMeshletBounds(local, corners, source.triangle_count, positions,
                                                     primitive.vertexCount, sizeof(Vertex))
                      : conservativeBounds(scene, primitive, local, source.vertex_count);
    const auto meshletIndex = static_cast<std::uint32_t>(out.meshlets.size());
    out.meshlets.push_back({.vertexOffset = static_cast<std::uint32_t>(out.vertices.size()),
                            .triangleOffset = static_cast<std::uint32_t>(out.triangles.size()),
                            .vertexCount = source.vertex_count,
                            .triangleCount = source.triangle_count,
                            .center = {bounds.center[0], bounds.center[1], bounds.center[2]},
                            .radius = bounds.radius,
                            .coneAxis = {bounds.cone_axis[0], bounds.cone_axis[1], bounds.cone_axis[2]},
                            .coneCutoff = bounds.cone_cutoff});
    out.vertices.insert(out.vertices.end(), local, local + source.vertex_count);
    out.triangles.insert(out.triangles.end(), corners, corners + source.triangle_count * 3);
    for (std::uint32_t triangle = 0; triangle < source.triangle_count; ++triangle) {
      const TriangleKey key =
          keyOf(local[corners[3 * triangle]], local[corners[3 * triangle + 1]], local[corners[3 * triangle + 2]]);
      auto match = std::lower_bound(original.begin(), original.end(), std::make_pair(key, std::uint32_t{0}));
      while (match != original.end() && match->first == key && assigned[match->second]) ++match;
      if (match == original.end() || match->first != key) continue;
      assigned[match->second] = true;
      out.triangleMeshlets[firstTriangle + match->second] = meshletIndex;
    }
  }
  primitive.meshletCount = static_cast<std::uint32_t>(count);
}

}  // namespace

double SceneMeshlets::trianglesPerMeshlet() const {
  if (meshlets.empty()) return 0.0;
  std::uint64_t triangleTotal = 0;
  for (const Meshlet& meshlet : meshlets) triangleTotal += meshlet.triangleCount;
  return static_cast<double>(triangleTotal) / static_cast<double>(meshlets.size());
}

void buildMeshlets(CpuScene& scene) {
  SceneMeshlets out;
  out.triangleMeshlets.assign(scene.indices.size() / 3, 0);
  for (Mesh& mesh : scene.meshes) {
    for (Primitive& primitive : mesh.primitives) buildPrimitive(scene, primitive, out);
  }
  out.meshlets.shrink_to_fit();
  out.vertices.shrink_to_fit();
  out.triangles.shrink_to_fit();
  scene.meshlets = std::move(out);
}

void ensureMeshlets(CpuScene& scene) {
  if (!scene.meshlets.meshlets.empty() && scene.meshlets.triangleMeshlets.size() == scene.indices.size() / 3) return;
  buildMeshlets(scene);
}

bool validateMeshlets(const std::vector<Mesh>& meshes, std::size_t indexCount, const SceneMeshlets& meshlets,
                      std::string* problem) {
  auto fail = [problem](std::string why) {
    if (problem != nullptr) *problem = std::move(why);
    return false;
  };
  if (meshlets.empty()) {
    for (const Mesh& mesh : meshes) {
      for (const Primitive& primitive : mesh.primitives) {
        if (primitive.meshletCount != 0) return fail("a primitive names meshlets the scene does not have");
      }
    }
    return true;
  }
  if (meshlets.triangleMeshlets.size() != indexCount / 3) return fail("not one meshlet id per triangle");
  for (const Mesh& mesh : meshes) {
    for (const Primitive& primitive : mesh.primitives) {
      const std::uint64_t end = std::uint64_t{primitive.firstMeshlet} + primitive.meshletCount;
      if (end > meshlets.meshlets.size()) return fail("a primitive's meshlets are out of range");
      if (primitive.meshletCount > primitive.indexCount / 3) return fail("more meshlets than triangles");
      for (std::uint32_t index = primitive.firstMeshlet; index < end; ++index) {
        const Meshlet& meshlet = meshlets.meshlets[index];
        if (meshlet.vertexCount == 0 || meshlet.vertexCount > kMeshletMaximumVertices ||
            meshlet.triangleCount == 0 || meshlet.triangleCount > kMeshletMaximumTriangles ||
            std::uint64_t{meshlet.vertexOffset} + meshlet.vertexCount > meshlets.vertices.size() ||
            std::uint64_t{meshlet.triangleOffset} + 3ull * meshlet.triangleCount > meshlets.triangles.size()) {
          return fail(fmt::format("meshlet {} is out of range", index));
        }
        for (std::uint32_t vertex = 0; vertex < meshlet.vertexCount; ++vertex) {
          if (meshlets.vertices[meshlet.vertexOffset + vertex] >= primitive.vertexCount) {
            return fail(fmt::format("meshlet {} names a vertex outside its primitive", index));
          }
        }
        for (std::uint32_t corner = 0; corner < 3 * meshlet.triangleCount; ++corner) {
          if (meshlets.triangles[meshlet.triangleOffset + corner] >= meshlet.vertexCount) {
            return fail(fmt::format("meshlet {} names a corner outside its vertices", index));
          }
        }
      }
      const std::size_t firstTriangle = primitive.firstIndex / 3;
      if (firstTriangle + primitive.indexCount / 3 > meshlets.triangleMeshlets.size()) {
        return fail("a primitive's triangles are out of range");
      }
      for (std::size_t triangle = 0; triangle < primitive.indexCount / 3; ++triangle) {
        const std::uint32_t id = meshlets.triangleMeshlets[firstTriangle + triangle];
        if (primitive.meshletCount != 0 && (id < primitive.firstMeshlet || id >= end)) {
          return fail("a triangle's meshlet is not one of its primitive's");
        }
      }
    }
  }
  for (const std::uint32_t id : meshlets.triangleMeshlets) {
    if (id >= meshlets.meshlets.size()) return fail("a triangle's meshlet is out of range");
  }
  return true;
}

}  // namespace salamander::scene
