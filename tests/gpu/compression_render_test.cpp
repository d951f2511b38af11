// EXT_meshopt_compression + KHR_mesh_quantization on lavapipe: the gltfpack-compressed copies in
// ../shared/assets/compression render as their uncompressed originals. Both are rendered through the real
// pipeline with one camera, framed on the original's bounds, and compared over the model's pixels (either
// model's, from the normal view) in linear space, clamped to the displayable [0, 1].
//
// The renders are not bit-identical, and need not be: gltfpack quantizes (positions to 14-bit integers
// under a dequantizing node transform, normals to 8-bit octahedral, UVs to 12..16-bit integers under a
// KHR_texture_transform) and merges vertices that become equal (DamagedHelmet 14556 -> 14356), so shading
// moves by about one 8-bit step and a few edge pixels flip between model and sky. Measured at 160x160 on
// lavapipe: DamagedHelmet PSNR 40.3 dB over its pixels, mean absolute difference 0.0019, 7 pixels differ
// by more than 0.1; CesiumMan (thin, so mostly edges) 34.3 dB, 0.0019, 9 pixels. A wrong decode does far
// worse: without the OCTAHEDRAL filter DamagedHelmet gives 17.3 dB and 0.058 with 871 such pixels, with
// its UVs read 4 bytes off 19.6 dB and 0.052 (and an ignored node transform leaves the frame empty).
// Hence the bounds: a mean absolute difference below 1/255 per channel, PSNR >= 30 dB (the bar of the
// Sample Viewer fidelity tests), and at most 1% of the model's pixels differing by more than 0.1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "renderer/camera.h"
#include "scene/gltf_loader.h"
#include "support/gpu_test_support.h"
#include "support/image_metrics.h"
#include "support/render_helpers.h"
#include "support/test_paths.h"

namespace salamander::test {
namespace {

struct CompressedCase {
  const char* compressed;
  const char* original;
  const char* name;
};

LinearImage clampedLinear(const output::ReadbackImage& image) {
  LinearImage out{image.width, image.height, std::vector<float>(std::size_t{image.width} * image.height * 3)};
  for (std::size_t pixel = 0; pixel < std::size_t{image.width} * image.height; ++pixel) {
    for (std::size_t channel = 0; channel < 3; ++channel) {
      out.rgb[pixel * 3 + channel] = std::clamp(image.rgbaFloat[pixel * 4 + channel], 0.0f, 1.0f);
    }
  }
  return out;
}

class CompressionRenderTest : public GpuTest, public ::testing::WithParamInterface<CompressedCase> {};

TEST_P(CompressionRenderTest, RendersAsTheOriginal) {
  const CompressedCase& item = GetParam();
  const auto compressedPath = assetPath(item.compressed);
  const auto originalPath = assetPath(item.original);
  SKIP_WITHOUT_ASSET(compressedPath);
  SKIP_WITHOUT_ASSET(originalPath);
  auto compressed = scene::loadGltf(compressedPath);
  ASSERT_TRUE(compressed.ok()) << compressed.error().message;
  auto original = scene::loadGltf(originalPath);
  ASSERT_TRUE(original.ok()) << original.error().message;
  // The compression adds no warning.
  EXPECT_EQ(compressed->warnings.size(), original->warnings.size())
      << (compressed->warnings.empty() ? "" : compressed->warnings.front());
  EXPECT_EQ(compressed->triangleCount(), original->triangleCount());

  const renderer::CameraState camera = renderer::frameBounds(original->bounds, glm::radians(45.0f));
  constexpr VkExtent2D kExtent{160, 160};
  struct Renders {
    output::ReadbackImage final, normals;
  };
  auto renderOf = [&](const scene::CpuScene& scene, const std::string& suffix) {
    TestRender render = prepareRender(context(), scene, testSky(), kExtent);
    EXPECT_TRUE(render.session);
    if (!render.session) return Renders{};
    renderer::RenderSettings settings = linearSettings();
    Renders out;
    out.final = render.session->render(2, camera, settings);
    settings.debugView = shared::kViewNormal;
    out.normals = render.session->render(1, camera, settings);
    saveForInspection(out.final, "compression_" + std::string(item.name) + suffix);
    return out;
  };
  const Renders compressedImages = renderOf(*compressed, "_meshopt");
  const Renders originalImages = renderOf(*original, "_original");
  constexpr std::size_t kPixels = std::size_t{kExtent.width} * kExtent.height;
  for (const Renders* renders : {&compressedImages, &originalImages}) {
    ASSERT_EQ(renders->final.rgbaFloat.size(), kPixels * 4);
    ASSERT_EQ(renders->normals.rgbaFloat.size(), kPixels * 4);
  }

  // The model's pixels: where either normal view is not black (n * 0.5 + 0.5 never is for a unit normal).
  std::vector<bool> model(kPixels, false);
  std::size_t covered = 0;
  for (std::uint32_t y = 0; y < kExtent.height; ++y) {
    for (std::uint32_t x = 0; x < kExtent.width; ++x) {
      auto onModel = [&](const Renders& renders) {
        const glm::vec3 normal = pixelLinear(renders.normals, x, y);
        return normal.r + normal.g + normal.b > 0.02f;
      };
      const bool inside = onModel(compressedImages) || onModel(originalImages);
      model[std::size_t{y} * kExtent.width + x] = inside;
      covered += inside ? 1 : 0;
    }
  }
  EXPECT_GT(covered, kPixels / 20) << "the model is missing from the frame";

  // |compressed - original| x 8, for a human to see where they differ.
  output::ReadbackImage difference{kExtent.width, kExtent.height, {}, std::vector<float>(kPixels * 4, 1.0f)};
  for (std::size_t index = 0; index < kPixels * 4; ++index) {
    if (index % 4 == 3) continue;
    const float a = std::clamp(compressedImages.final.rgbaFloat[index], 0.0f, 1.0f);
    const float b = std::clamp(originalImages.final.rgbaFloat[index], 0.0f, 1.0f);
    difference.rgbaFloat[index] = std::abs(a - b) * 8.0f;
  }
  saveForInspection(difference, "compression_" + std::string(item.name) + "_difference_x8");
  // Pixels whose coverage flipped between model and sky (an edge moved by the quantization), which no
  // average shows: few, or the geometry is wrong.
  std::size_t flipped = 0;
  for (std::size_t pixel = 0; pixel < kPixels; ++pixel) {
    float worst = 0.0f;
    for (std::size_t channel = 0; channel < 3; ++channel) {
      worst = std::max(worst, difference.rgbaFloat[pixel * 4 + channel] / 8.0f);
    }
    flipped += model[pixel] && worst > 0.1f ? 1 : 0;
  }

  const ErrorStatistics statistics =
      compareLinear(clampedLinear(compressedImages.final), clampedLinear(originalImages.final), model);
  RecordProperty("psnr_db", std::to_string(statistics.psnr));
  RecordProperty("mean_absolute_difference", std::to_string(statistics.meanAbsoluteError));
  std::printf("%s: over the model's %zu pixels PSNR %.2f dB, mean absolute difference %.5f (1/255 = %.5f), %zu "
              "pixels differ by more than 0.1\n",
              item.name, statistics.pixels, statistics.psnr, statistics.meanAbsoluteError, 1.0 / 255.0, flipped);
  EXPECT_LT(statistics.meanAbsoluteError, 1.0 / 255.0);
  EXPECT_GE(statistics.psnr, 30.0);
  EXPECT_LE(flipped, statistics.pixels / 100);
}

INSTANTIATE_TEST_SUITE_P(
    SharedAssets, CompressionRenderTest,
    ::testing::Values(CompressedCase{"compression/DamagedHelmet-meshopt.glb", "DamagedHelmet/glTF-Binary/DamagedHelmet.glb",
                                     "DamagedHelmet"},
                      CompressedCase{"compression/CesiumMan-meshopt.glb",
                                     "animation/CesiumMan/glTF-Binary/CesiumMan.glb", "CesiumMan"}),
    [](const ::testing::TestParamInfo<CompressedCase>& param) { return std::string(param.param.name); });

}  // namespace
}  // namespace salamander::test
