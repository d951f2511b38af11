// Geometry cache entries on disk (see geometry_cache.h for the contract).
#include "scene/geometry_cache.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <limits>
#include <string_view>
#include <system_error>

#include <fmt/format.h>

#include "scene/cache_file.h"
#include "scene/texture_cache.h"

namespace salamander::scene {
namespace {

using cache_file::FileDescriptor;
using cache_file::get;
using cache_file::put;
using cache_file::readExactly;
using cache_file::systemMessage;

// Entry layout, little-endian as the machine that wrote it:
//   magic[8] version:u32 vertexBytes:u32 keyLength:u64 metaLength:u64 vertexCount:u64 indexCount:u64
//   contentChecksum:u64 headerChecksum:u64 | key (GeometryCacheKey::encoded) | meta | vertices | indices
// meta: meshCount:u32, per mesh nameLength:u32 name primitiveCount:u32, per primitive firstIndex:u32
//   indexCount:u32 vertexOffset:u32 vertexCount:u32 material:i32 bounds:6 x f32 firstMeshlet:u32
//   meshletCount:u32; then warningCount:u32, per warning length:u32 text; then the meshlets (scene/meshlets.h),
//   each array as count:u32 and its elements' bytes: meshlets (48 bytes each), vertices (u32), triangles (u8),
//   triangleMeshlets (u32; 0 or indexCount / 3 of them).
// headerChecksum covers the 56 bytes before it and the key; contentChecksum meta, vertices and indices.
constexpr char kMagic[8] = {'S', 'A', 'L', 'G', 'E', 'O', 'M', '\x1a'};
constexpr std::size_t kHeaderBytes = 64;
constexpr std::size_t kHeaderChecksumOffset = 56;
constexpr std::uint64_t kMaximumKeyBytes = 1u << 20;
constexpr std::uint64_t kMaximumMetaBytes = 1ull << 30;
constexpr std::uint64_t kMaximumElements = std::numeric_limits<std::uint32_t>::max();
constexpr const char* kEntryExtension = ".geo";

template <typename T>
void append(std::vector<std::uint8_t>& out, T value) {
  const std::size_t offset = out.size();
  out.resize(offset + sizeof(T));
  std::memcpy(out.data() + offset, &value, sizeof(T));
}
void appendString(std::vector<std::uint8_t>& out, std::string_view text) {
  append(out, static_cast<std::uint32_t>(text.size()));
  out.insert(out.end(), text.begin(), text.end());
}

// Bounds-checked reading of the meta section: every read fails once the data runs out.
class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
  template <typename T>
  bool read(T& value) {
    if (bytes_.size() - offset_ < sizeof(T)) return false;
    std::memcpy(&value, bytes_.data() + offset_, sizeof(T));
    offset_ += sizeof(T);
    return true;
  }
  bool readString(std::string& text) {
    std::uint32_t length = 0;
    if (!read(length) || bytes_.size() - offset_ < length) return false;
    text.assign(reinterpret_cast<const char*>(bytes_.data() + offset_), length);
    offset_ += length;
    return true;
  }
  template <typename T>
  bool readArray(std::vector<T>& values) {
    std::uint32_t count = 0;
    if (!read(count) || count > remaining() / sizeof(T)) return false;
    values.resize(count);
    if (count > 0) std::memcpy(values.data(), bytes_.data() + offset_, count * sizeof(T));
    offset_ += count * sizeof(T);
    return true;
  }
  [[nodiscard]] std::size_t remaining() const { return bytes_.size() - offset_; }

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t offset_ = 0;
};

std::span<const std::uint8_t> asBytes(const void* data, std::size_t size) {
  return {static_cast<const std::uint8_t*>(data), size};
}

std::uint64_t headerChecksumOf(const std::uint8_t* headerBytes, std::span<const std::uint8_t> key) {
  std::vector<std::uint8_t> covered(headerBytes, headerBytes + kHeaderChecksumOffset);
  covered.insert(covered.end(), key.begin(), key.end());
  return textureCacheChecksum(covered);
}

std::uint64_t contentChecksumOf(std::span<const std::uint8_t> meta, std::span<const std::uint8_t> vertices,
                                std::span<const std::uint8_t> indices) {
  const std::uint64_t parts[3] = {textureCacheChecksum(meta), textureCacheChecksum(vertices),
                                  textureCacheChecksum(indices)};
  return textureCacheChecksum(asBytes(parts, sizeof(parts)));
}

template <typename T>
void appendArray(std::vector<std::uint8_t>& out, const std::vector<T>& values) {
  append(out, static_cast<std::uint32_t>(values.size()));
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(values.data());
  out.insert(out.end(), bytes, bytes + values.size() * sizeof(T));
}

std::vector<std::uint8_t> encodeMeta(std::span<const Mesh> meshes, std::span<const std::string> warnings,
                                     const SceneMeshlets& meshlets) {
  std::vector<std::uint8_t> meta;
  append(meta, static_cast<std::uint32_t>(meshes.size()));
  for (const Mesh& mesh : meshes) {
    appendString(meta, mesh.name);
    append(meta, static_cast<std::uint32_t>(mesh.primitives.size()));
    for (const Primitive& primitive : mesh.primitives) {
      append(meta, primitive.firstIndex);
      append(meta, primitive.indexCount);
      append(meta, primitive.vertexOffset);
      append(meta, primitive.vertexCount);
      append(meta, static_cast<std::int32_t>(primitive.material));
      for (int axis = 0; axis < 3; ++axis) append(meta, primitive.bounds.minimum[axis]);
      for (int axis = 0; axis < 3; ++axis) append(meta, primitive.bounds.maximum[axis]);
      append(meta, primitive.firstMeshlet);
      append(meta, primitive.meshletCount);
    }
  }
  append(meta, static_cast<std::uint32_t>(warnings.size()));
  for (const std::string& warning : warnings) appendString(meta, warning);
  appendArray(meta, meshlets.meshlets);
  appendArray(meta, meshlets.vertices);
  appendArray(meta, meshlets.triangles);
  appendArray(meta, meshlets.triangleMeshlets);
  return meta;
}

// False when the meta section is not what write() makes for `vertexCount` vertices and `indexCount` indices.
bool decodeMeta(std::span<const std::uint8_t> bytes, std::uint64_t vertexCount, std::uint64_t indexCount,
                std::vector<Mesh>& meshes, std::vector<std::string>& warnings, SceneMeshlets& meshlets) {
  constexpr std::size_t kPrimitiveBytes = 7 * 4 + 6 * 4;
  Reader reader(bytes);
  std::uint32_t meshCount = 0;
  if (!reader.read(meshCount) || meshCount > reader.remaining() / 8) return false;
  meshes.resize(meshCount);
  for (Mesh& mesh : meshes) {
    std::uint32_t primitiveCount = 0;
    if (!reader.readString(mesh.name) || !reader.read(primitiveCount) ||
        primitiveCount > reader.remaining() / kPrimitiveBytes) {
      return false;
    }
    mesh.primitives.resize(primitiveCount);
    for (Primitive& primitive : mesh.primitives) {
      std::int32_t material = 0;
      bool ok = reader.read(primitive.firstIndex) && reader.read(primitive.indexCount) &&
                reader.read(primitive.vertexOffset) && reader.read(primitive.vertexCount) && reader.read(material);
      for (int axis = 0; axis < 3; ++axis) ok = ok && reader.read(primitive.bounds.minimum[axis]);
      for (int axis = 0; axis < 3; ++axis) ok = ok && reader.read(primitive.bounds.maximum[axis]);
      ok = ok && reader.read(primitive.firstMeshlet) && reader.read(primitive.meshletCount);
      if (!ok || material < -1) return false;
      primitive.material = material;
      if (std::uint64_t{primitive.firstIndex} + primitive.indexCount > indexCount ||
          std::uint64_t{primitive.vertexOffset} + primitive.vertexCount > vertexCount) {
        return false;
      }
    }
  }
  std::uint32_t warningCount = 0;
  if (!reader.read(warningCount) || warningCount > reader.remaining() / 4) return false;
  warnings.resize(warningCount);
  for (std::string& warning : warnings) {
    if (!reader.readString(warning)) return false;
  }
  // Each count is checked against the bytes left before anything is allocated.
  if (!reader.readArray(meshlets.meshlets) || !reader.readArray(meshlets.vertices) ||
      !reader.readArray(meshlets.triangles) || !reader.readArray(meshlets.triangleMeshlets)) {
    return false;
  }
  return reader.remaining() == 0 && validateMeshlets(meshes, indexCount, meshlets, nullptr);
}

}  // namespace

std::vector<std::uint8_t> GeometryCacheKey::encoded() const {
  std::vector<std::uint8_t> out;
  appendString(out, identity);
  append(out, static_cast<std::uint32_t>(sources.size()));
  for (const GeometrySource& source : sources) {
    appendString(out, source.path);
    append(out, source.size);
    append(out, source.stamp);
  }
  return out;
}

std::optional<GeometryCacheKey> geometryCacheKeyForFiles(const std::filesystem::path& scene,
                                                         std::span<const std::filesystem::path> buffers) {
  GeometryCacheKey key;
  auto addSource = [&key](const std::filesystem::path& path) {
    auto file = textureCacheKeyForFile(path);
    if (!file) return false;
    key.settled = key.settled && file->settled;
    key.sources.push_back({.path = file->identity, .size = file->sourceSize, .stamp = file->sourceStamp});
    return true;
  };
  if (!addSource(scene)) return std::nullopt;
  key.identity = key.sources.front().path;
  for (const std::filesystem::path& buffer : buffers) {
    if (!addSource(buffer)) return std::nullopt;
  }
  return key;
}

std::filesystem::path GeometryCache::defaultDirectory() {
  const std::filesystem::path textures = TextureCache::defaultDirectory();
  if (textures.empty()) return {};
  return textures.parent_path() / "geometry";
}

std::filesystem::path GeometryCache::entryPath(const std::string& identity) const {
  return directory_ / fmt::format("{:016x}{}", textureCacheChecksum(asBytes(identity.data(), identity.size())),
                                  kEntryExtension);
}

GeometryCacheLookup GeometryCache::read(const GeometryCacheKey& key, CachedGeometry& geometry,
                                        std::string* problem) const {
  auto corrupt = [problem](std::string why) {
    if (problem != nullptr) *problem = std::move(why);
    return GeometryCacheLookup::Corrupt;
  };
  const std::filesystem::path path = entryPath(key.identity);
  FileDescriptor file(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (file.get() < 0) {
    if (errno == ENOENT) return GeometryCacheLookup::Miss;
    return corrupt(fmt::format("cannot be opened ({})", systemMessage(errno)));
  }
  struct stat status {};
  if (::fstat(file.get(), &status) != 0) return corrupt(fmt::format("cannot be examined ({})", systemMessage(errno)));
  const auto fileBytes = static_cast<std::uint64_t>(status.st_size);
  std::uint8_t header[kHeaderBytes];
  if (fileBytes < kHeaderBytes || !readExactly(file.get(), header, kHeaderBytes)) {
    return corrupt(fmt::format("shorter than its {}-byte header ({} bytes)", kHeaderBytes, fileBytes));
  }
  if (std::memcmp(header, kMagic, sizeof(kMagic)) != 0) return corrupt("not a geometry cache entry");
  if (get<std::uint32_t>(header, 8) != kGeometryCacheFormatVersion) return GeometryCacheLookup::Stale;
  const auto vertexBytes = get<std::uint32_t>(header, 12);
  const auto keyLength = get<std::uint64_t>(header, 16);
  const auto metaLength = get<std::uint64_t>(header, 24);
  const auto vertexCount = get<std::uint64_t>(header, 32);
  const auto indexCount = get<std::uint64_t>(header, 40);
  const auto contentChecksum = get<std::uint64_t>(header, 48);
  const auto headerChecksum = get<std::uint64_t>(header, kHeaderChecksumOffset);
  if (keyLength > kMaximumKeyBytes || metaLength > kMaximumMetaBytes || vertexCount > kMaximumElements ||
      indexCount > kMaximumElements) {
    return corrupt("implausible sizes in its header");
  }
  if (kHeaderBytes + keyLength > fileBytes) return corrupt("truncated inside its key");
  std::vector<std::uint8_t> storedKey(static_cast<std::size_t>(keyLength));
  if (!readExactly(file.get(), storedKey.data(), storedKey.size())) return corrupt("truncated inside its key");
  if (headerChecksumOf(header, storedKey) != headerChecksum) return corrupt("header checksum mismatch");
  // A sound entry for another Vertex layout or other sources (changed files, a file-name collision).
  if (vertexBytes != sizeof(Vertex) || storedKey != key.encoded()) return GeometryCacheLookup::Stale;
  const std::uint64_t expected = kHeaderBytes + keyLength + metaLength + vertexCount * sizeof(Vertex) + indexCount * 4;
  if (fileBytes != expected) {
    return corrupt(fmt::format("{} bytes where its header says {}", fileBytes, expected));
  }
  std::vector<std::uint8_t> meta(static_cast<std::size_t>(metaLength));
  CachedGeometry read;
  read.vertices.resize(static_cast<std::size_t>(vertexCount));
  read.indices.resize(static_cast<std::size_t>(indexCount));
  const std::size_t verticesSize = read.vertices.size() * sizeof(Vertex);
  const std::size_t indicesSize = read.indices.size() * sizeof(std::uint32_t);
  if (!readExactly(file.get(), meta.data(), meta.size()) ||
      !readExactly(file.get(), read.vertices.data(), verticesSize) ||
      !readExactly(file.get(), read.indices.data(), indicesSize)) {
    return corrupt("truncated while reading");
  }
  if (contentChecksumOf(meta, asBytes(read.vertices.data(), verticesSize), asBytes(read.indices.data(), indicesSize)) !=
      contentChecksum) {
    return corrupt("content checksum mismatch");
  }
  if (!decodeMeta(meta, vertexCount, indexCount, read.meshes, read.warnings, read.meshlets)) {
    return corrupt("malformed meshes or meshlets");
  }
  geometry = std::move(read);
  return GeometryCacheLookup::Hit;
}

bool GeometryCache::write(const GeometryCacheKey& key, std::span<const Vertex> vertices,
                          std::span<const std::uint32_t> indices, std::span<const Mesh> meshes,
                          std::span<const std::string> warnings, const SceneMeshlets& meshlets,
                          std::string* problem) const {
  auto fail = [problem](std::string why) {
    if (problem != nullptr) *problem = std::move(why);
    return false;
  };
  const std::vector<std::uint8_t> storedKey = key.encoded();
  const std::vector<std::uint8_t> meta = encodeMeta(meshes, warnings, meshlets);
  if (storedKey.size() > kMaximumKeyBytes || meta.size() > kMaximumMetaBytes || vertices.size() > kMaximumElements ||
      indices.size() > kMaximumElements) {
    return fail("too large to cache");
  }
  const auto vertexBytes = asBytes(vertices.data(), vertices.size_bytes());
  const auto indexBytes = asBytes(indices.data(), indices.size_bytes());
  std::uint8_t header[kHeaderBytes] = {};
  std::memcpy(header, kMagic, sizeof(kMagic));
  put(header, 8, kGeometryCacheFormatVersion);
  put(header, 12, static_cast<std::uint32_t>(sizeof(Vertex)));
  put(header, 16, static_cast<std::uint64_t>(storedKey.size()));
  put(header, 24, static_cast<std::uint64_t>(meta.size()));
  put(header, 32, static_cast<std::uint64_t>(vertices.size()));
  put(header, 40, static_cast<std::uint64_t>(indices.size()));
  put(header, 48, contentChecksumOf(meta, vertexBytes, indexBytes));
  put(header, kHeaderChecksumOffset, headerChecksumOf(header, storedKey));

  const std::span<const std::uint8_t> parts[] = {header, storedKey, meta, vertexBytes, indexBytes};
  std::string why;
  return cache_file::publish(entryPath(key.identity), parts, why) || fail(std::move(why));
}

}  // namespace salamander::scene
