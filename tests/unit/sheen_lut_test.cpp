// The sheen tables of upload/sheen_lut.h: the albedo-scaling channel stays in [0, 1], the directional albedo
// grows with roughness as the Charlie lobe widens, and the channel matches the Khronos Sample Viewer's own
// table (its lut_sheen_E.png, in ../shared/tools/khronos-reference; skipped when absent): the file stores E
// gamma-encoded (1/2.2, with an ICC profile the browser applies), its rows under roughness 0.25 equal that
// row; within 0.045 of the decoded values for cos >= 0.2 (at grazing cos 0.1 they differ by up to 0.075:
// the file's E is larger there, as with a visibility that is not clamped at 1).
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "output/image_file.h"
#include "support/test_paths.h"
#include "upload/sheen_lut.h"

namespace salamander::upload {
namespace {

TEST(SheenLookupTable, AlbedoIsAFraction) {
  const std::vector<glm::vec2> table = sheenLookupTable(kSheenLutSize, SheenConvention::Physical);
  ASSERT_EQ(table.size(), std::size_t{kSheenLutSize} * kSheenLutSize);
  for (const glm::vec2& entry : table) {
    EXPECT_GE(entry.x, 0.0f);
    EXPECT_LE(entry.x, 1.0f);
    EXPECT_GE(entry.y, 0.0f);
    EXPECT_TRUE(std::isfinite(entry.y));
  }
  for (const glm::vec2& entry : sheenLookupTable(kSheenLutSize, SheenConvention::SampleViewer)) {
    EXPECT_GE(entry.y, 0.0f);
    EXPECT_LT(entry.y, 3.0f) << "the viewer's Charlie term (its LUT's maximum is 2.5)";
  }
  EXPECT_GT(sheenDirectionalAlbedo(0.5f, 1.0f), sheenDirectionalAlbedo(0.5f, 0.3f)) << "rougher sheen reflects more";
}

TEST(SheenLookupTable, ConventionsDifferAsDocumented) {
  const std::vector<glm::vec2> physical = sheenLookupTable(8, SheenConvention::Physical);
  const std::vector<glm::vec2> viewer = sheenLookupTable(8, SheenConvention::SampleViewer);
  for (std::size_t index = 0; index < physical.size(); ++index) {
    EXPECT_EQ(physical[index].x, physical[index].y) << "physical: the IBL sheen reflects what the scaling takes";
    EXPECT_EQ(viewer[index].x, 0.0f) << "the viewer never scales the base";
  }
}

TEST(SheenLookupTable, MatchesTheSampleViewersTable) {
  const std::filesystem::path shared = test::sharedDirectory();
  const std::filesystem::path file =
      shared / "tools" / "khronos-reference" / "www" / "assets" / "images" / "lut_sheen_E.png";
  if (shared.empty() || !std::filesystem::exists(file)) GTEST_SKIP() << "needs " << file;
  auto image = output::readPng(file);
  ASSERT_TRUE(image.ok()) << image.error().message;
  double worst = 0.0;
  for (const float roughness : {0.0f, 0.1f, 0.25f, 0.4f, 0.5f, 0.75f, 0.99f}) {
    for (const float cosine : {0.2f, 0.35f, 0.5f, 0.8f, 0.99f}) {
      const auto x = std::min<std::uint32_t>(static_cast<std::uint32_t>(cosine * image->width), image->width - 1);
      const auto y = std::min<std::uint32_t>(static_cast<std::uint32_t>(roughness * image->height), image->height - 1);
      // The file's first ICC profile makes the browser decode it: the viewer samples the stored value^2.2.
      const float viewer = std::pow(image->rgba8[(std::size_t{y} * image->width + x) * 4] / 255.0f, 2.2f);
      const float ours = viewerSheenAlbedoScaling(cosine, roughness);
      worst = std::max(worst, static_cast<double>(std::abs(viewer - ours)));
      EXPECT_NEAR(ours, viewer, 0.045) << "cos " << cosine << ", roughness " << roughness;
    }
  }
  std::printf("sheen albedo against the Sample Viewer's table: worst difference %.4f\n", worst);
}

}  // namespace
}  // namespace salamander::upload
