// The built-in scenes. Units: metres, Y up; lights in KHR_lights_punctual units (lux for the sun,
// candela for point lights).
//
// Light levels are chosen for an exposure of about EV100 = 2 (exposure = 1 / (1.2 * 2^EV100) ~ 0.2), not
// for a physically real day (a real sun gives ~100000 lux): the sun gives 10 lux, the procedural sky
// (zenith radiance ~1) about 3 lux more, and each 20..60 cd point light 2..15 lux at the spheres, so that
// the coloured lights read clearly against the sunlight. A white diffuse surface facing the sun then
// reflects ~ 0.8 * 13 / pi ~ 3.3 cd/m^2, which lands around 0.7 after exposure, before tone mapping.
#include "scene/default_scene.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

namespace salamander::scene {
namespace {

constexpr int kSphereSegments = 64;
constexpr int kSphereRings = 32;

int addMaterial(CpuScene& scene, std::string name, glm::vec3 baseColor, float metallic, float roughness) {
  Material material;
  material.name = std::move(name);
  material.baseColorFactor = glm::vec4{baseColor, 1.0f};
  material.metallicFactor = metallic;
  material.roughnessFactor = roughness;
  scene.materials.push_back(std::move(material));
  return static_cast<int>(scene.materials.size()) - 1;
}

// Camera-to-world for a camera at `eye` looking at `target` (the camera looks down its local -Z).
glm::mat4 lookAtWorld(const glm::vec3& eye, const glm::vec3& target) {
  const glm::vec3 forward = glm::normalize(target - eye);
  const glm::vec3 up = std::abs(forward.y) > 0.999f ? glm::vec3{0.0f, 0.0f, -1.0f} : glm::vec3{0.0f, 1.0f, 0.0f};
  return glm::inverse(glm::lookAt(eye, target, up));
}

void addCamera(CpuScene& scene, std::string name, const glm::vec3& eye, const glm::vec3& target, float yfov) {
  Camera camera;
  camera.name = name;
  camera.yfov = yfov;
  camera.world = lookAtWorld(eye, target);
  scene.cameras.push_back(camera);
  Node node;
  node.name = std::move(name);
  node.local = camera.world;
  node.world = camera.world;
  node.camera = static_cast<int>(scene.cameras.size()) - 1;
  scene.nodes.push_back(std::move(node));
  scene.rootNodes.push_back(static_cast<int>(scene.nodes.size()) - 1);
}

// Adds the light and a node carrying it, oriented as glTF would have it (shining down the local -Z).
void addLight(CpuScene& scene, Light light) {
  Node node;
  node.name = light.name;
  node.local = light.type == LightType::Point ? glm::translate(glm::mat4{1.0f}, light.position)
                                              : lookAtWorld(light.position, light.position + light.direction);
  node.world = node.local;
  scene.lights.push_back(std::move(light));
  node.light = static_cast<int>(scene.lights.size()) - 1;
  scene.nodes.push_back(std::move(node));
  scene.rootNodes.push_back(static_cast<int>(scene.nodes.size()) - 1);
}

Light pointLight(std::string name, glm::vec3 position, glm::vec3 color, float candela) {
  Light light;
  light.name = std::move(name);
  light.type = LightType::Point;
  light.position = position;
  light.color = color;
  light.intensity = candela;
  light.range = 8.0f;
  return light;
}

glm::mat4 translation(const glm::vec3& offset) { return glm::translate(glm::mat4{1.0f}, offset); }

// A box resting on the floor (y = 0) at (x, z), turned by yawDegrees about +Y.
void addBoxOnFloor(CpuScene& scene, const std::string& name, int material, glm::vec3 halfExtent, float x, float z,
                   float yawDegrees) {
  const int mesh = addBoxMesh(scene, material, halfExtent);
  scene.meshes.back().name = name;
  const glm::mat4 world = glm::rotate(translation({x, halfExtent.y, z}), glm::radians(yawDegrees),
                                      glm::vec3{0.0f, 1.0f, 0.0f});
  addInstance(scene, mesh, world, name);
}

}  // namespace

// The 7x7 grid stands in the plane z = 0 facing +Z: column c (x = c - 3) has roughness c / 6, row r
// (centre y = 0.6 + r) has metallic r / 6, so the bottom spheres float 0.2 m above the floor and cast
// contact-close shadows. Roughness 0 is kept here; the shader clamps its minimum.
CpuScene makeDefaultScene() {
  CpuScene scene;
  scene.name = "Default";
  constexpr int kGrid = 7;
  constexpr float kRadius = 0.4f;
  constexpr float kSpacing = 1.0f;
  constexpr float kLowestCentre = 0.6f;
  const glm::vec3 gold{1.0f, 0.78f, 0.34f};  // one colour for all: the sweep shows metallic, not hue

  const int floorMaterial = addMaterial(scene, "floor", glm::vec3{0.8f}, 0.0f, 0.8f);
  addInstance(scene, addPlaneMesh(scene, floorMaterial, 15.0f, 15.0f), glm::mat4{1.0f}, "floor");
  scene.meshes.back().name = "floor";

  for (int row = 0; row < kGrid; ++row) {
    for (int column = 0; column < kGrid; ++column) {
      const float metallic = static_cast<float>(row) / (kGrid - 1);
      const float roughness = static_cast<float>(column) / (kGrid - 1);
      const std::string name = fmt::format("sphere row {} column {}", row, column);
      const int material = addMaterial(scene, fmt::format("sphere metallic {:.2f} roughness {:.2f}", metallic, roughness),
                                       gold, metallic, roughness);
      const int mesh = addSphereMesh(scene, material, kRadius, kSphereSegments, kSphereRings);
      scene.meshes.back().name = name;
      const glm::vec3 centre{(static_cast<float>(column) - (kGrid - 1) * 0.5f) * kSpacing,
                             kLowestCentre + static_cast<float>(row) * kSpacing, 0.0f};
      addInstance(scene, mesh, translation(centre), name);
    }
  }

  // Shadow casters around the grid: two columns at its sides, a cube and a long low block in front, and
  // a slender pillar whose shadow falls across that block.
  const int stone = addMaterial(scene, "stone", glm::vec3{0.6f, 0.6f, 0.58f}, 0.0f, 0.9f);
  const int blue = addMaterial(scene, "painted blue", glm::vec3{0.25f, 0.35f, 0.6f}, 0.0f, 0.4f);
  const int terracotta = addMaterial(scene, "terracotta", glm::vec3{0.7f, 0.32f, 0.2f}, 0.0f, 0.7f);
  const int white = addMaterial(scene, "white", glm::vec3{0.9f, 0.9f, 0.88f}, 0.0f, 0.5f);
  addBoxOnFloor(scene, "column right", stone, {0.4f, 2.0f, 0.4f}, 4.8f, 0.5f, 0.0f);
  addBoxOnFloor(scene, "column left", stone, {0.35f, 1.5f, 0.35f}, -4.8f, -0.5f, 0.0f);
  addBoxOnFloor(scene, "cube", blue, {0.5f, 0.5f, 0.5f}, -3.0f, 3.0f, 30.0f);
  addBoxOnFloor(scene, "block", terracotta, {0.9f, 0.3f, 0.6f}, 2.0f, 2.6f, -10.0f);
  addBoxOnFloor(scene, "pillar", white, {0.2f, 1.6f, 0.2f}, 3.6f, 3.6f, 0.0f);

  // The sun, from the front right at 40 degrees elevation (35 degrees azimuth from +Z towards +X): it
  // lights the grid's faces and throws the casters' shadows back and to the left across the floor.
  const float elevation = glm::radians(40.0f);
  const float azimuth = glm::radians(35.0f);
  const glm::vec3 towardsSun{std::sin(azimuth) * std::cos(elevation), std::sin(elevation),
                             std::cos(azimuth) * std::cos(elevation)};
  Light sun;
  sun.name = "Sun";
  sun.type = LightType::Directional;
  sun.color = glm::vec3{1.0f, 0.96f, 0.9f};
  sun.intensity = 10.0f;  // lux, see the top of this file
  sun.position = towardsSun * 20.0f;  // only orients the node; a directional light has no position
  sun.direction = -towardsSun;
  addLight(scene, sun);

  addLight(scene, pointLight("orange light", {-4.0f, 1.5f, 2.0f}, {1.0f, 0.6f, 0.25f}, 40.0f));
  addLight(scene, pointLight("cyan light", {4.0f, 1.5f, 2.0f}, {0.3f, 0.7f, 1.0f}, 40.0f));
  addLight(scene, pointLight("top light", {0.0f, 7.5f, 2.5f}, {1.0f, 0.9f, 0.8f}, 60.0f));
  addLight(scene, pointLight("magenta light", {-2.0f, 4.0f, 2.5f}, {1.0f, 0.35f, 0.7f}, 25.0f));
  addLight(scene, pointLight("green light", {2.0f, 4.0f, 2.5f}, {0.45f, 1.0f, 0.45f}, 25.0f));

  // From the front left and a little above the grid's middle; 45 degrees fits the grid and some floor.
  addCamera(scene, "Default", {-6.0f, 4.5f, 9.5f}, {0.0f, 3.4f, 0.0f}, glm::radians(45.0f));
  return scene;
}

// Two rows (metallic 0 at y = 0, metallic 1 at y = 1) of `columns` albedo-1 spheres, roughness 0..1 across.
// Radius 0.4, spacing 1; the camera sits on +Z far enough to fit the row width even in a square viewport.
CpuScene makeFurnaceScene(int columns) {
  CpuScene scene;
  scene.name = "Furnace";
  columns = std::max(columns, 1);
  constexpr float kRadius = 0.4f;
  for (int row = 0; row < 2; ++row) {
    for (int column = 0; column < columns; ++column) {
      const float roughness = columns == 1 ? 0.5f : static_cast<float>(column) / static_cast<float>(columns - 1);
      const float metallic = static_cast<float>(row);
      const std::string name = fmt::format("furnace row {} column {}", row, column);
      const int material = addMaterial(scene, name, glm::vec3{1.0f}, metallic, roughness);
      const int mesh = addSphereMesh(scene, material, kRadius, kSphereSegments, kSphereRings);
      scene.meshes.back().name = name;
      const glm::vec3 centre{static_cast<float>(column) - static_cast<float>(columns - 1) * 0.5f,
                             static_cast<float>(row), 0.0f};
      addInstance(scene, mesh, translation(centre), name);
    }
  }
  const float yfov = glm::radians(45.0f);
  const float halfWidth = static_cast<float>(columns) * 0.5f + 0.2f;
  const float distance = std::max(halfWidth, 1.5f) / std::tan(yfov * 0.5f) + kRadius;
  addCamera(scene, "Furnace", {0.0f, 0.5f, distance}, {0.0f, 0.5f, 0.0f}, yfov);
  return scene;
}

// The plane is 100 x 100 m (halfSize 50) so that its edges never enter a lighting test's view. The
// occluder is a 2 m cube centred 3 m above the origin (its underside at y = 2): a light straight above
// casts a 2 x 2 m square shadow centred on the origin. Materials: 0 = plane, 1 = occluder.
CpuScene makePlaneScene(glm::vec3 albedo, bool withOccluder) {
  CpuScene scene;
  scene.name = "Plane";
  const int planeMaterial = addMaterial(scene, "plane", albedo, 0.0f, 1.0f);
  addInstance(scene, addPlaneMesh(scene, planeMaterial, 50.0f, 50.0f), glm::mat4{1.0f}, "plane");
  if (withOccluder) {
    const int occluderMaterial = addMaterial(scene, "occluder", glm::vec3{0.5f}, 0.0f, 1.0f);
    addInstance(scene, addBoxMesh(scene, occluderMaterial, glm::vec3{1.0f}), translation({0.0f, 3.0f, 0.0f}),
                "occluder");
  }
  // Looking down at the origin from 45 degrees (8 m up, 8 m back).
  addCamera(scene, "Plane", {0.0f, 8.0f, 8.0f}, {0.0f, 0.0f, 0.0f}, glm::radians(45.0f));
  return scene;
}

}  // namespace salamander::scene
