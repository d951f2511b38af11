#include "scene/gltf_variants.h"

#include <vector>

namespace salamander::scene::gltf {
namespace {

constexpr const char* kVariants = "KHR_materials_variants";

// The variant names of the file's root extension, in order (empty when it has none).
std::vector<std::string> variantNames(const tinygltf::Model& model) {
  std::vector<std::string> names;
  const auto found = model.extensions.find(kVariants);
  if (found == model.extensions.end() || !found->second.IsObject() || !found->second.Has("variants")) return names;
  const tinygltf::Value& variants = found->second.Get("variants");
  if (!variants.IsArray()) return names;
  for (std::size_t index = 0; index < variants.ArrayLen(); ++index) {
    const tinygltf::Value& variant = variants.Get(static_cast<int>(index));
    names.push_back(variant.IsObject() && variant.Has("name") && variant.Get("name").IsString()
                        ? variant.Get("name").Get<std::string>()
                        : std::string{});
  }
  return names;
}

bool isIndex(const tinygltf::Value& value) {
  if (!value.IsNumber()) return false;
  const double number = value.GetNumberAsDouble();
  return number >= 0.0 && number <= 2147483647.0 && number == static_cast<double>(static_cast<int>(number));
}

// The material that primitive's mappings give variant `variant`, or -1 when none does.
Result<int> mappedMaterial(const tinygltf::Primitive& primitive, int variant, std::size_t materialCount,
                           const std::string& what) {
  const auto found = primitive.extensions.find(kVariants);
  if (found == primitive.extensions.end() || !found->second.IsObject() || !found->second.Has("mappings")) return -1;
  const tinygltf::Value& mappings = found->second.Get("mappings");
  if (!mappings.IsArray()) return -1;
  for (std::size_t index = 0; index < mappings.ArrayLen(); ++index) {
    const tinygltf::Value& mapping = mappings.Get(static_cast<int>(index));
    if (!mapping.IsObject() || !mapping.Has("variants") || !mapping.Has("material")) continue;
    const tinygltf::Value& variants = mapping.Get("variants");
    if (!variants.IsArray()) continue;
    for (std::size_t entry = 0; entry < variants.ArrayLen(); ++entry) {
      const tinygltf::Value& value = variants.Get(static_cast<int>(entry));
      if (!isIndex(value) || value.GetNumberAsInt() != variant) continue;
      const tinygltf::Value& material = mapping.Get("material");
      if (!isIndex(material) || static_cast<std::size_t>(material.GetNumberAsInt()) >= materialCount) {
        return makeError("{}: {} maps to material {}, which does not exist ({} materials)", what, kVariants,
                         material.IsNumber() ? material.GetNumberAsDouble() : -1.0, materialCount);
      }
      return material.GetNumberAsInt();
    }
  }
  return -1;
}

}  // namespace

Status applyMaterialVariant(const tinygltf::Model& model, const std::string& variant, CpuScene& scene) {
  if (variant.empty()) return success();
  const std::vector<std::string> names = variantNames(model);
  int selected = -1;
  std::string known;
  for (std::size_t index = 0; index < names.size(); ++index) {
    if (names[index] == variant && selected < 0) selected = static_cast<int>(index);
    known += (known.empty() ? "" : ", ") + ("'" + names[index] + "'");
  }
  if (selected < 0) {
    return makeError("--variant '{}': the file has {}", variant,
                     names.empty() ? std::string("no KHR_materials_variants variants") : "the variants " + known);
  }
  if (scene.meshes.size() != model.meshes.size()) return makeError("{}: the meshes do not match the file's", kVariants);
  for (std::size_t meshIndex = 0; meshIndex < model.meshes.size(); ++meshIndex) {
    const tinygltf::Mesh& mesh = model.meshes[meshIndex];
    std::vector<const tinygltf::Primitive*> drawn;  // the primitives the loader kept (triangles)
    for (const tinygltf::Primitive& primitive : mesh.primitives) {
      const bool pointsOrLines = primitive.mode >= TINYGLTF_MODE_POINTS && primitive.mode <= TINYGLTF_MODE_LINE_STRIP;
      if (!pointsOrLines) drawn.push_back(&primitive);
    }
    std::vector<Primitive>& primitives = scene.meshes[meshIndex].primitives;
    if (drawn.size() != primitives.size()) {
      return makeError("{}: mesh {} lost a primitive without triangles, so its mappings cannot be applied", kVariants,
                       meshIndex);
    }
    for (std::size_t index = 0; index < drawn.size(); ++index) {
      auto material = mappedMaterial(*drawn[index], selected, model.materials.size(),
                                     fmt::format("mesh {} primitive {}", meshIndex, index));
      if (!material.ok()) return material.error();
      if (*material >= 0) primitives[index].material = *material;
    }
  }
  return success();
}

}  // namespace salamander::scene::gltf
