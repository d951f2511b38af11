// glTF skin influences (JOINTS_n / WEIGHTS_n) and morph targets of one primitive, and glTF skins
// (issue 14). The data is checked here, before anything is handed to the GPU:
//   - JOINTS_n are VEC4 UNSIGNED_BYTE or UNSIGNED_SHORT, WEIGHTS_n VEC4 FLOAT or normalized UNSIGNED_BYTE /
//     UNSIGNED_SHORT, each set with its partner and with one element per vertex; up to kMaxInfluenceSets sets;
//   - weights must be finite and not negative; a vertex whose weights (over all its sets) do not sum to 1
//     within kWeightSumTolerance is normalized, with one warning for the primitive; one whose weights are all
//     zero is bound to its first joint with weight 1 (same warning);
//   - a morph target's POSITION, NORMAL and TANGENT are VEC3 with one element per vertex, finite;
//   - whether a joint index is below its skin's joint count is known only where a node pairs the mesh with a
//     skin: checkSkinnedMesh (gltf_nodes.cpp calls it);
//   - a skin has at least one joint, each an existing node, at most once; inverseBindMatrices (MAT4 FLOAT, one
//     per joint, finite) or identities.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>

#include "scene/gltf_deformation.h"

namespace salamander::scene::gltf {
namespace {

constexpr std::uint32_t kMaxInfluenceSets = 4;  // 16 joints a vertex
constexpr float kWeightSumTolerance = 0.02f;     // a normalized UNSIGNED_BYTE set is off by up to 4/255

std::string setName(const char* attribute, std::uint32_t set) { return fmt::format("{}_{}", attribute, set); }

Status checkJointsAccessor(const tinygltf::Model& model, int accessor, const std::string& what) {
  if (accessor < 0 || static_cast<std::size_t>(accessor) >= model.accessors.size()) return success();  // reader says it
  const tinygltf::Accessor& source = model.accessors[static_cast<std::size_t>(accessor)];
  if (source.type != TINYGLTF_TYPE_VEC4 || (source.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                                            source.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) ||
      source.normalized) {
    return makeError("{}: joints must be VEC4 unsigned byte or unsigned short, not normalized (type {}, "
                     "componentType {})",
                     what, source.type, source.componentType);
  }
  return success();
}

Status checkWeightsAccessor(const tinygltf::Model& model, int accessor, const std::string& what) {
  if (accessor < 0 || static_cast<std::size_t>(accessor) >= model.accessors.size()) return success();
  const tinygltf::Accessor& source = model.accessors[static_cast<std::size_t>(accessor)];
  const bool floatWeights = source.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
  const bool normalizedWeights = source.normalized && (source.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                                       source.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  if (source.type != TINYGLTF_TYPE_VEC4 || !(floatWeights || normalizedWeights)) {
    return makeError("{}: weights must be VEC4 float or normalized unsigned byte/short (type {}, componentType {})",
                     what, source.type, source.componentType);
  }
  return success();
}

Status readInfluences(const tinygltf::Primitive& primitive, std::size_t vertexCount, const StreamReader& readStream,
                      const std::string& what, Warnings& warnings, PrimitiveDeformation& out) {
  const tinygltf::Model& model = readStream.model;
  std::uint32_t sets = 0;
  while (primitive.attributes.count(setName("JOINTS", sets)) != 0 || primitive.attributes.count(setName("WEIGHTS", sets)) != 0) {
    ++sets;
    if (sets > kMaxInfluenceSets) {
      return makeError("{}: more than {} JOINTS_n/WEIGHTS_n sets ({} joints a vertex) are not supported", what,
                       kMaxInfluenceSets, kMaxInfluenceSets * 4);
    }
  }
  if (sets == 0) return success();
  out.influenceSets = sets;
  out.influences.assign(vertexCount * sets, SkinInfluence{});
  for (std::uint32_t set = 0; set < sets; ++set) {
    const std::string jointsName = setName("JOINTS", set);
    const std::string weightsName = setName("WEIGHTS", set);
    const auto joints = primitive.attributes.find(jointsName);
    const auto weights = primitive.attributes.find(weightsName);
    if (joints == primitive.attributes.end() || weights == primitive.attributes.end()) {
      return makeError("{}: {} without {}", what, joints == primitive.attributes.end() ? weightsName : jointsName,
                       joints == primitive.attributes.end() ? jointsName : weightsName);
    }
    SALAMANDER_TRY(checkJointsAccessor(model, joints->second, fmt::format("{} {}", what, jointsName)));
    SALAMANDER_TRY(checkWeightsAccessor(model, weights->second, fmt::format("{} {}", what, weightsName)));
    AttributeStream jointStream, weightStream;
    bool present = false;
    SALAMANDER_TRY(readStream.read(jointsName.c_str(), jointStream, present));
    SALAMANDER_TRY(readStream.read(weightsName.c_str(), weightStream, present));
    if (jointStream.values.size() != vertexCount || weightStream.values.size() != vertexCount) {
      return makeError("{}: {} has {} and {} has {} elements, but POSITION has {}", what, jointsName,
                       jointStream.values.size(), weightsName, weightStream.values.size(), vertexCount);
    }
    for (std::size_t vertex = 0; vertex < vertexCount; ++vertex) {
      SkinInfluence& influence = out.influences[vertex * sets + set];
      for (int component = 0; component < 4; ++component) {
        const float weight = weightStream.values[vertex][component];
        if (!std::isfinite(weight) || weight < 0.0f) {
          return makeError("{}: {} of vertex {} is {} (weights must be finite and not negative)", what, weightsName,
                           vertex, weight);
        }
        influence.weights[component] = weight;
        // Unsigned byte/short values convert to floats exactly (readFloatAccessor does not normalize them).
        influence.joints[static_cast<std::size_t>(component)] =
            static_cast<std::uint16_t>(jointStream.values[vertex][component]);
      }
    }
  }
  std::size_t normalized = 0;
  for (std::size_t vertex = 0; vertex < vertexCount; ++vertex) {
    float sum = 0.0f;
    for (std::uint32_t set = 0; set < sets; ++set) {
      const glm::vec4& weights = out.influences[vertex * sets + set].weights;
      sum += weights.x + weights.y + weights.z + weights.w;
    }
    if (std::abs(sum - 1.0f) <= kWeightSumTolerance) continue;
    ++normalized;
    if (sum > 0.0f) {
      for (std::uint32_t set = 0; set < sets; ++set) out.influences[vertex * sets + set].weights /= sum;
    } else {
      out.influences[vertex * sets].weights = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);
    }
  }
  if (normalized > 0) {
    warnings.add(fmt::format("{}: the skin weights of {} vertices do not sum to 1; normalized (all-zero ones bound "
                             "to their first joint)",
                             what, normalized));
  }
  return success();
}

Status readMorphTargets(const tinygltf::Primitive& primitive, std::size_t vertexCount, const tinygltf::Model& model,
                        const std::string& what, PrimitiveDeformation& out) {
  if (primitive.targets.empty()) return success();
  out.morphTargetCount = static_cast<std::uint32_t>(primitive.targets.size());
  // Bounded by what the accessors really hold: each target's POSITION must have vertexCount elements, and
  // readFloatAccessor checks the bytes exist before allocating; a target with no attribute costs zeros.
  out.deltas.assign(vertexCount * primitive.targets.size(), MorphDelta{});
  for (std::size_t target = 0; target < primitive.targets.size(); ++target) {
    for (const auto& [name, accessor] : primitive.targets[target]) {
      glm::vec3 MorphDelta::*member = nullptr;
      if (name == "POSITION") member = &MorphDelta::position;
      if (name == "NORMAL") member = &MorphDelta::normal;
      if (name == "TANGENT") member = &MorphDelta::tangent;
      if (member == nullptr) continue;  // e.g. TEXCOORD_n or COLOR_n targets: not applied
      const std::string where = fmt::format("{} morph target {} {}", what, target, name);
      auto stream = readFloatAccessor(model, accessor, where);
      if (!stream.ok()) return stream.error();
      if (stream->components != 3) {
        return makeError("{}: {} components per element (expected 3)", where, stream->components);
      }
      if (stream->values.size() != vertexCount) {
        return makeError("{}: {} elements, but the primitive's POSITION has {}", where, stream->values.size(),
                         vertexCount);
      }
      for (std::size_t vertex = 0; vertex < vertexCount; ++vertex) {
        const glm::vec3 delta(stream->values[vertex]);
        if (!std::isfinite(delta.x) || !std::isfinite(delta.y) || !std::isfinite(delta.z)) {
          return makeError("{}: the displacement of vertex {} is not finite", where, vertex);
        }
        out.deltas[target * vertexCount + vertex].*member = delta;
      }
    }
  }
  return success();
}

template <typename T>
std::vector<T> gatherPerVertex(const std::vector<T>& values, std::size_t stride, std::size_t groups,
                               std::size_t oldVertexCount, std::span<const std::uint32_t> order) {
  std::vector<T> result(order.size() * stride * groups);
  const std::size_t newVertexCount = order.size();
  for (std::size_t group = 0; group < groups; ++group) {
    for (std::size_t vertex = 0; vertex < newVertexCount; ++vertex) {
      for (std::size_t element = 0; element < stride; ++element) {
        result[(group * newVertexCount + vertex) * stride + element] =
            values[(group * oldVertexCount + order[vertex]) * stride + element];
      }
    }
  }
  return result;
}

glm::mat4 readMatrix(std::span<const std::uint8_t> bytes) {
  glm::mat4 matrix;
  std::memcpy(&matrix, bytes.data(), sizeof(matrix));  // glTF and glm are both column-major
  return matrix;
}

}  // namespace

Result<PrimitiveDeformation> readPrimitiveDeformation(const tinygltf::Primitive& primitive, std::size_t vertexCount,
                                                      const StreamReader& readStream, const std::string& what,
                                                      Warnings& warnings) {
  PrimitiveDeformation deformation;
  SALAMANDER_TRY(readInfluences(primitive, vertexCount, readStream, what, warnings, deformation));
  SALAMANDER_TRY(readMorphTargets(primitive, vertexCount, readStream.model, what, deformation));
  return deformation;
}

void PrimitiveDeformation::reorder(std::size_t oldVertexCount, std::span<const std::uint32_t> order) {
  if (influenceSets > 0) influences = gatherPerVertex(influences, influenceSets, 1, oldVertexCount, order);
  if (morphTargetCount > 0) deltas = gatherPerVertex(deltas, 1, morphTargetCount, oldVertexCount, order);
}

void appendDeformation(PrimitiveDeformation&& deformation, std::span<const Vertex> vertices, CpuScene& scene,
                       Primitive& primitive) {
  const std::size_t vertexCount = vertices.size();
  if (deformation.influenceSets > 0) {
    primitive.influenceOffset = static_cast<std::uint32_t>(scene.skinInfluences.size());
    primitive.influenceSets = deformation.influenceSets;
    for (std::size_t vertex = 0; vertex < vertexCount; ++vertex) {
      for (std::uint32_t set = 0; set < deformation.influenceSets; ++set) {
        const SkinInfluence& influence = deformation.influences[vertex * deformation.influenceSets + set];
        for (int component = 0; component < 4; ++component) {
          if (!(influence.weights[component] > 0.0f)) continue;
          const std::size_t joint = influence.joints[static_cast<std::size_t>(component)];
          if (joint >= primitive.jointBounds.size()) primitive.jointBounds.resize(joint + 1);
          primitive.jointBounds[joint].extend(vertices[vertex].position);
        }
      }
    }
    scene.skinInfluences.insert(scene.skinInfluences.end(), deformation.influences.begin(), deformation.influences.end());
  }
  if (deformation.morphTargetCount > 0) {
    primitive.morphOffset = static_cast<std::uint32_t>(scene.morphDeltas.size());
    primitive.morphTargetCount = deformation.morphTargetCount;
    primitive.morphDeltaBounds.assign(deformation.morphTargetCount, Bounds{});
    for (std::uint32_t target = 0; target < deformation.morphTargetCount; ++target) {
      Bounds& bounds = primitive.morphDeltaBounds[target];
      bounds.extend(glm::vec3(0.0f));  // a weight of 0 leaves the base shape
      for (std::size_t vertex = 0; vertex < vertexCount; ++vertex) {
        bounds.extend(deformation.deltas[target * vertexCount + vertex].position);
      }
    }
    scene.morphDeltas.insert(scene.morphDeltas.end(), deformation.deltas.begin(), deformation.deltas.end());
  }
}

Status loadSkins(const tinygltf::Model& model, CpuScene& scene) {
  scene.skins.reserve(model.skins.size());
  for (std::size_t index = 0; index < model.skins.size(); ++index) {
    const tinygltf::Skin& source = model.skins[index];
    const std::string what = fmt::format("skin {} '{}'", index, source.name);
    Skin skin;
    skin.name = source.name.empty() ? fmt::format("skin {}", index) : source.name;
    if (source.joints.empty()) return makeError("{}: has no joints", what);
    std::set<int> seen;
    for (const int joint : source.joints) {
      if (joint < 0 || static_cast<std::size_t>(joint) >= model.nodes.size()) {
        return makeError("{}: joint node {} does not exist ({} nodes)", what, joint, model.nodes.size());
      }
      if (!seen.insert(joint).second) return makeError("{}: node {} is listed twice as a joint", what, joint);
      skin.joints.push_back(static_cast<std::uint32_t>(joint));
    }
    if (source.skeleton < -1 || source.skeleton >= static_cast<int>(model.nodes.size())) {
      return makeError("{}: skeleton node {} does not exist ({} nodes)", what, source.skeleton, model.nodes.size());
    }
    skin.skeleton = source.skeleton;
    skin.inverseBindMatrices.assign(skin.joints.size(), glm::mat4(1.0f));
    if (source.inverseBindMatrices >= 0) {
      const std::string where = what + " inverseBindMatrices";
      if (static_cast<std::size_t>(source.inverseBindMatrices) >= model.accessors.size()) {
        return makeError("{}: accessor {} does not exist ({} accessors)", where, source.inverseBindMatrices,
                         model.accessors.size());
      }
      const tinygltf::Accessor& accessor = model.accessors[static_cast<std::size_t>(source.inverseBindMatrices)];
      if (accessor.type != TINYGLTF_TYPE_MAT4 || accessor.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT ||
          accessor.sparse.isSparse) {
        return makeError("{} (accessor {}): must be dense MAT4 FLOAT (type {}, componentType {})", where,
                         source.inverseBindMatrices, accessor.type, accessor.componentType);
      }
      if (accessor.count < skin.joints.size()) {
        return makeError("{} (accessor {}): {} matrices for {} joints", where, source.inverseBindMatrices,
                         accessor.count, skin.joints.size());
      }
      if (accessor.bufferView < 0) return makeError("{} (accessor {}): has no bufferView", where, source.inverseBindMatrices);
      auto view = bufferViewBytes(model, accessor.bufferView, where);
      if (!view.ok()) return view.error();
      const std::size_t stride =
          model.bufferViews[static_cast<std::size_t>(accessor.bufferView)].byteStride == 0
              ? sizeof(glm::mat4)
              : model.bufferViews[static_cast<std::size_t>(accessor.bufferView)].byteStride;
      const std::uint64_t end = accessor.byteOffset + (skin.joints.size() - 1) * std::uint64_t{stride} + sizeof(glm::mat4);
      if (stride < sizeof(glm::mat4) || end > view->size()) {
        return makeError("{} (accessor {}): {} matrices (stride {}) from offset {} exceed the bufferView's {} bytes",
                         where, source.inverseBindMatrices, skin.joints.size(), stride, accessor.byteOffset, view->size());
      }
      for (std::size_t joint = 0; joint < skin.joints.size(); ++joint) {
        const glm::mat4 value = readMatrix(view->subspan(accessor.byteOffset + joint * stride, sizeof(glm::mat4)));
        for (int column = 0; column < 4; ++column) {
          for (int row = 0; row < 4; ++row) {
            if (!std::isfinite(value[column][row])) {
              return makeError("{} (accessor {}): matrix {} is not finite", where, source.inverseBindMatrices, joint);
            }
          }
        }
        skin.inverseBindMatrices[joint] = value;
      }
    }
    scene.skins.push_back(std::move(skin));
  }
  return success();
}

Status checkSkinnedMesh(const CpuScene& scene, int skin, int mesh, const std::string& what) {
  const Mesh& target = scene.meshes[static_cast<std::size_t>(mesh)];
  const std::size_t jointCount = scene.skins[static_cast<std::size_t>(skin)].joints.size();
  for (std::size_t index = 0; index < target.primitives.size(); ++index) {
    const Primitive& primitive = target.primitives[index];
    if (primitive.jointBounds.size() > jointCount) {
      return makeError("{}: mesh {} '{}' primitive {} uses joint {}, but skin {} '{}' has {} joints", what, mesh,
                       target.name, index, primitive.jointBounds.size() - 1, skin,
                       scene.skins[static_cast<std::size_t>(skin)].name, jointCount);
    }
  }
  return success();
}

}  // namespace salamander::scene::gltf
