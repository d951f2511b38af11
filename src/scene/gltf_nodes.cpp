// glTF nodes -> CpuScene nodes, world matrices, mesh instances, world-space cameras and lights, bounds.
//
// The hierarchy must be a forest: a node with two parents, a node that is its own ancestor, or an index out of
// range is an error (checked before any traversal, so a cyclic file cannot hang the loader). Only nodes reachable
// from the chosen scene's roots produce instances, cameras and lights; every node still gets its world matrix.
// A glTF camera or light used by several nodes yields one CpuScene camera/light per node (they are placed in
// world space); Node::camera and Node::light index those, and are -1 on nodes outside the scene.
#include <algorithm>
#include <cmath>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "scene/gltf_deformation.h"
#include "scene/gltf_internal.h"

namespace salamander::scene::gltf {
namespace {

bool finite(const glm::mat4& matrix) {
  for (int column = 0; column < 4; ++column) {
    for (int row = 0; row < 4; ++row) {
      if (!std::isfinite(matrix[column][row])) return false;
    }
  }
  return true;
}

std::string nodeName(const tinygltf::Model& model, int index) {
  return fmt::format("node {} '{}'", index, model.nodes[static_cast<std::size_t>(index)].name);
}

// A node's local transform: its matrix (hasMatrix) or its TRS, checked.
struct LocalTransform {
  glm::mat4 matrix{1.0f};
  NodeTransform transform;
  bool hasMatrix = false;
};

Result<LocalTransform> localTransform(const tinygltf::Node& node, const std::string& what) {
  LocalTransform local;
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16) return makeError("{}: matrix has {} values, not 16", what, node.matrix.size());
    local.hasMatrix = true;
    for (int column = 0; column < 4; ++column) {
      for (int row = 0; row < 4; ++row) {
        // glTF matrices are column-major, like glm's.
        local.matrix[column][row] = static_cast<float>(node.matrix[static_cast<std::size_t>(column * 4 + row)]);
      }
    }
  } else {
    if (!node.translation.empty() && node.translation.size() != 3) {
      return makeError("{}: translation has {} values, not 3", what, node.translation.size());
    }
    if (!node.rotation.empty() && node.rotation.size() != 4) {
      return makeError("{}: rotation has {} values, not 4", what, node.rotation.size());
    }
    if (!node.scale.empty() && node.scale.size() != 3) {
      return makeError("{}: scale has {} values, not 3", what, node.scale.size());
    }
    NodeTransform& transform = local.transform;
    if (!node.translation.empty()) {
      transform.translation = glm::vec3(node.translation[0], node.translation[1], node.translation[2]);
    }
    if (!node.rotation.empty()) {
      // glTF stores x, y, z, w; glm's constructor takes w first.
      transform.rotation = glm::quat(static_cast<float>(node.rotation[3]), static_cast<float>(node.rotation[0]),
                                     static_cast<float>(node.rotation[1]), static_cast<float>(node.rotation[2]));
      const float length = glm::length(transform.rotation);
      if (length > 0.0f && std::isfinite(length)) transform.rotation /= length;
    }
    if (!node.scale.empty()) transform.scale = glm::vec3(node.scale[0], node.scale[1], node.scale[2]);
    local.matrix = transform.matrix();
  }
  if (!finite(local.matrix)) return makeError("{}: transform is not finite", what);
  return local;
}

// A KHR_lights_punctual definition, before a node places it.
Result<std::optional<Light>> convertLight(const tinygltf::Light& source, std::size_t index, Warnings& warnings) {
  const std::string what = fmt::format("light {} '{}'", index, source.name);
  Light light;
  light.name = source.name.empty() ? fmt::format("light {}", index) : source.name;
  if (source.type == "directional") {
    light.type = LightType::Directional;
  } else if (source.type == "point") {
    light.type = LightType::Point;
  } else if (source.type == "spot") {
    light.type = LightType::Spot;
  } else {
    warnings.add(fmt::format("{}: unknown type '{}'; light ignored", what, source.type));
    return std::optional<Light>{};
  }
  if (!source.color.empty()) {
    if (source.color.size() != 3) return makeError("{}: color has {} values, not 3", what, source.color.size());
    light.color = glm::vec3(source.color[0], source.color[1], source.color[2]);
  }
  light.intensity = static_cast<float>(source.intensity);
  light.range = static_cast<float>(source.range);
  light.innerConeAngle = static_cast<float>(source.spot.innerConeAngle);
  light.outerConeAngle = static_cast<float>(source.spot.outerConeAngle);
  if (!std::isfinite(light.color.r) || !std::isfinite(light.color.g) || !std::isfinite(light.color.b)) {
    return makeError("{}: color is not finite", what);
  }
  if (!std::isfinite(light.intensity)) return makeError("{}: intensity is not finite", what);
  if (!std::isfinite(light.range)) return makeError("{}: range is not finite", what);
  if (!std::isfinite(light.innerConeAngle) || !std::isfinite(light.outerConeAngle)) {
    return makeError("{}: spot cone angles are not finite", what);
  }
  if (light.range < 0.0f) return makeError("{}: range {} is negative", what, light.range);
  if (light.intensity < 0.0f) return makeError("{}: intensity {} is negative", what, light.intensity);
  if (light.type == LightType::Spot) {
    // glTF: 0 <= inner < outer <= pi/2.
    constexpr float kHalfPi = 1.5707964f;
    const float outer = std::clamp(light.outerConeAngle, 0.0f, kHalfPi);
    const float inner = std::clamp(light.innerConeAngle, 0.0f, outer);
    if (outer != light.outerConeAngle || inner != light.innerConeAngle) {
      warnings.add(fmt::format("{}: cone angles ({}, {}) clamped to ({}, {})", what, light.innerConeAngle,
                               light.outerConeAngle, inner, outer));
    }
    light.innerConeAngle = inner;
    light.outerConeAngle = outer;
  }
  return std::optional<Light>{light};
}

Result<Camera> convertCamera(const tinygltf::Camera& source, std::size_t index, Warnings& warnings) {
  const std::string what = fmt::format("camera {} '{}'", index, source.name);
  Camera camera;
  camera.name = source.name.empty() ? fmt::format("camera {}", index) : source.name;
  if (source.type == "perspective") {
    const tinygltf::PerspectiveCamera& perspective = source.perspective;
    if (perspective.yfov > 0.0) camera.yfov = static_cast<float>(perspective.yfov);
    camera.aspectRatio = static_cast<float>(std::max(perspective.aspectRatio, 0.0));
    if (perspective.znear > 0.0) camera.znear = static_cast<float>(perspective.znear);
    camera.zfar = static_cast<float>(std::max(perspective.zfar, 0.0));
  } else {
    // The renderer has perspective projection only; keep the placement and the depth range.
    warnings.add(fmt::format("{}: type '{}' is approximated by a perspective camera", what, source.type));
    if (source.orthographic.znear > 0.0) camera.znear = static_cast<float>(source.orthographic.znear);
    camera.zfar = static_cast<float>(std::max(source.orthographic.zfar, 0.0));
  }
  if (!std::isfinite(camera.yfov) || !std::isfinite(camera.aspectRatio) || !std::isfinite(camera.znear) ||
      !std::isfinite(camera.zfar)) {
    return makeError("{}: a projection value is not finite", what);
  }
  return camera;
}

// The KHR_lights_punctual light a node uses, or -1.
Result<int> nodeLight(const tinygltf::Node& node, std::size_t lightCount, const std::string& what) {
  const auto found = node.extensions.find("KHR_lights_punctual");
  if (found == node.extensions.end() || !found->second.IsObject() || !found->second.Has("light")) return -1;
  const tinygltf::Value& light = found->second.Get("light");
  if (!light.IsInt() || light.GetNumberAsInt() < 0 || static_cast<std::size_t>(light.GetNumberAsInt()) >= lightCount) {
    return makeError("{}: KHR_lights_punctual light is not an index below {}", what, lightCount);
  }
  return light.GetNumberAsInt();
}

// EXT_mesh_gpu_instancing: at most this many instances a node (each becomes a MeshInstance with its draws).
constexpr std::size_t kMaxGpuInstances = std::size_t{1} << 16;

// The EXT_mesh_gpu_instancing transforms of a node (TRANSLATION, ROTATION, SCALE accessors of one count;
// a missing one is the identity), or nothing when the node does not use the extension.
Result<std::optional<std::vector<glm::mat4>>> gpuInstanceTransforms(const tinygltf::Model& model,
                                                                    const tinygltf::Node& node,
                                                                    const std::string& what) {
  const auto found = node.extensions.find("EXT_mesh_gpu_instancing");
  if (found == node.extensions.end()) return std::optional<std::vector<glm::mat4>>{};
  const std::string where = what + " EXT_mesh_gpu_instancing";
  if (!found->second.IsObject() || !found->second.Has("attributes") || !found->second.Get("attributes").IsObject()) {
    return makeError("{}: has no attributes object", where);
  }
  const tinygltf::Value& attributes = found->second.Get("attributes");
  std::optional<std::size_t> count;
  std::array<AttributeStream, 3> streams;  // translation, rotation, scale
  const std::array<const char*, 3> names = {"TRANSLATION", "ROTATION", "SCALE"};
  for (std::size_t index = 0; index < names.size(); ++index) {
    if (!attributes.Has(names[index])) continue;
    const tinygltf::Value& accessor = attributes.Get(names[index]);
    if (!accessor.IsInt()) return makeError("{}: {} is not an accessor index", where, names[index]);
    auto stream = readFloatAccessor(model, accessor.GetNumberAsInt(), fmt::format("{} {}", where, names[index]));
    if (!stream.ok()) return stream.error();
    const int expected = index == 1 ? 4 : 3;
    if (stream->components != expected) {
      return makeError("{}: {} has {} components, not {}", where, names[index], stream->components, expected);
    }
    if (count && *count != stream->values.size()) {
      return makeError("{}: {} has {} elements, the other attributes {}", where, names[index], stream->values.size(), *count);
    }
    count = stream->values.size();
    streams[index] = std::move(stream).value();
  }
  if (!count) return makeError("{}: none of TRANSLATION, ROTATION, SCALE is given", where);
  if (*count > kMaxGpuInstances) {
    return makeError("{}: {} instances are more than the supported {}", where, *count, kMaxGpuInstances);
  }
  std::vector<glm::mat4> transforms(*count);
  for (std::size_t instance = 0; instance < *count; ++instance) {
    NodeTransform transform;
    if (!streams[0].values.empty()) transform.translation = glm::vec3(streams[0].values[instance]);
    if (!streams[1].values.empty()) {
      const glm::vec4 value = streams[1].values[instance];
      transform.rotation = glm::quat(value.w, value.x, value.y, value.z);
      const float length = glm::length(transform.rotation);
      if (length > 0.0f && std::isfinite(length)) transform.rotation /= length;
    }
    if (!streams[2].values.empty()) transform.scale = glm::vec3(streams[2].values[instance]);
    transforms[instance] = transform.matrix();
    if (!finite(transforms[instance])) return makeError("{}: instance {} is not finite", where, instance);
  }
  return std::optional<std::vector<glm::mat4>>{std::move(transforms)};
}

// The instances of a node with a mesh: one, or one per EXT_mesh_gpu_instancing instance; with the node's
// skin (checked against the mesh's joints) and morph weights.
Status addMeshInstances(const tinygltf::Model& model, int index, CpuScene& scene, Warnings& warnings) {
  const tinygltf::Node& source = model.nodes[static_cast<std::size_t>(index)];
  const Node& node = scene.nodes[static_cast<std::size_t>(index)];
  const std::string what = nodeName(model, index);
  const Mesh& mesh = scene.meshes[static_cast<std::size_t>(node.mesh)];
  MeshInstance instance;
  instance.mesh = node.mesh;
  instance.node = index;
  if (source.skin < -1 || source.skin >= static_cast<int>(scene.skins.size())) {
    return makeError("{}: skin {} does not exist ({} skins)", what, source.skin, scene.skins.size());
  }
  if (source.skin >= 0) {
    const bool influenced = std::any_of(mesh.primitives.begin(), mesh.primitives.end(),
                                        [](const Primitive& primitive) { return primitive.influenceSets > 0; });
    if (!influenced) {
      warnings.add(fmt::format("{}: has skin {} but mesh {} '{}' has no JOINTS_0/WEIGHTS_0; drawn without the skin",
                               what, source.skin, node.mesh, mesh.name));
    } else {
      SALAMANDER_TRY(checkSkinnedMesh(scene, source.skin, node.mesh, what));
      instance.skin = source.skin;
    }
  }
  if (!source.weights.empty()) {
    if (source.weights.size() != mesh.morphTargetCount) {
      warnings.add(fmt::format("{}: {} morph weights for the {} targets of mesh {}; the mesh's weights are used", what,
                               source.weights.size(), mesh.morphTargetCount, node.mesh));
    } else {
      for (const double weight : source.weights) {
        if (!std::isfinite(weight)) return makeError("{}: a morph weight is not finite", what);
        instance.morphWeights.push_back(static_cast<float>(weight));
      }
    }
  }
  auto transforms = gpuInstanceTransforms(model, source, what);
  if (!transforms.ok()) return transforms.error();
  const std::vector<glm::mat4> identity = {glm::mat4(1.0f)};
  for (const glm::mat4& transform : transforms->has_value() ? **transforms : identity) {
    instance.instanceTransform = transform;
    // A skinned mesh is placed by its joints alone (see MeshInstance::skin).
    instance.world = instance.skinned() ? transform : node.world * transform;
    instance.mirrored = glm::determinant(instance.world) < 0.0f;
    scene.instances.push_back(instance);
  }
  return success();
}

}  // namespace

Status loadNodes(const tinygltf::Model& model, int sceneIndex, CpuScene& scene, Warnings& warnings) {
  std::vector<std::optional<Light>> lightDefinitions;
  for (std::size_t index = 0; index < model.lights.size(); ++index) {
    auto light = convertLight(model.lights[index], index, warnings);
    if (!light.ok()) return light.error();
    lightDefinitions.push_back(std::move(light).value());
  }
  std::vector<Camera> cameraDefinitions;
  for (std::size_t index = 0; index < model.cameras.size(); ++index) {
    auto camera = convertCamera(model.cameras[index], index, warnings);
    if (!camera.ok()) return camera.error();
    cameraDefinitions.push_back(std::move(camera).value());
  }

  // Nodes, with every index and the forest shape checked before any traversal.
  const int nodeCount = static_cast<int>(model.nodes.size());
  std::vector<int> parents(model.nodes.size(), -1);
  std::vector<int> lightOfNode(model.nodes.size(), -1);
  scene.nodes.resize(model.nodes.size());
  for (int index = 0; index < nodeCount; ++index) {
    const tinygltf::Node& source = model.nodes[static_cast<std::size_t>(index)];
    const std::string what = nodeName(model, index);
    Node& node = scene.nodes[static_cast<std::size_t>(index)];
    node.name = source.name.empty() ? fmt::format("node {}", index) : source.name;
    auto local = localTransform(source, what);
    if (!local.ok()) return local.error();
    node.local = local->matrix;
    node.transform = local->transform;
    node.hasMatrix = local->hasMatrix;
    if (source.mesh < -1 || source.mesh >= static_cast<int>(model.meshes.size())) {
      return makeError("{}: mesh {} does not exist ({} meshes)", what, source.mesh, model.meshes.size());
    }
    node.mesh = source.mesh;
    if (source.camera < -1 || source.camera >= static_cast<int>(model.cameras.size())) {
      return makeError("{}: camera {} does not exist ({} cameras)", what, source.camera, model.cameras.size());
    }
    auto light = nodeLight(source, model.lights.size(), what);
    if (!light.ok()) return light.error();
    lightOfNode[static_cast<std::size_t>(index)] = light.value();
    for (const int child : source.children) {
      if (child < 0 || child >= nodeCount) {
        return makeError("{}: child {} does not exist ({} nodes)", what, child, nodeCount);
      }
      if (child == index) return makeError("{}: is its own child (cyclic node hierarchy)", what);
      int& parent = parents[static_cast<std::size_t>(child)];
      if (parent != -1) {
        return makeError("{} has two parents, node {} and node {} (the hierarchy must be a tree)",
                         nodeName(model, child), parent, index);
      }
      parent = index;
      scene.nodes[static_cast<std::size_t>(child)].parent = index;
      node.children.push_back(child);
    }
  }

  // World matrices, parents before children. With at most one parent per node, any node not reached from
  // the parentless ones lies on a cycle.
  std::vector<bool> reached(model.nodes.size(), false);
  std::vector<int> stack;
  for (int index = 0; index < nodeCount; ++index) {
    if (parents[static_cast<std::size_t>(index)] == -1) stack.push_back(index);
  }
  while (!stack.empty()) {
    const int index = stack.back();
    stack.pop_back();
    reached[static_cast<std::size_t>(index)] = true;
    Node& node = scene.nodes[static_cast<std::size_t>(index)];
    const int parent = parents[static_cast<std::size_t>(index)];
    node.world = parent == -1 ? node.local : scene.nodes[static_cast<std::size_t>(parent)].world * node.local;
    if (!finite(node.world)) return makeError("{}: world transform is not finite", nodeName(model, index));
    for (const int child : node.children) stack.push_back(child);
  }
  for (int index = 0; index < nodeCount; ++index) {
    if (!reached[static_cast<std::size_t>(index)]) {
      return makeError("{} is part of a cyclic node hierarchy", nodeName(model, index));
    }
  }

  // The scene's roots.
  if (sceneIndex >= static_cast<int>(model.scenes.size())) {
    return makeError("scene {} does not exist ({} scenes)", sceneIndex, model.scenes.size());
  }
  if (sceneIndex < 0) sceneIndex = model.defaultScene;
  if (sceneIndex >= static_cast<int>(model.scenes.size())) {
    return makeError("default scene {} does not exist ({} scenes)", sceneIndex, model.scenes.size());
  }
  if (sceneIndex < 0 && !model.scenes.empty()) sceneIndex = 0;
  if (sceneIndex >= 0) {
    const tinygltf::Scene& source = model.scenes[static_cast<std::size_t>(sceneIndex)];
    if (!source.name.empty()) scene.name = source.name;
    std::vector<bool> listed(model.nodes.size(), false);
    for (const int root : source.nodes) {
      if (root < 0 || root >= nodeCount) {
        return makeError("scene {}: node {} does not exist ({} nodes)", sceneIndex, root, nodeCount);
      }
      if (parents[static_cast<std::size_t>(root)] != -1) {
        return makeError("scene {}: {} is listed as a root but is a child of node {}", sceneIndex,
                         nodeName(model, root), parents[static_cast<std::size_t>(root)]);
      }
      if (listed[static_cast<std::size_t>(root)]) {
        return makeError("scene {}: {} is listed twice", sceneIndex, nodeName(model, root));
      }
      listed[static_cast<std::size_t>(root)] = true;
      scene.rootNodes.push_back(root);
    }
  } else {
    // No scene at all: glTF says nothing is to be shown, but a viewer is more useful showing every root.
    for (int index = 0; index < nodeCount; ++index) {
      if (parents[static_cast<std::size_t>(index)] == -1) scene.rootNodes.push_back(index);
    }
    if (nodeCount > 0) warnings.add("no scene is defined; showing every root node");
  }

  // Instances, cameras and lights of the scene, in hierarchy order (roots as listed, children in order).
  stack.assign(scene.rootNodes.rbegin(), scene.rootNodes.rend());
  while (!stack.empty()) {
    const int index = stack.back();
    stack.pop_back();
    Node& node = scene.nodes[static_cast<std::size_t>(index)];
    const glm::mat4& world = node.world;
    if (node.mesh >= 0) SALAMANDER_TRY(addMeshInstances(model, index, scene, warnings));
    const int sourceCamera = model.nodes[static_cast<std::size_t>(index)].camera;
    if (sourceCamera >= 0) {
      Camera camera = cameraDefinitions[static_cast<std::size_t>(sourceCamera)];
      // Cameras are picked by name (--camera); an unnamed one takes its node's name.
      const tinygltf::Node& sourceNode = model.nodes[static_cast<std::size_t>(index)];
      if (model.cameras[static_cast<std::size_t>(sourceCamera)].name.empty() && !sourceNode.name.empty()) {
        camera.name = sourceNode.name;
      }
      camera.world = world;
      node.camera = static_cast<int>(scene.cameras.size());
      scene.cameras.push_back(camera);
    }
    const int sourceLight = lightOfNode[static_cast<std::size_t>(index)];
    if (sourceLight >= 0 && lightDefinitions[static_cast<std::size_t>(sourceLight)]) {
      Light light = *lightDefinitions[static_cast<std::size_t>(sourceLight)];
      light.position = glm::vec3(world[3]);
      const glm::vec3 direction = glm::mat3(world) * glm::vec3(0.0f, 0.0f, -1.0f);
      const float length = glm::length(direction);
      if (!(length > 0.0f) || !std::isfinite(length)) {
        return makeError("{}: light '{}' has no direction (degenerate transform)", nodeName(model, index), light.name);
      }
      light.direction = direction / length;
      node.light = static_cast<int>(scene.lights.size());
      scene.lights.push_back(light);
    }
    for (auto child = node.children.rbegin(); child != node.children.rend(); ++child) stack.push_back(*child);
  }

  return success();
}

}  // namespace salamander::scene::gltf
