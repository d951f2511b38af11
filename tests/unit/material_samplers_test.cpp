// glTF sampler filters: the loader's reading of them (GL enums, missing, invalid) and the Vulkan samplers
// they become under both filtering conventions (upload/material_samplers.h). The pixels they give are
// checked on lavapipe by tests/gpu/texture_filter_test.cpp.
#include <gtest/gtest.h>

#include <fstream>
#include <optional>

#include <nlohmann/json.hpp>

#include "scene/gltf_loader.h"
#include "support/test_paths.h"
#include "upload/material_samplers.h"

namespace salamander::upload {
namespace {

using scene::Filter;

constexpr int kNearest = 9728, kLinear = 9729;
constexpr int kNearestMipmapNearest = 9984, kLinearMipmapNearest = 9985;
constexpr int kNearestMipmapLinear = 9986, kLinearMipmapLinear = 9987;

// The warnings about filters (the file has no image or mesh: warnings about those too).
std::vector<std::string> filterWarnings(const scene::CpuScene& scene) {
  std::vector<std::string> found;
  for (const std::string& warning : scene.warnings) {
    if (warning.find("Filter") != std::string::npos) found.push_back(warning);
  }
  return found;
}

// Loads a file holding only `samplers` (one texture each, so that every one is used).
scene::CpuScene loadSamplers(const nlohmann::json& samplers) {
  const std::filesystem::path folder = test::outputDirectory() / "material_samplers";
  std::filesystem::create_directories(folder);
  nlohmann::json textures = nlohmann::json::array();
  for (std::size_t index = 0; index < samplers.size(); ++index) textures.push_back({{"sampler", index}});
  const nlohmann::json document = {{"asset", {{"version", "2.0"}}}, {"samplers", samplers}, {"textures", textures}};
  std::ofstream(folder / "samplers.gltf") << document.dump();
  auto scene = scene::loadGltf(folder / "samplers.gltf", {.useTextureCache = false, .useGeometryCache = false});
  EXPECT_TRUE(scene.ok()) << scene.error().message;
  return scene.ok() ? std::move(scene).value() : scene::CpuScene{};
}

struct Expected {
  VkFilter magFilter;
  VkFilter minFilter;
  VkSamplerMipmapMode mipmapMode;
  bool levelZeroOnly;  // maxLod 0.25, else the whole chain
  bool anisotropy;     // the hardware's (Salamander's convention)
  bool viewerTaps;     // the shader's emulation of the viewer's (the Sample Viewer's convention)
  VkFilter viewerMagFilter;
  VkFilter viewerMinFilter;
};

TEST(MaterialSamplers, EveryGltfFilterCombinationMapsToItsVulkanSampler) {
  const VkFilter N = VK_FILTER_NEAREST, L = VK_FILTER_LINEAR;
  const VkSamplerMipmapMode MN = VK_SAMPLER_MIPMAP_MODE_NEAREST, ML = VK_SAMPLER_MIPMAP_MODE_LINEAR;
  struct Case {
    std::optional<int> magFilter;
    std::optional<int> minFilter;
    Expected expected;
  };
  std::vector<Case> cases;
  for (const std::optional<int> magnification : {std::optional<int>(kNearest), std::optional<int>(kLinear),
                                                 std::optional<int>()}) {
    const VkFilter mag = magnification == kNearest ? N : L;
    const bool linearMag = mag == L;
    // minFilter NEAREST, LINEAR: level 0 only, never anisotropic.
    cases.push_back({magnification, kNearest, {mag, N, MN, true, false, false, mag, N}});
    cases.push_back({magnification, kLinear, {mag, L, MN, true, false, false, mag, L}});
    // MIPMAP_NEAREST: the viewer does not ask for anisotropy.
    cases.push_back({magnification, kNearestMipmapNearest, {mag, N, MN, false, false, false, mag, N}});
    cases.push_back({magnification, kLinearMipmapNearest, {mag, L, MN, false, true, false, mag, L}});
    // MIPMAP_LINEAR (and missing = LINEAR_MIPMAP_LINEAR): the viewer's 16x anisotropy unless magFilter NEAREST.
    cases.push_back({magnification, kNearestMipmapLinear,
                     {mag, N, ML, false, false, linearMag, linearMag ? L : mag, linearMag ? L : N}});
    cases.push_back({magnification, kLinearMipmapLinear, {mag, L, ML, false, true, linearMag, mag, L}});
    cases.push_back({magnification, std::nullopt, {mag, L, ML, false, true, linearMag, mag, L}});
  }
  nlohmann::json samplers = nlohmann::json::array();
  for (const Case& entry : cases) {
    nlohmann::json sampler = nlohmann::json::object();
    if (entry.magFilter) sampler["magFilter"] = *entry.magFilter;
    if (entry.minFilter) sampler["minFilter"] = *entry.minFilter;
    samplers.push_back(sampler);
  }
  const scene::CpuScene scene = loadSamplers(samplers);
  ASSERT_EQ(scene.samplers.size(), cases.size());
  EXPECT_TRUE(filterWarnings(scene).empty()) << filterWarnings(scene).front();
  for (std::size_t index = 0; index < cases.size(); ++index) {
    SCOPED_TRACE(samplers[index].dump());
    const Expected& expected = cases[index].expected;
    const MaterialSampler own = materialSampler(scene.samplers[index], FilteringConvention::Gltf);
    EXPECT_EQ(own.description.magFilter, expected.magFilter);
    EXPECT_EQ(own.description.minFilter, expected.minFilter);
    EXPECT_EQ(own.description.mipmapMode, expected.mipmapMode);
    EXPECT_EQ(own.description.maxLod, expected.levelZeroOnly ? 0.25f : VK_LOD_CLAMP_NONE);
    EXPECT_EQ(own.description.anisotropy, expected.anisotropy);
    EXPECT_EQ(own.shaderAnisotropy, 0.0f);
    const MaterialSampler viewer = materialSampler(scene.samplers[index], FilteringConvention::SampleViewer);
    EXPECT_EQ(viewer.description.magFilter, expected.viewerMagFilter);
    EXPECT_EQ(viewer.description.minFilter, expected.viewerMinFilter);
    EXPECT_EQ(viewer.description.mipmapMode, expected.mipmapMode);
    EXPECT_EQ(viewer.description.maxLod, own.description.maxLod);
    EXPECT_FALSE(viewer.description.anisotropy) << "the viewer's anisotropy is the shader's, never the hardware's";
    EXPECT_EQ(viewer.shaderAnisotropy, expected.viewerTaps ? 16.0f : 0.0f);
  }
  // A texture without sampler gets the default one: LINEAR, LINEAR_MIPMAP_LINEAR, REPEAT.
  const MaterialSampler fallback = materialSampler(scene::Sampler{}, FilteringConvention::SampleViewer);
  EXPECT_EQ(fallback.shaderAnisotropy, 16.0f);
  EXPECT_EQ(fallback.description.addressU, VK_SAMPLER_ADDRESS_MODE_REPEAT);
}

TEST(MaterialSamplers, AFilterThatIsNoGlEnumWarnsAndUsesTheDefault) {
  const scene::CpuScene scene = loadSamplers(nlohmann::json::parse(R"([{"magFilter": 9986, "minFilter": 1234}])"));
  ASSERT_EQ(scene.samplers.size(), 1u);
  EXPECT_EQ(scene.samplers[0].magFilter, Filter::Linear);
  EXPECT_EQ(scene.samplers[0].minFilter, Filter::Linear);
  EXPECT_EQ(scene.samplers[0].mipmapFilter, Filter::Linear);
  EXPECT_TRUE(scene.samplers[0].useMipmaps);
  const std::vector<std::string> warnings = filterWarnings(scene);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("sampler 0: magFilter 9986"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("sampler 0: minFilter 1234"), std::string::npos) << warnings[1];
}

}  // namespace
}  // namespace salamander::upload
