// Geometry cache: the processed meshes of a glTF scene (what loadMeshes makes of it: vertices with their
// generated normals and tangents, triangle-list indices, meshes and primitives with their bounds, and the
// warnings that step gave) stored on disk, so that loading the same scene again skips that step (on
// Sponza the process step of a cached load goes from ~0.18 to ~0.08 s, docs/PERF.md "Scene load").
// Materials and nodes are cheap and still converted from the parsed file.
//
// Where: one file per scene in <cache directory>/geometry/ (the base directory of the texture cache:
// $SALAMANDER_CACHE_DIR, else $XDG_CACHE_HOME/salamander, else ~/.cache/salamander), named by a hash of the
// scene file's absolute path, so a changed scene overwrites its entry. One entry per scene file: the
// directory is not trimmed.
//
// Validity: the key lists every file the geometry comes from (the .gltf/.glb and each external buffer,
// by absolute path, size and modification time); the entry stores that list, the format version, the
// size of a Vertex and checksums of its header and of its contents. An entry whose list differs is stale
// (a source changed): the geometry is processed again and the entry rewritten. One that is short,
// truncated, of another format or whose checksum or structure fails is corrupt: ignored with one warning in
// the log and rewritten. Reading never crashes and never fails a load. Entries are written only when every
// source has settled (TextureCacheKey::settled explains why), to a temporary file renamed into place.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "scene/cpu_scene.h"

namespace salamander::scene {

// Bumped whenever the entry layout or what loadMeshes makes of a given file can change (normal or tangent
// generation, strip/fan conversion, attribute conversion, meshlet building): entries of another version are
// stale.
// 2: meshlets (scene/meshlets.h) per primitive.
inline constexpr std::uint32_t kGeometryCacheFormatVersion = 2;

struct GeometrySource {
  std::string path;             // absolute, normalised
  std::uint64_t size = 0;       // bytes
  std::uint64_t stamp = 0;      // modification time, ns
};

struct GeometryCacheKey {
  std::string identity;                 // the scene file's absolute path
  std::vector<GeometrySource> sources;  // the scene file first, then its external buffers
  bool settled = true;                  // every source modified more than kTextureCacheSettleNanoseconds ago
  // The sources as the entry stores them (compared byte for byte).
  [[nodiscard]] std::vector<std::uint8_t> encoded() const;
};

// The key of a scene file and its external buffer files; nothing when one of them cannot be examined
// (the cache is then not used for this load).
std::optional<GeometryCacheKey> geometryCacheKeyForFiles(const std::filesystem::path& scene,
                                                         std::span<const std::filesystem::path> buffers);

enum class GeometryCacheLookup { Hit, Miss, Stale, Corrupt };

// What an entry holds: the CpuScene fields loadMeshes fills, the meshlets built from them (consistent with
// them: validateMeshlets, else the entry is corrupt), and its warnings (without the file prefix).
struct CachedGeometry {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;
  std::vector<Mesh> meshes;
  std::vector<std::string> warnings;
  SceneMeshlets meshlets;
};

class GeometryCache {
 public:
  explicit GeometryCache(std::filesystem::path directory) : directory_(std::move(directory)) {}

  // <base>/geometry (see the top of this file); empty when no base can be found.
  static std::filesystem::path defaultDirectory();

  [[nodiscard]] const std::filesystem::path& directory() const { return directory_; }
  [[nodiscard]] std::filesystem::path entryPath(const std::string& identity) const;

  // On Hit `geometry` is filled; otherwise it is left alone. On Corrupt `problem` (if given) says why.
  // Safe on any file content.
  GeometryCacheLookup read(const GeometryCacheKey& key, CachedGeometry& geometry, std::string* problem = nullptr) const;

  // Stores the geometry under `key`, replacing any entry; false with `problem` set when it cannot be
  // written. Callers skip keys that have not settled.
  bool write(const GeometryCacheKey& key, std::span<const Vertex> vertices, std::span<const std::uint32_t> indices,
             std::span<const Mesh> meshes, std::span<const std::string> warnings, const SceneMeshlets& meshlets,
             std::string* problem = nullptr) const;

 private:
  std::filesystem::path directory_;
};

}  // namespace salamander::scene
