#include "scene/mesh_processing.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "scene/default_scene.h"

namespace salamander::scene {
namespace {

Vertex vertexAt(glm::vec3 position, glm::vec2 uv, glm::vec3 normal = {0.0f, 0.0f, 1.0f}) {
  Vertex vertex{};
  vertex.position = position;
  vertex.normal = normal;
  vertex.uv0x = uv.x;
  vertex.uv0y = uv.y;
  vertex.color = glm::vec4{1.0f};
  return vertex;
}

// A unit quad facing +Z, mapped the glTF way: uv (0,0) at the top-left corner, u right, v down.
std::vector<Vertex> quadFacingViewer() {
  return {vertexAt({-1, 1, 0}, {0, 0}), vertexAt({-1, -1, 0}, {0, 1}), vertexAt({1, -1, 0}, {1, 1}),
          vertexAt({1, 1, 0}, {1, 0})};
}
const std::vector<std::uint32_t> kQuadIndices{0, 1, 2, 0, 2, 3};

void expectVec4Near(const glm::vec4& actual, const glm::vec4& expected, float tolerance = 1e-5f) {
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(actual[i], expected[i], tolerance) << "component " << i;
}

TEST(MeshProcessingTangents, QuadWithStandardUvsGetsPlusXAndPositiveHandedness) {
  auto vertices = quadFacingViewer();
  generateTangents(vertices, kQuadIndices);
  for (const Vertex& vertex : vertices) expectVec4Near(vertex.tangent, {1, 0, 0, 1});
  // The bitangent w * cross(N, T) must point up the image (+Y here), where a normal map's green points.
  const glm::vec3 bitangent = vertices[0].tangent.w * glm::cross(vertices[0].normal, glm::vec3(vertices[0].tangent));
  EXPECT_NEAR(bitangent.y, 1.0f, 1e-5f);
}

TEST(MeshProcessingTangents, MirroredUvsGiveNegativeHandedness) {
  auto vertices = quadFacingViewer();
  for (Vertex& vertex : vertices) vertex.uv0x = 1.0f - vertex.uv0x;  // mirror u
  generateTangents(vertices, kQuadIndices);
  for (const Vertex& vertex : vertices) expectVec4Near(vertex.tangent, {-1, 0, 0, -1});
  const glm::vec3 bitangent = vertices[0].tangent.w * glm::cross(vertices[0].normal, glm::vec3(vertices[0].tangent));
  EXPECT_NEAR(bitangent.y, 1.0f, 1e-5f);  // mirroring u leaves "up the image" where it was
}

TEST(MeshProcessingTangents, TangentIsOrthogonalisedAgainstATiltedNormal) {
  auto vertices = quadFacingViewer();
  const glm::vec3 tilted = glm::normalize(glm::vec3{0.5f, 0.0f, 1.0f});
  for (Vertex& vertex : vertices) vertex.normal = tilted;
  generateTangents(vertices, kQuadIndices);
  for (const Vertex& vertex : vertices) {
    const glm::vec3 tangent{vertex.tangent};
    EXPECT_NEAR(glm::length(tangent), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(tangent, tilted), 0.0f, 1e-5f);
    EXPECT_GT(tangent.x, 0.8f);
    EXPECT_EQ(vertex.tangent.w, 1.0f);
  }
}

TEST(MeshProcessingTangents, DegenerateUvsFallBackToAPerpendicularUnitTangent) {
  auto vertices = quadFacingViewer();
  for (Vertex& vertex : vertices) vertex.uv0x = vertex.uv0y = 0.25f;
  generateTangents(vertices, kQuadIndices);
  for (const Vertex& vertex : vertices) {
    const glm::vec3 tangent{vertex.tangent};
    EXPECT_NEAR(glm::length(tangent), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(tangent, vertex.normal), 0.0f, 1e-5f);
    EXPECT_EQ(vertex.tangent.w, 1.0f);
  }
}

TEST(MeshProcessingTangents, UnweldedCopiesOfOneVertexGetTheSameTangent) {
  // After unwelding, MikkTSpace still treats identical position/normal/uv as one vertex.
  auto indices = kQuadIndices;
  auto vertices = unweldTriangles(quadFacingViewer(), indices);
  ASSERT_EQ(vertices.size(), 6u);
  vertices[1].uv0y += 0.3f;  // skew one triangle's mapping so the two faces disagree
  generateTangents(vertices, indices);
  expectVec4Near(vertices[0].tangent, vertices[3].tangent);  // both copies of the top-left corner
  expectVec4Near(vertices[2].tangent, vertices[4].tangent);  // both copies of the bottom-right corner
}

TEST(MeshProcessingTangents, MatchTheSphereGeneratorsAnalyticTangents) {
  CpuScene scene;
  addSphereMesh(scene, -1, 1.0f, 32, 16);
  std::vector<Vertex> generated = scene.vertices;
  generateTangents(generated, scene.indices);
  for (std::size_t i = 0; i < generated.size(); ++i) {
    const glm::vec4& expected = scene.vertices[i].tangent;
    const glm::vec4& actual = generated[i].tangent;
    EXPECT_EQ(actual.w, expected.w) << "vertex " << i;
    EXPECT_GT(glm::dot(glm::vec3(actual), glm::vec3(expected)), 0.99f) << "vertex " << i;
  }
}

TEST(MeshProcessingTangents, OutOfRangeIndicesAreIgnored) {
  auto vertices = quadFacingViewer();
  const std::vector<std::uint32_t> indices{0, 1, 2, 0, 2, 99};
  generateTangents(vertices, indices);
  for (const Vertex& vertex : vertices) EXPECT_NEAR(glm::length(glm::vec3(vertex.tangent)), 1.0f, 1e-5f);
}

TEST(MeshProcessingNormals, FlatNormalsOfAKnownTriangle) {
  std::vector<Vertex> vertices{vertexAt({0, 0, 0}, {0, 0}, {}), vertexAt({1, 0, 0}, {0, 0}, {}),
                               vertexAt({0, 0, -1}, {0, 0}, {})};
  const std::vector<std::uint32_t> indices{0, 1, 2};
  computeFlatNormals(vertices, indices);  // counter-clockwise seen from above: faces +Y
  for (const Vertex& vertex : vertices) {
    EXPECT_NEAR(vertex.normal.x, 0.0f, 1e-6f);
    EXPECT_NEAR(vertex.normal.y, 1.0f, 1e-6f);
    EXPECT_NEAR(vertex.normal.z, 0.0f, 1e-6f);
  }
}

TEST(MeshProcessingNormals, DegenerateTriangleStillGetsAUnitNormal) {
  std::vector<Vertex> vertices{vertexAt({0, 0, 0}, {0, 0}, {}), vertexAt({1, 1, 1}, {0, 0}, {}),
                               vertexAt({2, 2, 2}, {0, 0}, {})};
  computeFlatNormals(vertices, std::vector<std::uint32_t>{0, 1, 2});
  for (const Vertex& vertex : vertices) EXPECT_NEAR(glm::length(vertex.normal), 1.0f, 1e-6f);
}

TEST(MeshProcessingUnweld, GivesEveryTriangleItsOwnVertices) {
  auto indices = kQuadIndices;
  const auto original = quadFacingViewer();
  const auto vertices = unweldTriangles(original, indices);
  ASSERT_EQ(vertices.size(), 6u);
  ASSERT_EQ(indices, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5}));
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(vertices[i].position, original[kQuadIndices[i]].position);
}

TEST(MeshProcessingUnweld, DropsIncompleteAndOutOfRangeTriangles) {
  std::vector<std::uint32_t> indices{0, 1, 2, 0, 1, 7, 3, 2};
  const auto vertices = unweldTriangles(quadFacingViewer(), indices);
  EXPECT_EQ(vertices.size(), 3u);
  EXPECT_EQ(indices, (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(MeshProcessingTopology, StripFollowsTheGltfWinding) {
  const std::vector<std::uint32_t> strip{0, 1, 2, 3, 4};
  // glTF 2.0: triangle i = {v_i, v_(i+(1+i%2)), v_(i+(2-i%2))}.
  EXPECT_EQ(triangleStripToList(strip), (std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4}));
}

TEST(MeshProcessingTopology, StripSkipsDegenerateJoins) {
  // Two strips joined by repeating 3 and 4: the joining triangles draw nothing and are dropped.
  const std::vector<std::uint32_t> strip{0, 1, 2, 3, 3, 4, 4, 5, 6, 7};
  const auto list = triangleStripToList(strip);
  ASSERT_EQ(list.size() % 3, 0u);
  for (std::size_t i = 0; i < list.size(); i += 3) {
    EXPECT_NE(list[i], list[i + 1]);
    EXPECT_NE(list[i + 1], list[i + 2]);
    EXPECT_NE(list[i], list[i + 2]);
  }
  EXPECT_EQ(list.size(), 4u * 3u);  // 0-1-2, 1-3-2, then 4-5-6 and 5-7-6 after the join
  EXPECT_EQ((std::vector<std::uint32_t>(list.begin() + 6, list.end())),
            (std::vector<std::uint32_t>{4, 5, 6, 5, 7, 6}));
}

TEST(MeshProcessingTopology, FanFollowsTheGltfWinding) {
  const std::vector<std::uint32_t> fan{0, 1, 2, 3, 4};
  // glTF 2.0: triangle i = {v_(i+1), v_(i+2), v_0}.
  EXPECT_EQ(triangleFanToList(fan), (std::vector<std::uint32_t>{1, 2, 0, 2, 3, 0, 3, 4, 0}));
  EXPECT_EQ(triangleFanToList(std::vector<std::uint32_t>{0, 1, 1, 2}), (std::vector<std::uint32_t>{1, 2, 0}));
}

TEST(MeshProcessingTopology, ShortInputsGiveNothing) {
  EXPECT_TRUE(triangleStripToList(std::vector<std::uint32_t>{}).empty());
  EXPECT_TRUE(triangleStripToList(std::vector<std::uint32_t>{0, 1}).empty());
  EXPECT_TRUE(triangleFanToList(std::vector<std::uint32_t>{0, 1}).empty());
}

TEST(MeshProcessingTopology, StripTrianglesAllFaceTheSameWay) {
  // A zig-zag strip over a flat grid; every produced triangle must face +Z like the first.
  std::vector<glm::vec3> positions;
  for (int i = 0; i < 8; ++i) positions.push_back({static_cast<float>(i / 2), (i % 2) ? 0.0f : 1.0f, 0.0f});
  std::vector<std::uint32_t> strip(8);
  for (std::uint32_t i = 0; i < 8; ++i) strip[i] = i;
  const auto list = triangleStripToList(strip);
  for (std::size_t i = 0; i < list.size(); i += 3) {
    const glm::vec3 normal = glm::cross(positions[list[i + 1]] - positions[list[i]],
                                        positions[list[i + 2]] - positions[list[i]]);
    EXPECT_GT(normal.z, 0.0f) << "triangle " << i / 3;  // the first is counter-clockwise seen from +Z
  }
}

TEST(MeshProcessingBounds, CoverAllPositions) {
  const auto bounds = computeBounds(quadFacingViewer());
  ASSERT_TRUE(bounds.valid());
  EXPECT_EQ(bounds.minimum, glm::vec3(-1, -1, 0));
  EXPECT_EQ(bounds.maximum, glm::vec3(1, 1, 0));
  EXPECT_FALSE(computeBounds(std::vector<Vertex>{}).valid());
}

}  // namespace
}  // namespace salamander::scene
