// glTF samplers, textures and metallic-roughness materials -> CpuScene. Indices into other arrays are
// checked here (CpuScene's invariant: -1 or in range); an index out of range is a malformed file, an error.
#include <cmath>
#include <optional>

#include "scene/gltf_internal.h"

namespace salamander::scene::gltf {
namespace {

// tinygltf::Value accessors that never assert (Value::Get(key) asserts on non-objects).
const tinygltf::Value* member(const tinygltf::Value& object, const char* key) {
  if (!object.IsObject() || !object.Has(key)) return nullptr;
  return &object.Get(key);
}

const tinygltf::Value* extension(const tinygltf::ExtensionMap& extensions, const char* name) {
  const auto found = extensions.find(name);
  return found == extensions.end() ? nullptr : &found->second;
}

std::optional<double> numberMember(const tinygltf::Value& object, const char* key) {
  const tinygltf::Value* value = member(object, key);
  if (value == nullptr || !value->IsNumber()) return std::nullopt;
  return value->GetNumberAsDouble();
}

std::optional<glm::vec2> vec2Member(const tinygltf::Value& object, const char* key) {
  const tinygltf::Value* value = member(object, key);
  if (value == nullptr || !value->IsArray() || value->ArrayLen() != 2) return std::nullopt;
  const tinygltf::Value& x = value->Get(0);
  const tinygltf::Value& y = value->Get(1);
  if (!x.IsNumber() || !y.IsNumber()) return std::nullopt;
  return glm::vec2(static_cast<float>(x.GetNumberAsDouble()), static_cast<float>(y.GetNumberAsDouble()));
}

// glTF's filters are GL enums; a missing one (-1 from tinygltf) is the viewer's choice: magFilter LINEAR,
// minFilter LINEAR_MIPMAP_LINEAR, as the Khronos Sample Viewer picks (upload/material_samplers.h says
// what each becomes on the GPU). Returns false for a value that is no GL filter of its kind.
bool applyMagFilter(int glFilter, Sampler& sampler) {
  sampler.magFilter = glFilter == TINYGLTF_TEXTURE_FILTER_NEAREST ? Filter::Nearest : Filter::Linear;
  return glFilter == -1 || glFilter == TINYGLTF_TEXTURE_FILTER_NEAREST || glFilter == TINYGLTF_TEXTURE_FILTER_LINEAR;
}

bool applyMinFilter(int glFilter, Sampler& sampler) {
  // X_MIPMAP_Y: X within a level, Y between levels; NEAREST and LINEAR read level 0 only.
  struct Mapping {
    int glFilter;
    Filter minFilter;
    Filter mipmapFilter;
    bool useMipmaps;
  };
  static constexpr Mapping kMappings[] = {
      {TINYGLTF_TEXTURE_FILTER_NEAREST, Filter::Nearest, Filter::Nearest, false},
      {TINYGLTF_TEXTURE_FILTER_LINEAR, Filter::Linear, Filter::Nearest, false},
      {TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST, Filter::Nearest, Filter::Nearest, true},
      {TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST, Filter::Linear, Filter::Nearest, true},
      {TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR, Filter::Nearest, Filter::Linear, true},
      {TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR, Filter::Linear, Filter::Linear, true},
  };
  for (const Mapping& mapping : kMappings) {
    if (mapping.glFilter != glFilter) continue;
    sampler.minFilter = mapping.minFilter;
    sampler.mipmapFilter = mapping.mipmapFilter;
    sampler.useMipmaps = mapping.useMipmaps;
    return true;
  }
  sampler.minFilter = Filter::Linear;  // missing, or not a filter: LINEAR_MIPMAP_LINEAR
  sampler.mipmapFilter = Filter::Linear;
  sampler.useMipmaps = true;
  return glFilter == -1;
}

Wrap wrapOf(int glWrap) {
  switch (glWrap) {
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return Wrap::ClampToEdge;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return Wrap::MirroredRepeat;
    default: return Wrap::Repeat;
  }
}

bool finite(float value) { return std::isfinite(value); }

class MaterialConverter {
 public:
  MaterialConverter(const tinygltf::Model& model, Warnings& warnings) : model_(model), warnings_(warnings) {}

  Result<Material> convert(std::size_t index) {
    const tinygltf::Material& source = model_.materials[index];
    what_ = fmt::format("material {} '{}'", index, source.name);
    Material material;
    material.name = source.name.empty() ? fmt::format("material {}", index) : source.name;

    const tinygltf::PbrMetallicRoughness& pbr = source.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() == 4) {
      material.baseColorFactor = glm::vec4(static_cast<float>(pbr.baseColorFactor[0]),
                                           static_cast<float>(pbr.baseColorFactor[1]),
                                           static_cast<float>(pbr.baseColorFactor[2]),
                                           static_cast<float>(pbr.baseColorFactor[3]));
    } else {
      warnings_.add(fmt::format("{}: baseColorFactor needs 4 values; using white", what_));
    }
    material.metallicFactor = static_cast<float>(pbr.metallicFactor);
    material.roughnessFactor = static_cast<float>(pbr.roughnessFactor);
    if (source.emissiveFactor.size() == 3) {
      material.emissiveFactor = glm::vec3(static_cast<float>(source.emissiveFactor[0]),
                                          static_cast<float>(source.emissiveFactor[1]),
                                          static_cast<float>(source.emissiveFactor[2]));
    }
    if (const tinygltf::Value* strength = extension(source.extensions, "KHR_materials_emissive_strength")) {
      material.emissiveStrength = static_cast<float>(numberMember(*strength, "emissiveStrength").value_or(1.0));
    }
    material.normalScale = static_cast<float>(source.normalTexture.scale);
    material.occlusionStrength = static_cast<float>(source.occlusionTexture.strength);
    material.alphaCutoff = static_cast<float>(source.alphaCutoff);
    material.doubleSided = source.doubleSided;
    if (source.alphaMode == "MASK") {
      material.alphaMode = AlphaMode::Mask;
    } else if (source.alphaMode == "BLEND") {
      material.alphaMode = AlphaMode::Blend;
    } else if (source.alphaMode != "OPAQUE") {
      warnings_.add(fmt::format("{}: unknown alphaMode '{}'; using OPAQUE", what_, source.alphaMode));
    }

    SALAMANDER_TRY(slot("baseColorTexture", pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                        pbr.baseColorTexture.extensions, material.baseColor));
    SALAMANDER_TRY(slot("metallicRoughnessTexture", pbr.metallicRoughnessTexture.index,
                        pbr.metallicRoughnessTexture.texCoord, pbr.metallicRoughnessTexture.extensions,
                        material.metallicRoughness));
    SALAMANDER_TRY(slot("normalTexture", source.normalTexture.index, source.normalTexture.texCoord,
                        source.normalTexture.extensions, material.normal));
    SALAMANDER_TRY(slot("occlusionTexture", source.occlusionTexture.index, source.occlusionTexture.texCoord,
                        source.occlusionTexture.extensions, material.occlusion));
    SALAMANDER_TRY(slot("emissiveTexture", source.emissiveTexture.index, source.emissiveTexture.texCoord,
                        source.emissiveTexture.extensions, material.emissive));

    const float factors[] = {material.baseColorFactor.r, material.baseColorFactor.g, material.baseColorFactor.b,
                             material.baseColorFactor.a, material.metallicFactor, material.roughnessFactor,
                             material.emissiveFactor.r, material.emissiveFactor.g, material.emissiveFactor.b,
                             material.emissiveStrength, material.normalScale, material.occlusionStrength,
                             material.alphaCutoff};
    for (const float factor : factors) {
      if (!finite(factor)) return makeError("{}: a factor is not finite (or overflows a float)", what_);
    }
    return material;
  }

 private:
  Status slot(const char* slotName, int textureIndex, int texCoord, const tinygltf::ExtensionMap& extensions,
              TextureSlot& out) {
    if (textureIndex < 0) return success();
    if (static_cast<std::size_t>(textureIndex) >= model_.textures.size()) {
      return makeError("{} {}: texture {} does not exist ({} textures)", what_, slotName, textureIndex,
                       model_.textures.size());
    }
    out.texture = textureIndex;
    out.texCoord = texCoord;
    if (const tinygltf::Value* transform = extension(extensions, "KHR_texture_transform")) {
      out.transform.offset = vec2Member(*transform, "offset").value_or(glm::vec2(0.0f));
      out.transform.scale = vec2Member(*transform, "scale").value_or(glm::vec2(1.0f));
      out.transform.rotation = static_cast<float>(numberMember(*transform, "rotation").value_or(0.0));
      if (const auto overridden = numberMember(*transform, "texCoord")) out.texCoord = static_cast<int>(*overridden);
      const float values[] = {out.transform.offset.x, out.transform.offset.y, out.transform.scale.x,
                              out.transform.scale.y, out.transform.rotation};
      for (const float value : values) {
        if (!finite(value)) return makeError("{} {}: KHR_texture_transform value is not finite", what_, slotName);
      }
    }
    if (out.texCoord != 0 && out.texCoord != 1) {
      warnings_.add(fmt::format("{} {}: texCoord {} is not supported (only 0 and 1); using 0", what_, slotName,
                                out.texCoord));
      out.texCoord = 0;
    }
    return success();
  }

  const tinygltf::Model& model_;
  Warnings& warnings_;
  std::string what_;
};

}  // namespace

Status loadMaterials(const tinygltf::Model& model, CpuScene& scene, Warnings& warnings) {
  scene.samplers.reserve(model.samplers.size());
  for (std::size_t index = 0; index < model.samplers.size(); ++index) {
    const tinygltf::Sampler& source = model.samplers[index];
    Sampler sampler;
    if (!applyMagFilter(source.magFilter, sampler)) {
      warnings.add(fmt::format("sampler {}: magFilter {} is not NEAREST (9728) or LINEAR (9729); using LINEAR", index,
                               source.magFilter));
    }
    if (!applyMinFilter(source.minFilter, sampler)) {
      warnings.add(fmt::format("sampler {}: minFilter {} is not a GL minification filter; using LINEAR_MIPMAP_LINEAR",
                               index, source.minFilter));
    }
    sampler.wrapS = wrapOf(source.wrapS);
    sampler.wrapT = wrapOf(source.wrapT);
    scene.samplers.push_back(sampler);
  }

  scene.textures.reserve(model.textures.size());
  for (std::size_t index = 0; index < model.textures.size(); ++index) {
    const tinygltf::Texture& source = model.textures[index];
    Texture texture;
    // EXT_texture_webp's image, else `source`, else KHR_texture_basisu's (see gltf_extensions.cpp).
    texture.image = textureImageSource(source);
    texture.sampler = source.sampler;
    if (texture.image < -1 || texture.image >= static_cast<int>(model.images.size())) {
      return makeError("texture {}: image {} does not exist ({} images)", index, texture.image, model.images.size());
    }
    if (texture.sampler < -1 || texture.sampler >= static_cast<int>(model.samplers.size())) {
      return makeError("texture {}: sampler {} does not exist ({} samplers)", index, texture.sampler,
                       model.samplers.size());
    }
    if (texture.image < 0) warnings.add(fmt::format("texture {} has no image it can use", index));
    scene.textures.push_back(texture);
  }

  MaterialConverter converter(model, warnings);
  scene.materials.reserve(model.materials.size());
  for (std::size_t index = 0; index < model.materials.size(); ++index) {
    auto material = converter.convert(index);
    if (!material.ok()) return material.error();
    scene.materials.push_back(std::move(material).value());
  }
  return success();
}

}  // namespace salamander::scene::gltf
