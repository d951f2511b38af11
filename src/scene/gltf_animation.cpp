// glTF animations -> CpuScene::animations (scene/animation.h). Runs after loadNodes (channels name nodes).
//
// Errors (the load fails, naming the animation, channel or sampler): a channel's sampler or node that does
// not exist, a path glTF does not define, an input accessor that is not SCALAR FLOAT, no keys, key times that
// are not finite or not strictly increasing, values that are not finite, an output whose count disagrees with
// the input's (x3 for CUBICSPLINE, x the morph target count for weights), an output of the wrong type for its
// path, an unknown interpolation. Counts are checked against the accessor's data before anything is
// allocated for them, and samplers of more than kMaxKeyframes keys are refused.
// Warnings (the channel is ignored, the rest of the animation plays): a channel on a node given by a matrix
// (glTF forbids animating it), a channel without a target node or with KHR_animation_pointer's "pointer"
// path, a weights channel on a node whose mesh has no morph targets.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include "scene/gltf_internal.h"

namespace salamander::scene::gltf {
namespace {

// 2^20 keys: 16 MiB of vec4 while reading; no real file comes near (CesiumMan has 48 a sampler).
constexpr std::size_t kMaxKeyframes = std::size_t{1} << 20;
// Elements of an accessor without a bufferView (zeros, perhaps sparse): its count is not backed by any data,
// so it is held much lower.
constexpr std::size_t kMaxUnbackedElements = std::size_t{1} << 16;

Result<Interpolation> interpolationOf(const std::string& name, const std::string& what) {
  if (name.empty() || name == "LINEAR") return Interpolation::Linear;
  if (name == "STEP") return Interpolation::Step;
  if (name == "CUBICSPLINE") return Interpolation::CubicSpline;
  return makeError("{}: unknown interpolation '{}' (glTF has LINEAR, STEP and CUBICSPLINE)", what, name);
}

// The accessor at `index`, which must exist; its count bounded before anything is allocated for it.
Result<const tinygltf::Accessor*> animationAccessor(const tinygltf::Model& model, int index, std::size_t maximumCount,
                                                    const std::string& what) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
    return makeError("{}: accessor {} does not exist ({} accessors)", what, index, model.accessors.size());
  }
  const tinygltf::Accessor& accessor = model.accessors[static_cast<std::size_t>(index)];
  if (accessor.count == 0) return makeError("{} (accessor {}): no elements", what, index);
  if (accessor.count > maximumCount) {
    return makeError("{} (accessor {}): {} elements, more than the {} expected", what, index, accessor.count, maximumCount);
  }
  if (accessor.bufferView < 0 && accessor.count > kMaxUnbackedElements) {
    return makeError("{} (accessor {}): {} elements without a bufferView, more than the {} supported", what, index,
                     accessor.count, kMaxUnbackedElements);
  }
  return &accessor;
}

Result<std::vector<float>> readKeyTimes(const tinygltf::Model& model, int index, const std::string& what) {
  const std::string where = what + " input";
  auto found = animationAccessor(model, index, kMaxKeyframes, where);
  if (!found.ok()) return found.error();
  const tinygltf::Accessor& accessor = **found;
  if (accessor.type != TINYGLTF_TYPE_SCALAR || accessor.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) {
    return makeError("{} (accessor {}): keyframe times must be SCALAR FLOAT (type {}, componentType {})", where, index,
                     accessor.type, accessor.componentType);
  }
  auto stream = readFloatAccessor(model, index, where);
  if (!stream.ok()) return stream.error();
  std::vector<float> times;
  times.reserve(stream->values.size());
  for (const glm::vec4& value : stream->values) times.push_back(value.x);
  for (std::size_t key = 0; key < times.size(); ++key) {
    if (!std::isfinite(times[key])) {
      return makeError("{} (accessor {}): keyframe time {} is not finite", where, index, key);
    }
    if (key > 0 && !(times[key] > times[key - 1])) {
      return makeError("{} (accessor {}): keyframe times are not strictly increasing (key {} at {} s, key {} at {} s)",
                       where, index, key - 1, times[key - 1], key, times[key]);
    }
  }
  return times;
}

// Morph targets of a node's mesh (of its first primitive: glTF requires every primitive to have as many).
std::size_t morphTargetCount(const tinygltf::Model& model, int nodeIndex) {
  const int mesh = model.nodes[static_cast<std::size_t>(nodeIndex)].mesh;
  if (mesh < 0 || static_cast<std::size_t>(mesh) >= model.meshes.size()) return 0;
  const tinygltf::Mesh& source = model.meshes[static_cast<std::size_t>(mesh)];
  return source.primitives.empty() ? 0 : source.primitives.front().targets.size();
}

// One sampler as a channel of `path` needs it; `valuesPerKey` is 3 or 4 for TRS, the morph target count
// for weights.
Result<AnimationSampler> readSampler(const tinygltf::Model& model, const tinygltf::AnimationSampler& source,
                                     AnimationPath path, std::size_t valuesPerKey, const std::string& what) {
  AnimationSampler sampler;
  auto interpolation = interpolationOf(source.interpolation, what);
  if (!interpolation.ok()) return interpolation.error();
  sampler.interpolation = *interpolation;
  auto times = readKeyTimes(model, source.input, what);
  if (!times.ok()) return times.error();
  sampler.times = std::move(times).value();
  sampler.valuesPerKey = static_cast<std::uint32_t>(valuesPerKey);

  const std::string where = what + " output";
  const std::size_t elementsPerKey = sampler.interpolation == Interpolation::CubicSpline ? 3 : 1;
  const bool weights = path == AnimationPath::Weights;
  // Weights are SCALAR, one element per target; translation/scale VEC3 and rotation VEC4, one per key.
  const std::size_t expectedCount = sampler.times.size() * elementsPerKey * (weights ? valuesPerKey : 1);
  // The count must equal expectedCount (checked below, before reading): bounded by the input's count, itself
  // bounded above; the morph target count only multiplies what the accessor must then really hold
  // (readFloatAccessor checks its bytes before allocating).
  auto found = animationAccessor(model, source.output, std::numeric_limits<std::size_t>::max(), where);
  if (!found.ok()) return found.error();
  const tinygltf::Accessor& accessor = **found;
  const int expectedType = weights ? TINYGLTF_TYPE_SCALAR : valuesPerKey == 4 ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3;
  if (accessor.type != expectedType) {
    return makeError("{} (accessor {}): {} values must be {} (type {})", where, source.output, animationPathName(path),
                     weights ? "SCALAR" : valuesPerKey == 4 ? "VEC4" : "VEC3", accessor.type);
  }
  if (accessor.count != expectedCount) {
    return makeError("{} (accessor {}): {} output elements for {} keyframes, expected {}{}", where, source.output,
                     accessor.count, sampler.times.size(), expectedCount,
                     sampler.interpolation == Interpolation::CubicSpline ? " (CUBICSPLINE: in-tangent, value, out-tangent a key)" : "");
  }
  auto stream = readFloatAccessor(model, source.output, where);
  if (!stream.ok()) return stream.error();
  const std::size_t components = weights ? 1 : valuesPerKey;
  sampler.values.reserve(stream->values.size() * components);
  for (const glm::vec4& value : stream->values) {
    for (std::size_t component = 0; component < components; ++component) {
      const float number = value[static_cast<int>(component)];
      if (!std::isfinite(number)) return makeError("{} (accessor {}): a keyframe value is not finite", where, source.output);
      sampler.values.push_back(number);
    }
  }
  return sampler;
}

}  // namespace

Status loadAnimations(const tinygltf::Model& model, CpuScene& scene, Warnings& warnings) {
  const std::size_t nodeCount = model.nodes.size();
  for (std::size_t animationIndex = 0; animationIndex < model.animations.size(); ++animationIndex) {
    const tinygltf::Animation& source = model.animations[animationIndex];
    const std::string what = fmt::format("animation {} '{}'", animationIndex, source.name);
    Animation animation;
    animation.name = source.name.empty() ? fmt::format("animation {}", animationIndex) : source.name;
    // A sampler may serve several channels of the same shape: read once per (sampler, path, width).
    std::map<std::tuple<int, AnimationPath, std::size_t>, std::uint32_t> readSamplers;
    for (std::size_t channelIndex = 0; channelIndex < source.channels.size(); ++channelIndex) {
      const tinygltf::AnimationChannel& channel = source.channels[channelIndex];
      const std::string where = fmt::format("{} channel {}", what, channelIndex);
      if (channel.sampler < 0 || static_cast<std::size_t>(channel.sampler) >= source.samplers.size()) {
        return makeError("{}: sampler {} does not exist ({} samplers)", where, channel.sampler, source.samplers.size());
      }
      const std::string samplerWhat = fmt::format("{} sampler {}", what, channel.sampler);
      AnimationPath path = AnimationPath::Translation;
      if (channel.target_path == "translation") {
        path = AnimationPath::Translation;
      } else if (channel.target_path == "rotation") {
        path = AnimationPath::Rotation;
      } else if (channel.target_path == "scale") {
        path = AnimationPath::Scale;
      } else if (channel.target_path == "weights") {
        path = AnimationPath::Weights;
      } else if (channel.target_path == "pointer") {
        warnings.add(fmt::format("{}: KHR_animation_pointer is not supported; channel ignored", where));
        continue;
      } else {
        return makeError("{}: unknown target path '{}' (glTF has translation, rotation, scale and weights)", where,
                         channel.target_path);
      }
      if (channel.target_node < 0) {
        warnings.add(fmt::format("{}: no target node; channel ignored", where));
        continue;
      }
      if (static_cast<std::size_t>(channel.target_node) >= nodeCount) {
        return makeError("{}: targets node {}, which does not exist ({} nodes)", where, channel.target_node, nodeCount);
      }
      const Node& node = scene.nodes[static_cast<std::size_t>(channel.target_node)];
      std::size_t valuesPerKey = path == AnimationPath::Rotation ? 4 : 3;
      bool ignored = false;
      if (path == AnimationPath::Weights) {
        valuesPerKey = morphTargetCount(model, channel.target_node);
        if (valuesPerKey == 0) {
          warnings.add(fmt::format("{}: weights of node {} '{}', whose mesh has no morph targets; channel ignored",
                                   where, channel.target_node, node.name));
          ignored = true;
        }
      } else if (node.hasMatrix) {
        warnings.add(fmt::format("{}: node {} '{}' is given by a matrix, which glTF does not allow to animate; channel "
                                 "ignored",
                                 where, channel.target_node, node.name));
        ignored = true;
      }
      if (ignored) {
        // Still counted in the loop length, as the Sample Viewer counts every channel.
        auto times = readKeyTimes(model, source.samplers[static_cast<std::size_t>(channel.sampler)].input, samplerWhat);
        if (!times.ok()) return times.error();
        animation.duration = std::max(animation.duration, times->back());
        continue;
      }
      const auto key = std::make_tuple(channel.sampler, path == AnimationPath::Scale ? AnimationPath::Translation : path,
                                       valuesPerKey);
      auto known = readSamplers.find(key);
      std::uint32_t samplerIndex = 0;
      if (known != readSamplers.end()) {
        samplerIndex = known->second;
      } else {
        auto sampler = readSampler(model, source.samplers[static_cast<std::size_t>(channel.sampler)], path, valuesPerKey,
                                   samplerWhat);
        if (!sampler.ok()) return sampler.error();
        samplerIndex = static_cast<std::uint32_t>(animation.samplers.size());
        animation.samplers.push_back(std::move(sampler).value());
        readSamplers.emplace(key, samplerIndex);
      }
      animation.duration = std::max(animation.duration, animation.samplers[samplerIndex].lastTime());
      animation.channels.push_back({.sampler = samplerIndex,
                                    .node = static_cast<std::uint32_t>(channel.target_node),
                                    .path = path});
    }
    scene.animations.push_back(std::move(animation));
  }
  return success();
}

}  // namespace salamander::scene::gltf
