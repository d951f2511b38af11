// EXT_meshopt_compression: the pre-pass's part (takeMeshoptViews) and the decoding of the compressed
// bufferViews with libmeshoptimizer (Debian's 0.18).
//
// The pre-pass validates every view's extension object before tinygltf parses: mode, filter, byteStride
// and count follow the extension's rules (which meshoptimizer's decoders assert on), the decoded size
// equals the view's byteLength and obeys the size rules of gltf_internal.h (a view decodes to at most 64x
// its compressed bytes, all views to at most 64x the loaded buffers), and the buffers only compressed
// views use (the fallback buffers) are replaced by 1-byte placeholders that tinygltf need not load. After
// the parse, each view is decoded, then filtered (octahedral, quaternion, exponential), into one new
// buffer; the bufferViews are pointed there, so every reader after this (accessors, sparse data, Draco,
// animation) sees plain data.
//
// meshoptimizer's decoders are safe on untrusted input and return a non-zero code for a stream that is
// corrupt or truncated; the load then fails naming the bufferView and the code. Decoded garbage (indices
// out of range, non-finite floats) is caught where the data is used, as for any other bufferView.
#include <algorithm>
#include <cstring>
#include <limits>

#include <meshoptimizer.h>

#include "scene/gltf_internal.h"
#include "scene/gltf_json_members.h"

namespace salamander::scene::gltf {
namespace {

// --- the pre-pass: the extension objects, against the rules of the extension and the size limits

struct BufferFacts {
  std::uint64_t byteLength = 0;
  bool lengthKnown = false;
  bool hasUri = false;
  bool markedFallback = false;          // extensions.EXT_meshopt_compression.fallback == true
  bool usedByCompressedView = false;    // as a bufferView's `buffer`
  bool usedByUncompressedView = false;
};

Result<std::string> readString(const Json& object, const char* key, const std::string& where) {
  const auto found = object.find(key);
  if (found == object.end()) return std::string{};
  if (!found->is_string()) return makeError("{}: {} must be a string", where, key);
  return found->get<std::string>();
}

// One bufferView's extension object -> MeshoptView, with every rule of the extension and the size limits.
Result<MeshoptView> parseMeshoptView(const Json& view, const Json& extension, const std::vector<BufferFacts>& buffers,
                                     const std::vector<bool>& placeholder, const std::string& where) {
  if (!extension.is_object()) return makeError("{}: not a JSON object", where);
  MeshoptView out;
  std::uint64_t buffer = 0, byteOffset = 0, byteLength = 0, byteStride = 0, count = 0;
  bool hasBuffer = false, hasOffset = false, hasLength = false, hasStride = false, hasCount = false;
  SALAMANDER_TRY(readUnsigned(extension, "buffer", where, buffer, hasBuffer));
  SALAMANDER_TRY(readUnsigned(extension, "byteOffset", where, byteOffset, hasOffset));
  SALAMANDER_TRY(readUnsigned(extension, "byteLength", where, byteLength, hasLength));
  SALAMANDER_TRY(readUnsigned(extension, "byteStride", where, byteStride, hasStride));
  SALAMANDER_TRY(readUnsigned(extension, "count", where, count, hasCount));
  if (!hasBuffer || !hasLength || !hasStride || !hasCount) {
    return makeError("{}: buffer, byteLength, byteStride and count are required", where);
  }
  auto mode = readString(extension, "mode", where);
  if (!mode.ok()) return mode.error();
  auto filter = readString(extension, "filter", where);
  if (!filter.ok()) return filter.error();
  if (*mode == "ATTRIBUTES") {
    out.mode = MeshoptMode::Attributes;
  } else if (*mode == "TRIANGLES") {
    out.mode = MeshoptMode::Triangles;
  } else if (*mode == "INDICES") {
    out.mode = MeshoptMode::Indices;
  } else {
    return makeError("{}: mode '{}' is not ATTRIBUTES, TRIANGLES or INDICES", where, *mode);
  }
  if (filter->empty() || *filter == "NONE") {
    out.filter = MeshoptFilter::None;
  } else if (*filter == "OCTAHEDRAL") {
    out.filter = MeshoptFilter::Octahedral;
  } else if (*filter == "QUATERNION") {
    out.filter = MeshoptFilter::Quaternion;
  } else if (*filter == "EXPONENTIAL") {
    out.filter = MeshoptFilter::Exponential;
  } else {
    return makeError("{}: filter '{}' is not NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL", where, *filter);
  }

  // The extension's rules (its README, "JSON schema updates"), which meshoptimizer's decoders assert.
  if (count == 0 || count > kMeshoptMaxCount) {
    return makeError("{}: count {} is not in 1..{}", where, count, kMeshoptMaxCount);
  }
  if (out.mode == MeshoptMode::Attributes) {
    if (byteStride == 0 || byteStride > 256 || byteStride % 4 != 0) {
      return makeError("{}: ATTRIBUTES needs a byteStride divisible by 4 and at most 256, got {}", where, byteStride);
    }
  } else {
    if (byteStride != 2 && byteStride != 4) {
      return makeError("{}: {} needs a byteStride of 2 or 4, got {}", where, *mode, byteStride);
    }
    if (out.filter != MeshoptFilter::None) return makeError("{}: {} allows no filter, got {}", where, *mode, *filter);
    if (out.mode == MeshoptMode::Triangles && count % 3 != 0) {
      return makeError("{}: TRIANGLES needs a count divisible by 3, got {}", where, count);
    }
  }
  if (out.filter == MeshoptFilter::Octahedral && byteStride != 4 && byteStride != 8) {
    return makeError("{}: the OCTAHEDRAL filter needs a byteStride of 4 or 8, got {}", where, byteStride);
  }
  if (out.filter == MeshoptFilter::Quaternion && byteStride != 8) {
    return makeError("{}: the QUATERNION filter needs a byteStride of 8, got {}", where, byteStride);
  }
  // EXPONENTIAL needs a byteStride divisible by 4, which ATTRIBUTES already does.

  const std::uint64_t decodedLength = count * byteStride;  // < 2^35
  std::uint64_t viewStride = 0, viewLength = 0;
  bool viewHasStride = false, viewHasLength = false;
  SALAMANDER_TRY(readUnsigned(view, "byteStride", where, viewStride, viewHasStride));
  SALAMANDER_TRY(readUnsigned(view, "byteLength", where, viewLength, viewHasLength));
  if (viewHasStride && viewStride != byteStride) {
    return makeError("{}: byteStride {} differs from the bufferView's {}", where, byteStride, viewStride);
  }
  if (!viewHasLength || viewLength != decodedLength) {
    return makeError("{}: the bufferView's byteLength must be count * byteStride = {} * {} = {}", where, count,
                     byteStride, decodedLength);
  }

  if (buffer >= buffers.size()) return makeError("{}: buffer {} does not exist ({} buffers)", where, buffer, buffers.size());
  const BufferFacts& source = buffers[buffer];
  if (placeholder[buffer]) {
    return makeError("{}: buffer {} is a fallback buffer, which holds no compressed data", where, buffer);
  }
  if (byteLength == 0) return makeError("{}: byteLength is 0", where);
  if (source.lengthKnown && (byteLength > source.byteLength || byteOffset > source.byteLength - byteLength)) {
    return makeError("{}: compressed bytes [{}, {}+{}) are outside buffer {} of {} bytes", where, byteOffset,
                     byteOffset, byteLength, buffer, source.byteLength);
  }
  if (decodedLength > meshoptMaxExpansion(out.mode) * byteLength) {
    return makeError("{}: {} bytes cannot decode from {} compressed bytes ({} allows at most {}x); the data is "
                     "corrupt",
                     where, decodedLength, byteLength, *mode, meshoptMaxExpansion(out.mode));
  }
  out.buffer = static_cast<int>(buffer);
  out.byteOffset = byteOffset;
  out.byteLength = byteLength;
  out.byteStride = static_cast<std::uint32_t>(byteStride);
  out.count = static_cast<std::uint32_t>(count);
  return out;
}

// --- decoding

constexpr std::uint64_t kViewAlignment = 16;  // the filters read 16-bit and 32-bit components in place

const char* modeName(MeshoptMode mode) {
  switch (mode) {
    case MeshoptMode::Attributes: return "ATTRIBUTES";
    case MeshoptMode::Triangles: return "TRIANGLES";
    case MeshoptMode::Indices: return "INDICES";
  }
  return "?";
}

const char* filterName(MeshoptFilter filter) {
  switch (filter) {
    case MeshoptFilter::None: return "NONE";
    case MeshoptFilter::Octahedral: return "OCTAHEDRAL";
    case MeshoptFilter::Quaternion: return "QUATERNION";
    case MeshoptFilter::Exponential: return "EXPONENTIAL";
  }
  return "?";
}

// The octahedral filter divides by each element's third component (the encoding of 1.0, (1 << (K-1)) - 1 for
// K bits): a zero there would give infinities that the library converts to integers. Refused instead.
Status checkOctahedralOnes(const std::uint8_t* decoded, const MeshoptView& view, const std::string& where) {
  for (std::uint32_t element = 0; element < view.count; ++element) {
    const std::uint8_t* bytes = decoded + std::size_t{element} * view.byteStride;
    bool zero = false;
    if (view.byteStride == 4) {
      zero = bytes[2] == 0;
    } else {
      std::int16_t one = 0;
      std::memcpy(&one, bytes + 4, sizeof(one));
      zero = one == 0;
    }
    if (zero) {
      return makeError("{}: element {} has a third component of 0, where the OCTAHEDRAL filter needs the encoding of "
                       "1.0; the data is corrupt",
                       where, element);
    }
  }
  return success();
}

// Decodes and filters one view into `destination` (count * byteStride bytes).
Status decodeView(const tinygltf::Model& model, const MeshoptView& view, std::uint8_t* destination,
                  const std::string& where) {
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) {
    return makeError("{}: buffer {} does not exist", where, view.buffer);
  }
  const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
  if (view.byteLength > data.size() || view.byteOffset > data.size() - view.byteLength) {
    return makeError("{}: compressed bytes [{}, {}+{}) are outside buffer {} of {} bytes", where, view.byteOffset,
                     view.byteOffset, view.byteLength, view.buffer, data.size());
  }
  const unsigned char* compressed = data.data() + view.byteOffset;
  const auto compressedSize = static_cast<std::size_t>(view.byteLength);

  int code = 0;
  const char* decoder = "";
  switch (view.mode) {
    case MeshoptMode::Attributes:
      decoder = "meshopt_decodeVertexBuffer";
      code = meshopt_decodeVertexBuffer(destination, view.count, view.byteStride, compressed, compressedSize);
      break;
    case MeshoptMode::Triangles:
      decoder = "meshopt_decodeIndexBuffer";
      code = meshopt_decodeIndexBuffer(destination, view.count, view.byteStride, compressed, compressedSize);
      break;
    case MeshoptMode::Indices:
      decoder = "meshopt_decodeIndexSequence";
      code = meshopt_decodeIndexSequence(destination, view.count, view.byteStride, compressed, compressedSize);
      break;
  }
  if (code != 0) {
    return makeError("{}: {} failed with error {} (the compressed data is corrupt or truncated, or does not hold {} "
                     "elements of {} bytes)",
                     where, decoder, code, view.count, view.byteStride);
  }

  switch (view.filter) {
    case MeshoptFilter::None: break;
    case MeshoptFilter::Octahedral:
      SALAMANDER_TRY(checkOctahedralOnes(destination, view, where));
      meshopt_decodeFilterOct(destination, view.count, view.byteStride);
      break;
    case MeshoptFilter::Quaternion: meshopt_decodeFilterQuat(destination, view.count, view.byteStride); break;
    case MeshoptFilter::Exponential: meshopt_decodeFilterExp(destination, view.count, view.byteStride); break;
  }
  return success();
}

}  // namespace

// Records the EXT_meshopt_compression bufferViews and replaces the buffers that only they refer to (the
// fallback buffers, often without a uri) by a 1-byte data URI: such a buffer need not be loaded (the
// extension's fallback rule), tinygltf fails on a .gltf buffer without a uri, and it would fill one of a
// .glb from the BIN chunk. A fallback buffer must not be used otherwise: by a bufferView without the
// extension, as compressed data, or by an image (tinygltf reads image bytes during its parse).
Status takeMeshoptViews(Json& document, bool binary, JsonPrepass& prepass) {
  const auto views = document.find("bufferViews");
  if (views == document.end() || !views->is_array()) return success();
  std::vector<BufferFacts> buffers;
  if (const Json* bufferArray = arrayMember(document, "buffers")) {
    for (const Json& buffer : *bufferArray) {
      BufferFacts facts;
      if (buffer.is_object()) {
        bool present = false;
        std::uint64_t length = 0;
        if (readUnsigned(buffer, "byteLength", "buffer", length, present).ok() && present) {
          facts.byteLength = length;
          facts.lengthKnown = true;
        }
        facts.hasUri = buffer.contains("uri");
        const auto extensions = buffer.find("extensions");
        if (extensions != buffer.end() && extensions->is_object()) {
          const auto meshopt = extensions->find("EXT_meshopt_compression");
          if (meshopt != extensions->end() && meshopt->is_object()) {
            const auto fallback = meshopt->find("fallback");
            facts.markedFallback = fallback != meshopt->end() && fallback->is_boolean() && fallback->get<bool>();
          }
        }
      }
      buffers.push_back(facts);
    }
  }

  std::vector<int> viewBuffer(views->size(), -1);
  for (std::size_t index = 0; index < views->size(); ++index) {
    const Json& view = (*views)[index];
    if (!view.is_object()) continue;
    const auto buffer = view.find("buffer");
    if (buffer == view.end() || !buffer->is_number_unsigned() || buffer->get<std::uint64_t>() >= buffers.size()) {
      continue;  // checkBufferViews or tinygltf reports it
    }
    viewBuffer[index] = static_cast<int>(buffer->get<std::uint64_t>());
    const auto extensions = view.find("extensions");
    const bool compressed = extensions != view.end() && extensions->is_object() &&
                            extensions->contains("EXT_meshopt_compression");
    BufferFacts& facts = buffers[static_cast<std::size_t>(viewBuffer[index])];
    (compressed ? facts.usedByCompressedView : facts.usedByUncompressedView) = true;
  }

  constexpr std::uint64_t kNoLimit = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t loadedBytes = 0;
  std::vector<bool> placeholder(buffers.size(), false);
  for (std::size_t index = 0; index < buffers.size(); ++index) {
    const BufferFacts& facts = buffers[index];
    const bool binChunk = binary && index == 0 && !facts.hasUri;
    placeholder[index] = facts.markedFallback ||
                         (!facts.hasUri && !binChunk && facts.usedByCompressedView && !facts.usedByUncompressedView);
    if (facts.markedFallback && facts.usedByUncompressedView) {
      return makeError("buffer {} is an EXT_meshopt_compression fallback buffer (no data needs to be loaded), but "
                       "a bufferView without the extension uses it",
                       index);
    }
    // Saturating: tinygltf checks each loaded buffer's byteLength against its real bytes afterwards.
    if (!placeholder[index]) loadedBytes += std::min(facts.byteLength, kNoLimit - loadedBytes);
  }

  std::uint64_t decodedBytes = 0;
  for (std::size_t index = 0; index < views->size(); ++index) {
    const Json& view = (*views)[index];
    if (!view.is_object()) continue;
    const auto extensions = view.find("extensions");
    if (extensions == view.end() || !extensions->is_object()) continue;
    const auto extension = extensions->find("EXT_meshopt_compression");
    if (extension == extensions->end()) continue;
    const std::string where = fmt::format("bufferView {} EXT_meshopt_compression", index);
    auto parsed = parseMeshoptView(view, *extension, buffers, placeholder, where);
    if (!parsed.ok()) return parsed.error();
    // Each view adds < 2^35 and the check stops the sum at 64 * loadedBytes + 2^35; with loaded buffers of
    // 2^58 bytes and more (which tinygltf refuses to read anyway) there is no check to wrap.
    decodedBytes += std::uint64_t{parsed->count} * parsed->byteStride;
    if (loadedBytes < kNoLimit / kMeshoptMaxExpansion && decodedBytes > kMeshoptMaxExpansion * loadedBytes) {
      return makeError("{}: the compressed bufferViews decode to more than {} times the {} bytes of the loaded "
                       "buffers; the data is corrupt",
                       where, kMeshoptMaxExpansion, loadedBytes);
    }
    prepass.meshoptViews.emplace(static_cast<int>(index), *parsed);
  }

  if (const Json* images = arrayMember(document, "images")) {
    for (std::size_t index = 0; index < images->size(); ++index) {
      const Json& image = (*images)[index];
      if (!image.is_object()) continue;
      const auto view = image.find("bufferView");
      if (view == image.end() || !view->is_number_unsigned() || view->get<std::uint64_t>() >= viewBuffer.size()) continue;
      const int buffer = viewBuffer[view->get<std::uint64_t>()];
      if (buffer >= 0 && placeholder[static_cast<std::size_t>(buffer)]) {
        return makeError("image {}: bufferView {} is EXT_meshopt_compression data in fallback buffer {}; images "
                         "cannot be compressed that way",
                         index, view->get<std::uint64_t>(), buffer);
      }
    }
  }

  Json& bufferArray = document["buffers"];
  for (std::size_t index = 0; index < placeholder.size(); ++index) {
    if (!placeholder[index]) continue;
    Json replacement = {{"byteLength", 1}, {"uri", "data:application/octet-stream;base64,AA=="}};
    for (const char* kept : {"name", "extensions", "extras"}) {
      if (bufferArray[index].contains(kept)) replacement[kept] = bufferArray[index][kept];
    }
    bufferArray[index] = std::move(replacement);
    prepass.placeholderBuffers.push_back(static_cast<int>(index));
    prepass.changed = true;
  }
  return success();
}

Status decodeMeshoptViews(tinygltf::Model& model, const JsonPrepass& prepass) {
  if (prepass.meshoptViews.empty()) return success();
  if (model.buffers.size() >= static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    return makeError("too many buffers");
  }
  // Where each view goes in the decoded buffer; the total is bounded by the pre-pass's size rules.
  std::vector<std::uint64_t> offsets;
  std::uint64_t total = 0;
  for (const auto& [viewIndex, view] : prepass.meshoptViews) {
    if (viewIndex < 0 || static_cast<std::size_t>(viewIndex) >= model.bufferViews.size()) {
      return makeError("bufferView {} EXT_meshopt_compression: the bufferView does not exist", viewIndex);
    }
    total = (total + kViewAlignment - 1) / kViewAlignment * kViewAlignment;
    offsets.push_back(total);
    total += std::uint64_t{view.count} * view.byteStride;
  }
  if (total > std::numeric_limits<std::size_t>::max()) return makeError("the decoded bufferViews do not fit in memory");

  tinygltf::Buffer decoded;
  decoded.name = "EXT_meshopt_compression decoded bufferViews";
  decoded.data.resize(static_cast<std::size_t>(total));
  std::size_t position = 0;
  for (const auto& [viewIndex, view] : prepass.meshoptViews) {
    const std::string where = fmt::format("bufferView {} EXT_meshopt_compression ({}, filter {}, {} x {} bytes)",
                                          viewIndex, modeName(view.mode), filterName(view.filter), view.count,
                                          view.byteStride);
    SALAMANDER_TRY(decodeView(model, view, decoded.data.data() + offsets[position], where));
    ++position;
  }

  const int decodedIndex = static_cast<int>(model.buffers.size());
  model.buffers.push_back(std::move(decoded));
  position = 0;
  for (const auto& [viewIndex, view] : prepass.meshoptViews) {
    tinygltf::BufferView& target = model.bufferViews[static_cast<std::size_t>(viewIndex)];
    target.buffer = decodedIndex;
    target.byteOffset = static_cast<std::size_t>(offsets[position]);
    target.byteLength = static_cast<std::size_t>(std::uint64_t{view.count} * view.byteStride);
    ++position;
  }
  return success();
}

}  // namespace salamander::scene::gltf
