// A CpuScene posed by its animations (issue 14), on the CPU, no Vulkan: evaluates the chosen animations at
// a time (scene/animation.h) and carries the pose through the hierarchy.
//
// What moves: the nodes a translation, rotation or scale channel of a chosen animation targets, and their
// descendants. create() finds them once; every apply() then rewrites exactly those nodes' local and world
// matrices (parents before children) and the instances on them (world, mirrored), and recomputes the
// scene bounds from the cached bounds of everything static plus the moving instances. Nothing else is
// touched: a static subtree keeps its matrices bit for bit.
// Deformed instances (skinned or morphed, scene/deformation.h) are moving instances too: every apply()
// poses their joint matrices and weights (deformationFrame(), for the GPU skinning pass) and their bounds.
// A skinned instance's world matrix stays its placement (its node's transform does not place it).
// Not moved (yet): cameras and lights (placed at load).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "scene/cpu_scene.h"
#include "scene/deformation.h"

namespace salamander::scene {

class SceneAnimator {
 public:
  // `active`: indices into scene.animations (checked: out-of-range ones are dropped). The scene must be the
  // one apply() is given, with the same hierarchy.
  static SceneAnimator create(const CpuScene& scene, std::vector<std::uint32_t> active);

  // Whether apply() moves anything.
  [[nodiscard]] bool moves() const { return !movingNodes_.empty() || !movingInstances_.empty(); }
  [[nodiscard]] std::span<const std::uint32_t> activeAnimations() const { return active_; }
  // Nodes a translation, rotation or scale channel of an active animation targets (the animated nodes).
  [[nodiscard]] std::size_t animatedNodeCount() const { return animatedNodes_.size(); }
  // Instances whose world matrix apply() rewrites, ascending; the same for every apply().
  [[nodiscard]] std::span<const std::uint32_t> movingInstances() const { return movingInstances_; }
  // The longest duration among the active animations (0 when none): a timeline's length.
  [[nodiscard]] float duration() const { return duration_; }

  // Poses `scene` at `seconds` (see the top of this file).
  void apply(CpuScene& scene, double seconds);
  // The morph weights the last apply() evaluated, per node (empty where no active channel targets it).
  [[nodiscard]] std::span<const NodeWeights> weights() const { return weights_; }
  // The deformed instances' inputs at the last apply() (empty layout: nothing deformed).
  [[nodiscard]] const DeformationLayout& deformationLayout() const { return layout_; }
  [[nodiscard]] const DeformationFrame& deformationFrame() const { return frame_; }

 private:
  std::vector<std::uint32_t> active_;
  std::vector<std::uint32_t> animatedNodes_;    // targets of TRS channels, ascending
  std::vector<std::uint32_t> movingNodes_;      // the animated nodes and their descendants, parents first
  std::vector<std::uint32_t> movingInstances_;
  std::vector<NodeTransform> locals_;           // per node: the rest pose, then the last evaluation
  std::vector<NodeWeights> weights_;
  DeformationLayout layout_;
  DeformationFrame frame_;
  Bounds staticBounds_;  // over the instances that never move
  float duration_ = 0.0f;
};

}  // namespace salamander::scene
