// Geometry utilities shared by the glTF loader and the default-scene generator. Pure CPU, no Vulkan.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "scene/cpu_scene.h"

namespace salamander::scene {

// Replaces normals by face normals. The triangles must not share vertices (call unweldTriangles first).
void computeFlatNormals(std::span<Vertex> vertices, std::span<const std::uint32_t> indices);

// Makes every triangle own its three vertices: returns new vertices; `indices` becomes 0,1,2,...
std::vector<Vertex> unweldTriangles(std::span<const Vertex> vertices, std::vector<std::uint32_t>& indices);

// Generates per-vertex tangents (xyz + handedness in w) for an indexed triangle list with normals and
// texture coordinates, with results compatible with MikkTSpace (the glTF reference): per-triangle tangent
// frames accumulated per vertex with angle weights, orthogonalised against the normal, handedness from the
// bitangent's sign. Degenerate UVs fall back to an arbitrary tangent perpendicular to the normal.
// `texCoord` selects the UV set the tangents follow (0: uv0, 1: uv1): the one the normal texture uses.
void generateTangents(std::span<Vertex> vertices, std::span<const std::uint32_t> indices, int texCoord = 0);

// Converts TRIANGLE_STRIP / TRIANGLE_FAN index sequences to a triangle list (glTF winding rules).
std::vector<std::uint32_t> triangleStripToList(std::span<const std::uint32_t> strip);
std::vector<std::uint32_t> triangleFanToList(std::span<const std::uint32_t> fan);

Bounds computeBounds(std::span<const Vertex> vertices);

}  // namespace salamander::scene
