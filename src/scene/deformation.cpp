#include "scene/deformation.h"

#include <algorithm>

namespace salamander::scene {

namespace {

// The object-space box of a primitive's morphed vertices at `weights` (conservative: see the header).
Bounds widenByMorph(const Bounds& base, const Primitive& primitive, std::span<const float> weights) {
  if (!base.valid() || primitive.morphTargetCount == 0) return base;
  Bounds result = base;
  for (std::uint32_t target = 0; target < primitive.morphTargetCount && target < weights.size(); ++target) {
    const Bounds& delta = primitive.morphDeltaBounds[target];
    const float weight = weights[target];
    result.minimum += glm::min(delta.minimum * weight, delta.maximum * weight);
    result.maximum += glm::max(delta.minimum * weight, delta.maximum * weight);
  }
  return result;
}

// The world box of instance `index` were its world matrix `world`.
Bounds deformedInstanceBounds(const CpuScene& scene, std::uint32_t index, const glm::mat4& world,
                              const DeformationLayout& layout, const DeformationFrame& frame) {
  const MeshInstance& instance = scene.instances[index];
  const Mesh& mesh = scene.meshes[static_cast<std::size_t>(instance.mesh)];
  const std::int32_t weightOffset = layout.instanceWeightOffsets[index];
  const std::span<const float> weights =
      weightOffset < 0 ? std::span<const float>{}
                       : std::span<const float>(frame.weights).subspan(static_cast<std::size_t>(weightOffset),
                                                                       mesh.morphTargetCount);
  Bounds bounds;
  for (const Primitive& primitive : mesh.primitives) {
    if (!instance.skinned() || primitive.influenceSets == 0) {
      bounds.extend(widenByMorph(primitive.bounds, primitive, weights).transformed(world));
      continue;
    }
    const std::uint32_t firstJoint = layout.skinJointOffsets[static_cast<std::size_t>(instance.skin)];
    for (std::size_t joint = 0; joint < primitive.jointBounds.size(); ++joint) {
      const Bounds& jointBox = primitive.jointBounds[joint];
      if (!jointBox.valid()) continue;
      bounds.extend(widenByMorph(jointBox, primitive, weights)
                        .transformed(world * frame.jointMatrices[firstJoint + joint]));
    }
  }
  return bounds;
}

}  // namespace

bool isDeformed(const CpuScene& scene, const MeshInstance& instance) {
  return instance.skinned() || scene.meshes[static_cast<std::size_t>(instance.mesh)].morphTargetCount > 0;
}

DeformationLayout layoutDeformation(const CpuScene& scene) {
  DeformationLayout layout;
  layout.skinJointOffsets.reserve(scene.skins.size());
  for (const Skin& skin : scene.skins) {
    layout.skinJointOffsets.push_back(layout.jointMatrixCount);
    layout.jointMatrixCount += static_cast<std::uint32_t>(skin.joints.size());
  }
  layout.instanceWeightOffsets.assign(scene.instances.size(), -1);
  for (std::uint32_t index = 0; index < scene.instances.size(); ++index) {
    const MeshInstance& instance = scene.instances[index];
    const Mesh& mesh = scene.meshes[static_cast<std::size_t>(instance.mesh)];
    if (!isDeformed(scene, instance)) continue;
    layout.deformedInstances.push_back(index);
    if (mesh.morphTargetCount > 0) {
      layout.instanceWeightOffsets[index] = static_cast<std::int32_t>(layout.weightCount);
      layout.weightCount += mesh.morphTargetCount;
    }
  }
  return layout;
}

std::span<const float> instanceMorphWeights(const CpuScene& scene, const MeshInstance& instance,
                                            std::span<const NodeWeights> animatedWeights) {
  const Mesh& mesh = scene.meshes[static_cast<std::size_t>(instance.mesh)];
  if (instance.node >= 0 && static_cast<std::size_t>(instance.node) < animatedWeights.size()) {
    const NodeWeights& animated = animatedWeights[static_cast<std::size_t>(instance.node)];
    if (animated.size() == mesh.morphTargetCount && !animated.empty()) return animated;
  }
  if (instance.morphWeights.size() == mesh.morphTargetCount && !instance.morphWeights.empty()) return instance.morphWeights;
  return mesh.weights;
}

void poseDeformation(const CpuScene& scene, const DeformationLayout& layout,
                     std::span<const NodeWeights> animatedWeights, DeformationFrame& frame) {
  frame.jointMatrices.resize(layout.jointMatrixCount);
  frame.jointNormalMatrices.resize(layout.jointMatrixCount);
  for (std::size_t skinIndex = 0; skinIndex < scene.skins.size(); ++skinIndex) {
    const Skin& skin = scene.skins[skinIndex];
    glm::mat4* out = frame.jointMatrices.data() + layout.skinJointOffsets[skinIndex];
    for (std::size_t joint = 0; joint < skin.joints.size(); ++joint) {
      out[joint] = scene.nodes[skin.joints[joint]].world * skin.inverseBindMatrices[joint];
      frame.jointNormalMatrices[layout.skinJointOffsets[skinIndex] + joint] = glm::transpose(glm::inverse(out[joint]));
    }
  }
  frame.weights.resize(layout.weightCount);
  for (const std::uint32_t index : layout.deformedInstances) {
    const std::int32_t offset = layout.instanceWeightOffsets[index];
    if (offset < 0) continue;
    const std::span<const float> weights = instanceMorphWeights(scene, scene.instances[index], animatedWeights);
    std::copy(weights.begin(), weights.end(), frame.weights.begin() + offset);
  }
}

void updateDeformedBounds(CpuScene& scene, const DeformationLayout& layout, const DeformationFrame& frame) {
  // Instances of one node (and so one skin, mesh and weights) and one instanceTransform differ only by their
  // placement (the bench's grid copies): the box without placement is computed once and carried for each.
  struct Shared {
    int node = -1;
    glm::mat4 instanceTransform{1.0f};
    Bounds unplaced;
  };
  std::vector<Shared> shared;
  for (const std::uint32_t index : layout.deformedInstances) {
    MeshInstance& instance = scene.instances[index];
    const auto found = std::find_if(shared.begin(), shared.end(), [&instance](const Shared& entry) {
      return entry.node == instance.node && entry.instanceTransform == instance.instanceTransform;
    });
    if (found == shared.end() || instance.node < 0) {
      const glm::mat4 unplacedWorld = glm::inverse(instance.placement) * instance.world;
      shared.push_back({instance.node, instance.instanceTransform,
                        deformedInstanceBounds(scene, index, unplacedWorld, layout, frame)});
      instance.deformedBounds = shared.back().unplaced.transformed(instance.placement);
    } else {
      instance.deformedBounds = found->unplaced.transformed(instance.placement);
    }
  }
}

Bounds instanceWorldBounds(const CpuScene& scene, const MeshInstance& instance) {
  if (instance.deformed) return instance.deformedBounds;
  Bounds bounds;
  for (const Primitive& primitive : scene.meshes[static_cast<std::size_t>(instance.mesh)].primitives) {
    bounds.extend(primitive.bounds.transformed(instance.world));
  }
  return bounds;
}

void finishScenePose(CpuScene& scene) {
  for (MeshInstance& instance : scene.instances) instance.deformed = isDeformed(scene, instance);
  const DeformationLayout layout = layoutDeformation(scene);
  if (!layout.empty()) {
    DeformationFrame frame;
    poseDeformation(scene, layout, {}, frame);
    updateDeformedBounds(scene, layout, frame);
  }
  scene.bounds = Bounds{};
  for (const MeshInstance& instance : scene.instances) scene.bounds.extend(instanceWorldBounds(scene, instance));
}

}  // namespace salamander::scene
