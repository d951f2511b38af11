// The built-in default scene, generated in code with no files: a floor, a 7x7 grid of spheres sweeping
// roughness (columns, 0..1 left to right) and metallic (rows, 0..1 bottom to top), boxes and columns that
// cast shadows, coloured point lights and a sun. Also small analytic test scenes used by the GPU tests.
#pragma once

#include "scene/cpu_scene.h"

namespace salamander::scene {

CpuScene makeDefaultScene();

// Spheres of albedo 1 (roughness 0..1 across, metallic 0 in the bottom row and 1 in the top row), nothing
// else: the white-furnace test scene.
CpuScene makeFurnaceScene(int columns = 6);

// A single large plane (y = 0, facing +Y, albedo given, roughness 1, metallic 0) and optionally a box
// floating above its centre to cast a shadow: the analytic lighting test scene.
CpuScene makePlaneScene(glm::vec3 albedo, bool withOccluder);

// Appends a UV sphere / box / plane mesh (one primitive, given material) and returns the mesh index.
int addSphereMesh(CpuScene& scene, int material, float radius, int segments, int rings);
int addBoxMesh(CpuScene& scene, int material, glm::vec3 halfExtent);
int addPlaneMesh(CpuScene& scene, int material, float halfSize, float uvScale);
// Places a mesh at a world transform (also adds a node) and updates scene bounds.
void addInstance(CpuScene& scene, int mesh, const glm::mat4& world, const std::string& name);

}  // namespace salamander::scene
