// glTF 2.0 (.gltf, .glb, embedded data URIs) -> CpuScene. Never includes Vulkan. The extensions it
// implements (Draco and meshopt compression, mesh quantization, WebP, lights, texture transforms, ...) are
// listed in scene/gltf_extensions.h; another one is ignored with one warning when the file only uses it.
// Expected failures (missing file, malformed JSON, out-of-range accessors, corrupt compressed data, a
// required extension not in that list, ...) come back as an Error naming the file and the problem; missing
// or undecodable textures become a magenta/black checker with one warning in CpuScene::warnings.
#pragma once

#include <filesystem>

#include "core/result.h"
#include "scene/cpu_scene.h"

namespace salamander::scene {

struct GltfLoadOptions {
  unsigned decodeThreads = 0;  // 0: std::thread::hardware_concurrency()
  int sceneIndex = -1;         // -1: the file's default scene (or scene 0)
  // Decoded textures are looked up in and stored to the texture cache (scene/texture_cache.h), so that a
  // second load of the same scene skips image decoding. The pixels are the same either way.
  bool useTextureCache = true;
  std::filesystem::path textureCacheDirectory;  // empty: TextureCache::defaultDirectory()
  // Texture cache hits keep their pixels on disk (Image::cachedPixels, verified) for the uploader to read
  // straight into staging memory, instead of in Image::rgba8 and mipChains. For a caller that only uploads
  // the scene (the app): it makes a cached load several times faster and the CpuScene hundreds of MiB
  // smaller. Hits past kMaximumEntriesKeptOnDisk (each holds an open file) come into memory as usual.
  bool keepCachedPixelsOnDisk = false;
  // The processed meshes (vertices with generated normals and tangents, indices, primitives) are looked up
  // in and stored to the geometry cache (scene/geometry_cache.h). The result is the same either way.
  bool useGeometryCache = true;
  std::filesystem::path geometryCacheDirectory;  // empty: GeometryCache::defaultDirectory()
  // KHR_materials_variants: the variant whose materials replace the primitives' defaults (by name; a name the
  // file lacks fails the load, listing its variants). Empty: the default materials.
  std::string variant;
};

Result<CpuScene> loadGltf(const std::filesystem::path& path, const GltfLoadOptions& options = {});

}  // namespace salamander::scene
