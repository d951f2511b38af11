// glTF animations on the CPU (issue 14), no Vulkan: keyframe data as the loader leaves it
// (scene/gltf_animation.cpp), sampling, and evaluating a set of animations at a time into node local
// transforms. scene/scene_animation.h carries such a pose into a CpuScene (world matrices, instances,
// bounds).
//
// Timing follows the Khronos glTF Sample Viewer (1.1.0, ../shared/tools/khronos-reference): each
// animation loops at its own duration (the latest last keyframe over its channels): local time =
// fmod(seconds, duration), then every channel clamps it to its own key range, so a time before a
// channel's first key gives its first value and a time after its last key gives its last value.
// Interpolation (glTF 2.0 Appendix C, as the viewer evaluates it):
//   STEP         the value of the last key at or before t;
//   LINEAR       component-wise lerp; rotations by spherical linear interpolation of the normalized keys
//                along the shorter arc, normalized after (a near-zero angle lerps instead);
//   CUBICSPLINE  the cubic Hermite spline through the two values with the out-tangent of the first key
//                and the in-tangent of the second, both scaled by the keys' interval; rotations are
//                normalized after.
// One difference on purpose: at the exact time of a STEP key the viewer still shows the previous key's
// value (its search treats t == t_k as the end of the interval before it); the spec, and Salamander, show
// the key's own value. It matters at those instants only (and at a STEP channel's last key).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/result.h"

namespace salamander::scene {

// A node's local transform as glTF composes it: translation * rotation * scale.
struct NodeTransform {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // unit length (glm stores w, x, y, z)
  glm::vec3 scale{1.0f};
  [[nodiscard]] glm::mat4 matrix() const;
};

enum class Interpolation : std::uint8_t { Step, Linear, CubicSpline };
enum class AnimationPath : std::uint8_t { Translation, Rotation, Scale, Weights };

const char* interpolationName(Interpolation interpolation);  // "STEP", "LINEAR", "CUBICSPLINE"
const char* animationPathName(AnimationPath path);           // "translation", "rotation", "scale", "weights"

// One sampler: keyframe times and the values at them. Invariants (established by the loader, checked by
// validateAnimations): at least one key; times finite and strictly increasing; values finite;
// values.size() == times.size() * valuesPerKey * (CUBICSPLINE ? 3 : 1). A CUBICSPLINE key holds its
// in-tangent, its value and its out-tangent, valuesPerKey floats each, in that order.
// valuesPerKey: 3 for translation and scale, 4 for rotation (x, y, z, w as glTF stores it), the number of
// morph targets for weights.
struct AnimationSampler {
  Interpolation interpolation = Interpolation::Linear;
  std::uint32_t valuesPerKey = 0;
  std::vector<float> times;
  std::vector<float> values;

  [[nodiscard]] std::size_t keyCount() const { return times.size(); }
  [[nodiscard]] float firstTime() const { return times.front(); }
  [[nodiscard]] float lastTime() const { return times.back(); }
};

// What one channel animates: `path` of node `node` (an index into CpuScene::nodes) from `sampler` (an
// index into its animation's samplers, whose valuesPerKey fits the path).
struct AnimationChannel {
  std::uint32_t sampler = 0;
  std::uint32_t node = 0;
  AnimationPath path = AnimationPath::Translation;
};

struct Animation {
  std::string name;  // the file's name, or "animation N"
  std::vector<AnimationSampler> samplers;
  std::vector<AnimationChannel> channels;
  // Where it loops: the latest last keyframe time over the file's channels (those the loader ignored with a
  // warning included, as the Sample Viewer counts them).
  float duration = 0.0f;
};

// Checks the invariants above and that channels name existing samplers and nodes (`nodeCount`). Used by the
// loader's result check and by tests.
[[nodiscard]] bool validateAnimations(std::span<const Animation> animations, std::size_t nodeCount,
                                      std::string* problem);

// The animation's local time for a global time: fmod(seconds, duration) (negative stays negative, and
// every channel then clamps it to its first key); 0 for an animation whose duration is 0.
[[nodiscard]] double animationLocalTime(const Animation& animation, double seconds);

// Samples `sampler` at `time` (clamped to its key range) into `out` (valuesPerKey floats). `rotation`:
// the values are quaternions (x, y, z, w): slerp for LINEAR, normalized for CUBICSPLINE.
void sampleAnimation(const AnimationSampler& sampler, double time, bool rotation, std::span<float> out);

// Spherical linear interpolation of unit quaternions along the shorter arc, normalized; a near-zero angle
// interpolates linearly. Exposed for tests.
[[nodiscard]] glm::quat slerpShortest(const glm::quat& from, const glm::quat& to, float amount);

// The morph weights of one node as animations leave them; empty when no active weights channel targets it.
using NodeWeights = std::vector<float>;

// Evaluates the animations `active` (indices into `animations`, checked) at `seconds` into `locals` (one per
// node; each channel overwrites its property, the rest keep what `locals` held, normally the rest pose) and
// `weights` (one per node; a weights channel sizes its node's entry to the sampler's valuesPerKey). When
// several active channels target the same property, the later animation (in `active` order) wins.
// Channels whose node is >= locals.size() are skipped (the loader never makes them).
void evaluateAnimations(std::span<const Animation> animations, std::span<const std::uint32_t> active, double seconds,
                        std::span<NodeTransform> locals, std::span<NodeWeights> weights);

// The animations `--animation` selects: "all", "none", an animation's exact name, or a comma-separated list
// of indices ("0,2"). Names are tried before indices. An error says what the file has.
[[nodiscard]] Result<std::vector<std::uint32_t>> selectAnimations(std::span<const Animation> animations,
                                                                  const std::string& selection);

}  // namespace salamander::scene
