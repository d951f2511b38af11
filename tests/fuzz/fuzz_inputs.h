// The bodies of the libFuzzer targets (tests/fuzz/*_fuzzer.cpp), shared with the normal unit test that replays
// every committed corpus and regression input (tests/unit/bad_input_corpus_test.cpp), so that an input which
// once crashed a loader is checked on every `make test`, with and without ASan+UBSan.
//
// Contract checked for every input, beyond "no crash, no hang, no sanitizer report" (which the sanitizers and
// libFuzzer's -timeout/-rss_limit_mb check): a failed load is an Error whose message names the file; a
// successful load returns consistent data (pixel counts match sizes, values finite, the scene validates).
#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>

#include <fmt/format.h>

#include "scene/gltf_loader.h"
#include "scene/hdr_image.h"
#include "scene/scene_animation.h"

namespace salamander::fuzz {

enum class Target {
  Gltf,   // the bytes are a .gltf or .glb (the loader tells them apart by the "glTF" magic)
  Image,  // the bytes are the only texture of a fixed, valid .gltf: PNG, JPEG or WebP (anything else is refused)
  Hdr,    // the bytes are a Radiance .hdr
};

inline const char* targetName(Target target) {
  switch (target) {
    case Target::Gltf: return "gltf";
    case Target::Image: return "image";
    case Target::Hdr: return "hdr";
  }
  return "?";
}

namespace detail {

inline bool writeFile(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
  std::ofstream stream(path, std::ios::binary | std::ios::trunc);
  stream.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return static_cast<bool>(stream);
}

inline bool writeText(const std::filesystem::path& path, const std::string& text) {
  return writeFile(path, {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()});
}

// One textured triangle whose geometry is a data URI, so that only texture.png comes from outside.
inline std::string texturedTriangleJson() {
  // 3 float3 positions, 3 float2 uvs, 3 u16 indices + 2 bytes padding = 36 + 24 + 8 = 68 bytes, base64.
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2, "material": 0}]}],
  "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
  "textures": [{"source": 0}], "images": [{"uri": "texture.png"}],
  "buffers": [{"byteLength": 68, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAABAAIAAAA="}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 24},
                  {"buffer": 0, "byteOffset": 60, "byteLength": 6}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"},
                {"bufferView": 2, "componentType": 5123, "count": 3, "type": "SCALAR"}]})";
}

inline std::string checkGltfScene(const Result<scene::CpuScene>& result, const std::string& fileName) {
  if (!result.ok()) {
    if (result.error().message.find(fileName) == std::string::npos) {
      return fmt::format("the error does not name {}: {}", fileName, result.error().message);
    }
    return {};
  }
  const scene::CpuScene& loaded = result.value();
  std::string problem;
  if (!scene::validateScene(loaded, &problem)) return "the loaded scene does not validate: " + problem;
  for (const scene::Image& image : loaded.images) {
    if (image.width == 0 || image.height == 0 ||
        image.rgba8.size() != std::size_t{image.width} * image.height * 4) {
      return fmt::format("image '{}' is {}x{} with {} bytes", image.name, image.width, image.height, image.rgba8.size());
    }
  }
  for (const scene::Vertex& vertex : loaded.vertices) {
    if (!std::isfinite(vertex.position.x) || !std::isfinite(vertex.position.y) || !std::isfinite(vertex.position.z)) {
      return "a loaded vertex position is not finite";
    }
  }
  // Every animation played at a few times, before, inside and past the keys (the sanitizers watch; extreme
  // finite keyframes may give non-finite matrices, which is not a contract violation).
  if (!loaded.animations.empty()) {
    scene::CpuScene posed;
    posed.meshes = loaded.meshes;
    posed.nodes = loaded.nodes;
    posed.instances = loaded.instances;
    posed.animations = loaded.animations;
    posed.skins = loaded.skins;
    posed.skinInfluences = loaded.skinInfluences;
    posed.morphDeltas = loaded.morphDeltas;
    posed.bounds = loaded.bounds;
    auto all = scene::selectAnimations(posed.animations, "all");
    if (!all.ok()) return "--animation all failed: " + all.error().message;
    scene::SceneAnimator animator = scene::SceneAnimator::create(posed, *all);
    for (const double seconds : {-1.0, 0.0, 0.37, 1.0, 1e3}) animator.apply(posed, seconds);
    if (posed.nodes.size() != loaded.nodes.size() || posed.instances.size() != loaded.instances.size()) {
      return "animating changed the hierarchy";
    }
  }
  return {};
}

}  // namespace detail

// Runs one input through `target`, writing its files into `directory` (which must exist). Returns an empty
// string when the contract above holds, otherwise what was violated.
inline std::string runInput(Target target, std::span<const std::uint8_t> bytes, const std::filesystem::path& directory) {
  switch (target) {
    case Target::Gltf: {
      const std::filesystem::path path = directory / "input.gltf";
      if (!detail::writeFile(path, bytes)) return "cannot write " + path.string();
      return detail::checkGltfScene(scene::loadGltf(path, {.decodeThreads = 1}), "input.gltf");
    }
    case Target::Image: {
      const std::filesystem::path path = directory / "textured.gltf";
      if (!detail::writeText(path, detail::texturedTriangleJson()) || !detail::writeFile(directory / "texture.png", bytes)) {
        return "cannot write into " + directory.string();
      }
      auto result = scene::loadGltf(path, {.decodeThreads = 1});
      if (!result.ok()) return "a broken texture failed the whole load: " + result.error().message;
      if (std::string problem = detail::checkGltfScene(result, "textured.gltf"); !problem.empty()) return problem;
      if (result->images.size() != 1) return fmt::format("{} images instead of 1", result->images.size());
      if (result->images[0].isFallback &&
          (result->warnings.size() != 1 || result->warnings[0].find("texture.png") == std::string::npos)) {
        return "a fallback texture without exactly one warning naming texture.png";
      }
      return {};
    }
    case Target::Hdr: {
      const std::filesystem::path path = directory / "input.hdr";
      if (!detail::writeFile(path, bytes)) return "cannot write " + path.string();
      auto result = scene::loadHdr(path);
      if (!result.ok()) {
        if (result.error().message.find("input.hdr") == std::string::npos) {
          return "the error does not name input.hdr: " + result.error().message;
        }
        return {};
      }
      const scene::HdrImage& image = result.value();
      if (image.width == 0 || image.height == 0 || image.width > 32768 || image.height > 32768 ||
          image.rgba.size() != std::size_t{image.width} * image.height * 4) {
        return fmt::format("a {}x{} image with {} floats", image.width, image.height, image.rgba.size());
      }
      for (float value : image.rgba) {
        if (!std::isfinite(value) || value < 0.0f) return "a decoded radiance value is negative or not finite";
      }
      return {};
    }
  }
  return "unknown target";
}

}  // namespace salamander::fuzz
