// A glTF file's extension lists against the loader's (scene/gltf_extensions.h), and KHR_texture_basisu's
// fallback rule: Debian 12 packages no KTX2 / Basis Universal decoder, so a texture with the extension
// samples its PNG/JPEG `source` (one warning for all of them); a texture without one fails the load when
// the file requires the extension, else samples a checker with a warning naming the extension.
#include <algorithm>
#include <optional>
#include <set>

#include "scene/gltf_extensions.h"
#include "scene/gltf_internal.h"

namespace salamander::scene::gltf {
namespace {

constexpr const char* kBasisu = "KHR_texture_basisu";

// The image index an extension object's `source` names; nothing when absent or not an integer >= 0.
std::optional<int> sourceMember(const tinygltf::ExtensionMap& extensions, const char* name) {
  const auto found = extensions.find(name);
  if (found == extensions.end() || !found->second.IsObject() || !found->second.Has("source")) return std::nullopt;
  const tinygltf::Value& source = found->second.Get("source");
  if (!source.IsNumber()) return std::nullopt;
  const double value = source.GetNumberAsDouble();
  if (!(value >= 0.0 && value <= 2147483647.0) || value != static_cast<double>(static_cast<int>(value))) {
    return std::nullopt;
  }
  return static_cast<int>(value);
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

// The names of `list` that the loader does not implement, each once, in the file's order.
std::vector<std::string> notImplemented(const std::vector<std::string>& list) {
  std::vector<std::string> out;
  for (const std::string& name : list) {
    if (findGltfExtension(name) == nullptr && std::find(out.begin(), out.end(), name) == out.end()) {
      out.push_back(name);
    }
  }
  return out;
}

}  // namespace

Status checkExtensions(const tinygltf::Model& model, Warnings& warnings) {
  const std::vector<std::string> required = notImplemented(model.extensionsRequired);
  if (!required.empty()) {
    return makeError("requires the extension{} {}, which Salamander does not implement", required.size() > 1 ? "s" : "",
                     joined(required));
  }
  const std::vector<std::string> ignored = notImplemented(model.extensionsUsed);
  if (!ignored.empty()) {
    warnings.add(fmt::format("ignored: {} (the file uses {}, which Salamander does not implement; the scene loads "
                             "without {})",
                             joined(ignored), ignored.size() > 1 ? "these extensions" : "this extension",
                             ignored.size() > 1 ? "them" : "it"));
  }
  return success();
}

int textureImageSource(const tinygltf::Texture& texture) {
  if (const auto webp = sourceMember(texture.extensions, "EXT_texture_webp")) return *webp;
  if (texture.source >= 0) return texture.source;
  if (const auto ktx2 = sourceMember(texture.extensions, kBasisu)) return *ktx2;
  return -1;
}

Result<Ktx2Images> resolveBasisuTextures(const tinygltf::Model& model, Warnings& warnings) {
  const bool required = std::find(model.extensionsRequired.begin(), model.extensionsRequired.end(), kBasisu) !=
                        model.extensionsRequired.end();
  std::set<int> ktx2;     // images named by the extension
  std::set<int> sampled;  // images some texture samples
  std::size_t fallbacks = 0;
  for (std::size_t index = 0; index < model.textures.size(); ++index) {
    const tinygltf::Texture& texture = model.textures[index];
    const int image = textureImageSource(texture);
    if (image >= 0) sampled.insert(image);
    const auto basisu = sourceMember(texture.extensions, kBasisu);
    if (!basisu) continue;
    ktx2.insert(*basisu);
    if (image != *basisu) {
      ++fallbacks;
      continue;
    }
    if (required) {
      return makeError("requires the extension {}, and texture {} has only its KTX2 image, no PNG/JPEG fallback "
                       "`source`: Salamander cannot decode KTX2 (Debian 12 packages no KTX2 / Basis Universal decoder)",
                       kBasisu, index);
    }
  }
  Ktx2Images out;
  for (const int image : ktx2) {
    if (image >= static_cast<int>(model.images.size())) continue;  // loadMaterials reports a texture's bad image
    if (sampled.count(image) == 0) {
      out.unsampled.push_back(image);
    } else {
      out.undecodable.emplace(image, fmt::format("a {} (KTX2) image cannot be decoded (Debian 12 packages no KTX2 "
                                                 "decoder) and its texture has no PNG/JPEG fallback `source`",
                                                 kBasisu));
    }
  }
  if (fallbacks > 0) {
    warnings.add(fmt::format("{}: {} texture{} sample{} {} PNG/JPEG/WebP fallback image instead of the KTX2 one "
                             "(Salamander has no KTX2 decoder)",
                             kBasisu, fallbacks, fallbacks > 1 ? "s" : "", fallbacks > 1 ? "" : "s",
                             fallbacks > 1 ? "their" : "its"));
  }
  return out;
}

}  // namespace salamander::scene::gltf
