// Small animated glTF files made by unit tests (issue 14): one triangle on node 0 in anim.gltf + anim.bin,
// plus whatever animation, skin or morph data a test adds as float (or unsigned short) accessors.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "scene/gltf_loader.h"
#include "support/test_scratch.h"

namespace salamander::test {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// One triangle on node 0 plus whatever animation data a test adds; everything in anim.bin.
struct AnimatedFile {
  Json document;
  std::vector<std::uint8_t> bin;

  AnimatedFile() {
    document = Json::parse(R"({
      "asset": {"version": "2.0"},
      "scene": 0,
      "scenes": [{"nodes": [0]}],
      "nodes": [{"mesh": 0, "name": "moving"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
      "buffers": [{"uri": "anim.bin", "byteLength": 0}],
      "bufferViews": [],
      "accessors": [],
      "animations": [{"name": "clip", "channels": [], "samplers": []}]
    })");
    addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", {{"min", {0, 0, 0}}, {"max", {1, 1, 0}}});
  }

  // Appends floats as a new bufferView + accessor; returns the accessor's index.
  int addFloats(const std::vector<float>& values, const std::string& type, const Json& extra = Json::object(),
                int componentType = 5126) {
    const std::size_t width = type == "SCALAR" ? 1 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 1;
    const std::size_t offset = bin.size();
    if (componentType == 5126) {
      bin.resize(offset + values.size() * 4);
      std::memcpy(bin.data() + offset, values.data(), values.size() * 4);
    } else {  // unsigned short, for the wrong-type tests
      for (const float value : values) {
        const auto number = static_cast<std::uint16_t>(value);
        bin.push_back(static_cast<std::uint8_t>(number & 0xFF));
        bin.push_back(static_cast<std::uint8_t>(number >> 8));
      }
    }
    while (bin.size() % 4 != 0) bin.push_back(0);
    document["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bin.size() - offset}});
    Json accessor = {{"bufferView", document["bufferViews"].size() - 1},
                     {"componentType", componentType},
                     {"count", values.size() / width},
                     {"type", type}};
    for (const auto& [key, value] : extra.items()) accessor[key] = value;
    document["accessors"].push_back(accessor);
    return static_cast<int>(document["accessors"].size() - 1);
  }

  // A sampler over new accessors and a channel using it; returns the channel's JSON for edits.
  Json& addChannel(const std::string& path, const std::vector<float>& times, const std::vector<float>& values,
                   const std::string& valueType, const std::string& interpolation = "LINEAR", int node = 0) {
    Json& animation = document["animations"][0];
    const int input = addFloats(times, "SCALAR");
    const int output = addFloats(values, valueType);
    animation["samplers"].push_back({{"input", input}, {"output", output}, {"interpolation", interpolation}});
    animation["channels"].push_back(
        {{"sampler", animation["samplers"].size() - 1}, {"target", {{"node", node}, {"path", path}}}});
    return animation["channels"].back();
  }

  fs::path write(const fs::path& directory) const {
    Json copy = document;
    copy["buffers"][0]["byteLength"] = bin.size();
    std::ofstream(directory / "anim.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(bin.data()), static_cast<std::streamsize>(bin.size()));
    std::ofstream(directory / "anim.gltf") << copy.dump();
    return directory / "anim.gltf";
  }
};

inline Result<scene::CpuScene> loadSmallGltf(const fs::path& path) {
  return scene::loadGltf(path, {.decodeThreads = 1, .useTextureCache = false, .useGeometryCache = false});
}

// Writes `file` into `directory`, loads it, expects an error naming the file and containing `part`.
inline void expectLoadError(const AnimatedFile& file, const fs::path& directory, const std::string& part) {
  const fs::path path = file.write(directory);
  auto result = loadSmallGltf(path);
  ASSERT_FALSE(result.ok()) << "loaded, expected an error with \"" << part << '"';
  EXPECT_CONTAINS(result.error().message, "anim.gltf");
  EXPECT_CONTAINS(result.error().message, part);
}

}  // namespace salamander::test
