// Internals of the glTF loader: skin influences, morph targets and skins (gltf_deformation.cpp, issue 14).
// The checks it makes are listed at the top of the .cpp.
#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "scene/gltf_internal.h"

namespace salamander::scene::gltf {

// Reads one vertex attribute by name (from Draco data where the primitive is compressed, else its
// accessor); `present` tells whether the primitive has it.
struct StreamReader {
  const tinygltf::Model& model;
  std::function<Status(const char* name, AttributeStream& out, bool& present)> read;
};

// What one primitive deforms with, per vertex of its attribute streams.
struct PrimitiveDeformation {
  std::uint32_t influenceSets = 0;
  std::vector<SkinInfluence> influences;  // vertex v's set s at [v * influenceSets + s]
  std::uint32_t morphTargetCount = 0;
  std::vector<MorphDelta> deltas;  // target t of vertex v at [t * vertexCount + v]

  // The vertices were rebuilt as new vertex k = old vertex order[k] (unwelding): the same for this data.
  void reorder(std::size_t oldVertexCount, std::span<const std::uint32_t> order);
};

Result<PrimitiveDeformation> readPrimitiveDeformation(const tinygltf::Primitive& primitive, std::size_t vertexCount,
                                                      const StreamReader& readStream, const std::string& what,
                                                      Warnings& warnings);

// Appends the data to the scene's arrays and sets the primitive's offsets, joint boxes (from `vertices`,
// the primitive's final vertices) and morph displacement boxes.
void appendDeformation(PrimitiveDeformation&& deformation, std::span<const Vertex> vertices, CpuScene& scene,
                       Primitive& primitive);

// model.skins -> scene.skins (before loadNodes, which pairs them with meshes).
Status loadSkins(const tinygltf::Model& model, CpuScene& scene);

// Fails when a primitive of `mesh` names a joint at or above the joint count of `skin`.
Status checkSkinnedMesh(const CpuScene& scene, int skin, int mesh, const std::string& what);

}  // namespace salamander::scene::gltf
