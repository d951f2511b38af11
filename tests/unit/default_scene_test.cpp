#include "scene/default_scene.h"

#include <cmath>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "scene/mesh_processing.h"

namespace salamander::scene {
namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Per-vertex invariants every generated mesh keeps, and index ranges per primitive.
void expectWellFormedGeometry(const CpuScene& scene) {
  for (std::size_t i = 0; i < scene.vertices.size(); ++i) {
    const Vertex& vertex = scene.vertices[i];
    ASSERT_TRUE(finite(vertex.position) && finite(vertex.normal) && finite(glm::vec3(vertex.tangent)) &&
                std::isfinite(vertex.uv0x) && std::isfinite(vertex.uv0y))
        << "vertex " << i;
    ASSERT_NEAR(glm::length(vertex.normal), 1.0f, 1e-5f) << "vertex " << i;
    ASSERT_NEAR(glm::length(glm::vec3(vertex.tangent)), 1.0f, 1e-5f) << "vertex " << i;
    ASSERT_NEAR(glm::dot(glm::vec3(vertex.tangent), vertex.normal), 0.0f, 1e-5f) << "vertex " << i;
    ASSERT_TRUE(vertex.tangent.w == 1.0f || vertex.tangent.w == -1.0f) << "vertex " << i;
  }
  for (const Mesh& mesh : scene.meshes) {
    for (const Primitive& primitive : mesh.primitives) {
      ASSERT_EQ(primitive.indexCount % 3, 0u);
      ASSERT_LE(primitive.firstIndex + primitive.indexCount, scene.indices.size());
      ASSERT_LE(primitive.vertexOffset + primitive.vertexCount, scene.vertices.size());
      for (std::uint32_t i = 0; i < primitive.indexCount; ++i) {
        ASSERT_LT(scene.indices[primitive.firstIndex + i], primitive.vertexCount) << mesh.name;
      }
      ASSERT_GE(primitive.material, 0);
      ASSERT_LT(primitive.material, static_cast<int>(scene.materials.size()));
    }
  }
  for (const MeshInstance& instance : scene.instances) {
    ASSERT_GE(instance.mesh, 0);
    ASSERT_LT(instance.mesh, static_cast<int>(scene.meshes.size()));
    ASSERT_GE(instance.node, 0);
    ASSERT_LT(instance.node, static_cast<int>(scene.nodes.size()));
    EXPECT_EQ(scene.nodes[static_cast<std::size_t>(instance.node)].mesh, instance.mesh);
    EXPECT_FALSE(instance.mirrored);
  }
  std::string problem;
  EXPECT_TRUE(validateScene(scene, &problem)) << problem;
}

// Every triangle must wind counter-clockwise seen from outside: its geometric normal agrees with the
// vertex normals.
void expectOutwardWinding(const CpuScene& scene) {
  for (const Mesh& mesh : scene.meshes) {
    for (const Primitive& primitive : mesh.primitives) {
      for (std::uint32_t i = 0; i < primitive.indexCount; i += 3) {
        const Vertex* v = scene.vertices.data() + primitive.vertexOffset;
        const std::uint32_t* index = scene.indices.data() + primitive.firstIndex + i;
        const glm::vec3 face = glm::cross(v[index[1]].position - v[index[0]].position,
                                          v[index[2]].position - v[index[0]].position);
        ASSERT_GT(glm::length(face), 0.0f) << mesh.name << " triangle " << i / 3 << " is degenerate";
        const glm::vec3 averageNormal = v[index[0]].normal + v[index[1]].normal + v[index[2]].normal;
        ASSERT_GT(glm::dot(face, averageNormal), 0.0f) << mesh.name << " triangle " << i / 3;
      }
    }
  }
}

TEST(DefaultScenePrimitives, SphereIsWellFormed) {
  CpuScene scene;
  scene.materials.push_back(Material{});
  const int mesh = addSphereMesh(scene, 0, 0.5f, 16, 8);
  addInstance(scene, mesh, glm::mat4{1.0f}, "sphere");
  expectWellFormedGeometry(scene);
  expectOutwardWinding(scene);
  // 16 quads per ring, minus the poles' degenerate halves.
  EXPECT_EQ(scene.triangleCount(), 16u * 8u * 2u - 2u * 16u);
  for (const Vertex& vertex : scene.vertices) {
    EXPECT_NEAR(glm::length(vertex.position), 0.5f, 1e-5f);
    EXPECT_NEAR(glm::distance(vertex.position / 0.5f, vertex.normal), 0.0f, 1e-5f);
    EXPECT_GE(vertex.uv0x, 0.0f);
    EXPECT_LE(vertex.uv0x, 1.0f);
  }
  EXPECT_NEAR(scene.bounds.minimum.y, -0.5f, 1e-5f);
  EXPECT_NEAR(scene.bounds.maximum.x, 0.5f, 1e-5f);
}

TEST(DefaultScenePrimitives, SphereTangentsAgreeWithGenerateTangents) {
  CpuScene scene;
  addSphereMesh(scene, -1, 1.0f, 24, 12);
  std::vector<Vertex> regenerated = scene.vertices;
  generateTangents(regenerated, scene.indices);
  for (std::size_t i = 0; i < regenerated.size(); ++i) {
    EXPECT_EQ(regenerated[i].tangent.w, scene.vertices[i].tangent.w);
    EXPECT_GT(glm::dot(glm::vec3(regenerated[i].tangent), glm::vec3(scene.vertices[i].tangent)), 0.99f);
  }
}

TEST(DefaultScenePrimitives, BoxHasPerFaceNormals) {
  CpuScene scene;
  scene.materials.push_back(Material{});
  const int mesh = addBoxMesh(scene, 0, {1.0f, 2.0f, 3.0f});
  addInstance(scene, mesh, glm::mat4{1.0f}, "box");
  expectWellFormedGeometry(scene);
  expectOutwardWinding(scene);
  EXPECT_EQ(scene.vertices.size(), 24u);
  EXPECT_EQ(scene.indices.size(), 36u);
  std::map<std::string, int> normals;
  for (const Vertex& vertex : scene.vertices) {
    EXPECT_NEAR(std::abs(glm::dot(vertex.position, vertex.normal)),
                std::abs(glm::dot(glm::vec3(1, 2, 3), vertex.normal)), 1e-6f);  // on the face it claims
    ++normals[std::to_string(vertex.normal.x) + "," + std::to_string(vertex.normal.y) + "," +
              std::to_string(vertex.normal.z)];
  }
  EXPECT_EQ(normals.size(), 6u);
  for (const auto& [normal, count] : normals) EXPECT_EQ(count, 4) << normal;
  // The analytic tangents are what generateTangents derives from the UVs.
  std::vector<Vertex> regenerated = scene.vertices;
  generateTangents(regenerated, scene.indices);
  for (std::size_t i = 0; i < regenerated.size(); ++i) {
    EXPECT_GT(glm::dot(glm::vec4(regenerated[i].tangent), scene.vertices[i].tangent), 1.99f) << i;
  }
}

TEST(DefaultScenePrimitives, PlaneFacesUpWithStandardTangents) {
  CpuScene scene;
  scene.materials.push_back(Material{});
  addInstance(scene, addPlaneMesh(scene, 0, 5.0f, 2.0f), glm::mat4{1.0f}, "plane");
  expectWellFormedGeometry(scene);
  expectOutwardWinding(scene);
  std::vector<Vertex> regenerated = scene.vertices;
  generateTangents(regenerated, scene.indices);
  for (std::size_t i = 0; i < regenerated.size(); ++i) {
    EXPECT_GT(glm::dot(glm::vec4(regenerated[i].tangent), scene.vertices[i].tangent), 1.99f) << i;
  }
  EXPECT_EQ(scene.bounds.minimum, glm::vec3(-5, 0, -5));
  EXPECT_EQ(scene.bounds.maximum, glm::vec3(5, 0, 5));
}

TEST(DefaultScene, HasTheGridFloorCastersLightsAndCamera) {
  const CpuScene scene = makeDefaultScene();
  expectWellFormedGeometry(scene);
  expectOutwardWinding(scene);
  int spheres = 0;
  for (const MeshInstance& instance : scene.instances) {
    if (scene.meshes[static_cast<std::size_t>(instance.mesh)].name.starts_with("sphere")) ++spheres;
  }
  EXPECT_EQ(spheres, 49);
  EXPECT_GE(scene.instances.size(), 49u + 1u + 3u);  // spheres, floor, at least three casters
  EXPECT_GE(scene.materials.size(), 49u + 2u);
  ASSERT_EQ(scene.cameras.size(), 1u);
  EXPECT_EQ(scene.cameras[0].name, "Default");

  int suns = 0, points = 0;
  for (const Light& light : scene.lights) {
    EXPECT_TRUE(finite(light.position) && finite(light.color) && std::isfinite(light.intensity));
    if (light.type == LightType::Directional) {
      ++suns;
      EXPECT_NEAR(glm::length(light.direction), 1.0f, 1e-5f);
      EXPECT_LT(light.direction.y, -0.5f);  // shines downwards from ~40 degrees elevation
      EXPECT_NEAR(std::asin(-light.direction.y), glm::radians(40.0f), 1e-4f);
    } else if (light.type == LightType::Point) {
      ++points;
      EXPECT_GE(light.intensity, 20.0f);
      EXPECT_LE(light.intensity, 60.0f);
      EXPECT_EQ(light.range, 8.0f);
    }
  }
  EXPECT_EQ(suns, 1);
  EXPECT_GE(points, 4);
  EXPECT_LE(points, 6);

  // The floor is ~30 x 30 m at y = 0; the top of the grid is 7 m up.
  EXPECT_NEAR(scene.bounds.minimum.y, 0.0f, 1e-5f);
  EXPECT_NEAR(scene.bounds.minimum.x, -15.0f, 1e-4f);
  EXPECT_NEAR(scene.bounds.maximum.z, 15.0f, 1e-4f);
  EXPECT_NEAR(scene.bounds.maximum.y, 7.0f, 1e-4f);
}

TEST(DefaultScene, SphereGridSweepsRoughnessAcrossAndMetallicUp) {
  const CpuScene scene = makeDefaultScene();
  int checked = 0;
  for (const MeshInstance& instance : scene.instances) {
    const Mesh& mesh = scene.meshes[static_cast<std::size_t>(instance.mesh)];
    if (!mesh.name.starts_with("sphere")) continue;
    const Material& material = scene.materials[static_cast<std::size_t>(mesh.primitives[0].material)];
    const glm::vec3 centre{instance.world[3]};
    const float column = centre.x + 3.0f;  // x = column - 3, spacing 1
    const float row = centre.y - 0.6f;     // y = 0.6 + row
    EXPECT_NEAR(material.roughnessFactor, column / 6.0f, 1e-5f) << mesh.name;
    EXPECT_NEAR(material.metallicFactor, row / 6.0f, 1e-5f) << mesh.name;
    EXPECT_NEAR(centre.z, 0.0f, 1e-6f);
    EXPECT_GT(centre.y - 0.4f, 0.1f) << "lowest row must float above the floor";
    EXPECT_NEAR(mesh.primitives[0].bounds.maximum.x - mesh.primitives[0].bounds.minimum.x, 0.8f, 1e-4f);
    ++checked;
  }
  EXPECT_EQ(checked, 49);
}

TEST(DefaultScene, CameraFramesTheGridFromTheFrontLeftAbove) {
  const CpuScene scene = makeDefaultScene();
  const Camera& camera = scene.cameras.at(0);
  const glm::vec3 eye{camera.world[3]};
  const glm::vec3 forward = -glm::normalize(glm::vec3(camera.world[2]));
  EXPECT_LT(eye.x, 0.0f);
  EXPECT_GT(eye.z, 0.0f);
  EXPECT_GT(eye.y, 3.5f);
  const glm::vec3 toGridCentre = glm::normalize(glm::vec3{0.0f, 3.6f, 0.0f} - eye);
  EXPECT_GT(glm::dot(forward, toGridCentre), 0.99f);
  // Every sphere centre lies inside the vertical field of view (assuming at least a square viewport).
  for (const MeshInstance& instance : scene.instances) {
    if (!scene.meshes[static_cast<std::size_t>(instance.mesh)].name.starts_with("sphere")) continue;
    const glm::vec3 view = glm::vec3(glm::inverse(camera.world) * instance.world[3]);
    ASSERT_LT(view.z, 0.0f);
    EXPECT_LT(std::abs(view.y / view.z), std::tan(camera.yfov * 0.5f));
    EXPECT_LT(std::abs(view.x / view.z), std::tan(camera.yfov * 0.5f));
  }
}

TEST(DefaultScene, FurnaceSceneIsTwoRowsOfWhiteSpheresAndNothingElse) {
  const CpuScene scene = makeFurnaceScene(6);
  expectWellFormedGeometry(scene);
  EXPECT_EQ(scene.instances.size(), 12u);
  EXPECT_TRUE(scene.lights.empty());
  ASSERT_EQ(scene.cameras.size(), 1u);
  int metals = 0;
  for (const MeshInstance& instance : scene.instances) {
    const Mesh& mesh = scene.meshes[static_cast<std::size_t>(instance.mesh)];
    const Material& material = scene.materials[static_cast<std::size_t>(mesh.primitives[0].material)];
    EXPECT_EQ(material.baseColorFactor, glm::vec4(1.0f));
    EXPECT_TRUE(material.metallicFactor == 0.0f || material.metallicFactor == 1.0f);
    metals += material.metallicFactor == 1.0f ? 1 : 0;
    const float column = instance.world[3].x + 2.5f;
    EXPECT_NEAR(material.roughnessFactor, column / 5.0f, 1e-5f);
    EXPECT_EQ(material.metallicFactor, instance.world[3].y);  // metals on top
  }
  EXPECT_EQ(metals, 6);
  // The camera sees every sphere, even in a square viewport.
  const Camera& camera = scene.cameras[0];
  for (const MeshInstance& instance : scene.instances) {
    const glm::vec3 view = glm::vec3(glm::inverse(camera.world) * instance.world[3]);
    ASSERT_LT(view.z, 0.0f);
    EXPECT_LT((std::abs(view.x) + 0.4f) / -view.z, std::tan(camera.yfov * 0.5f));
  }
}

TEST(DefaultScene, PlaneSceneHasOnlyThePlaneAndOptionalOccluder) {
  const CpuScene bare = makePlaneScene({0.5f, 0.25f, 0.125f}, false);
  expectWellFormedGeometry(bare);
  EXPECT_EQ(bare.instances.size(), 1u);
  EXPECT_TRUE(bare.lights.empty());
  ASSERT_EQ(bare.materials.size(), 1u);
  EXPECT_EQ(bare.materials[0].baseColorFactor, glm::vec4(0.5f, 0.25f, 0.125f, 1.0f));
  EXPECT_EQ(bare.materials[0].roughnessFactor, 1.0f);
  EXPECT_EQ(bare.materials[0].metallicFactor, 0.0f);
  EXPECT_EQ(bare.bounds.minimum, glm::vec3(-50, 0, -50));
  EXPECT_EQ(bare.bounds.maximum, glm::vec3(50, 0, 50));
  for (const Vertex& vertex : bare.vertices) EXPECT_EQ(vertex.normal, glm::vec3(0, 1, 0));

  const CpuScene occluded = makePlaneScene({0.5f, 0.5f, 0.5f}, true);
  expectWellFormedGeometry(occluded);
  EXPECT_EQ(occluded.instances.size(), 2u);
  EXPECT_TRUE(occluded.lights.empty());
  EXPECT_NEAR(occluded.bounds.maximum.y, 4.0f, 1e-5f);
  ASSERT_EQ(occluded.cameras.size(), 1u);
  const glm::vec3 forward = -glm::vec3(occluded.cameras[0].world[2]);
  EXPECT_LT(forward.y, -0.5f);  // looks down at the plane
}

}  // namespace
}  // namespace salamander::scene
