// loadGltf: reads the file, runs the JSON pre-pass, lets tinygltf parse, then converts (see gltf_internal.h
// for the stages). This is the one translation unit that compiles tinygltf's implementation.
#define TINYGLTF_IMPLEMENTATION
#include "scene/gltf_internal.h"
#include "scene/gltf_variants.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <thread>

#include "core/log.h"
#include "scene/deformation.h"
#include "scene/geometry_cache.h"
#include "scene/gltf_deformation.h"
#include "scene/gltf_loader.h"
#include "scene/mip_chain.h"

namespace salamander::scene {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

constexpr std::uint32_t kJsonChunkType = 0x4E4F534A;  // "JSON"

Result<std::vector<std::uint8_t>> readWholeFile(const std::filesystem::path& path, const std::string& file) {
  std::error_code code;
  const auto status = std::filesystem::status(path, code);
  if (code || !std::filesystem::exists(status)) return makeError("{}: file not found", file);
  if (std::filesystem::is_directory(status)) return makeError("{}: is a directory, not a glTF file", file);
  std::ifstream stream(path, std::ios::binary);
  if (!stream) return makeError("{}: cannot be opened", file);
  stream.seekg(0, std::ios::end);
  const std::streamoff size = stream.tellg();
  stream.seekg(0, std::ios::beg);
  if (size < 0) return makeError("{}: cannot be read", file);
  if (size == 0) return makeError("{}: empty file", file);
  // tinygltf takes sizes as unsigned int.
  if (static_cast<std::uint64_t>(size) > std::numeric_limits<unsigned>::max()) {
    return makeError("{}: larger than 4 GiB", file);
  }
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  if (!stream.read(reinterpret_cast<char*>(bytes.data()), size)) return makeError("{}: cannot be read", file);
  return bytes;
}

bool hasGlbExtension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char character) { return static_cast<char>(std::tolower(character)); });
  return extension == ".glb";
}

std::uint32_t readU32(const std::vector<std::uint8_t>& bytes, std::size_t offset) {
  std::uint32_t value = 0;
  std::memcpy(&value, bytes.data() + offset, 4);
  return value;
}

// The JSON chunk of a .glb whose header is sound; nothing when it is not (tinygltf then reports why).
std::optional<std::string_view> glbJsonChunk(const std::vector<std::uint8_t>& bytes) {
  if (bytes.size() < 20 || std::memcmp(bytes.data(), "glTF", 4) != 0) return std::nullopt;
  const std::uint64_t declaredLength = readU32(bytes, 8);
  const std::uint64_t jsonLength = readU32(bytes, 12);
  if (readU32(bytes, 16) != kJsonChunkType || declaredLength > bytes.size() || 20 + jsonLength > declaredLength) {
    return std::nullopt;
  }
  return std::string_view(reinterpret_cast<const char*>(bytes.data()) + 20, static_cast<std::size_t>(jsonLength));
}

// tinygltf looks for external buffers in the base directory and then in the working directory; only the
// former is the file's, so the latter is refused (a load must not depend on where the program runs).
bool fileExistsInBase(const std::string& absolutePath, void* userData) {
  const std::string& base = *static_cast<const std::string*>(userData);
  if (absolutePath.rfind(base, 0) != 0) return false;
  return tinygltf::FileExists(absolutePath, nullptr);
}

std::string trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) text.pop_back();
  std::replace(text.begin(), text.end(), '\n', ';');
  return text;
}

// The external buffer files of `model` (data URIs and a .glb's own chunk are part of the scene file);
// nothing when one cannot be found (the load then reports it, or the geometry cache is just not used).
std::optional<std::vector<std::filesystem::path>> externalBufferFiles(const tinygltf::Model& model,
                                                                      const std::filesystem::path& baseDirectory) {
  std::vector<std::filesystem::path> files;
  for (const tinygltf::Buffer& buffer : model.buffers) {
    if (buffer.uri.empty() || buffer.uri.rfind("data:", 0) == 0) continue;
    std::error_code code;
    std::filesystem::path file = baseDirectory / gltf::decodeUri(buffer.uri);
    if (!std::filesystem::is_regular_file(file, code)) file = baseDirectory / buffer.uri;
    if (!std::filesystem::is_regular_file(file, code)) return std::nullopt;
    files.push_back(std::move(file));
  }
  return files;
}

// Fills scene.meshes, vertices, indices and meshlets from the geometry cache (Hit) or by loadMeshes, storing the
// result for the next load. Cache problems only ever cost the cache: they never fail the load.
Status loadOrCacheMeshes(const tinygltf::Model& model, const gltf::JsonPrepass& prepass, CpuScene& scene,
                         gltf::Warnings& warnings, const std::optional<GeometryCache>& cache,
                         const std::filesystem::path& sceneFile, const std::filesystem::path& baseDirectory) {
  std::optional<GeometryCacheKey> key;
  // Skinned and morphed geometry (its influences, targets and their boxes) is not in the cache format: such
  // files, small as they usually are, are always processed.
  const bool deforms = std::any_of(model.meshes.begin(), model.meshes.end(), [](const tinygltf::Mesh& mesh) {
    return std::any_of(mesh.primitives.begin(), mesh.primitives.end(), [](const tinygltf::Primitive& primitive) {
      return !primitive.targets.empty() || primitive.attributes.count("JOINTS_0") != 0 ||
             primitive.attributes.count("WEIGHTS_0") != 0;
    });
  });
  if (cache && !deforms) {
    if (auto buffers = externalBufferFiles(model, baseDirectory)) key = geometryCacheKeyForFiles(sceneFile, *buffers);
  }
  if (key) {
    CachedGeometry cached;
    std::string problem;
    const GeometryCacheLookup lookup = cache->read(*key, cached, &problem);
    if (lookup == GeometryCacheLookup::Hit) {
      scene.vertices = std::move(cached.vertices);
      scene.indices = std::move(cached.indices);
      scene.meshes = std::move(cached.meshes);
      scene.meshlets = std::move(cached.meshlets);
      for (const std::string& warning : cached.warnings) warnings.add(warning);
      return success();
    }
    if (lookup == GeometryCacheLookup::Corrupt) {
      // Not a CpuScene warning: the scene is fine, only the cache was damaged (and is rewritten below).
      log::warn("geometry cache entry {} is ignored ({}); the geometry is processed again",
                cache->entryPath(key->identity).string(), problem);
    }
  }
  const std::size_t warningsBefore = scene.warnings.size();
  SALAMANDER_TRY(gltf::loadMeshes(model, prepass, scene, warnings));
  buildMeshlets(scene);
  if (key && key->settled) {
    // The messages without the "<file>: " prefix Warnings::add gives them, so a hit can add them again.
    const std::string prefix = warnings.file() + ": ";
    std::vector<std::string> messages;
    for (std::size_t index = warningsBefore; index < scene.warnings.size(); ++index) {
      const std::string& line = scene.warnings[index];
      messages.push_back(line.rfind(prefix, 0) == 0 ? line.substr(prefix.size()) : line);
    }
    std::string problem;
    if (!cache->write(*key, scene.vertices, scene.indices, scene.meshes, messages, scene.meshlets, &problem)) {
      log::warn("geometry cache: {}", problem);
    }
  }
  return success();
}

}  // namespace

Result<CpuScene> loadGltf(const std::filesystem::path& path, const GltfLoadOptions& options) {
  using namespace gltf;
  const Clock::time_point parseStart = Clock::now();
  const std::string file = displayPath(path);
  auto withFile = [&file](const Error& error) { return makeError("{}: {}", file, error.message); };

  auto read = readWholeFile(path, file);
  if (!read.ok()) return read.error();
  std::vector<std::uint8_t> bytes = std::move(read).value();
  const bool binary = hasGlbExtension(path) || (bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0);

  std::optional<std::string_view> json;
  if (binary) {
    json = glbJsonChunk(bytes);
  } else {
    json = std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  }
  JsonPrepass prepass;
  if (json) {
    auto prepared = prepareJson(*json, binary);
    if (!prepared.ok()) return withFile(prepared.error());
    prepass = std::move(prepared).value();
  }

  std::error_code code;
  std::filesystem::path absolute = std::filesystem::absolute(path, code);
  if (code) absolute = path;
  const std::filesystem::path baseDirectory = absolute.parent_path();
  std::string baseString = baseDirectory.string();

  tinygltf::TinyGLTF parser;
  parser.SetImageLoader(&keepEncodedImage, nullptr);
  tinygltf::FsCallbacks callbacks{&fileExistsInBase, &tinygltf::ExpandFilePath, &tinygltf::ReadWholeFile,
                                  &tinygltf::WriteWholeFile, &baseString};
  parser.SetFsCallbacks(callbacks);
  tinygltf::Model model;
  std::string parseError;
  std::string parseWarning;
  bool parsed = false;
  try {
    if (binary) {
      std::vector<std::uint8_t> rewritten;
      if (prepass.changed) rewritten = replaceGlbJson(bytes, json->size(), prepass.json);
      const std::vector<std::uint8_t>& container = prepass.changed ? rewritten : bytes;
      parsed = parser.LoadBinaryFromMemory(&model, &parseError, &parseWarning, container.data(),
                                           static_cast<unsigned>(container.size()), baseString);
    } else {
      const char* text = prepass.changed ? prepass.json.data() : json->data();
      const std::size_t length = prepass.changed ? prepass.json.size() : json->size();
      if (length > std::numeric_limits<unsigned>::max()) return makeError("{}: JSON larger than 4 GiB", file);
      parsed = parser.LoadASCIIFromString(&model, &parseError, &parseWarning, text, static_cast<unsigned>(length),
                                          baseString);
    }
  } catch (const std::exception& exception) {  // tinygltf uses vector::at and may throw on malformed input
    parsed = false;
    parseError = exception.what();
  }
  if (!parsed) {
    return makeError("{}: tinygltf: {}", file, parseError.empty() ? "failed without a message" : trimmed(parseError));
  }
  bytes = {};
  prepass.json = {};

  CpuScene scene;
  scene.name = displayPath(path.stem());
  Warnings warnings(file, scene.warnings);
  if (!parseWarning.empty()) warnings.add(fmt::format("tinygltf: {}", trimmed(parseWarning)));
  // The extension lists (scene/gltf_extensions.h), then the data the extensions change before any reader.
  if (auto status = checkExtensions(model, warnings); !status.ok()) return withFile(status.error());
  if (auto status = decodeMeshoptViews(model, prepass); !status.ok()) return withFile(status.error());
  auto ktx2Images = resolveBasisuTextures(model, warnings);
  if (!ktx2Images.ok()) return withFile(ktx2Images.error());
  scene.timings.parseMs = millisecondsSince(parseStart);

  // Materials first (quick: no pixels): they say in which colour spaces each image is sampled, which the
  // decoder needs for the mip chains it makes. Counted in processMs as before.
  const Clock::time_point materialsStart = Clock::now();
  if (auto status = loadMaterials(model, scene, warnings); !status.ok()) return withFile(status.error());
  const double materialsMs = millisecondsSince(materialsStart);

  // Images decode on worker threads while the rest is converted here.
  const unsigned threads = options.decodeThreads != 0 ? options.decodeThreads
                                                      : std::max(1u, std::thread::hardware_concurrency());
  std::optional<TextureCache> textureCache;
  if (options.useTextureCache) {
    std::filesystem::path directory =
        options.textureCacheDirectory.empty() ? TextureCache::defaultDirectory() : options.textureCacheDirectory;
    if (!directory.empty()) textureCache.emplace(std::move(directory));
  }
  std::vector<EncodedImage> encodedImages =
      collectImages(model, prepass, baseDirectory, absolute.lexically_normal());
  const std::vector<ColorSpaces> colorSpaces =
      imageColorSpaces(scene.materials, scene.textures, encodedImages.size());
  for (std::size_t index = 0; index < encodedImages.size(); ++index) {
    encodedImages[index].colorSpaces = colorSpaces[index];
  }
  for (const int image : ktx2Images->unsampled) encodedImages.at(static_cast<std::size_t>(image)).unsampled = true;
  for (const auto& [image, problem] : ktx2Images->undecodable) {
    encodedImages.at(static_cast<std::size_t>(image)).problem = problem;
  }
  ImageDecoder decoder(std::move(encodedImages), threads, textureCache ? &*textureCache : nullptr,
                       options.keepCachedPixelsOnDisk ? TextureCacheRead::KeepOnDisk : TextureCacheRead::IntoMemory);

  const Clock::time_point processStart = Clock::now();
  std::optional<GeometryCache> geometryCache;
  if (options.useGeometryCache) {
    std::filesystem::path directory =
        options.geometryCacheDirectory.empty() ? GeometryCache::defaultDirectory() : options.geometryCacheDirectory;
    if (!directory.empty()) geometryCache.emplace(std::move(directory));
  }
  if (auto status = loadOrCacheMeshes(model, prepass, scene, warnings, geometryCache, absolute.lexically_normal(),
                                      baseDirectory);
      !status.ok()) {
    return withFile(status.error());
  }
  if (auto status = applyMaterialVariant(model, options.variant, scene); !status.ok()) return withFile(status.error());
  if (auto status = loadSkins(model, scene); !status.ok()) return withFile(status.error());
  if (auto status = loadNodes(model, options.sceneIndex, scene, warnings); !status.ok()) {
    return withFile(status.error());
  }
  if (auto status = loadAnimations(model, scene, warnings); !status.ok()) return withFile(status.error());
  finishScenePose(scene);  // deformed instances' rest-pose boxes and the scene bounds
  scene.timings.processMs = materialsMs + millisecondsSince(processStart);
  scene.timings.decodeMs = decoder.finish(scene.images, warnings);
  const TextureCacheStatistics& cacheStatistics = decoder.cacheStatistics();
  if (textureCache && cacheStatistics.written > 0) textureCache->trim(kTextureCacheDefaultLimitBytes);

  if (scene.triangleCount() == 0) warnings.add("the scene has no triangles to draw");
  std::string problem;
  if (!validateScene(scene, &problem)) return makeError("{}: the loaded scene is inconsistent: {}", file, problem);

  log::info("{}: {} meshes, {} primitives, {} instances, {} triangles, {} images ({} from the texture cache), "
            "{} lights, {} animations (parse {:.1f} ms, decode {:.1f} ms, process {:.1f} ms)",
            file, scene.meshes.size(), scene.primitiveCount(), scene.instances.size(), scene.triangleCount(),
            scene.images.size(), cacheStatistics.hits, scene.lights.size(), scene.animations.size(), scene.timings.parseMs,
            scene.timings.decodeMs, scene.timings.processMs);
  return scene;
}

}  // namespace salamander::scene
