#include "scene/animation.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <glm/gtc/matrix_transform.hpp>

namespace salamander::scene {

namespace {

bool fail(std::string* problem, std::string message) {
  if (problem != nullptr) *problem = std::move(message);
  return false;
}

std::uint32_t expectedValuesPerKey(AnimationPath path) {
  switch (path) {
    case AnimationPath::Translation:
    case AnimationPath::Scale: return 3;
    case AnimationPath::Rotation: return 4;
    case AnimationPath::Weights: return 0;  // any: the morph target count
  }
  return 0;
}

// A unit quaternion from four floats (x, y, z, w as glTF stores them); identity when degenerate.
glm::quat normalizedQuat(float x, float y, float z, float w) {
  const glm::quat quaternion(w, x, y, z);
  const float length = glm::length(quaternion);
  if (!(length > 0.0f) || !std::isfinite(length)) return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  return quaternion / length;
}

// Where `time` falls among the keys: the key at or before it and the fraction towards the next one.
// `next == key` when the time is at or beyond the last key (or there is a single key).
struct KeySpan {
  std::size_t key = 0;
  std::size_t next = 0;
  float amount = 0.0f;
  float interval = 0.0f;  // seconds between the two keys
};

KeySpan findKeys(const std::vector<float>& times, double time) {
  const std::size_t last = times.size() - 1;
  if (!(time > times.front())) return {0, 0, 0.0f, 0.0f};  // also a NaN time: the first key
  if (time >= times.back()) return {last, last, 0.0f, 0.0f};
  // The first key strictly after `time`; time > times[0] makes it >= 1, time < times[last] makes it <= last.
  const auto after = std::upper_bound(times.begin(), times.end(), static_cast<float>(time));
  std::size_t next = static_cast<std::size_t>(after - times.begin());
  next = std::clamp<std::size_t>(next, 1, last);
  const std::size_t key = next - 1;
  const double interval = static_cast<double>(times[next]) - times[key];
  const double amount = interval > 0.0 ? (time - times[key]) / interval : 0.0;
  return {key, next, static_cast<float>(std::clamp(amount, 0.0, 1.0)), static_cast<float>(interval)};
}

}  // namespace

glm::mat4 NodeTransform::matrix() const {
  return glm::translate(glm::mat4(1.0f), translation) * glm::mat4_cast(rotation) * glm::scale(glm::mat4(1.0f), scale);
}

const char* interpolationName(Interpolation interpolation) {
  switch (interpolation) {
    case Interpolation::Step: return "STEP";
    case Interpolation::Linear: return "LINEAR";
    case Interpolation::CubicSpline: return "CUBICSPLINE";
  }
  return "?";
}

const char* animationPathName(AnimationPath path) {
  switch (path) {
    case AnimationPath::Translation: return "translation";
    case AnimationPath::Rotation: return "rotation";
    case AnimationPath::Scale: return "scale";
    case AnimationPath::Weights: return "weights";
  }
  return "?";
}

bool validateAnimations(std::span<const Animation> animations, std::size_t nodeCount, std::string* problem) {
  for (std::size_t animationIndex = 0; animationIndex < animations.size(); ++animationIndex) {
    const Animation& animation = animations[animationIndex];
    const std::string where = fmt::format("animation {} '{}'", animationIndex, animation.name);
    float duration = 0.0f;
    for (std::size_t samplerIndex = 0; samplerIndex < animation.samplers.size(); ++samplerIndex) {
      const AnimationSampler& sampler = animation.samplers[samplerIndex];
      const std::string what = fmt::format("{} sampler {}", where, samplerIndex);
      if (sampler.times.empty()) return fail(problem, what + ": no keyframes");
      for (std::size_t key = 0; key < sampler.times.size(); ++key) {
        if (!std::isfinite(sampler.times[key])) return fail(problem, fmt::format("{}: key {} time is not finite", what, key));
        if (key > 0 && !(sampler.times[key] > sampler.times[key - 1])) {
          return fail(problem, fmt::format("{}: key times are not strictly increasing at key {}", what, key));
        }
      }
      const std::size_t perKey = std::size_t{sampler.valuesPerKey} * (sampler.interpolation == Interpolation::CubicSpline ? 3 : 1);
      if (sampler.valuesPerKey == 0 || sampler.values.size() != sampler.times.size() * perKey) {
        return fail(problem, fmt::format("{}: {} values for {} keys of {} values", what, sampler.values.size(),
                                         sampler.times.size(), perKey));
      }
      for (const float value : sampler.values) {
        if (!std::isfinite(value)) return fail(problem, what + ": a value is not finite");
      }
    }
    for (std::size_t channelIndex = 0; channelIndex < animation.channels.size(); ++channelIndex) {
      const AnimationChannel& channel = animation.channels[channelIndex];
      const std::string what = fmt::format("{} channel {}", where, channelIndex);
      if (channel.sampler >= animation.samplers.size()) return fail(problem, what + ": sampler out of range");
      if (channel.node >= nodeCount) return fail(problem, what + ": node out of range");
      const AnimationSampler& sampler = animation.samplers[channel.sampler];
      const std::uint32_t expected = expectedValuesPerKey(channel.path);
      if (expected != 0 && sampler.valuesPerKey != expected) {
        return fail(problem, fmt::format("{}: {} needs {} values a key, its sampler has {}", what,
                                         animationPathName(channel.path), expected, sampler.valuesPerKey));
      }
      duration = std::max(duration, sampler.lastTime());
    }
    // At least: the loader also counts the channels it ignores (with a warning), as the Sample Viewer does.
    if (!(animation.duration >= duration) || !std::isfinite(animation.duration)) {
      return fail(problem, fmt::format("{}: duration {} is before its channels' last key {}", where, animation.duration, duration));
    }
  }
  return true;
}

double animationLocalTime(const Animation& animation, double seconds) {
  if (!(animation.duration > 0.0f) || !std::isfinite(seconds)) return 0.0;
  return std::fmod(seconds, static_cast<double>(animation.duration));
}

glm::quat slerpShortest(const glm::quat& from, const glm::quat& to, float amount) {
  glm::quat end = to;
  float cosine = glm::dot(from, end);
  if (cosine < 0.0f) {  // q and -q are the same rotation: take the shorter way round
    end = -end;
    cosine = -cosine;
  }
  float fromWeight = 1.0f - amount;
  float toWeight = amount;
  if (1.0f - cosine > 1e-6f) {
    const float angle = std::acos(std::min(cosine, 1.0f));
    const float sine = std::sin(angle);
    fromWeight = std::sin((1.0f - amount) * angle) / sine;
    toWeight = std::sin(amount * angle) / sine;
  }
  const glm::quat result = from * fromWeight + end * toWeight;
  return normalizedQuat(result.x, result.y, result.z, result.w);
}

void sampleAnimation(const AnimationSampler& sampler, double time, bool rotation, std::span<float> out) {
  const std::size_t width = sampler.valuesPerKey;
  const bool cubic = sampler.interpolation == Interpolation::CubicSpline;
  const std::size_t stride = cubic ? width * 3 : width;
  const std::size_t valueOffset = cubic ? width : 0;  // a cubic key is in-tangent, value, out-tangent
  const KeySpan span = findKeys(sampler.times, time);
  const float* key = sampler.values.data() + span.key * stride;
  const float* next = sampler.values.data() + span.next * stride;
  const std::size_t count = std::min(width, out.size());

  if (span.key == span.next || sampler.interpolation == Interpolation::Step) {
    for (std::size_t component = 0; component < count; ++component) out[component] = key[valueOffset + component];
  } else if (sampler.interpolation == Interpolation::Linear) {
    if (rotation && width == 4) {
      const glm::quat result = slerpShortest(normalizedQuat(key[0], key[1], key[2], key[3]),
                                             normalizedQuat(next[0], next[1], next[2], next[3]), span.amount);
      const float components[4] = {result.x, result.y, result.z, result.w};
      for (std::size_t component = 0; component < count; ++component) out[component] = components[component];
      return;
    }
    for (std::size_t component = 0; component < count; ++component) {
      out[component] = key[component] * (1.0f - span.amount) + next[component] * span.amount;
    }
  } else {
    // Hermite basis; tangents are per second, so they scale by the interval.
    const float t = span.amount;
    const float t2 = t * t;
    const float t3 = t2 * t;
    const float valueWeight = 2.0f * t3 - 3.0f * t2 + 1.0f;
    const float outTangentWeight = (t3 - 2.0f * t2 + t) * span.interval;
    const float nextValueWeight = -2.0f * t3 + 3.0f * t2;
    const float inTangentWeight = (t3 - t2) * span.interval;
    for (std::size_t component = 0; component < count; ++component) {
      out[component] = valueWeight * key[width + component] + outTangentWeight * key[2 * width + component] +
                       nextValueWeight * next[width + component] + inTangentWeight * next[component];
    }
  }
  if (rotation && width == 4 && count == 4) {
    const glm::quat result = normalizedQuat(out[0], out[1], out[2], out[3]);
    out[0] = result.x;
    out[1] = result.y;
    out[2] = result.z;
    out[3] = result.w;
  }
}

void evaluateAnimations(std::span<const Animation> animations, std::span<const std::uint32_t> active, double seconds,
                        std::span<NodeTransform> locals, std::span<NodeWeights> weights) {
  float values[4];
  for (const std::uint32_t animationIndex : active) {
    if (animationIndex >= animations.size()) continue;
    const Animation& animation = animations[animationIndex];
    const double time = animationLocalTime(animation, seconds);
    for (const AnimationChannel& channel : animation.channels) {
      if (channel.node >= locals.size() || channel.sampler >= animation.samplers.size()) continue;
      const AnimationSampler& sampler = animation.samplers[channel.sampler];
      NodeTransform& local = locals[channel.node];
      switch (channel.path) {
        case AnimationPath::Translation:
          sampleAnimation(sampler, time, false, values);
          local.translation = glm::vec3(values[0], values[1], values[2]);
          break;
        case AnimationPath::Scale:
          sampleAnimation(sampler, time, false, values);
          local.scale = glm::vec3(values[0], values[1], values[2]);
          break;
        case AnimationPath::Rotation:
          sampleAnimation(sampler, time, true, values);
          local.rotation = glm::quat(values[3], values[0], values[1], values[2]);
          break;
        case AnimationPath::Weights:
          if (channel.node < weights.size()) {
            NodeWeights& target = weights[channel.node];
            target.resize(sampler.valuesPerKey);
            sampleAnimation(sampler, time, false, target);
          }
          break;
      }
    }
  }
}

Result<std::vector<std::uint32_t>> selectAnimations(std::span<const Animation> animations, const std::string& selection) {
  std::vector<std::uint32_t> selected;
  if (selection == "all") {
    for (std::uint32_t index = 0; index < animations.size(); ++index) selected.push_back(index);
    return selected;
  }
  if (selection == "none") return selected;
  for (std::uint32_t index = 0; index < animations.size(); ++index) {
    if (animations[index].name == selection) return std::vector<std::uint32_t>{index};
  }
  auto describe = [&animations]() {
    std::string names;
    for (std::size_t index = 0; index < animations.size(); ++index) {
      names += fmt::format("{}{} '{}'", index == 0 ? "" : ", ", index, animations[index].name);
    }
    return animations.empty() ? std::string("the scene has no animations")
                              : fmt::format("the scene has {} animations: {}", animations.size(), names);
  };
  std::vector<std::string> fields(1);
  for (const char character : selection) {
    if (character == ',') {
      fields.emplace_back();
    } else {
      fields.back() += character;
    }
  }
  for (const std::string& field : fields) {
    char* end = nullptr;
    const unsigned long long index = std::strtoull(field.c_str(), &end, 10);
    const bool digits = !field.empty() && std::all_of(field.begin(), field.end(), [](char character) {
      return character >= '0' && character <= '9';
    });
    if (!digits || end != field.c_str() + field.size()) {
      return makeError("--animation {}: no animation has this name and '{}' is not an index ({})", selection, field,
                       describe());
    }
    if (index >= animations.size()) {
      return makeError("--animation {}: index {} is out of range ({})", selection, field, describe());
    }
    const auto chosen = static_cast<std::uint32_t>(index);
    if (std::find(selected.begin(), selected.end(), chosen) == selected.end()) selected.push_back(chosen);
  }
  if (selected.empty()) return makeError("--animation '{}': expected all, none, a name or indices ({})", selection, describe());
  return selected;
}

}  // namespace salamander::scene
