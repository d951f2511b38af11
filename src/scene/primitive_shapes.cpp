// Generated meshes for the built-in scenes (declared in default_scene.h): UV spheres, boxes and planes
// with unit normals, uv0 in glTF's convention (origin at the image's top-left, u right, v down as seen
// from outside) and analytic MikkTSpace-compatible tangents (w = +1: nothing here is mirrored).
// Every triangle winds counter-clockwise seen from outside, the glTF front face.
#include <algorithm>
#include <cmath>

#include "scene/default_scene.h"
#include "scene/mesh_processing.h"

namespace salamander::scene {
namespace {

constexpr float kPi = 3.14159265358979323846f;

Vertex makeVertex(const glm::vec3& position, const glm::vec3& normal, const glm::vec3& tangent, glm::vec2 uv) {
  Vertex vertex{};
  vertex.position = position;
  vertex.normal = normal;
  vertex.uv0x = uv.x;
  vertex.uv0y = uv.y;
  vertex.tangent = glm::vec4{tangent, 1.0f};
  vertex.color = glm::vec4{1.0f};
  vertex.uv1 = uv;  // so that a material reading TEXCOORD_1 still gets a sensible mapping
  return vertex;
}

// Appends the vertices and (primitive-relative) indices as a one-primitive mesh.
int appendMesh(CpuScene& scene, std::string name, int material, const std::vector<Vertex>& vertices,
               const std::vector<std::uint32_t>& indices) {
  Primitive primitive;
  primitive.firstIndex = static_cast<std::uint32_t>(scene.indices.size());
  primitive.indexCount = static_cast<std::uint32_t>(indices.size());
  primitive.vertexOffset = static_cast<std::uint32_t>(scene.vertices.size());
  primitive.vertexCount = static_cast<std::uint32_t>(vertices.size());
  primitive.material = material;
  primitive.bounds = computeBounds(vertices);
  scene.vertices.insert(scene.vertices.end(), vertices.begin(), vertices.end());
  scene.indices.insert(scene.indices.end(), indices.begin(), indices.end());
  Mesh mesh;
  mesh.name = std::move(name);
  mesh.primitives.push_back(primitive);
  scene.meshes.push_back(std::move(mesh));
  return static_cast<int>(scene.meshes.size()) - 1;
}

}  // namespace

// Rows run from the north pole (v = 0, +Y) to the south pole (v = 1); columns from u = 0 to u = 1 with a
// duplicated seam column. p(u, v) = r (sin t cos f, cos t, -sin t sin f) with t = v pi, f = 2 pi u, so
// that u grows to the right seen from outside. Each pole row holds one vertex per column, at the
// column's centre u, and the pole caps are single triangles: no degenerate triangles, no unused vertices.
int addSphereMesh(CpuScene& scene, int material, float radius, int segments, int rings) {
  const std::uint32_t columns = static_cast<std::uint32_t>(std::max(segments, 3));
  const std::uint32_t rows = static_cast<std::uint32_t>(std::max(rings, 2));
  std::vector<Vertex> vertices;
  vertices.reserve((columns + 1) * (rows - 1) + 2 * columns);
  for (std::uint32_t row = 0; row <= rows; ++row) {
    const bool pole = row == 0 || row == rows;
    const float v = static_cast<float>(row) / static_cast<float>(rows);
    for (std::uint32_t column = 0; column < (pole ? columns : columns + 1); ++column) {
      const float u = (static_cast<float>(column) + (pole ? 0.5f : 0.0f)) / static_cast<float>(columns);
      const float azimuth = u * 2.0f * kPi;
      // At the poles sin(polar) is exactly 0 and cos(polar) exactly +-1 so the normal is unit there too.
      const float sinPolar = pole ? 0.0f : std::sin(v * kPi);
      const float cosPolar = pole ? (row == 0 ? 1.0f : -1.0f) : std::cos(v * kPi);
      const glm::vec3 normal{sinPolar * std::cos(azimuth), cosPolar, -sinPolar * std::sin(azimuth)};
      const glm::vec3 tangent{-std::sin(azimuth), 0.0f, -std::cos(azimuth)};  // along dP/du
      vertices.push_back(makeVertex(normal * radius, glm::normalize(normal), tangent, {u, v}));
    }
  }
  // Row 0 has `columns` vertices, rows 1..rows-1 have columns + 1, the last row `columns` again.
  const auto at = [&](std::uint32_t column, std::uint32_t row) {
    return row == 0 ? column : columns + (row - 1) * (columns + 1) + column;
  };
  std::vector<std::uint32_t> indices;
  indices.reserve(columns * (rows - 1) * 6);
  for (std::uint32_t row = 0; row < rows; ++row) {
    for (std::uint32_t column = 0; column < columns; ++column) {
      const std::uint32_t topLeft = at(column, row), bottomLeft = at(column, row + 1);
      if (row == 0) {  // north cap: the pole vertex of this column, then the ring below
        indices.insert(indices.end(), {topLeft, bottomLeft, at(column + 1, 1)});
      } else if (row == rows - 1) {  // south cap: the ring, then the pole vertex of this column
        indices.insert(indices.end(), {topLeft, bottomLeft, at(column + 1, row)});
      } else {
        const std::uint32_t topRight = at(column + 1, row), bottomRight = at(column + 1, row + 1);
        indices.insert(indices.end(), {topLeft, bottomLeft, topRight, topRight, bottomLeft, bottomRight});
      }
    }
  }
  return appendMesh(scene, "sphere", material, vertices, indices);
}

// Four vertices per face so that each face has its own normal. Per face: normal n, right t (uv's u) and
// up b = cross(n, t) (towards decreasing v), all seen from outside the box.
int addBoxMesh(CpuScene& scene, int material, glm::vec3 halfExtent) {
  struct Face {
    glm::vec3 normal, right, up;
  };
  static constexpr Face kFaces[6] = {
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
  };
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;
  for (const Face& face : kFaces) {
    const auto base = static_cast<std::uint32_t>(vertices.size());
    const auto corner = [&](float right, float up, glm::vec2 uv) {
      const glm::vec3 unitPosition = face.normal + face.right * right + face.up * up;
      vertices.push_back(makeVertex(unitPosition * halfExtent, face.normal, face.right, uv));
    };
    corner(-1, 1, {0, 0});   // top left
    corner(-1, -1, {0, 1});  // bottom left
    corner(1, -1, {1, 1});   // bottom right
    corner(1, 1, {1, 0});    // top right
    indices.insert(indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  return appendMesh(scene, "box", material, vertices, indices);
}

// The square [-halfSize, halfSize]^2 in y = 0 facing +Y; u runs along +X and v along +Z (seen from
// above with -Z up the screen), repeating uvScale times across the plane.
int addPlaneMesh(CpuScene& scene, int material, float halfSize, float uvScale) {
  const glm::vec3 up{0.0f, 1.0f, 0.0f};
  const glm::vec3 tangent{1.0f, 0.0f, 0.0f};
  std::vector<Vertex> vertices;
  const auto corner = [&](float x, float z) {
    const glm::vec2 uv = (glm::vec2{x, z} * 0.5f + 0.5f) * uvScale;
    vertices.push_back(makeVertex(glm::vec3{x, 0.0f, z} * halfSize, up, tangent, uv));
  };
  corner(-1, -1);
  corner(-1, 1);
  corner(1, 1);
  corner(1, -1);
  return appendMesh(scene, "plane", material, vertices, {0, 1, 2, 0, 2, 3});
}

void addInstance(CpuScene& scene, int mesh, const glm::mat4& world, const std::string& name) {
  if (mesh < 0 || mesh >= static_cast<int>(scene.meshes.size())) return;  // generator bug; keeps invariants
  Node node;
  node.name = name;
  node.local = world;
  node.world = world;
  node.hasMatrix = true;  // placed by a matrix (Node's contract: its TRS is unused)
  node.mesh = mesh;
  scene.nodes.push_back(std::move(node));
  const int nodeIndex = static_cast<int>(scene.nodes.size()) - 1;
  scene.rootNodes.push_back(nodeIndex);

  MeshInstance instance;
  instance.mesh = mesh;
  instance.node = nodeIndex;
  instance.world = world;
  instance.mirrored = glm::determinant(glm::mat3(world)) < 0.0f;
  scene.instances.push_back(instance);
  for (const Primitive& primitive : scene.meshes[static_cast<std::size_t>(mesh)].primitives) {
    scene.bounds.extend(primitive.bounds.transformed(world));
  }
}

}  // namespace salamander::scene
