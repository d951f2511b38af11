#include "scene/mesh_processing.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace salamander::scene {
namespace {

// Below this squared length a vector is treated as zero (degenerate edge, UV derivative or normal).
constexpr float kTinySquared = 1e-20f;

bool isUsable(const glm::vec3& vector) {
  const float squared = glm::dot(vector, vector);
  return std::isfinite(squared) && squared > kTinySquared;
}

// Any unit vector perpendicular to `normal`, stable for all normals: +X projected onto the tangent plane
// unless the normal is close to X, then +Y. A floor facing +Y thus gets tangent +X, like a UV-mapped one.
glm::vec3 anyPerpendicular(const glm::vec3& normal) {
  const glm::vec3 axis = std::abs(normal.x) < 0.9f ? glm::vec3{1.0f, 0.0f, 0.0f} : glm::vec3{0.0f, 1.0f, 0.0f};
  return glm::normalize(axis - normal * glm::dot(normal, axis));
}

bool triangleInRange(std::span<const std::uint32_t> indices, std::size_t first, std::size_t vertexCount) {
  return indices[first] < vertexCount && indices[first + 1] < vertexCount && indices[first + 2] < vertexCount;
}

// The UV set tangents are generated for (generateTangents' texCoord).
glm::vec2 uvOf(const Vertex& vertex, int texCoord) {
  return texCoord == 1 ? vertex.uv1 : glm::vec2{vertex.uv0x, vertex.uv0y};
}

// The attributes MikkTSpace uses to decide that two vertex indices are the same vertex: position, normal
// and the tangent UV set, compared exactly (as bit patterns, with -0 folded into +0 so that == semantics are kept).
struct WeldKey {
  std::array<std::uint32_t, 8> bits{};
  bool operator==(const WeldKey&) const = default;
};

struct WeldKeyHash {
  std::size_t operator()(const WeldKey& key) const {
    std::uint64_t hash = 1469598103934665603ull;  // FNV-1a over the 8 words
    for (std::uint32_t word : key.bits) {
      hash ^= word;
      hash *= 1099511628211ull;
    }
    return static_cast<std::size_t>(hash ^ (hash >> 29));
  }
};

WeldKey makeWeldKey(const Vertex& vertex, int texCoord) {
  const glm::vec2 uv = uvOf(vertex, texCoord);
  const std::array<float, 8> values{vertex.position.x, vertex.position.y, vertex.position.z, vertex.normal.x,
                                    vertex.normal.y,   vertex.normal.z,   uv.x,              uv.y};
  WeldKey key;
  for (std::size_t i = 0; i < values.size(); ++i) key.bits[i] = std::bit_cast<std::uint32_t>(values[i] + 0.0f);
  return key;
}

// For every vertex, the index of the first vertex with identical position, normal and UV.
std::vector<std::uint32_t> weldIdenticalVertices(std::span<const Vertex> vertices, int texCoord) {
  std::vector<std::uint32_t> canonical(vertices.size());
  std::unordered_map<WeldKey, std::uint32_t, WeldKeyHash> firstIndex;
  firstIndex.reserve(vertices.size());
  for (std::uint32_t i = 0; i < vertices.size(); ++i) {
    canonical[i] = firstIndex.try_emplace(makeWeldKey(vertices[i], texCoord), i).first->second;
  }
  return canonical;
}

// Per (welded) vertex: the tangent directions accumulated from the triangles of each UV orientation.
// A vertex shared by mirrored and unmirrored triangles would be split by MikkTSpace; we cannot add
// vertices here, so the orientation with the larger total corner angle wins.
struct TangentAccumulator {
  glm::vec3 sum[2]{glm::vec3{0.0f}, glm::vec3{0.0f}};  // [0]: w = +1, [1]: w = -1
  float weight[2]{0.0f, 0.0f};
};

}  // namespace

void computeFlatNormals(std::span<Vertex> vertices, std::span<const std::uint32_t> indices) {
  for (std::size_t first = 0; first + 3 <= indices.size(); first += 3) {
    if (!triangleInRange(indices, first, vertices.size())) continue;
    Vertex& a = vertices[indices[first]];
    Vertex& b = vertices[indices[first + 1]];
    Vertex& c = vertices[indices[first + 2]];
    const glm::vec3 cross = glm::cross(b.position - a.position, c.position - a.position);
    // A zero-area triangle covers no pixels; any unit normal keeps the vertex data valid.
    const glm::vec3 normal = isUsable(cross) ? glm::normalize(cross) : glm::vec3{0.0f, 0.0f, 1.0f};
    a.normal = normal;
    b.normal = normal;
    c.normal = normal;
  }
}

std::vector<Vertex> unweldTriangles(std::span<const Vertex> vertices, std::vector<std::uint32_t>& indices) {
  std::vector<Vertex> result;
  result.reserve(indices.size() - indices.size() % 3);
  for (std::size_t first = 0; first + 3 <= indices.size(); first += 3) {
    // Out-of-range triangles (which validateScene rejects anyway) are dropped rather than read.
    if (!triangleInRange(indices, first, vertices.size())) continue;
    for (std::size_t corner = 0; corner < 3; ++corner) result.push_back(vertices[indices[first + corner]]);
  }
  indices.resize(result.size());
  std::iota(indices.begin(), indices.end(), 0u);
  return result;
}

// glTF's UV origin is the image's top-left, so v grows *down* the image, while a normal map's +Y (green)
// points *up* it. The bitangent B = w * cross(N, T) must point up the image, i.e. along -dP/dv. We
// therefore follow MikkTSpace as run on the upright texture (v' = 1 - v), which is what glTF exporters
// and the Sample Viewer amount to: a quad with u to the right and v downwards gets w = +1, and mirroring
// u gives w = -1. For a consistently wound mesh this equals sign(dot(cross(N, T), -dP/dv)).
void generateTangents(std::span<Vertex> vertices, std::span<const std::uint32_t> indices, int texCoord) {
  const std::vector<std::uint32_t> canonical = weldIdenticalVertices(vertices, texCoord);

  // The normal each welded vertex uses: its own, or for a broken (zero/NaN) normal the sum of the
  // adjacent face normals, so that tangents stay perpendicular to something sensible.
  std::vector<glm::vec3> normals(vertices.size(), glm::vec3{0.0f});
  for (std::size_t first = 0; first + 3 <= indices.size(); first += 3) {
    if (!triangleInRange(indices, first, vertices.size())) continue;
    const glm::vec3& a = vertices[indices[first]].position;
    const glm::vec3 faceNormal = glm::cross(vertices[indices[first + 1]].position - a,
                                            vertices[indices[first + 2]].position - a);
    if (!isUsable(faceNormal)) continue;
    for (std::size_t corner = 0; corner < 3; ++corner) normals[canonical[indices[first + corner]]] += faceNormal;
  }
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if (canonical[i] != i) continue;
    const glm::vec3& own = vertices[i].normal;
    if (isUsable(own)) {
      normals[i] = glm::normalize(own);
    } else {
      normals[i] = isUsable(normals[i]) ? glm::normalize(normals[i]) : glm::vec3{0.0f, 1.0f, 0.0f};
    }
  }

  std::vector<TangentAccumulator> accumulators(vertices.size());
  for (std::size_t first = 0; first + 3 <= indices.size(); first += 3) {
    if (!triangleInRange(indices, first, vertices.size())) continue;
    const std::uint32_t corners[3] = {indices[first], indices[first + 1], indices[first + 2]};
    const Vertex& v0 = vertices[corners[0]];
    const Vertex& v1 = vertices[corners[1]];
    const Vertex& v2 = vertices[corners[2]];
    const glm::vec3 edge1 = v1.position - v0.position;
    const glm::vec3 edge2 = v2.position - v0.position;
    const glm::vec2 st1 = uvOf(v1, texCoord) - uvOf(v0, texCoord);
    const glm::vec2 st2 = uvOf(v2, texCoord) - uvOf(v0, texCoord);
    const float signedUvArea = st1.x * st2.y - st1.y * st2.x;  // in glTF's v-down UV space
    // Degenerate UVs: no derivative exists; the triangle contributes nothing and its vertices take
    // their tangent from neighbouring triangles (or the perpendicular fallback), as in MikkTSpace.
    if (!(std::abs(signedUvArea) > 1e-30f) || !std::isfinite(signedUvArea)) continue;
    const glm::vec3 dPdu = (edge1 * st2.y - edge2 * st1.y) / signedUvArea;
    if (!isUsable(dPdu)) continue;
    const glm::vec3 faceTangent = glm::normalize(dPdu);
    // Negative area in v-down space is positive area in the upright texture: w = +1 (slot 0).
    const int orientation = signedUvArea < 0.0f ? 0 : 1;

    for (int corner = 0; corner < 3; ++corner) {
      const std::uint32_t vertex = canonical[corners[corner]];
      const glm::vec3& normal = normals[vertex];
      const glm::vec3 projected = faceTangent - normal * glm::dot(normal, faceTangent);
      if (!isUsable(projected)) continue;
      // The corner angle, measured in the vertex's tangent plane like MikkTSpace does.
      const glm::vec3& here = vertices[corners[corner]].position;
      glm::vec3 toNext = vertices[corners[(corner + 1) % 3]].position - here;
      glm::vec3 toPrevious = vertices[corners[(corner + 2) % 3]].position - here;
      toNext -= normal * glm::dot(normal, toNext);
      toPrevious -= normal * glm::dot(normal, toPrevious);
      if (!isUsable(toNext) || !isUsable(toPrevious)) continue;
      const float cosine = glm::dot(glm::normalize(toNext), glm::normalize(toPrevious));
      const float angle = std::acos(std::clamp(cosine, -1.0f, 1.0f));
      accumulators[vertex].sum[orientation] += glm::normalize(projected) * angle;
      accumulators[vertex].weight[orientation] += angle;
    }
  }

  std::vector<glm::vec4> tangents(vertices.size(), glm::vec4{0.0f});
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if (canonical[i] != i) continue;
    const glm::vec3& normal = normals[i];
    const TangentAccumulator& accumulator = accumulators[i];
    const int orientation = accumulator.weight[1] > accumulator.weight[0] ? 1 : 0;
    glm::vec3 tangent = accumulator.sum[orientation];
    tangent -= normal * glm::dot(normal, tangent);  // Gram-Schmidt: exact perpendicularity to the normal
    const bool found = isUsable(tangent);
    tangent = found ? glm::normalize(tangent) : anyPerpendicular(normal);
    tangents[i] = glm::vec4{tangent, (found && orientation == 1) ? -1.0f : 1.0f};
  }
  for (std::size_t i = 0; i < vertices.size(); ++i) vertices[i].tangent = tangents[canonical[i]];
}

// glTF 2.0, 3.7.2.1: strip triangle i is {v_i, v_(i+(1+i%2)), v_(i+(2-i%2))}, which keeps every
// triangle's winding the same as the first one's.
std::vector<std::uint32_t> triangleStripToList(std::span<const std::uint32_t> strip) {
  std::vector<std::uint32_t> list;
  if (strip.size() < 3) return list;
  list.reserve((strip.size() - 2) * 3);
  for (std::size_t i = 0; i + 2 < strip.size(); ++i) {
    const std::uint32_t a = strip[i];
    const std::uint32_t b = strip[i + 1 + i % 2];
    const std::uint32_t c = strip[i + 2 - i % 2];
    if (a == b || b == c || a == c) continue;  // degenerate: joins strips, draws nothing
    list.insert(list.end(), {a, b, c});
  }
  return list;
}

// glTF 2.0, 3.7.2.1: fan triangle i is {v_(i+1), v_(i+2), v_0}.
std::vector<std::uint32_t> triangleFanToList(std::span<const std::uint32_t> fan) {
  std::vector<std::uint32_t> list;
  if (fan.size() < 3) return list;
  list.reserve((fan.size() - 2) * 3);
  for (std::size_t i = 0; i + 2 < fan.size(); ++i) {
    const std::uint32_t a = fan[i + 1];
    const std::uint32_t b = fan[i + 2];
    const std::uint32_t c = fan[0];
    if (a == b || b == c || a == c) continue;
    list.insert(list.end(), {a, b, c});
  }
  return list;
}

Bounds computeBounds(std::span<const Vertex> vertices) {
  Bounds bounds;
  for (const Vertex& vertex : vertices) bounds.extend(vertex.position);
  return bounds;
}

}  // namespace salamander::scene
