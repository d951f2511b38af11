// glTF samplers, textures and metallic-roughness materials -> CpuScene. Indices into other arrays are
// checked here (CpuScene's invariant: -1 or in range); an index out of range is a malformed file, an error.
#include <algorithm>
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

constexpr float kUnbounded = 3.4e38f;  // the upper end of a factor the specification does not bound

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

    SALAMANDER_TRY(readShadingExtensions(source, material.extensions));

    const float factors[] = {material.baseColorFactor.r, material.baseColorFactor.g, material.baseColorFactor.b,
                             material.baseColorFactor.a, material.metallicFactor, material.roughnessFactor,
                             material.emissiveFactor.r, material.emissiveFactor.g, material.emissiveFactor.b,
                             material.emissiveStrength, material.normalScale, material.occlusionStrength,
                             material.alphaCutoff, material.extensions.ior, material.extensions.specularFactor,
                             material.extensions.specularColorFactor.r, material.extensions.specularColorFactor.g,
                             material.extensions.specularColorFactor.b, material.extensions.clearcoatFactor,
                             material.extensions.clearcoatRoughnessFactor, material.extensions.clearcoatNormalScale,
                             material.extensions.sheenColorFactor.r, material.extensions.sheenColorFactor.g,
                             material.extensions.sheenColorFactor.b, material.extensions.sheenRoughnessFactor,
                             material.extensions.transmissionFactor, material.extensions.thicknessFactor,
                             material.extensions.attenuationColor.r, material.extensions.attenuationColor.g,
                             material.extensions.attenuationColor.b, material.extensions.attenuationDistance,
                             material.extensions.dispersion, material.extensions.iridescenceFactor,
                             material.extensions.iridescenceIor, material.extensions.iridescenceThicknessMinimum,
                             material.extensions.iridescenceThicknessMaximum};
    for (const float factor : factors) {
      if (!finite(factor)) return makeError("{}: a factor is not finite (or overflows a float)", what_);
    }
    return material;
  }

 private:
  // `value` clamped to [minimum, maximum], with a warning naming the material when it was outside (a value
  // that is not finite is left for the finite check, which refuses it).
  float clamped(float value, float minimum, float maximum, const char* what) {
    if (!std::isfinite(value) || (value >= minimum && value <= maximum)) return value;
    const float result = std::min(std::max(value, minimum), maximum);
    warnings_.add(fmt::format("{}: {} {} is out of range [{}, {}]; using {}", what_, what, value, minimum,
                              maximum == kUnbounded ? std::string("inf") : fmt::format("{}", maximum), result));
    return result;
  }

  std::optional<glm::vec3> vec3Member(const tinygltf::Value& object, const char* key) {
    const tinygltf::Value* value = member(object, key);
    if (value == nullptr) return std::nullopt;
    if (!value->IsArray() || value->ArrayLen() != 3 || !value->Get(0).IsNumber() || !value->Get(1).IsNumber() ||
        !value->Get(2).IsNumber()) {
      warnings_.add(fmt::format("{}: {} needs 3 numbers; using the default", what_, key));
      return std::nullopt;
    }
    return glm::vec3(static_cast<float>(value->Get(0).GetNumberAsDouble()),
                     static_cast<float>(value->Get(1).GetNumberAsDouble()),
                     static_cast<float>(value->Get(2).GetNumberAsDouble()));
  }

  float factor(const tinygltf::Value& object, const char* key, float fallback, float minimum, float maximum) {
    return clamped(static_cast<float>(numberMember(object, key).value_or(fallback)), minimum, maximum, key);
  }

  glm::vec3 colorFactor(const tinygltf::Value& object, const char* key, glm::vec3 fallback, float maximum) {
    const glm::vec3 value = vec3Member(object, key).value_or(fallback);
    return {clamped(value.r, 0.0f, maximum, key), clamped(value.g, 0.0f, maximum, key),
            clamped(value.b, 0.0f, maximum, key)};
  }

  // KHR_materials_unlit, _ior, _specular, _clearcoat, _sheen, _transmission, _volume, _dispersion and
  // _iridescence (readIridescence): factors
  // clamped to their ranges (with a warning), textures checked like the core slots (an index out of range fails
  // the load).
  Status readShadingExtensions(const tinygltf::Material& source, MaterialExtensions& out) {
    if (extension(source.extensions, "KHR_materials_unlit") != nullptr) out.unlit = true;
    if (const tinygltf::Value* ior = extension(source.extensions, "KHR_materials_ior")) {
      out.specular = true;
      out.ior = factor(*ior, "ior", 1.5f, 1.0f, kUnbounded);
    }
    if (const tinygltf::Value* specular = extension(source.extensions, "KHR_materials_specular")) {
      out.specular = true;
      out.specularFactor = factor(*specular, "specularFactor", 1.0f, 0.0f, 1.0f);
      out.specularColorFactor = colorFactor(*specular, "specularColorFactor", glm::vec3(1.0f), kUnbounded);
      SALAMANDER_TRY(valueSlot("specularTexture", *specular, "specularTexture", out.specularTexture));
      SALAMANDER_TRY(valueSlot("specularColorTexture", *specular, "specularColorTexture", out.specularColorTexture));
    }
    if (const tinygltf::Value* clearcoat = extension(source.extensions, "KHR_materials_clearcoat")) {
      out.clearcoat = true;
      out.clearcoatFactor = factor(*clearcoat, "clearcoatFactor", 0.0f, 0.0f, 1.0f);
      out.clearcoatRoughnessFactor = factor(*clearcoat, "clearcoatRoughnessFactor", 0.0f, 0.0f, 1.0f);
      SALAMANDER_TRY(valueSlot("clearcoatTexture", *clearcoat, "clearcoatTexture", out.clearcoatTexture));
      SALAMANDER_TRY(valueSlot("clearcoatRoughnessTexture", *clearcoat, "clearcoatRoughnessTexture",
                               out.clearcoatRoughnessTexture));
      SALAMANDER_TRY(valueSlot("clearcoatNormalTexture", *clearcoat, "clearcoatNormalTexture",
                               out.clearcoatNormalTexture, &out.clearcoatNormalScale));
    }
    if (const tinygltf::Value* sheen = extension(source.extensions, "KHR_materials_sheen")) {
      out.sheen = true;
      out.sheenColorFactor = colorFactor(*sheen, "sheenColorFactor", glm::vec3(0.0f), 1.0f);
      out.sheenRoughnessFactor = factor(*sheen, "sheenRoughnessFactor", 0.0f, 0.0f, 1.0f);
      SALAMANDER_TRY(valueSlot("sheenColorTexture", *sheen, "sheenColorTexture", out.sheenColorTexture));
      SALAMANDER_TRY(valueSlot("sheenRoughnessTexture", *sheen, "sheenRoughnessTexture", out.sheenRoughnessTexture));
    }
    if (const tinygltf::Value* transmission = extension(source.extensions, "KHR_materials_transmission")) {
      out.transmission = true;
      out.transmissionFactor = factor(*transmission, "transmissionFactor", 0.0f, 0.0f, 1.0f);
      SALAMANDER_TRY(valueSlot("transmissionTexture", *transmission, "transmissionTexture", out.transmissionTexture));
    }
    if (const tinygltf::Value* volume = extension(source.extensions, "KHR_materials_volume")) {
      out.volume = true;
      out.thicknessFactor = factor(*volume, "thicknessFactor", 0.0f, 0.0f, kUnbounded);
      SALAMANDER_TRY(valueSlot("thicknessTexture", *volume, "thicknessTexture", out.thicknessTexture));
      out.attenuationColor = colorFactor(*volume, "attenuationColor", glm::vec3(1.0f), 1.0f);
      // The schema says exclusiveMinimum 0 and a default of +infinity (no attenuation), which JSON cannot
      // spell: absent, zero or negative all mean "no attenuation" (0 here), with a warning for the latter two.
      if (const std::optional<double> distance = numberMember(*volume, "attenuationDistance")) {
        out.attenuationDistance = static_cast<float>(*distance);
        if (!(out.attenuationDistance > 0.0f) && std::isfinite(out.attenuationDistance)) {
          warnings_.add(fmt::format("{}: attenuationDistance {} is not above 0; using infinity (no attenuation)",
                                    what_, *distance));
          out.attenuationDistance = 0.0f;
        }
      }
      if (!out.transmission) {
        warnings_.add(fmt::format("{}: KHR_materials_volume without KHR_materials_transmission has no effect", what_));
      }
    }
    if (const tinygltf::Value* dispersion = extension(source.extensions, "KHR_materials_dispersion")) {
      out.dispersion = factor(*dispersion, "dispersion", 0.0f, 0.0f, kUnbounded);
      if (!out.volume) {
        warnings_.add(fmt::format("{}: KHR_materials_dispersion without KHR_materials_volume has no effect", what_));
      }
    }
    return readIridescence(source, out);
  }

  // KHR_materials_iridescence: factor in [0, 1], ior >= 1, thicknesses >= 0 and minimum <= maximum (a
  // minimum above the maximum is lowered to it, with a warning).
  Status readIridescence(const tinygltf::Material& source, MaterialExtensions& out) {
    const tinygltf::Value* iridescence = extension(source.extensions, "KHR_materials_iridescence");
    if (iridescence == nullptr) return success();
    out.iridescence = true;
    out.iridescenceFactor = factor(*iridescence, "iridescenceFactor", 0.0f, 0.0f, 1.0f);
    out.iridescenceIor = factor(*iridescence, "iridescenceIor", 1.3f, 1.0f, kUnbounded);
    out.iridescenceThicknessMinimum = factor(*iridescence, "iridescenceThicknessMinimum", 100.0f, 0.0f, kUnbounded);
    out.iridescenceThicknessMaximum = factor(*iridescence, "iridescenceThicknessMaximum", 400.0f, 0.0f, kUnbounded);
    if (out.iridescenceThicknessMinimum > out.iridescenceThicknessMaximum) {
      warnings_.add(fmt::format("{}: iridescenceThicknessMinimum {} is above iridescenceThicknessMaximum {}; using {}",
                                what_, out.iridescenceThicknessMinimum, out.iridescenceThicknessMaximum,
                                out.iridescenceThicknessMaximum));
      out.iridescenceThicknessMinimum = out.iridescenceThicknessMaximum;
    }
    SALAMANDER_TRY(valueSlot("iridescenceTexture", *iridescence, "iridescenceTexture", out.iridescenceTexture));
    return valueSlot("iridescenceThicknessTexture", *iridescence, "iridescenceThicknessTexture",
                     out.iridescenceThicknessTexture);
  }

  Status slot(const char* slotName, int textureIndex, int texCoord, const tinygltf::ExtensionMap& extensions,
              TextureSlot& out) {
    if (textureIndex < 0) return success();
    if (static_cast<std::size_t>(textureIndex) >= model_.textures.size()) {
      return makeError("{} {}: texture {} does not exist ({} textures)", what_, slotName, textureIndex,
                       model_.textures.size());
    }
    return fillSlot(slotName, textureIndex, texCoord, extension(extensions, "KHR_texture_transform"), out);
  }

  // A textureInfo inside an extension object (tinygltf leaves those as plain JSON values): member `key` of
  // `object`. Absent: no texture. `scale`: the normalTextureInfo's scale, where the slot has one.
  Status valueSlot(const char* slotName, const tinygltf::Value& object, const char* key, TextureSlot& out,
                   float* scale = nullptr) {
    const tinygltf::Value* info = member(object, key);
    if (info == nullptr) return success();
    const std::optional<double> index = info->IsObject() ? numberMember(*info, "index") : std::nullopt;
    if (!index) {
      warnings_.add(fmt::format("{} {}: not a textureInfo with an index; ignored", what_, slotName));
      return success();
    }
    if (!(*index >= 0.0 && *index <= 2147483647.0) || *index != std::floor(*index)) {
      return makeError("{} {}: texture index {} is not an index", what_, slotName, *index);
    }
    const double texCoord = numberMember(*info, "texCoord").value_or(0.0);
    if (scale != nullptr) *scale = static_cast<float>(numberMember(*info, "scale").value_or(1.0));
    const tinygltf::Value* extensions = member(*info, "extensions");
    const tinygltf::Value* transform = extensions != nullptr ? member(*extensions, "KHR_texture_transform") : nullptr;
    const int texCoordIndex = texCoord >= 0.0 && texCoord <= 2.0 ? static_cast<int>(texCoord) : 2;
    if (static_cast<std::size_t>(*index) >= model_.textures.size()) {
      return makeError("{} {}: texture {} does not exist ({} textures)", what_, slotName, *index,
                       model_.textures.size());
    }
    return fillSlot(slotName, static_cast<int>(*index), texCoordIndex, transform, out);
  }

  Status fillSlot(const char* slotName, int textureIndex, int texCoord, const tinygltf::Value* transform,
                  TextureSlot& out) {
    out.texture = textureIndex;
    out.texCoord = texCoord;
    if (transform != nullptr) {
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
