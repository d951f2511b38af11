#include "scene/scene_animation.h"

#include <algorithm>

namespace salamander::scene {

SceneAnimator SceneAnimator::create(const CpuScene& scene, std::vector<std::uint32_t> active) {
  SceneAnimator animator;
  active.erase(std::remove_if(active.begin(), active.end(),
                              [&scene](std::uint32_t index) { return index >= scene.animations.size(); }),
               active.end());
  animator.active_ = std::move(active);
  const std::size_t nodeCount = scene.nodes.size();
  animator.locals_.resize(nodeCount);
  animator.weights_.resize(nodeCount);
  for (std::size_t index = 0; index < nodeCount; ++index) animator.locals_[index] = scene.nodes[index].transform;

  std::vector<bool> animated(nodeCount, false);
  for (const std::uint32_t animationIndex : animator.active_) {
    const Animation& animation = scene.animations[animationIndex];
    animator.duration_ = std::max(animator.duration_, animation.duration);
    for (const AnimationChannel& channel : animation.channels) {
      // The loader drops channels on matrix nodes; the check keeps a hand-made scene from moving one.
      if (channel.path == AnimationPath::Weights || channel.node >= nodeCount || scene.nodes[channel.node].hasMatrix) {
        continue;
      }
      animated[channel.node] = true;
    }
  }
  for (std::uint32_t index = 0; index < nodeCount; ++index) {
    if (animated[index]) animator.animatedNodes_.push_back(index);
  }

  // The moving nodes, parents first: a depth-first walk from each root of the forest, entering a subtree's
  // motion at its first animated node. The hierarchy is a validated forest (no cycles).
  std::vector<bool> moving(nodeCount, false);
  std::vector<std::pair<std::uint32_t, bool>> stack;  // (node, an ancestor moves)
  for (std::uint32_t index = 0; index < nodeCount; ++index) {
    if (scene.nodes[index].parent == -1) stack.emplace_back(index, false);
  }
  while (!stack.empty()) {
    const auto [index, ancestorMoves] = stack.back();
    stack.pop_back();
    const bool moves = ancestorMoves || animated[index];
    if (moves) {
      moving[index] = true;
      animator.movingNodes_.push_back(index);
    }
    for (const int child : scene.nodes[index].children) stack.emplace_back(static_cast<std::uint32_t>(child), moves);
  }

  // Deformed instances move whenever an animation plays (their joints or weights may be animated); the
  // others when their node does.
  animator.layout_ = layoutDeformation(scene);
  const bool playing = !animator.active_.empty();
  for (std::uint32_t index = 0; index < scene.instances.size(); ++index) {
    const MeshInstance& instance = scene.instances[index];
    const bool movesWithNode = instance.node >= 0 && moving[static_cast<std::size_t>(instance.node)] && !instance.skinned();
    if (movesWithNode || (playing && isDeformed(scene, instance))) {
      animator.movingInstances_.push_back(index);
    } else {
      animator.staticBounds_.extend(instanceWorldBounds(scene, instance));
    }
  }
  if (!animator.layout_.empty()) poseDeformation(scene, animator.layout_, animator.weights_, animator.frame_);
  return animator;
}

void SceneAnimator::apply(CpuScene& scene, double seconds) {
  if (active_.empty()) return;  // nothing plays: the pose (deformations included) is the one create() saw
  evaluateAnimations(scene.animations, active_, seconds, locals_, weights_);
  for (const std::uint32_t index : animatedNodes_) scene.nodes[index].local = locals_[index].matrix();
  for (const std::uint32_t index : movingNodes_) {
    Node& node = scene.nodes[index];
    node.world = node.parent == -1 ? node.local : scene.nodes[static_cast<std::size_t>(node.parent)].world * node.local;
  }
  for (const std::uint32_t index : movingInstances_) {
    MeshInstance& instance = scene.instances[index];
    if (instance.skinned()) continue;
    instance.world = instance.placement * scene.nodes[static_cast<std::size_t>(instance.node)].world * instance.instanceTransform;
    instance.mirrored = glm::determinant(instance.world) < 0.0f;
  }
  if (!layout_.empty()) {
    poseDeformation(scene, layout_, weights_, frame_);
    updateDeformedBounds(scene, layout_, frame_);
  }
  Bounds bounds = staticBounds_;
  for (const std::uint32_t index : movingInstances_) bounds.extend(instanceWorldBounds(scene, scene.instances[index]));
  if (moves()) scene.bounds = bounds;
}

}  // namespace salamander::scene
