// Internals of the glTF loader (src/scene/gltf_*.cpp), shared by its translation units only.
//
// The pipeline, and why it has these stages:
//   1. read the file ourselves (any path bytes, clear messages), pick .glb or .gltf;
//   2. prepareJson: a pre-pass over the JSON with nlohmann::json that rejects what tinygltf 2.7 would accept
//      silently or crash on (negative offsets read as 0, bufferViews outside their buffer, which its image
//      code dereferences unchecked), takes every image data URI out of tinygltf's hands (it fails the
//      whole load on a webp or empty one), strips the Draco primitives' `indices` (see below), validates
//      the EXT_meshopt_compression bufferViews and replaces their fallback buffers by a 1-byte placeholder
//      (see gltf_meshopt.cpp: they need not exist, and tinygltf fails on a .gltf buffer without a uri);
//   3. tinygltf parses (no image decoding: our callback keeps the encoded bytes);
//   4. the extension lists are checked (gltf_extensions.cpp) and the meshopt bufferViews are decoded into a
//      buffer of their own, which the views then point into: everything after reads them as plain views;
//   5. images decode on worker threads while the geometry, materials and nodes are converted.
//
// tinygltf's own Draco support is compiled out: it indexes accessors, bufferViews and decoded attributes
// without any bounds check (a malformed file crashes it). We decode KHR_draco_mesh_compression ourselves
// (gltf_draco.cpp) with every index validated. The `indices` member of a Draco primitive is removed in the
// pre-pass because tinygltf requires the index accessor to have a bufferView, which a Draco one does not.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "core/result.h"
#include "scene/cpu_scene.h"
#include "scene/texture_cache.h"

// The same configuration in every translation unit that includes tiny_gltf.h (one definition rule).
#ifdef TINYGLTF_ENABLE_DRACO
#undef TINYGLTF_ENABLE_DRACO
#endif
#ifndef TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE
#endif
#ifndef TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#endif
#ifndef TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#endif
// tinygltf is third-party code: its own warnings are not ours to fix.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#include <tiny_gltf.h>
#pragma GCC diagnostic pop

namespace salamander::scene::gltf {

// A KHR_draco_mesh_compression primitive found by the pre-pass.
struct DracoPrimitive {
  int bufferView = -1;
  int indicesAccessor = -1;  // the primitive's `indices` before the pre-pass removed it; -1 when absent
  std::vector<std::pair<std::string, int>> attributes;  // glTF attribute name -> Draco unique id
};

// An image whose data URI the pre-pass decoded (tinygltf then sees a placeholder URI).
struct EmbeddedImage {
  std::vector<std::uint8_t> bytes;
  std::string mimeType;
  std::string problem;  // non-empty when the URI could not be decoded
};

// EXT_meshopt_compression's size rules, checked by the pre-pass before anything is allocated, so that a
// small file never makes the loader allocate much more than the data it holds:
//  - a view has at most kMeshoptMaxCount elements (as accessors) of at most 256 bytes;
//  - a view decodes to at most meshoptMaxExpansion(mode) times its compressed byteLength: the bitstreams
//    cannot expand more (ATTRIBUTES: 2 header bits stand for 16 zero deltas of one byte column, 64x;
//    TRIANGLES: at least one code byte per triangle of three indices of up to 4 bytes, 12x; INDICES: at
//    least one byte per index of up to 4 bytes, 4x), so a view that claims more is corrupt;
//  - all views together decode to at most kMeshoptMaxExpansion times the bytes of the buffers that are
//    loaded (views may share compressed bytes, so the rule per view does not bound the sum).
enum class MeshoptMode { Attributes, Triangles, Indices };
inline constexpr std::uint64_t kMeshoptMaxCount = std::uint64_t{1} << 26;
inline constexpr std::uint64_t kMeshoptMaxExpansion = 64;
constexpr std::uint64_t meshoptMaxExpansion(MeshoptMode mode) {
  return mode == MeshoptMode::Attributes ? kMeshoptMaxExpansion : mode == MeshoptMode::Triangles ? 12 : 4;
}
enum class MeshoptFilter { None, Octahedral, Quaternion, Exponential };

// The EXT_meshopt_compression object of one bufferView, validated by the pre-pass against the rules of the
// extension and the size limits of gltf_meshopt.cpp: the decoded data is exactly the view's byteLength
// (count * byteStride), and the compressed bytes lie inside `buffer`, which is not a placeholder.
struct MeshoptView {
  int buffer = -1;
  std::uint64_t byteOffset = 0;
  std::uint64_t byteLength = 0;  // of the compressed data
  std::uint32_t byteStride = 0;
  std::uint32_t count = 0;
  MeshoptMode mode = MeshoptMode::Attributes;
  MeshoptFilter filter = MeshoptFilter::None;
};

struct JsonPrepass {
  bool changed = false;  // `json` must be given to tinygltf instead of the file's JSON
  std::string json;
  std::map<std::pair<int, int>, DracoPrimitive> draco;  // (mesh, primitive) -> Draco data
  std::map<int, EmbeddedImage> embeddedImages;         // image index -> decoded data URI
  std::map<int, MeshoptView> meshoptViews;             // bufferView index -> its compressed data
  // Buffers only compressed bufferViews refer to (EXT_meshopt_compression fallback buffers): not loaded,
  // tinygltf gets a 1-byte placeholder for each.
  std::vector<int> placeholderBuffers;
  std::map<int, std::string> imageMimeTypes;           // image index -> its mimeType, where it has one
};

// The pre-pass. `binary`: the JSON is a .glb's (whose buffer 0 without a uri is the BIN chunk). An
// unparsable document is not an error here (returns an empty prepass): tinygltf then fails on it with its
// own message, which is the one the user sees.
Result<JsonPrepass> prepareJson(std::string_view json, bool binary);

// Base64 (RFC 4648, padding optional, whitespace not allowed); false on any other character.
bool decodeBase64(std::string_view text, std::vector<std::uint8_t>& out);

// Replaces the JSON chunk of a .glb (whose header was validated by the caller) and keeps the rest.
std::vector<std::uint8_t> replaceGlbJson(const std::vector<std::uint8_t>& glb, std::size_t jsonChunkLength,
                                         const std::string& json);

// Percent-decodes a URI path ("%20" -> " "); malformed escapes are kept as written.
std::string decodeUri(std::string_view uri);

// A path for messages: the bytes as UTF-8 where they are valid, \xNN escapes elsewhere.
std::string displayPath(const std::filesystem::path& path);

// Warnings go both to CpuScene::warnings and to the log, one line each.
class Warnings {
 public:
  Warnings(std::string file, std::vector<std::string>& sink) : file_(std::move(file)), sink_(sink) {}
  void add(const std::string& message);
  [[nodiscard]] const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<std::string>& sink_;
};

// --- accessors (gltf_accessors.cpp). `what` names the accessor's user in messages, e.g.
// "mesh 0 'Box' primitive 0 POSITION". Everything is validated against the real buffer sizes.

// Up to four float components per element; integer components converted (normalised ones to [0,1]/[-1,1]).
// Components an element does not have are 0.
struct AttributeStream {
  std::vector<glm::vec4> values;
  int components = 0;
};

Result<AttributeStream> readFloatAccessor(const tinygltf::Model& model, int accessorIndex,
                                          const std::string& what);
Result<std::vector<std::uint32_t>> readIndexAccessor(const tinygltf::Model& model, int accessorIndex,
                                                     const std::string& what);

// The bytes of bufferView `viewIndex`, checked against its buffer.
Result<std::span<const std::uint8_t>> bufferViewBytes(const tinygltf::Model& model, int viewIndex,
                                                       const std::string& what);

// Components of one accessor type (SCALAR 1 ... VEC4 4), 0 for matrices and unknown types.
int componentCountOf(int accessorType);

// --- Draco (gltf_draco.cpp)

struct DracoGeometry {
  std::map<std::string, AttributeStream> attributes;  // by glTF attribute name
  std::vector<std::uint32_t> indices;
  std::size_t pointCount = 0;
};

// `primitive` supplies the accessors of the compressed attributes (their `normalized` flags).
Result<DracoGeometry> decodeDraco(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                                  const DracoPrimitive& draco, const std::string& what);

// --- EXT_meshopt_compression (gltf_meshopt.cpp)

// Decodes every bufferView of `prepass.meshoptViews` (with its filter) into one new buffer appended to
// `model.buffers` and points the views there (byteOffset 16-byte aligned), so that accessors, Draco and
// animation data read them as plain bufferViews. Errors name the bufferView and meshopt's error code.
Status decodeMeshoptViews(tinygltf::Model& model, const JsonPrepass& prepass);

// --- extensions (gltf_extensions.cpp; the list of implemented ones is scene/gltf_extensions.h)

// Fails when `extensionsRequired` names an extension the loader does not implement; adds one warning
// naming the extensions of `extensionsUsed` it ignores.
Status checkExtensions(const tinygltf::Model& model, Warnings& warnings);

// The image a texture samples: EXT_texture_webp's `source`, else the texture's `source`, else (a texture
// with no fallback) KHR_texture_basisu's KTX2 image, which cannot be decoded. -1 when there is none.
int textureImageSource(const tinygltf::Texture& texture);

// KHR_texture_basisu's KTX2 images: those no texture samples (each of their textures uses its fallback)
// are not decoded; those a texture without a fallback samples become checkers with this problem. Fails
// when KHR_texture_basisu is required and a texture has no fallback; one warning for the fallbacks used.
struct Ktx2Images {
  std::vector<int> unsampled;
  std::map<int, std::string> undecodable;  // image index -> the warning's problem
};
Result<Ktx2Images> resolveBasisuTextures(const tinygltf::Model& model, Warnings& warnings);

// --- geometry (gltf_geometry.cpp): meshes -> CpuScene::meshes/vertices/indices.
Status loadMeshes(const tinygltf::Model& model, const JsonPrepass& prepass, CpuScene& scene, Warnings& warnings);

// --- materials (gltf_materials.cpp): samplers, textures, materials.
Status loadMaterials(const tinygltf::Model& model, CpuScene& scene, Warnings& warnings);

// --- nodes (gltf_nodes.cpp): node hierarchy, world matrices, instances, cameras, lights, bounds.
Status loadNodes(const tinygltf::Model& model, int sceneIndex, CpuScene& scene, Warnings& warnings);

// --- animations (gltf_animation.cpp): CpuScene::animations, after loadNodes (channels are checked against
// the nodes).
Status loadAnimations(const tinygltf::Model& model, CpuScene& scene, Warnings& warnings);

// --- images (gltf_images.cpp)

// tinygltf::LoadImageDataFunction that keeps the encoded bytes instead of decoding them.
bool keepEncodedImage(tinygltf::Image* image, int imageIndex, std::string* error, std::string* warning,
                      int requestedWidth, int requestedHeight, const unsigned char* bytes, int size,
                      void* userData);

// One image to decode: the encoded bytes, or the file to read them from.
struct EncodedImage {
  std::string name;  // Image::name
  std::string source;  // for messages: the file path, "data URI" or "bufferView N"
  std::filesystem::path file;  // read by the worker when not empty
  std::vector<std::uint8_t> bytes;
  std::string problem;  // known before decoding (bad data URI, bad bufferView): becomes the checker
  // What the glTF says the image is: its mimeType (for a data URI, the URI's media type when the image has
  // none); empty when not given, and then a file's extension says it. Compared with the content only.
  std::string mimeType;
  // The texture cache identity of an embedded image ("<container>#image N"); empty for a file, whose
  // cache key is its own path, size and modification time.
  std::string cacheIdentity;
  // The colour spaces the materials sample the image in: the decoder makes (or the cache gives) a mip
  // chain for each (scene/mip_chain.h).
  ColorSpaces colorSpaces = 0;
  // No texture samples the image (a KHR_texture_basisu KTX2 image whose textures use their fallback): it is
  // not decoded and becomes a 1x1 white placeholder, without a warning.
  bool unsampled = false;
};

// Takes the encoded bytes out of `model` (moved, not copied). `container` is the loaded .gltf/.glb, named
// in the cache identity of embedded images.
std::vector<EncodedImage> collectImages(tinygltf::Model& model, JsonPrepass& prepass,
                                        const std::filesystem::path& baseDirectory,
                                        const std::filesystem::path& container);

// What the texture cache did during one load.
struct TextureCacheStatistics {
  std::size_t hits = 0;
  std::size_t written = 0;
  std::size_t corrupt = 0;        // entries ignored (one warning each) and rewritten
  std::size_t writeFailures = 0;  // one warning for all of them, naming the first problem
  std::string firstWriteProblem;
};

// Decodes `images` on `threadCount` worker threads, started by the constructor, so the caller can convert
// geometry meanwhile; the same workers make each image's mip chains (EncodedImage::colorSpaces). The
// destructor cancels and joins (an early error return must not wait for decoding).
// With a `cache` (which must outlive the decoder), each worker first looks its image up there and stores
// what it decoded with its chains; the cache never changes the pixels, only how fast they arrive.
class ImageDecoder {
 public:
  // `cacheRead`: where a hit's pixels go (TextureCacheRead::KeepOnDisk for at most
  // kMaximumEntriesKeptOnDisk images, the rest IntoMemory).
  ImageDecoder(std::vector<EncodedImage> images, unsigned threadCount, const TextureCache* cache = nullptr,
               TextureCacheRead cacheRead = TextureCacheRead::IntoMemory);
  ~ImageDecoder();
  ImageDecoder(const ImageDecoder&) = delete;
  ImageDecoder& operator=(const ImageDecoder&) = delete;

  // Joins the workers. Undecodable images become checkers, each with one warning. Returns the decode time
  // (first worker start to last worker end) in milliseconds.
  double finish(std::vector<Image>& images, Warnings& warnings);
  // Valid after finish().
  [[nodiscard]] const TextureCacheStatistics& cacheStatistics() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// The 8x8 magenta/black checker used for missing or undecodable images.
Image makeCheckerImage(std::string name);

}  // namespace salamander::scene::gltf
