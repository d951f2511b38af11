// The glTF JSON pre-pass (see gltf_internal.h for why it exists) and small text utilities of the loader.
#include <algorithm>
#include <cstring>

#include "core/log.h"
#include "scene/gltf_internal.h"
#include "scene/gltf_json_members.h"

namespace salamander::scene::gltf {

// A member that glTF defines as a non-negative integer. tinygltf reads a negative or fractional one as
// absent (offset 0), which would silently read the wrong bytes, so any other JSON type is an error here.
// Absent members are left to tinygltf (which knows which are required); `present` says which case it was.
Status readUnsigned(const Json& object, const char* key, const std::string& where, std::uint64_t& value,
                    bool& present) {
  present = false;
  const auto found = object.find(key);
  if (found == object.end()) return success();
  if (!found->is_number_unsigned()) {
    return makeError("{}: {} must be a non-negative integer, got {}", where, key,
                     found->dump(-1, ' ', false, Json::error_handler_t::replace));
  }
  value = found->get<std::uint64_t>();
  present = true;
  return success();
}

const Json* arrayMember(const Json& object, const char* key) {
  const auto found = object.find(key);
  return (found != object.end() && found->is_array()) ? &*found : nullptr;
}

namespace {

Status checkUnsigned(const Json& object, const char* key, const std::string& where) {
  std::uint64_t ignored = 0;
  bool present = false;
  return readUnsigned(object, key, where, ignored, present);
}

// bufferViews must lie inside their buffer's declared byteLength (tinygltf guarantees that a loaded
// buffer has exactly that many bytes, and its image code reads through a bufferView without checking).
Status checkBufferViews(const Json& document) {
  std::vector<std::uint64_t> bufferLengths;
  std::vector<bool> bufferLengthKnown;
  if (const Json* buffers = arrayMember(document, "buffers")) {
    for (std::size_t index = 0; index < buffers->size(); ++index) {
      const Json& buffer = (*buffers)[index];
      std::uint64_t length = 0;
      bool present = false;
      if (buffer.is_object()) {
        SALAMANDER_TRY(readUnsigned(buffer, "byteLength", fmt::format("buffer {}", index), length, present));
      }
      bufferLengths.push_back(length);
      bufferLengthKnown.push_back(present);
    }
  }
  const Json* views = arrayMember(document, "bufferViews");
  if (views == nullptr) return success();
  for (std::size_t index = 0; index < views->size(); ++index) {
    const Json& view = (*views)[index];
    if (!view.is_object()) continue;  // tinygltf reports it
    const std::string where = fmt::format("bufferView {}", index);
    std::uint64_t buffer = 0, offset = 0, length = 0;
    bool hasBuffer = false, hasOffset = false, hasLength = false;
    SALAMANDER_TRY(readUnsigned(view, "buffer", where, buffer, hasBuffer));
    SALAMANDER_TRY(readUnsigned(view, "byteOffset", where, offset, hasOffset));
    SALAMANDER_TRY(readUnsigned(view, "byteLength", where, length, hasLength));
    SALAMANDER_TRY(checkUnsigned(view, "byteStride", where));
    if (!hasBuffer || !hasLength) continue;  // tinygltf reports the missing required member
    if (buffer >= bufferLengths.size()) {
      return makeError("{}: buffer {} does not exist ({} buffers)", where, buffer, bufferLengths.size());
    }
    if (length == 0) return makeError("{}: byteLength is 0", where);
    if (!bufferLengthKnown[buffer]) continue;
    const std::uint64_t bufferLength = bufferLengths[buffer];
    // Overflow-safe form of offset + length <= bufferLength.
    if (length > bufferLength || offset > bufferLength - length) {
      return makeError("{}: bytes [{}, {}+{}) are outside buffer {} of {} bytes", where, offset, offset, length,
                       buffer, bufferLength);
    }
  }
  return success();
}

Status checkAccessors(const Json& document) {
  const Json* accessors = arrayMember(document, "accessors");
  if (accessors == nullptr) return success();
  for (std::size_t index = 0; index < accessors->size(); ++index) {
    const Json& accessor = (*accessors)[index];
    if (!accessor.is_object()) continue;
    const std::string where = fmt::format("accessor {}", index);
    SALAMANDER_TRY(checkUnsigned(accessor, "byteOffset", where));
    SALAMANDER_TRY(checkUnsigned(accessor, "count", where));
    SALAMANDER_TRY(checkUnsigned(accessor, "bufferView", where));
    const auto sparse = accessor.find("sparse");
    if (sparse == accessor.end() || !sparse->is_object()) continue;
    const std::string sparseWhere = where + " sparse";
    SALAMANDER_TRY(checkUnsigned(*sparse, "count", sparseWhere));
    for (const char* part : {"indices", "values"}) {
      const auto member = sparse->find(part);
      if (member == sparse->end() || !member->is_object()) continue;
      const std::string partWhere = fmt::format("{} {}", sparseWhere, part);
      SALAMANDER_TRY(checkUnsigned(*member, "bufferView", partWhere));
      SALAMANDER_TRY(checkUnsigned(*member, "byteOffset", partWhere));
    }
  }
  return success();
}

// Records KHR_draco_mesh_compression primitives and removes their `indices` (gltf_internal.h says why).
Status takeDracoPrimitives(Json& document, JsonPrepass& prepass) {
  const auto meshes = document.find("meshes");
  if (meshes == document.end() || !meshes->is_array()) return success();
  for (std::size_t meshIndex = 0; meshIndex < meshes->size(); ++meshIndex) {
    Json& mesh = (*meshes)[meshIndex];
    if (!mesh.is_object()) continue;
    const auto primitives = mesh.find("primitives");
    if (primitives == mesh.end() || !primitives->is_array()) continue;
    for (std::size_t primitiveIndex = 0; primitiveIndex < primitives->size(); ++primitiveIndex) {
      Json& primitive = (*primitives)[primitiveIndex];
      if (!primitive.is_object()) continue;
      const auto extensions = primitive.find("extensions");
      if (extensions == primitive.end() || !extensions->is_object()) continue;
      const auto extension = extensions->find("KHR_draco_mesh_compression");
      if (extension == extensions->end()) continue;
      const std::string where = fmt::format("mesh {} primitive {} KHR_draco_mesh_compression", meshIndex,
                                            primitiveIndex);
      if (!extension->is_object()) return makeError("{}: not a JSON object", where);
      DracoPrimitive draco;
      std::uint64_t bufferView = 0;
      bool present = false;
      SALAMANDER_TRY(readUnsigned(*extension, "bufferView", where, bufferView, present));
      if (!present || bufferView > 0x7fffffffu) return makeError("{}: needs a valid bufferView", where);
      draco.bufferView = static_cast<int>(bufferView);
      const auto attributes = extension->find("attributes");
      if (attributes == extension->end() || !attributes->is_object()) {
        return makeError("{}: needs an attributes object", where);
      }
      for (const auto& [name, id] : attributes->items()) {
        if (!id.is_number_unsigned() || id.get<std::uint64_t>() > 0x7fffffffu) {
          return makeError("{}: attribute {} needs a non-negative integer id", where, name);
        }
        draco.attributes.emplace_back(name, static_cast<int>(id.get<std::uint64_t>()));
      }
      const auto indices = primitive.find("indices");
      if (indices != primitive.end()) {
        if (!indices->is_number_unsigned() || indices->get<std::uint64_t>() > 0x7fffffffu) {
          return makeError("mesh {} primitive {}: indices must be an accessor index", meshIndex, primitiveIndex);
        }
        draco.indicesAccessor = static_cast<int>(indices->get<std::uint64_t>());
        primitive.erase("indices");
      }
      prepass.draco.emplace(std::make_pair(static_cast<int>(meshIndex), static_cast<int>(primitiveIndex)),
                            std::move(draco));
      prepass.changed = true;
    }
  }
  return success();
}

// Decodes image data URIs ourselves and hands tinygltf a placeholder URI instead (it fails the whole load on
// one it cannot decode, e.g. image/webp; with TINYGLTF_NO_EXTERNAL_IMAGE it only stores the placeholder).
// Also records every image's mimeType (tinygltf keeps it only for bufferView images).
void takeEmbeddedImages(Json& document, JsonPrepass& prepass) {
  const auto images = document.find("images");
  if (images == document.end() || !images->is_array()) return;
  for (std::size_t index = 0; index < images->size(); ++index) {
    Json& image = (*images)[index];
    if (!image.is_object()) continue;
    const auto mimeType = image.find("mimeType");
    if (mimeType != image.end() && mimeType->is_string()) {
      prepass.imageMimeTypes.emplace(static_cast<int>(index), mimeType->get<std::string>());
    }
    const auto uri = image.find("uri");
    if (uri == image.end() || !uri->is_string()) continue;
    const std::string& text = uri->get_ref<const std::string&>();
    if (text.rfind("data:", 0) != 0) continue;
    EmbeddedImage embedded;
    const std::size_t comma = text.find(',');
    const std::string_view header = std::string_view(text).substr(0, comma == std::string::npos ? 0 : comma);
    constexpr std::string_view kBase64Suffix = ";base64";
    if (comma == std::string::npos || header.size() < kBase64Suffix.size() ||
        header.substr(header.size() - kBase64Suffix.size()) != kBase64Suffix) {
      embedded.problem = "the data URI is not base64";
    } else {
      embedded.mimeType = std::string(header.substr(5, header.size() - 5 - kBase64Suffix.size()));
      if (!decodeBase64(std::string_view(text).substr(comma + 1), embedded.bytes)) {
        embedded.problem = "the data URI has invalid base64";
        embedded.bytes.clear();
      }
    }
    prepass.embeddedImages.emplace(static_cast<int>(index), std::move(embedded));
    *uri = fmt::format("salamander-embedded-image-{}", index);
    prepass.changed = true;
  }
}

int base64Value(char character) {
  if (character >= 'A' && character <= 'Z') return character - 'A';
  if (character >= 'a' && character <= 'z') return character - 'a' + 26;
  if (character >= '0' && character <= '9') return character - '0' + 52;
  if (character == '+') return 62;
  if (character == '/') return 63;
  return -1;
}

}  // namespace

Result<JsonPrepass> prepareJson(std::string_view json, bool binary) {
  JsonPrepass prepass;
  Json document = Json::parse(json.begin(), json.end(), nullptr, /*allow_exceptions=*/false);
  if (document.is_discarded() || !document.is_object()) return prepass;  // tinygltf reports it

  SALAMANDER_TRY(checkBufferViews(document));
  SALAMANDER_TRY(checkAccessors(document));
  SALAMANDER_TRY(takeDracoPrimitives(document, prepass));
  SALAMANDER_TRY(takeMeshoptViews(document, binary, prepass));
  takeEmbeddedImages(document, prepass);
  if (prepass.changed) prepass.json = document.dump(-1, ' ', false, Json::error_handler_t::replace);
  return prepass;
}

bool decodeBase64(std::string_view text, std::vector<std::uint8_t>& out) {
  while (!text.empty() && text.back() == '=') text.remove_suffix(1);
  out.clear();
  out.reserve(text.size() / 4 * 3 + 3);
  std::uint32_t accumulator = 0;
  int bits = 0;
  for (const char character : text) {
    const int value = base64Value(character);
    if (value < 0) return false;
    accumulator = (accumulator << 6) | static_cast<std::uint32_t>(value);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<std::uint8_t>((accumulator >> bits) & 0xffu));
    }
  }
  return true;
}

std::vector<std::uint8_t> replaceGlbJson(const std::vector<std::uint8_t>& glb, std::size_t jsonChunkLength,
                                         const std::string& json) {
  constexpr std::size_t kHeaderSize = 12;
  constexpr std::size_t kChunkHeaderSize = 8;
  std::uint32_t declaredLength = 0;
  std::memcpy(&declaredLength, glb.data() + 8, 4);
  const std::size_t restBegin = kHeaderSize + kChunkHeaderSize + jsonChunkLength;
  const std::size_t restEnd = std::min<std::size_t>(declaredLength, glb.size());
  const std::size_t restSize = restEnd > restBegin ? restEnd - restBegin : 0;

  std::string paddedJson = json;
  while (paddedJson.size() % 4 != 0) paddedJson.push_back(' ');  // chunks are 4-byte aligned

  const auto jsonLength = static_cast<std::uint32_t>(paddedJson.size());
  const auto totalLength = static_cast<std::uint32_t>(kHeaderSize + kChunkHeaderSize + paddedJson.size() + restSize);
  constexpr std::uint32_t kJsonChunkType = 0x4E4F534A;  // "JSON"

  std::vector<std::uint8_t> out(totalLength);
  std::memcpy(out.data(), glb.data(), 8);  // magic + version
  std::memcpy(out.data() + 8, &totalLength, 4);
  std::memcpy(out.data() + 12, &jsonLength, 4);
  std::memcpy(out.data() + 16, &kJsonChunkType, 4);
  std::memcpy(out.data() + 20, paddedJson.data(), paddedJson.size());
  if (restSize > 0) std::memcpy(out.data() + 20 + paddedJson.size(), glb.data() + restBegin, restSize);
  return out;
}

std::string decodeUri(std::string_view uri) {
  auto hexValue = [](char character) -> int {
    if (character >= '0' && character <= '9') return character - '0';
    if (character >= 'a' && character <= 'f') return character - 'a' + 10;
    if (character >= 'A' && character <= 'F') return character - 'A' + 10;
    return -1;
  };
  std::string out;
  out.reserve(uri.size());
  for (std::size_t index = 0; index < uri.size(); ++index) {
    if (uri[index] == '%' && index + 2 < uri.size()) {
      const int high = hexValue(uri[index + 1]);
      const int low = hexValue(uri[index + 2]);
      if (high >= 0 && low >= 0) {
        out.push_back(static_cast<char>(high * 16 + low));
        index += 2;
        continue;
      }
    }
    out.push_back(uri[index]);
  }
  return out;
}

std::string displayPath(const std::filesystem::path& path) {
  const std::string& bytes = path.native();
  std::string out;
  out.reserve(bytes.size());
  std::size_t index = 0;
  while (index < bytes.size()) {
    const auto lead = static_cast<unsigned char>(bytes[index]);
    std::size_t length = 0;
    if (lead < 0x80) length = 1;
    else if (lead >= 0xC2 && lead <= 0xDF) length = 2;
    else if (lead >= 0xE0 && lead <= 0xEF) length = 3;
    else if (lead >= 0xF0 && lead <= 0xF4) length = 4;
    bool valid = length > 0 && index + length <= bytes.size();
    for (std::size_t next = 1; valid && next < length; ++next) {
      valid = (static_cast<unsigned char>(bytes[index + next]) & 0xC0u) == 0x80u;
    }
    if (valid) {
      out.append(bytes, index, length);
      index += length;
    } else {
      out += fmt::format("\\x{:02X}", lead);
      ++index;
    }
  }
  return out;
}

void Warnings::add(const std::string& message) {
  std::string line = fmt::format("{}: {}", file_, message);
  log::warn("{}", line);
  sink_.push_back(std::move(line));
}

}  // namespace salamander::scene::gltf
