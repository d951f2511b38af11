// CpuScene: everything a scene file (or the default-scene generator) produces, in memory, before any GPU
// upload. This module never includes Vulkan. Invariants (established by every producer, checked by
// validateScene): every index is < the primitive's vertexCount; every material/texture/image/sampler
// index is -1 or in range; positions, lights and transforms are finite; instances are flattened in world space;
// a node's parent is -1 or the node that lists it as a child; animations satisfy validateAnimations;
// an image's mip chains are empty or of its chain's size; an image's pixels are in memory (rgba8 of its
// size) or on disk (cachedPixels of its size, rgba8 and mipChains empty), never both.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/animation.h"
#include "scene/meshlets.h"
#include "shared/scene_types.h"

namespace salamander::scene {

using shared::Vertex;

struct Bounds {
  glm::vec3 minimum{1e30f};
  glm::vec3 maximum{-1e30f};
  [[nodiscard]] bool valid() const { return minimum.x <= maximum.x; }
  void extend(const glm::vec3& point) {
    minimum = glm::min(minimum, point);
    maximum = glm::max(maximum, point);
  }
  void extend(const Bounds& other) {
    if (other.valid()) { extend(other.minimum); extend(other.maximum); }
  }
  [[nodiscard]] glm::vec3 center() const { return (minimum + maximum) * 0.5f; }
  [[nodiscard]] float radius() const { return glm::length(maximum - minimum) * 0.5f; }
  [[nodiscard]] Bounds transformed(const glm::mat4& transform) const;
};

enum class AlphaMode : std::uint32_t { Opaque = 0, Mask = 1, Blend = 2 };

// How a texture's texels are read. glTF 2.0: base colour and emissive textures are sRGB-encoded, the other
// material textures linear. It belongs to the material slot, not to the image: one image may serve both.
enum class ColorSpace : std::uint8_t { Srgb = 0, Linear = 1 };
inline constexpr std::size_t kColorSpaceCount = 2;
// A set of colour spaces: bit (1 << ColorSpace) for each member.
using ColorSpaces = std::uint8_t;
constexpr ColorSpaces colorSpaceBit(ColorSpace space) {
  return static_cast<ColorSpaces>(1u << static_cast<unsigned>(space));
}
inline constexpr ColorSpaces kAllColorSpaces = 0b11;

class CachedPixels;  // scene/texture_cache.h

// A decoded image, always RGBA8. Whether it is sRGB or linear depends on the material slot that uses it
// (materialTextureSlots); the uploader picks the Vulkan format from that usage.
// Its pixels are in memory (rgba8, mipChains), or, for a texture cache hit the loader was asked to leave
// on disk (GltfLoadOptions::keepCachedPixelsOnDisk), in that verified cache entry (cachedPixels; rgba8
// and mipChains are then empty): the uploader reads them from there straight into staging memory, and
// CachedPixels::load brings them into memory for anyone else.
struct Image {
  std::string name;  // file name or "image N"
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint8_t> rgba8;  // mip level 0
  // Levels 1.. of the mip chain, per colour space (the filter differs), packed one after another; sizes and
  // filter in scene/mip_chain.h. The glTF loader fills the chains of the colour spaces the materials sample
  // the image in (decoded once on its worker threads, or read from the texture cache). An empty chain has
  // not been made and the uploader makes it. Whoever changes rgba8 afterwards must clear these: nothing
  // checks them against it.
  std::array<std::vector<std::uint8_t>, kColorSpaceCount> mipChains;
  bool isFallback = false;  // true when the file was missing/undecodable and a checker was substituted
  std::shared_ptr<const CachedPixels> cachedPixels;  // set only while the pixels are on disk (see above)

  [[nodiscard]] std::vector<std::uint8_t>& mipChain(ColorSpace space) {
    return mipChains[static_cast<std::size_t>(space)];
  }
  [[nodiscard]] const std::vector<std::uint8_t>& mipChain(ColorSpace space) const {
    return mipChains[static_cast<std::size_t>(space)];
  }
};

enum class Filter : std::uint8_t { Nearest, Linear };
enum class Wrap : std::uint8_t { Repeat, ClampToEdge, MirroredRepeat };

// A glTF sampler in GL's terms (the loader's mapping: scene/gltf_materials.cpp; what the GPU makes of it:
// upload/material_samplers.h). The default is what a missing filter or sampler gets: LINEAR magnification,
// LINEAR_MIPMAP_LINEAR minification, REPEAT.
struct Sampler {
  Filter magFilter = Filter::Linear;
  Filter minFilter = Filter::Linear;     // X of minFilter X_MIPMAP_Y, or NEAREST / LINEAR
  Filter mipmapFilter = Filter::Linear;  // Y of minFilter X_MIPMAP_Y; unused without mipmaps
  bool useMipmaps = true;  // false for minFilter NEAREST / LINEAR: level 0 only
  Wrap wrapS = Wrap::Repeat;
  Wrap wrapT = Wrap::Repeat;
};

struct Texture {
  int image = -1;
  int sampler = -1;  // -1: the default sampler (linear, repeat, mipmapped)
};

struct TextureTransform {
  glm::vec2 offset{0.0f};
  glm::vec2 scale{1.0f};
  float rotation = 0.0f;
  [[nodiscard]] glm::mat3 matrix() const;  // translation * rotation * scale, as KHR_texture_transform defines
};

struct TextureSlot {
  int texture = -1;  // index into CpuScene::textures, -1 = none
  int texCoord = 0;  // 0 or 1
  TextureTransform transform;
};

// The KHR_materials_* shading extensions of one material (scene/gltf_materials.cpp reads them, clamped to
// their valid ranges). A material with none of them (`any()` false) renders exactly as before: only the
// materials with one go through the forward materials pass (passes/forward_materials).
struct MaterialExtensions {
  bool unlit = false;     // KHR_materials_unlit: base colour * vertex colour, no lighting
  bool specular = false;  // KHR_materials_ior and/or KHR_materials_specular
  bool clearcoat = false; // KHR_materials_clearcoat
  bool sheen = false;     // KHR_materials_sheen
  float ior = 1.5f;       // >= 1
  float specularFactor = 1.0f;            // >= 0
  glm::vec3 specularColorFactor{1.0f};    // >= 0
  TextureSlot specularTexture;            // A channel
  TextureSlot specularColorTexture;       // sRGB RGB
  float clearcoatFactor = 0.0f;           // [0, 1]
  float clearcoatRoughnessFactor = 0.0f;  // [0, 1]
  float clearcoatNormalScale = 1.0f;
  TextureSlot clearcoatTexture;           // R channel
  TextureSlot clearcoatRoughnessTexture;  // G channel
  TextureSlot clearcoatNormalTexture;
  glm::vec3 sheenColorFactor{0.0f};       // [0, 1]
  float sheenRoughnessFactor = 0.0f;      // [0, 1]
  TextureSlot sheenColorTexture;          // sRGB RGB
  TextureSlot sheenRoughnessTexture;      // A channel
  // KHR_materials_transmission: the fraction of the light that passes through the surface (refracted view of
  // the scene behind it, passes/transmission); the material is drawn after the opaque frame is copied.
  bool transmission = false;
  float transmissionFactor = 0.0f;        // [0, 1]
  TextureSlot transmissionTexture;        // R channel
  // KHR_materials_volume (meaningful with transmission): the thickness of the volume under the surface in
  // the mesh's object space (scaled by the node's matrix), and Beer-Lambert attenuation inside it.
  bool volume = false;
  float thicknessFactor = 0.0f;           // >= 0; 0: a thin-walled surface
  TextureSlot thicknessTexture;           // G channel
  glm::vec3 attenuationColor{1.0f};       // [0, 1]
  float attenuationDistance = 0.0f;       // > 0; 0 stands for the specification's default, infinity
  // KHR_materials_dispersion (meaningful with volume): the Abbe-number-based spread of the ior over the
  // colour channels, 20 / Abbe number; 0: none.
  float dispersion = 0.0f;                // >= 0
  // KHR_materials_iridescence: a thin film over the base layer whose interference (lib/iridescence.glsl)
  // replaces the base Fresnel, mixed in by the factor. Thickness in nanometres: the maximum without a
  // thickness texture, else minimum + (maximum - minimum) * texture G.
  bool iridescence = false;
  float iridescenceFactor = 0.0f;               // [0, 1]
  float iridescenceIor = 1.3f;                  // >= 1
  float iridescenceThicknessMinimum = 100.0f;   // >= 0, <= maximum
  float iridescenceThicknessMaximum = 400.0f;   // >= 0
  TextureSlot iridescenceTexture;               // R channel
  TextureSlot iridescenceThicknessTexture;      // G channel
  [[nodiscard]] bool any() const { return unlit || specular || clearcoat || sheen || transmission || iridescence; }
};

struct Material {
  std::string name;
  glm::vec4 baseColorFactor{1.0f};
  float metallicFactor = 1.0f;
  float roughnessFactor = 1.0f;
  glm::vec3 emissiveFactor{0.0f};
  float emissiveStrength = 1.0f;  // KHR_materials_emissive_strength
  float normalScale = 1.0f;
  float occlusionStrength = 1.0f;
  AlphaMode alphaMode = AlphaMode::Opaque;
  float alphaCutoff = 0.5f;
  bool doubleSided = false;
  TextureSlot baseColor;
  TextureSlot metallicRoughness;  // glTF: roughness in G, metallic in B
  TextureSlot normal;
  TextureSlot occlusion;  // R channel
  TextureSlot emissive;
  MaterialExtensions extensions;
};

// A material's five texture slots in the order of their descriptor bindings, each with the colour space
// it is sampled in: the one place that says which slot is sRGB (the loader's mip chains and the uploader's
// image formats both follow it).
struct MaterialTextureSlot {
  const TextureSlot* slot;
  ColorSpace colorSpace;
};
inline std::array<MaterialTextureSlot, 5> materialTextureSlots(const Material& material) {
  return {{{&material.baseColor, ColorSpace::Srgb},
           {&material.metallicRoughness, ColorSpace::Linear},
           {&material.normal, ColorSpace::Linear},
           {&material.occlusion, ColorSpace::Linear},
           {&material.emissive, ColorSpace::Srgb}}};
}

// The extension texture slots in the order of their descriptor bindings in the extension set
// (shaders/shared/material_extension_types.h), each with its colour space, as materialTextureSlots. Slots
// 0..8 are bindings 1..9, the iridescence slots 9 and 10 bindings 11 and 12 (after the sheen tables).
inline std::array<MaterialTextureSlot, 11> extensionTextureSlots(const Material& material) {
  const MaterialExtensions& e = material.extensions;
  return {{{&e.specularTexture, ColorSpace::Linear},
           {&e.specularColorTexture, ColorSpace::Srgb},
           {&e.clearcoatTexture, ColorSpace::Linear},
           {&e.clearcoatRoughnessTexture, ColorSpace::Linear},
           {&e.clearcoatNormalTexture, ColorSpace::Linear},
           {&e.sheenColorTexture, ColorSpace::Srgb},
           {&e.sheenRoughnessTexture, ColorSpace::Linear},
           {&e.transmissionTexture, ColorSpace::Linear},
           {&e.thicknessTexture, ColorSpace::Linear},
           {&e.iridescenceTexture, ColorSpace::Linear},
           {&e.iridescenceThicknessTexture, ColorSpace::Linear}}};
}

// A triangle list inside the global vertex/index arrays. Indices are relative to vertexOffset.
struct Primitive {
  std::uint32_t firstIndex = 0;
  std::uint32_t indexCount = 0;
  std::uint32_t vertexOffset = 0;
  std::uint32_t vertexCount = 0;
  int material = -1;  // -1: the default material (glTF spec: white, metallic 1, roughness 1)
  Bounds bounds;      // object space
  // Skin influences (JOINTS_n/WEIGHTS_n, issue 14): `influenceSets` groups of four per vertex, vertex v's
  // set s at CpuScene::skinInfluences[influenceOffset + v * influenceSets + s]; 0 sets: not skinnable.
  std::uint32_t influenceOffset = 0;
  std::uint32_t influenceSets = 0;
  // Per joint index the influences name: the object-space box of the vertices that joint moves (weight > 0);
  // invalid for joints no vertex uses. Skinned bounds are these boxes carried by the joint matrices
  // (scene/deformation.h). Sized to the largest joint index + 1.
  std::vector<Bounds> jointBounds;
  // Morph targets: target t's displacement of vertex v at CpuScene::morphDeltas[morphOffset + t * vertexCount
  // + v]; `morphDeltaBounds[t]` bounds that target's position displacements.
  std::uint32_t morphOffset = 0;
  std::uint32_t morphTargetCount = 0;
  std::vector<Bounds> morphDeltaBounds;
  // The file gave no normals: flat ones were computed (triangles unwelded), and a deformed pose recomputes them.
  bool flatNormals = false;
  // Its meshlets: CpuScene::meshlets.meshlets[firstMeshlet .. firstMeshlet + meshletCount) (scene/meshlets.h).
  std::uint32_t firstMeshlet = 0;
  std::uint32_t meshletCount = 0;
};

// Four joint influences of one vertex (one JOINTS_n/WEIGHTS_n pair): joint indices into the skin's joints,
// weights as the file gives them (normalized over all sets of the vertex at load when they do not sum to 1).
struct SkinInfluence {
  std::array<std::uint16_t, 4> joints{};
  glm::vec4 weights{0.0f};
};

// One morph target's displacement of one vertex (POSITION, NORMAL, TANGENT; zero where the target lacks one).
struct MorphDelta {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f};
  glm::vec3 tangent{0.0f};
};

struct Mesh {
  std::string name;
  std::vector<Primitive> primitives;
  std::vector<float> weights;  // the default morph weights (mesh.weights; zeros when absent), one per target
  std::uint32_t morphTargetCount = 0;  // the same for every primitive (glTF requires it)
};

// A glTF skin: jointMatrix[j] = world(joints[j]) * inverseBindMatrices[j]; a skinned vertex is
// sum_s weight_s * jointMatrix[joint_s] * position, in world space (the mesh node's own transform is ignored,
// as glTF says).
struct Skin {
  std::string name;
  std::vector<std::uint32_t> joints;             // node indices
  std::vector<glm::mat4> inverseBindMatrices;    // one per joint (identity when the file has none)
  int skeleton = -1;                             // the file's skeleton root (informational: glTF does not use it)
};

// A node of the hierarchy. `local` is always the node's current local matrix: transform.matrix() for a
// node given by TRS (an animation changes transform and local together, scene/scene_animation.h), or the
// file's matrix, which glTF does not let animations target (hasMatrix; transform is then the identity).
struct Node {
  std::string name;
  glm::mat4 local{1.0f};
  glm::mat4 world{1.0f};
  NodeTransform transform;  // the rest pose as the file gives it (TRS); unused when hasMatrix
  bool hasMatrix = false;
  int parent = -1;  // -1 for a root of the forest
  int mesh = -1;
  int camera = -1;
  int light = -1;
  std::vector<int> children;
};

// One mesh placed in the world: what the passes draw.
struct MeshInstance {
  int mesh = -1;
  int node = -1;
  glm::mat4 world{1.0f};
  bool mirrored = false;  // determinant of world < 0: front faces wind the other way
  // world = placement * nodes[node].world * instanceTransform. placement: a world-space offset on top of the
  // hierarchy (the bench's stress grid); instanceTransform: one EXT_mesh_gpu_instancing instance's TRS, in
  // the node's space. Both identity for a plain node.
  glm::mat4 placement{1.0f};
  glm::mat4 instanceTransform{1.0f};
  // The node's skin (index into CpuScene::skins), -1 for none. A skinned instance's vertices are placed by
  // placement * jointMatrix (its node's world is ignored); `world` is then `placement`.
  int skin = -1;
  // Node morph weights (node.weights), overriding the mesh's default; empty: the mesh's.
  std::vector<float> morphWeights;
  // Skinned or morphed (its mesh has morph targets): its vertices are computed each frame on the GPU
  // (passes/skinning) and `deformedBounds` (world space, over all its primitives, at the current pose;
  // scene/deformation.h keeps it) bounds them.
  bool deformed = false;
  Bounds deformedBounds;
  [[nodiscard]] bool skinned() const { return skin >= 0; }
};

enum class LightType : std::uint8_t { Directional, Point, Spot };

// A punctual light in world space (KHR_lights_punctual units: lux for directional, candela otherwise).
struct Light {
  std::string name;
  LightType type = LightType::Point;
  glm::vec3 color{1.0f};
  float intensity = 1.0f;
  float range = 0.0f;  // 0 = infinite
  float innerConeAngle = 0.0f;
  float outerConeAngle = 0.7853982f;
  glm::vec3 position{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // the way the light shines
};

struct Camera {
  std::string name;
  float yfov = 0.7853982f;  // radians
  float aspectRatio = 0.0f;  // 0: use the viewport's
  float znear = 0.05f;
  float zfar = 0.0f;  // 0: infinite / choose from the scene bounds
  glm::mat4 world{1.0f};  // camera-to-world; the camera looks down its local -Z
};

struct LoadTimings {
  double parseMs = 0.0;
  double decodeMs = 0.0;
  double processMs = 0.0;  // tangents, normals, flattening
};

struct CpuScene {
  std::string name;
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::vector<Image> images;
  std::vector<Sampler> samplers;
  std::vector<Node> nodes;
  std::vector<int> rootNodes;
  std::vector<MeshInstance> instances;
  std::vector<Light> lights;
  std::vector<Camera> cameras;
  std::vector<Animation> animations;  // channels index `nodes`
  std::vector<Skin> skins;
  std::vector<SkinInfluence> skinInfluences;  // Primitive::influenceOffset indexes it
  std::vector<MorphDelta> morphDeltas;        // Primitive::morphOffset indexes it
  SceneMeshlets meshlets;  // Primitive::firstMeshlet indexes it; empty until buildMeshlets (scene/meshlets.h)
  Bounds bounds;  // world space, over all instances (of the current pose)
  LoadTimings timings;
  std::vector<std::string> warnings;

  [[nodiscard]] std::size_t primitiveCount() const;  // over meshes (not instances)
  [[nodiscard]] std::size_t triangleCount() const;   // over instances, as drawn
};

// Checks the invariants stated at the top of this file; used by tests and after loading.
[[nodiscard]] bool validateScene(const CpuScene& scene, std::string* problem);

}  // namespace salamander::scene
