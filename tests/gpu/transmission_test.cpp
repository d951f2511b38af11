// KHR_materials_transmission / _volume through the real pipeline (passes/scene_copy, passes/transmission):
// a thin, clear slab (white, metallic 0, roughness 0, ior 1.0, transmission 1) in front of a known
// background shows that background unchanged within 2% (KHR_materials_transmission's energy statement for
// this limit: no Fresnel at ior 1, no blur at roughness 0 or ior 1, no attenuation), both thin-walled and
// with a thin volume (which refracts the ray to an exit point and projects it into the copy: a wrong
// projection, e.g. a flipped y, would show another part of the asymmetric background). An opaque slab in
// the same place does hide it (the check can fail). The background is unlit quads of three colours and the
// sky; the glTF is written by the test.
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "renderer/camera.h"
#include "scene/gltf_loader.h"
#include "support/gltf_files.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"

namespace salamander::test {
namespace {

using Json = nlohmann::json;

enum class Slab { None, ThinWalled, ThinVolume, Opaque };

// Three unlit background quads at z = -3 (red left, green top right, blue bottom right) and, unless
// Slab::None, a 1.6 x 1.6 slab quad at z = 0 facing the camera (+z).
std::filesystem::path writeSlabScene(const std::filesystem::path& directory, Slab slab) {
  Bytes bin;
  // One quad: positions (x, y in [-1, 1], z 0), normals +z, two triangles.
  const float positions[4][3] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  for (const auto& position : positions) {
    for (const float value : position) append(bin, value);
  }
  for (int vertex = 0; vertex < 4; ++vertex) {
    for (const float value : {0.0f, 0.0f, 1.0f}) append(bin, value);
  }
  for (const std::uint16_t index : {0, 1, 2, 0, 2, 3}) append(bin, index);
  Json document = {
      {"asset", {{"version", "2.0"}}},
      {"extensionsUsed", {"KHR_materials_unlit", "KHR_materials_transmission", "KHR_materials_ior",
                          "KHR_materials_volume"}},
      {"scene", 0},
      {"buffers", {{{"byteLength", bin.size()}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 48}},
        {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 48}},
        {{"buffer", 0}, {"byteOffset", 96}, {"byteLength", 12}}}},
      {"accessors",
       {{{"bufferView", 0}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}, {"min", {-1, -1, 0}},
         {"max", {1, 1, 0}}},
        {{"bufferView", 1}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}},
        {{"bufferView", 2}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}}}},
  };
  auto unlit = [](float r, float g, float b) {
    return Json{{"pbrMetallicRoughness", {{"baseColorFactor", {r, g, b, 1.0}}}},
                {"extensions", {{"KHR_materials_unlit", Json::object()}}}};
  };
  Json slabMaterial = {{"name", "slab"},
                       {"pbrMetallicRoughness",
                        {{"baseColorFactor", {1.0, 1.0, 1.0, 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.0}}},
                       {"extensions",
                        {{"KHR_materials_transmission", {{"transmissionFactor", slab == Slab::Opaque ? 0.0 : 1.0}}},
                         {"KHR_materials_ior", {{"ior", 1.0}}}}}};
  if (slab == Slab::ThinVolume) slabMaterial["extensions"]["KHR_materials_volume"] = {{"thicknessFactor", 0.02}};
  document["materials"] = {unlit(0.8f, 0.1f, 0.1f), unlit(0.1f, 0.7f, 0.2f), unlit(0.15f, 0.2f, 0.9f), slabMaterial};
  Json meshes = Json::array();
  for (int material = 0; material < 4; ++material) {
    meshes.push_back({{"primitives",
                       {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}, {"indices", 2}, {"material", material}}}}});
  }
  document["meshes"] = meshes;
  document["nodes"] = {
      {{"mesh", 0}, {"translation", {-1.0, 0.0, -3.0}}},
      {{"mesh", 1}, {"translation", {1.0, 0.5, -3.0}}, {"scale", {1.0, 0.5, 1.0}}},
      {{"mesh", 2}, {"translation", {1.0, -0.5, -3.0}}, {"scale", {1.0, 0.5, 1.0}}},
      {{"mesh", 3}, {"scale", {0.8, 0.8, 0.8}}},
  };
  Json roots = {0, 1, 2};
  if (slab != Slab::None) roots.push_back(3);
  document["scenes"] = {{{"nodes", roots}}};
  const std::filesystem::path path = directory / ("slab_" + std::to_string(static_cast<int>(slab)) + ".glb");
  writeFile(path, makeGlb(document, bin));
  return path;
}

class TransmissionTest : public GpuTest {
 protected:
  static constexpr VkExtent2D kExtent{96, 96};

  void TearDown() override {
    render_ = {};
    GpuTest::TearDown();
  }

  // Renders the scene with `slab` (linear float output, IBL from the test sky, no sun); `view` a debug view.
  output::ReadbackImage renderSlab(Slab slab, std::uint32_t view = shared::kViewFinal) {
    const std::filesystem::path directory = scratchDirectory("salamander_transmission");
    auto scene = scene::loadGltf(writeSlabScene(directory, slab));
    EXPECT_TRUE(scene.ok()) << scene.error().message;
    if (!scene.ok()) return {};
    render_ = prepareRender(context(), *scene, testSky(), kExtent);
    if (!render_.session) return {};
    renderer::CameraState camera;
    camera.eye = {0.0f, 0.0f, 3.0f};
    camera.target = {0.0f, 0.0f, 0.0f};
    camera.yfov = glm::radians(45.0f);
    camera.znear = 0.1f;
    camera.zfar = 20.0f;
    renderer::RenderSettings settings = linearSettings();
    settings.sun.enabled = false;
    settings.shadows = false;
    settings.debugView = view;
    return render_.session->render(2, camera, settings);
  }

  TestRender render_;
};

TEST_F(TransmissionTest, ThinClearIorOneSlabShowsTheBackgroundUnchanged) {
  const output::ReadbackImage background = renderSlab(Slab::None);
  const output::ReadbackImage coverage = renderSlab(Slab::ThinWalled, shared::kViewTransmission);
  ASSERT_EQ(background.rgbaFloat.size(), std::size_t{kExtent.width} * kExtent.height * 4);
  ASSERT_EQ(coverage.rgbaFloat.size(), background.rgbaFloat.size());
  saveForInspection(background, "transmission_slab_background");
  // The slab's pixels (the transmission view shows its factor, 1), one pixel in from its edges.
  auto covered = [&](std::uint32_t x, std::uint32_t y) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (pixelLinear(coverage, x + dx, y + dy).r < 0.5f) return false;
      }
    }
    return true;
  };
  for (const Slab slab : {Slab::ThinWalled, Slab::ThinVolume, Slab::Opaque}) {
    SCOPED_TRACE(slab == Slab::ThinWalled ? "thin-walled" : slab == Slab::ThinVolume ? "thin volume" : "opaque");
    const output::ReadbackImage through = renderSlab(slab);
    ASSERT_EQ(through.rgbaFloat.size(), background.rgbaFloat.size());
    saveForInspection(through, slab == Slab::ThinWalled   ? "transmission_slab_thin_walled"
                               : slab == Slab::ThinVolume ? "transmission_slab_thin_volume"
                                                          : "transmission_slab_opaque");
    std::size_t pixels = 0, outside = 0, red = 0, green = 0, blue = 0;
    double worst = 0.0;
    for (std::uint32_t y = 1; y + 1 < kExtent.height; ++y) {
      for (std::uint32_t x = 1; x + 1 < kExtent.width; ++x) {
        if (!covered(x, y)) continue;
        ++pixels;
        const glm::vec3 expected = pixelLinear(background, x, y);
        const glm::vec3 seen = pixelLinear(through, x, y);
        red += expected.r > 0.5f;
        green += expected.g > 0.5f;
        blue += expected.b > 0.5f && expected.r < 0.5f;
        bool within = true;
        for (int channel = 0; channel < 3; ++channel) {
          const double error = std::abs(seen[channel] - expected[channel]) / (expected[channel] + 0.01);
          worst = std::max(worst, error);
          within = within && error <= 0.02;
        }
        outside += within ? 0 : 1;
      }
    }
    ASSERT_GT(pixels, std::size_t{kExtent.width} * kExtent.height / 5) << "the slab should cover the view's centre";
    EXPECT_GT(red, pixels / 10) << "the slab should cover the red quad";
    EXPECT_GT(green, pixels / 20) << "the slab should cover the green quad";
    EXPECT_GT(blue, pixels / 20) << "the slab should cover the blue quad";
    std::printf("slab %d: %zu pixels, %zu beyond 2%%, worst relative error %.4f\n", static_cast<int>(slab), pixels,
                outside, worst);
    if (slab == Slab::Opaque) {
      EXPECT_GT(outside, pixels / 2) << "an opaque slab should hide the background";
    } else {
      EXPECT_EQ(outside, 0u) << "the background through the slab differs by more than 2% (worst " << worst << ")";
    }
  }
}

// The transmission view shows the factor on transmissive surfaces and 0 elsewhere; the thickness view the
// volume's thickness factor (0.02 here) and 0 on the thin-walled slab.
TEST_F(TransmissionTest, DebugViewsShowTheFactorAndTheThickness) {
  const output::ReadbackImage factor = renderSlab(Slab::ThinVolume, shared::kViewTransmission);
  const output::ReadbackImage thickness = renderSlab(Slab::ThinVolume, shared::kViewThickness);
  const output::ReadbackImage thinWalled = renderSlab(Slab::ThinWalled, shared::kViewThickness);
  ASSERT_FALSE(factor.rgbaFloat.empty());
  const std::uint32_t centre = kExtent.width / 2;
  EXPECT_NEAR(pixelLinear(factor, centre, centre).r, 1.0f, 1e-3f);
  EXPECT_NEAR(pixelLinear(factor, 2, 2).r, 0.0f, 1e-3f) << "the sky shows 0";
  EXPECT_NEAR(pixelLinear(thickness, centre, centre).r, 0.02f, 1e-3f);
  EXPECT_NEAR(pixelLinear(thinWalled, centre, centre).r, 0.0f, 1e-3f);
}

}  // namespace
}  // namespace salamander::test
