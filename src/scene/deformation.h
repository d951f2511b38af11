// Skins and morph targets on the CPU (issue 14), no Vulkan: what the GPU skinning pass needs each frame
// (every skin's joint matrices, every morphed instance's weights, in one layout fixed at upload) and
// conservative world boxes of the deformed instances for culling and shadow fitting.
//
// Joint matrices: jointMatrix[j] = world(joint j) * inverseBindMatrix[j]; a skinned vertex is
//   placement * instanceTransform * sum_k weight_k * jointMatrix[joint_k] * (base + sum_t w_t * delta_t),
// normals and tangents by the inverse transpose of the same blended matrix (tangents: its upper 3x3).
// Morph weights of an instance: those an active animation's weights channel gives its node, else the node's
// (MeshInstance::morphWeights), else the mesh's defaults.
// Bounds: a skinned primitive's box is the union over its joints of the joint's box (Primitive::jointBounds,
// widened by the morph displacement box) carried by that joint's matrix: every skinned vertex is a convex
// combination of points inside those boxes, so it lies inside their union's box. A morphed vertex moves at
// most sum_t w_t * delta_t, bounded per axis by the targets' displacement boxes (Primitive::morphDeltaBounds).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "scene/cpu_scene.h"

namespace salamander::scene {

// Where each deformed instance's inputs are in the per-frame arrays. Fixed for a scene (made once, at upload).
struct DeformationLayout {
  std::vector<std::uint32_t> deformedInstances;     // indices into CpuScene::instances, ascending
  std::vector<std::uint32_t> skinJointOffsets;      // per skin: its first matrix in DeformationFrame::jointMatrices
  std::uint32_t jointMatrixCount = 0;
  std::vector<std::int32_t> instanceWeightOffsets;  // per instance: its first weight, -1 when its mesh has no targets
  std::uint32_t weightCount = 0;
  [[nodiscard]] bool empty() const { return deformedInstances.empty(); }
};

// One frame's deformation inputs.
struct DeformationFrame {
  std::vector<glm::mat4> jointMatrices;
  std::vector<glm::mat4> jointNormalMatrices;  // transpose(inverse(jointMatrices[j])), for the normals
  std::vector<float> weights;
};

// Whether the instance is skinned or its mesh has morph targets (what MeshInstance::deformed caches).
[[nodiscard]] bool isDeformed(const CpuScene& scene, const MeshInstance& instance);

// Lays out the inputs of the deformed instances (isDeformed).
[[nodiscard]] DeformationLayout layoutDeformation(const CpuScene& scene);

// The weights an instance is morphed with (see the top of this file). `animatedWeights`: per node, as
// SceneAnimator::weights() gives them (may be empty: no animation).
[[nodiscard]] std::span<const float> instanceMorphWeights(const CpuScene& scene, const MeshInstance& instance,
                                                          std::span<const NodeWeights> animatedWeights);

// Fills `frame` for the scene's current node worlds and weights.
void poseDeformation(const CpuScene& scene, const DeformationLayout& layout,
                     std::span<const NodeWeights> animatedWeights, DeformationFrame& frame);

// Sets deformedBounds of every deformed instance from `frame` (instances of one node share the work: the
// bench's grid copies differ by placement alone).
void updateDeformedBounds(CpuScene& scene, const DeformationLayout& layout, const DeformationFrame& frame);

// The world box of one instance: deformedBounds when deformed, else its primitives' boxes through world.
[[nodiscard]] Bounds instanceWorldBounds(const CpuScene& scene, const MeshInstance& instance);

// Sets MeshInstance::deformed, poses (at the current node worlds, no animation) and bounds the deformed
// instances, then sets scene.bounds over every instance: what a loader (or anyone who changes instances)
// calls last.
void finishScenePose(CpuScene& scene);

}  // namespace salamander::scene
