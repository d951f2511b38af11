#include "scene/cpu_scene.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "scene/mip_chain.h"
#include "scene/texture_cache.h"

namespace salamander::scene {
namespace {

bool finite(const glm::vec3& value) {
  return std::isfinite(value.x) && std::isfinite(value.y) && std::isfinite(value.z);
}

bool finite(const glm::mat4& matrix) {
  for (int column = 0; column < 4; ++column) {
    for (int row = 0; row < 4; ++row) {
      if (!std::isfinite(matrix[column][row])) return false;
    }
  }
  return true;
}

bool fail(std::string* problem, std::string message) {
  if (problem != nullptr) *problem = std::move(message);
  return false;
}

bool indexValid(int index, std::size_t count) { return index >= -1 && index < static_cast<int>(count); }

}  // namespace

// The box around the transformed box: centre maps through the matrix, the half extent through |M| (each
// output axis gathers the absolute contributions of the input axes). Exact for affine transforms.
Bounds Bounds::transformed(const glm::mat4& transform) const {
  if (!valid()) return *this;
  const glm::vec3 halfExtent = (maximum - minimum) * 0.5f;
  const glm::vec3 center = glm::vec3(transform * glm::vec4(this->center(), 1.0f));
  glm::vec3 extent(0.0f);
  for (int axis = 0; axis < 3; ++axis) {
    extent += glm::abs(glm::vec3(transform[axis])) * halfExtent[axis];
  }
  Bounds result;
  result.minimum = center - extent;
  result.maximum = center + extent;
  return result;
}

// KHR_texture_transform: uv' = T * R * S * (uv, 1). The rotation turns UVs counter-clockwise as seen in
// glTF's UV space (u right, v down), as the extension's prose says and as the sample model
// TextureTransformTest, Babylon.js, three.js and Blender implement it. Its GLSL listing has the transposed
// rotation (KhronosGroup/glTF issue #1563); we follow the implementations.
glm::mat3 TextureTransform::matrix() const {
  const float cosine = std::cos(rotation);
  const float sine = std::sin(rotation);
  // glm is column-major: each glm::vec3 below is a column.
  const glm::mat3 translationMatrix(glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f),
                                    glm::vec3(offset.x, offset.y, 1.0f));
  const glm::mat3 rotationMatrix(glm::vec3(cosine, -sine, 0.0f), glm::vec3(sine, cosine, 0.0f),
                                 glm::vec3(0.0f, 0.0f, 1.0f));
  const glm::mat3 scaleMatrix(glm::vec3(scale.x, 0.0f, 0.0f), glm::vec3(0.0f, scale.y, 0.0f),
                              glm::vec3(0.0f, 0.0f, 1.0f));
  return translationMatrix * rotationMatrix * scaleMatrix;
}

std::size_t CpuScene::primitiveCount() const {
  std::size_t count = 0;
  for (const Mesh& mesh : meshes) count += mesh.primitives.size();
  return count;
}

std::size_t CpuScene::triangleCount() const {
  std::size_t count = 0;
  for (const MeshInstance& instance : instances) {
    if (instance.mesh < 0 || static_cast<std::size_t>(instance.mesh) >= meshes.size()) continue;
    for (const Primitive& primitive : meshes[static_cast<std::size_t>(instance.mesh)].primitives) {
      count += primitive.indexCount / 3;
    }
  }
  return count;
}

bool validateScene(const CpuScene& scene, std::string* problem) {
  for (std::size_t meshIndex = 0; meshIndex < scene.meshes.size(); ++meshIndex) {
    const Mesh& mesh = scene.meshes[meshIndex];
    for (std::size_t primitiveIndex = 0; primitiveIndex < mesh.primitives.size(); ++primitiveIndex) {
      const Primitive& primitive = mesh.primitives[primitiveIndex];
      const std::string where = fmt::format("mesh {} '{}' primitive {}", meshIndex, mesh.name, primitiveIndex);
      // 64-bit sums: the 32-bit fields cannot overflow them.
      if (std::uint64_t{primitive.firstIndex} + primitive.indexCount > scene.indices.size()) {
        return fail(problem, fmt::format("{}: indices [{}, +{}) exceed the {} indices", where, primitive.firstIndex,
                                         primitive.indexCount, scene.indices.size()));
      }
      if (std::uint64_t{primitive.vertexOffset} + primitive.vertexCount > scene.vertices.size()) {
        return fail(problem, fmt::format("{}: vertices [{}, +{}) exceed the {} vertices", where,
                                         primitive.vertexOffset, primitive.vertexCount, scene.vertices.size()));
      }
      for (std::uint32_t offset = 0; offset < primitive.indexCount; ++offset) {
        const std::uint32_t index = scene.indices[primitive.firstIndex + offset];
        if (index >= primitive.vertexCount) {
          return fail(problem, fmt::format("{}: index {} is not below its vertex count {}", where, index,
                                           primitive.vertexCount));
        }
      }
      for (std::uint32_t vertex = 0; vertex < primitive.vertexCount; ++vertex) {
        if (!finite(scene.vertices[primitive.vertexOffset + vertex].position)) {
          return fail(problem, fmt::format("{}: vertex {} has a non-finite position", where, vertex));
        }
      }
      if (!indexValid(primitive.material, scene.materials.size())) {
        return fail(problem, fmt::format("{}: material {} out of range", where, primitive.material));
      }
      if (std::uint64_t{primitive.influenceOffset} + std::uint64_t{primitive.vertexCount} * primitive.influenceSets >
          scene.skinInfluences.size()) {
        return fail(problem, fmt::format("{}: skin influences exceed the {} stored", where, scene.skinInfluences.size()));
      }
      if (std::uint64_t{primitive.morphOffset} + std::uint64_t{primitive.vertexCount} * primitive.morphTargetCount >
              scene.morphDeltas.size() ||
          primitive.morphDeltaBounds.size() != primitive.morphTargetCount ||
          primitive.morphTargetCount != mesh.morphTargetCount) {
        return fail(problem, fmt::format("{}: {} morph targets do not match the mesh's {} or the {} deltas stored",
                                         where, primitive.morphTargetCount, mesh.morphTargetCount,
                                         scene.morphDeltas.size()));
      }
    }
    if (mesh.weights.size() != mesh.morphTargetCount) {
      return fail(problem, fmt::format("mesh {} '{}': {} default weights for {} morph targets", meshIndex, mesh.name,
                                       mesh.weights.size(), mesh.morphTargetCount));
    }
  }
  for (std::size_t index = 0; index < scene.skins.size(); ++index) {
    const Skin& skin = scene.skins[index];
    if (skin.joints.empty() || skin.inverseBindMatrices.size() != skin.joints.size()) {
      return fail(problem, fmt::format("skin {}: {} joints with {} inverse bind matrices", index, skin.joints.size(),
                                       skin.inverseBindMatrices.size()));
    }
    for (const std::uint32_t joint : skin.joints) {
      if (joint >= scene.nodes.size()) return fail(problem, fmt::format("skin {}: joint node {} out of range", index, joint));
    }
  }
  for (const SkinInfluence& influence : scene.skinInfluences) {
    if (!finite(glm::vec3(influence.weights)) || !std::isfinite(influence.weights.w)) {
      return fail(problem, "a skin weight is not finite");
    }
  }
  for (std::size_t index = 0; index < scene.materials.size(); ++index) {
    const Material& material = scene.materials[index];
    std::vector<const TextureSlot*> slots;
    for (const MaterialTextureSlot& slot : materialTextureSlots(material)) slots.push_back(slot.slot);
    for (const MaterialTextureSlot& slot : extensionTextureSlots(material)) slots.push_back(slot.slot);
    for (const TextureSlot* slot : slots) {
      if (!indexValid(slot->texture, scene.textures.size())) {
        return fail(problem, fmt::format("material {}: texture {} out of range", index, slot->texture));
      }
      if (slot->texCoord != 0 && slot->texCoord != 1) {
        return fail(problem, fmt::format("material {}: texCoord {} is not 0 or 1", index, slot->texCoord));
      }
    }
  }
  for (std::size_t index = 0; index < scene.textures.size(); ++index) {
    const Texture& texture = scene.textures[index];
    if (!indexValid(texture.image, scene.images.size()) || !indexValid(texture.sampler, scene.samplers.size())) {
      return fail(problem, fmt::format("texture {}: image {} or sampler {} out of range", index, texture.image,
                                       texture.sampler));
    }
  }
  for (std::size_t index = 0; index < scene.images.size(); ++index) {
    const Image& image = scene.images[index];
    if (image.cachedPixels) {
      if (image.cachedPixels->width() != image.width || image.cachedPixels->height() != image.height ||
          !image.rgba8.empty() || !image.mipChains[0].empty() || !image.mipChains[1].empty()) {
        return fail(problem, fmt::format("image {}: {}x{} with pixels both in memory and in a {}x{} cache entry",
                                         index, image.width, image.height, image.cachedPixels->width(),
                                         image.cachedPixels->height()));
      }
      continue;
    }
    if (std::uint64_t{image.width} * image.height * 4 != image.rgba8.size()) {
      return fail(problem, fmt::format("image {}: {}x{} does not match its {} bytes", index, image.width,
                                       image.height, image.rgba8.size()));
    }
    for (const std::vector<std::uint8_t>& chain : image.mipChains) {
      if (!chain.empty() && chain.size() != mipChainBytes(image.width, image.height)) {
        return fail(problem, fmt::format("image {}: a mip chain of {} bytes for {}x{}", index, chain.size(),
                                         image.width, image.height));
      }
    }
  }
  for (std::size_t index = 0; index < scene.nodes.size(); ++index) {
    const Node& node = scene.nodes[index];
    if (!indexValid(node.mesh, scene.meshes.size()) || !indexValid(node.camera, scene.cameras.size()) ||
        !indexValid(node.light, scene.lights.size())) {
      return fail(problem, fmt::format("node {}: mesh, camera or light index out of range", index));
    }
    for (const int child : node.children) {
      if (child < 0 || static_cast<std::size_t>(child) >= scene.nodes.size()) {
        return fail(problem, fmt::format("node {}: child {} out of range", index, child));
      }
    }
    if (!finite(node.world)) return fail(problem, fmt::format("node {}: non-finite world transform", index));
    if (node.parent != -1) {
      if (node.parent < 0 || static_cast<std::size_t>(node.parent) >= scene.nodes.size()) {
        return fail(problem, fmt::format("node {}: parent {} out of range", index, node.parent));
      }
      const std::vector<int>& siblings = scene.nodes[static_cast<std::size_t>(node.parent)].children;
      if (std::find(siblings.begin(), siblings.end(), static_cast<int>(index)) == siblings.end()) {
        return fail(problem, fmt::format("node {}: parent {} does not list it as a child", index, node.parent));
      }
    }
  }
  if (!validateAnimations(scene.animations, scene.nodes.size(), problem)) return false;
  for (const int root : scene.rootNodes) {
    if (root < 0 || static_cast<std::size_t>(root) >= scene.nodes.size()) {
      return fail(problem, fmt::format("root node {} out of range", root));
    }
  }
  for (std::size_t index = 0; index < scene.instances.size(); ++index) {
    const MeshInstance& instance = scene.instances[index];
    if (instance.mesh < 0 || static_cast<std::size_t>(instance.mesh) >= scene.meshes.size()) {
      return fail(problem, fmt::format("instance {}: mesh {} out of range", index, instance.mesh));
    }
    if (!indexValid(instance.node, scene.nodes.size())) {
      return fail(problem, fmt::format("instance {}: node {} out of range", index, instance.node));
    }
    if (!finite(instance.world)) return fail(problem, fmt::format("instance {}: non-finite transform", index));
    if (!indexValid(instance.skin, scene.skins.size())) {
      return fail(problem, fmt::format("instance {}: skin {} out of range", index, instance.skin));
    }
    const Mesh& mesh = scene.meshes[static_cast<std::size_t>(instance.mesh)];
    if (!instance.morphWeights.empty() && instance.morphWeights.size() != mesh.morphTargetCount) {
      return fail(problem, fmt::format("instance {}: {} morph weights for {} targets", index,
                                       instance.morphWeights.size(), mesh.morphTargetCount));
    }
    if (instance.skinned()) {
      const std::size_t jointCount = scene.skins[static_cast<std::size_t>(instance.skin)].joints.size();
      for (const Primitive& primitive : mesh.primitives) {
        if (primitive.jointBounds.size() > jointCount) {
          return fail(problem, fmt::format("instance {}: its mesh names joint {} of a skin with {} joints", index,
                                           primitive.jointBounds.size() - 1, jointCount));
        }
      }
    }
  }
  for (std::size_t index = 0; index < scene.lights.size(); ++index) {
    const Light& light = scene.lights[index];
    if (!finite(light.color) || !finite(light.position) || !finite(light.direction) ||
        !std::isfinite(light.intensity) || !std::isfinite(light.range) || !std::isfinite(light.innerConeAngle) ||
        !std::isfinite(light.outerConeAngle)) {
      return fail(problem, fmt::format("light {} '{}': a value is not finite", index, light.name));
    }
  }
  for (std::size_t index = 0; index < scene.cameras.size(); ++index) {
    if (!finite(scene.cameras[index].world)) {
      return fail(problem, fmt::format("camera {}: non-finite transform", index));
    }
  }
  return true;
}

}  // namespace salamander::scene
