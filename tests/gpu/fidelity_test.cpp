// Image fidelity against the Khronos glTF Sample Viewer (issue 8): every model of
// ../shared/reference/sample-viewer rendered on lavapipe at the reference's size, camera and clip planes,
// with the reference's conditions (venice_sunset_1k.hdr at rotation 90, IBL only, exposure 1, gamma 2.2,
// sharp background, the Sample Viewer's IBL filtering), compared in linear light over the model's pixels.
// Pass bar: PSNR >= 30 dB for every model, with tone mapping none and with Khronos PBR Neutral.
//
// One context and one IBL bake serve the whole suite (the bake is most of its time on lavapipe).
// Results: a table on stdout and test-output/fidelity/ (strips and table.md); with
// SALAMANDER_FIDELITY_DOCS=DIR also DIR/<model>.png strips and DIR/table.md (tools/fidelity/update-docs.sh).
// Skips with a message when ../shared is absent.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <set>

#include "fidelity/animation_references.h"
#include "fidelity/environment_check.h"
#include "fidelity/fidelity_render.h"
#include "fidelity/fidelity_report.h"
#include "fidelity/image_metrics.h"
#include "fidelity/material_references.h"
#include "fidelity/reference_set.h"
#include "scene/hdr_image.h"
#include "support/test_paths.h"

namespace salamander::test {
namespace {

using fidelity::ModelResult;
using fidelity::ReferenceKind;
using fidelity::ReferenceView;

constexpr float kDifferenceGain = 8.0f;  // the strips' difference panel: |linear difference| x 8
// Face means of our baked maps against the viewer's: half floats, a different sampling basis and smaller
// irradiance tables leave well under this.
constexpr double kFilteredMapTolerance = 0.02;

std::filesystem::path referenceFolder() {
  const std::filesystem::path shared = sharedDirectory();
  return shared.empty() ? std::filesystem::path{} : shared / "reference" / "sample-viewer";
}

bool referencesPresent() {
  return !referenceFolder().empty() && std::filesystem::is_directory(referenceFolder()) &&
         std::filesystem::exists(assetPath("hdri/venice_sunset_1k.hdr"));
}

// Shared by every test of the suite: one context and one IBL bake, created by the first test that needs
// them and destroyed (validation counters checked, results reported) after the last test of the binary.
struct SuiteState {
  bool initialized = false;
  std::unique_ptr<gpu::GpuContext> context;
  std::unique_ptr<passes::Environment> environment;
  std::string error;  // why the context or the bake failed
  double bakeSeconds = 0.0;
  std::map<std::string, ModelResult> results;
};

SuiteState& state() {
  static SuiteState suite;
  return suite;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

SuiteState& sharedSuite() {
  SuiteState& suite = state();
  if (suite.initialized) return suite;
  suite.initialized = true;
  auto context = gpu::GpuContext::create({.validation = true});
  if (!context) {
    suite.error = context.error().message;
    return suite;
  }
  suite.context = std::move(context).value();
  auto panorama = scene::loadHdr(assetPath("hdri/venice_sunset_1k.hdr"));
  if (!panorama) {
    suite.error = panorama.error().message;
    return suite;
  }
  const auto start = std::chrono::steady_clock::now();
  // The defaults are the Sample Viewer's filtering (environment.h), irradiance and LUT tables excepted.
  auto environment = passes::bakeEnvironment(*suite.context, *panorama, passes::EnvironmentSettings{});
  if (!environment) {
    suite.error = environment.error().message;
    return suite;
  }
  suite.environment = std::make_unique<passes::Environment>(std::move(environment).value());
  suite.bakeSeconds = secondsSince(start);
  std::printf("[fidelity] IBL bake (Sample Viewer filtering) %.1f s\n", suite.bakeSeconds);
  return suite;
}

std::filesystem::path docsDirectory() {
  const char* value = std::getenv("SALAMANDER_FIDELITY_DOCS");
  return value && *value ? std::filesystem::path(value) : std::filesystem::path{};
}

void report(const SuiteState& suite) {
  std::vector<ModelResult> ordered;
  std::vector<std::string> names = fidelity::referenceModelNames();
  names.insert(names.end(), fidelity::projectModelNames().begin(), fidelity::projectModelNames().end());
  for (const std::string& name : names) {
    auto found = suite.results.find(name);
    if (found != suite.results.end()) ordered.push_back(found->second);
  }
  std::printf("[fidelity] linear-light comparison over the model's pixels (bar: PSNR >= %.0f dB)\n%s",
              fidelity::kPassPsnr, fidelity::consoleTable(ordered).c_str());
  const std::string table = fidelity::markdownTable(ordered);
  for (const std::filesystem::path& directory : {outputDirectory() / "fidelity", docsDirectory()}) {
    if (directory.empty()) continue;
    std::filesystem::create_directories(directory);
    std::ofstream(directory / "table.md") << table;
  }
}

// After the binary's last test: the table, then the shared context is destroyed and its validation checked.
class SuiteTeardown : public ::testing::Environment {
 public:
  void TearDown() override {
    SuiteState& suite = state();
    if (!suite.results.empty()) report(suite);
    if (!suite.context) return;
    suite.context->waitIdle();
    suite.environment.reset();
    const auto validation = suite.context->validationCounters();
    suite.context.reset();
    EXPECT_EQ(validation->errors.load(), 0u) << "fidelity suite: validation errors (see the log above)";
    EXPECT_EQ(validation->warnings.load(), 0u) << "fidelity suite: validation warnings not on the allow-list";
  }
};
[[maybe_unused]] ::testing::Environment* const kSuiteTeardown =
    ::testing::AddGlobalTestEnvironment(new SuiteTeardown);

void writeImage(const std::filesystem::path& path, const output::ReadbackImage& image) {
  auto status = output::writePng(path, image.width, image.height, image.rgba8);
  EXPECT_TRUE(status.ok()) << (status.ok() ? "" : status.error().message);
}

// reference | Salamander | amplified difference, each panel at half size.
output::ReadbackImage strip(const output::ReadbackImage& reference, const output::ReadbackImage& ours,
                            const std::vector<bool>& mask) {
  const output::ReadbackImage difference = fidelity::amplifiedDifference(
      fidelity::decodeGamma(ours), fidelity::decodeGamma(reference), mask, kDifferenceGain);
  return fidelity::sideBySide(
      {fidelity::halfSize(reference), fidelity::halfSize(ours), fidelity::halfSize(difference)}, 4);
}

// Skips without ../shared; fails when the shared context or bake could not be made.
#define FIDELITY_REQUIRE_SUITE(suite)                                                                   \
  if (!referencesPresent()) {                                                                          \
    GTEST_SKIP() << "needs ../shared/reference/sample-viewer and ../shared/assets/hdri (absent in a fresh clone)"; \
  }                                                                                                    \
  SuiteState& suite = sharedSuite();                                                                   \
  ASSERT_TRUE(suite.error.empty()) << suite.error;                                                     \
  ASSERT_TRUE(suite.environment)

class FidelityTest : public ::testing::TestWithParam<std::string> {};

TEST(FidelityReferences, CoverEveryModelOfTheReferenceSet) {
  if (referenceFolder().empty()) GTEST_SKIP() << "needs ../shared/reference/sample-viewer (absent in a fresh clone)";
  const auto& names = fidelity::referenceModelNames();
  const std::set<std::string> known(names.begin(), names.end());
  std::size_t found = 0;
  for (const auto& entry : std::filesystem::directory_iterator(referenceFolder())) {
    const std::string file = entry.path().filename().string();
    const std::string suffix = std::string(fidelity::referenceSuffix(ReferenceKind::None)) + ".json";
    if (file.size() <= suffix.size() || file.compare(file.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    const std::string model = file.substr(0, file.size() - suffix.size());
    EXPECT_TRUE(known.count(model)) << model << " has a reference but no fidelity test";
    ++found;
  }
  EXPECT_EQ(found, names.size()) << "a model of the list has no reference image";
}

TEST_P(FidelityTest, MatchesTheSampleViewer) {
  FIDELITY_REQUIRE_SUITE(suite);
  const std::string& model = GetParam();
  const std::filesystem::path shared = sharedDirectory();
  auto none = fidelity::readReferenceView(shared, model, ReferenceKind::None);
  ASSERT_TRUE(none.ok()) << none.error().message;
  auto noBackground = fidelity::readReferenceView(shared, model, ReferenceKind::NoBackground);
  ASSERT_TRUE(noBackground.ok()) << noBackground.error().message;
  auto neutral = fidelity::readReferenceView(shared, model, ReferenceKind::PbrNeutral);
  ASSERT_TRUE(neutral.ok()) << neutral.error().message;
  auto referenceNone = output::readPng(none->image);
  ASSERT_TRUE(referenceNone.ok()) << referenceNone.error().message;
  auto referenceMask = output::readPng(noBackground->image);
  ASSERT_TRUE(referenceMask.ok()) << referenceMask.error().message;
  auto referenceNeutral = output::readPng(neutral->image);
  ASSERT_TRUE(referenceNeutral.ok()) << referenceNeutral.error().message;
  const std::vector<bool> mask = fidelity::modelMask(*referenceMask);

  const auto start = std::chrono::steady_clock::now();
  auto renderer = fidelity::ModelRenderer::create(*suite.context, none->model, *suite.environment,
                                                  {referenceNone->width, referenceNone->height});
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  const renderer::RenderSettings noneSettings = fidelity::referenceSettings(*none, shared::kTonemapNone);
  const output::ReadbackImage oursNone = (*renderer)->render(none->camera, noneSettings);
  const output::ReadbackImage oursNeutral =
      (*renderer)->render(neutral->camera, fidelity::referenceSettings(*neutral, shared::kTonemapKhronosPbrNeutral));
  // The same without the multi-scatter term: shows how much of the match the Sample Viewer's own
  // multi-scatter compensation accounts for.
  renderer::RenderSettings singleScatterSettings = noneSettings;
  singleScatterSettings.multiScatter = false;
  const output::ReadbackImage oursSingleScatter = (*renderer)->render(none->camera, singleScatterSettings);

  ModelResult result;
  result.model = model;
  result.renderSeconds = secondsSince(start);
  const fidelity::LinearImage linearReference = fidelity::decodeGamma(*referenceNone);
  const fidelity::LinearImage linearNone = fidelity::decodeGamma(oursNone);
  result.none = fidelity::compareLinear(linearNone, linearReference, mask);
  result.background = fidelity::compareLinear(linearNone, linearReference, fidelity::invertMask(mask));
  result.neutral = fidelity::compareLinear(fidelity::decodeGamma(oursNeutral), fidelity::decodeGamma(*referenceNeutral),
                                           mask);
  result.singleScatter = fidelity::compareLinear(fidelity::decodeGamma(oursSingleScatter), linearReference, mask);
  suite.results[model] = result;

  for (const std::filesystem::path& directory : {outputDirectory() / "fidelity", docsDirectory()}) {
    if (directory.empty()) continue;
    writeImage(directory / (model + ".png"), strip(*referenceNone, oursNone, mask));
  }
  writeImage(outputDirectory() / "fidelity" / (model + "_pbr_neutral.png"), strip(*referenceNeutral, oursNeutral, mask));
  // Full-size renders for a closer look (not for the docs: too large).
  writeImage(outputDirectory() / "fidelity" / "full" / (model + "_none.png"), oursNone);
  writeImage(outputDirectory() / "fidelity" / "full" / (model + "_pbr_neutral.png"), oursNeutral);
  writeImage(outputDirectory() / "fidelity" / "full" / (model + "_single_scatter.png"), oursSingleScatter);

  ASSERT_GT(result.none.pixels, 0u) << "the reference mask is empty";
  EXPECT_GE(result.none.psnr, fidelity::kPassPsnr)
      << model << ", tone mapping none: MAE " << result.none.meanAbsoluteError << ", worst 1% "
      << result.none.worstPercentError << "; reproduce with: salamander " << none->model.string()
      << " --headless --size 512x512 --env venice_sunset_1k.hdr --tonemap none --sample-viewer --camera \""
      << fidelity::cameraArgument(none->camera) << "\"";
  EXPECT_GE(result.neutral.psnr, fidelity::kPassPsnr)
      << model << ", Khronos PBR Neutral: MAE " << result.neutral.meanAbsoluteError << ", worst 1% "
      << result.neutral.worstPercentError;
}

// The models made for this project (reference_set.h: their references live in the source tree, background
// off): the same bar, and Salamander's own filtering convention rendered too, which must be further from the
// viewer (the strip reference | Salamander's default | the viewer's convention goes to the docs).
class FidelityProjectModel : public ::testing::TestWithParam<std::string> {};

TEST_P(FidelityProjectModel, MatchesTheSampleViewer) {
  FIDELITY_REQUIRE_SUITE(suite);
  const std::string& model = GetParam();
  const std::filesystem::path source = SALAMANDER_SOURCE_DIR;
  auto none = fidelity::readProjectReferenceView(source, model, ReferenceKind::None);
  ASSERT_TRUE(none.ok()) << none.error().message;
  auto neutral = fidelity::readProjectReferenceView(source, model, ReferenceKind::PbrNeutral);
  ASSERT_TRUE(neutral.ok()) << neutral.error().message;
  auto referenceNone = output::readPng(none->image);
  ASSERT_TRUE(referenceNone.ok()) << referenceNone.error().message;
  auto referenceNeutral = output::readPng(neutral->image);
  ASSERT_TRUE(referenceNeutral.ok()) << referenceNeutral.error().message;
  const std::vector<bool> mask = fidelity::modelMask(*referenceNone);  // the background is off: black

  const auto start = std::chrono::steady_clock::now();
  const VkExtent2D extent{referenceNone->width, referenceNone->height};
  auto renderer = fidelity::ModelRenderer::create(*suite.context, none->model, *suite.environment, extent);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  auto ownRenderer = fidelity::ModelRenderer::create(*suite.context, none->model, *suite.environment, extent,
                                                     {.sampleViewerFiltering = false});
  ASSERT_TRUE(ownRenderer.ok()) << ownRenderer.error().message;
  const renderer::RenderSettings noneSettings = fidelity::referenceSettings(*none, shared::kTonemapNone);
  const output::ReadbackImage oursNone = (*renderer)->render(none->camera, noneSettings);
  const output::ReadbackImage oursNeutral =
      (*renderer)->render(neutral->camera, fidelity::referenceSettings(*neutral, shared::kTonemapKhronosPbrNeutral));
  renderer::RenderSettings singleScatterSettings = noneSettings;
  singleScatterSettings.multiScatter = false;
  const output::ReadbackImage oursSingleScatter = (*renderer)->render(none->camera, singleScatterSettings);
  const output::ReadbackImage own = (*ownRenderer)->render(none->camera, noneSettings);

  ModelResult result;
  result.model = model;
  result.renderSeconds = secondsSince(start);
  const fidelity::LinearImage linearReference = fidelity::decodeGamma(*referenceNone);
  result.none = fidelity::compareLinear(fidelity::decodeGamma(oursNone), linearReference, mask);
  result.background.psnr = std::numeric_limits<double>::quiet_NaN();  // no background in the reference
  result.neutral = fidelity::compareLinear(fidelity::decodeGamma(oursNeutral), fidelity::decodeGamma(*referenceNeutral),
                                           mask);
  result.singleScatter = fidelity::compareLinear(fidelity::decodeGamma(oursSingleScatter), linearReference, mask);
  suite.results[model] = result;
  const double ownPsnr = fidelity::compareLinear(fidelity::decodeGamma(own), linearReference, mask).psnr;
  std::printf("[fidelity] %s: the viewer's filtering %.2f dB, Salamander's default filtering %.2f dB\n", model.c_str(),
              result.none.psnr, ownPsnr);

  const output::ReadbackImage panels = fidelity::sideBySide(
      {fidelity::halfSize(*referenceNone), fidelity::halfSize(own), fidelity::halfSize(oursNone)}, 4);
  for (const std::filesystem::path& directory : {outputDirectory() / "fidelity", docsDirectory()}) {
    if (directory.empty()) continue;
    std::filesystem::create_directories(directory);
    writeImage(directory / (model + ".png"), strip(*referenceNone, oursNone, mask));
    writeImage(directory / ("difference_filtering_" + model + ".png"), panels);
  }
  writeImage(outputDirectory() / "fidelity" / "full" / (model + "_none.png"), oursNone);

  ASSERT_GT(result.none.pixels, 0u) << "the reference mask is empty";
  EXPECT_GE(result.none.psnr, fidelity::kPassPsnr)
      << model << ", tone mapping none: MAE " << result.none.meanAbsoluteError << ", worst 1% "
      << result.none.worstPercentError << "; reproduce with: salamander " << none->model.string()
      << " --headless --size 512x512 --env venice_sunset_1k.hdr --tonemap none --sample-viewer --camera \""
      << fidelity::cameraArgument(none->camera) << "\"";
  EXPECT_GE(result.neutral.psnr, fidelity::kPassPsnr)
      << model << ", Khronos PBR Neutral: MAE " << result.neutral.meanAbsoluteError << ", worst 1% "
      << result.neutral.worstPercentError;
  EXPECT_GT(result.none.psnr, ownPsnr + 1.0) << "the viewer's filtering does not move the image towards the viewer's";
}

INSTANTIATE_TEST_SUITE_P(Fidelity, FidelityProjectModel, ::testing::ValuesIn(fidelity::projectModelNames()),
                         [](const ::testing::TestParamInfo<std::string>& parameter) { return parameter.param; });

// The baked maps against the viewer's own filtered maps (face means from the reference's iblCheck): checks
// orientation, the roughness of every mip and the filtering in one go, independently of any model.
TEST(FidelityEnvironment, BakedMapsMatchTheSampleViewersFilteredMaps) {
  FIDELITY_REQUIRE_SUITE(suite);
  std::optional<fidelity::ReferenceFilteredMaps> reference;
  for (const std::string& model : fidelity::referenceModelNames()) {
    for (ReferenceKind kind : {ReferenceKind::None, ReferenceKind::NoBackground, ReferenceKind::PbrNeutral}) {
      if (!reference) {
        reference = fidelity::readReferenceFilteredMaps(
            referenceFolder() / (model + fidelity::referenceSuffix(kind) + ".json"));
      }
    }
  }
  ASSERT_TRUE(reference) << "no reference .json holds the viewer's filtered-map check (iblCheck)";
  const passes::Environment& environment = *suite.environment;
  auto irradiance = passes::readImage(*suite.context, environment.irradianceCube, 0, 0, 6);
  ASSERT_TRUE(irradiance.ok()) << irradiance.error().message;
  const double irradianceDifference =
      fidelity::largestRelativeDifference(fidelity::salamanderFaceMeans(*irradiance), reference->lambertian);
  std::printf("[fidelity] irradiance: largest face-mean difference %.2f%%\n", 100.0 * irradianceDifference);
  EXPECT_LT(irradianceDifference, kFilteredMapTolerance) << "Lambertian irradiance";
  // The viewer writes one mip more than its lookup reads (roughness 1.25); compare the mips both have.
  const std::uint32_t mips = std::min<std::uint32_t>(environment.prefilteredMips,
                                                     static_cast<std::uint32_t>(reference->ggx.size()));
  ASSERT_GE(mips, 5u);
  for (std::uint32_t mip = 0; mip < mips; ++mip) {
    auto prefiltered = passes::readImage(*suite.context, environment.prefilteredCube, mip, 0, 6);
    ASSERT_TRUE(prefiltered.ok()) << prefiltered.error().message;
    const double difference =
        fidelity::largestRelativeDifference(fidelity::salamanderFaceMeans(*prefiltered), reference->ggx[mip]);
    std::printf("[fidelity] GGX mip %u (roughness %.2f): largest face-mean difference %.2f%%\n", mip,
                static_cast<double>(mip) / static_cast<double>(environment.prefilteredMips - 1), 100.0 * difference);
    EXPECT_LT(difference, kFilteredMapTolerance) << "GGX mip " << mip;
  }
}

// Where Salamander differs from the viewer on purpose, the suite above renders with the viewer's convention;
// this test renders both ways, writes reference | Salamander's default | the viewer's convention for
// docs/FIDELITY.md and checks that the convention option is what closes the gap.
struct DeliberateDifference {
  const char* name;
  const char* model;
  bool overBackground;  // compare the background pixels instead of the model's
  // Salamander's own default for the one convention this difference is about (the rest as the viewer's).
  bool ownFiltering = false;   // upload::UploadOptions::sampleViewerFiltering off
  bool ownBackground = false;  // RenderSettings::sampleViewerBackground off
};

class FidelityDifferences : public ::testing::TestWithParam<DeliberateDifference> {};

TEST_P(FidelityDifferences, TheViewersConventionClosesTheGap) {
  FIDELITY_REQUIRE_SUITE(suite);
  const DeliberateDifference& difference = GetParam();
  const std::filesystem::path shared = sharedDirectory();
  auto view = fidelity::readReferenceView(shared, difference.model, ReferenceKind::None);
  ASSERT_TRUE(view.ok()) << view.error().message;
  auto reference = output::readPng(view->image);
  ASSERT_TRUE(reference.ok()) << reference.error().message;
  auto noBackground = fidelity::readReferenceView(shared, difference.model, ReferenceKind::NoBackground);
  ASSERT_TRUE(noBackground.ok()) << noBackground.error().message;
  auto noBackgroundImage = output::readPng(noBackground->image);
  ASSERT_TRUE(noBackgroundImage.ok()) << noBackgroundImage.error().message;
  std::vector<bool> mask = fidelity::modelMask(*noBackgroundImage);
  if (difference.overBackground) mask = fidelity::invertMask(mask);

  const VkExtent2D extent{reference->width, reference->height};
  const renderer::RenderSettings viewerSettings = fidelity::referenceSettings(*view, shared::kTonemapNone);
  renderer::RenderSettings ownSettings = viewerSettings;
  ownSettings.sampleViewerBackground = !difference.ownBackground;
  const upload::UploadOptions ownUpload{.sampleViewerFiltering = !difference.ownFiltering};
  auto viewerRenderer = fidelity::ModelRenderer::create(*suite.context, view->model, *suite.environment, extent);
  ASSERT_TRUE(viewerRenderer.ok()) << viewerRenderer.error().message;
  auto ownRenderer =
      fidelity::ModelRenderer::create(*suite.context, view->model, *suite.environment, extent, ownUpload);
  ASSERT_TRUE(ownRenderer.ok()) << ownRenderer.error().message;
  const output::ReadbackImage viewerConvention = (*viewerRenderer)->render(view->camera, viewerSettings);
  const output::ReadbackImage own = (*ownRenderer)->render(view->camera, ownSettings);

  const fidelity::LinearImage linearReference = fidelity::decodeGamma(*reference);
  const double ownPsnr = fidelity::compareLinear(fidelity::decodeGamma(own), linearReference, mask).psnr;
  const double viewerPsnr = fidelity::compareLinear(fidelity::decodeGamma(viewerConvention), linearReference, mask).psnr;
  std::printf("[fidelity] %s on %s: Salamander's default %.2f dB, the viewer's convention %.2f dB\n", difference.name,
              difference.model, ownPsnr, viewerPsnr);
  EXPECT_GT(viewerPsnr, ownPsnr + 1.0) << "the option does not move the image towards the viewer's";

  const output::ReadbackImage panels = fidelity::sideBySide(
      {fidelity::halfSize(*reference), fidelity::halfSize(own), fidelity::halfSize(viewerConvention)}, 4);
  for (const std::filesystem::path& directory : {outputDirectory() / "fidelity", docsDirectory()}) {
    if (directory.empty()) continue;
    std::filesystem::create_directories(directory);
    writeImage(directory / (std::string("difference_") + difference.name + ".png"), panels);
  }
}

INSTANTIATE_TEST_SUITE_P(Fidelity, FidelityDifferences,
                         ::testing::Values(DeliberateDifference{.name = "filtering",
                                                                .model = "NormalTangentTest",
                                                                .overBackground = false,
                                                                .ownFiltering = true},
                                           DeliberateDifference{.name = "background",
                                                                .model = "NormalTangentTest",
                                                                .overBackground = true,
                                                                .ownBackground = true}),
                         [](const ::testing::TestParamInfo<DeliberateDifference>& parameter) {
                           return std::string(parameter.param.name);
                         });

// Node-animated models (issue 14) posed with --animation all --time T against the project's Sample Viewer
// references (tests/fidelity/animation_references.h): the same conditions and bar as the still models, tone
// mapping none, over the model's pixels (the references have no background).
class AnimationFidelityTest : public ::testing::TestWithParam<fidelity::AnimationReference> {};

TEST_P(AnimationFidelityTest, MatchesTheSampleViewerAtThisTime) {
  FIDELITY_REQUIRE_SUITE(suite);
  const fidelity::AnimationReference& reference = GetParam();
  const std::filesystem::path folder = std::filesystem::path(SALAMANDER_SOURCE_DIR) / "tests" / "reference" / "animation";
  auto view = fidelity::readAnimationReference(folder, sharedDirectory(), reference);
  ASSERT_TRUE(view.ok()) << view.error().message;
  SKIP_WITHOUT_ASSET(view->model);
  auto image = output::readPng(view->image);
  ASSERT_TRUE(image.ok()) << image.error().message;
  const std::vector<bool> mask = fidelity::modelMask(*image);

  auto renderer = fidelity::ModelRenderer::create(*suite.context, view->model, *suite.environment,
                                                  {image->width, image->height}, {.sampleViewerFiltering = true},
                                                  reference.time);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  const output::ReadbackImage ours = (*renderer)->render(view->camera, fidelity::referenceSettings(*view, shared::kTonemapNone));
  const fidelity::ImageMetrics metrics =
      fidelity::compareLinear(fidelity::decodeGamma(ours), fidelity::decodeGamma(*image), mask);
  std::printf("[fidelity] %s at %.3f s: PSNR %.2f dB over %zu model pixels (MAE %.4f)\n", reference.model.c_str(),
              reference.time, metrics.psnr, metrics.pixels, metrics.meanAbsoluteError);
  writeImage(outputDirectory() / "fidelity" / "animation" / (reference.stem + ".png"), strip(*image, ours, mask));

  ASSERT_GT(metrics.pixels, 0u) << "the reference mask is empty";
  EXPECT_GE(metrics.psnr, fidelity::kPassPsnr)
      << reference.model << " at " << reference.time << " s: MAE " << metrics.meanAbsoluteError << ", worst 1% "
      << metrics.worstPercentError << "; reproduce with: salamander " << view->model.string()
      << " --headless --size " << image->width << "x" << image->height
      << " --env venice_sunset_1k.hdr --tonemap none --sample-viewer --time " << reference.time << " --camera \""
      << fidelity::cameraArgument(view->camera) << "\"";
}

INSTANTIATE_TEST_SUITE_P(Fidelity, AnimationFidelityTest, ::testing::ValuesIn(fidelity::animationReferences()),
                         [](const ::testing::TestParamInfo<fidelity::AnimationReference>& parameter) {
                           return parameter.param.stem;
                         });

// The KHR_materials_* models (issue 15) against the project's Sample Viewer references
// (tests/fidelity/material_references.h): the same conditions and bar, tone mapping none and Khronos PBR
// Neutral, over the model's pixels (the references have no background).
class MaterialFidelityTest : public ::testing::TestWithParam<fidelity::MaterialReference> {};

TEST_P(MaterialFidelityTest, MatchesTheSampleViewer) {
  FIDELITY_REQUIRE_SUITE(suite);
  const fidelity::MaterialReference& reference = GetParam();
  const std::filesystem::path folder =
      std::filesystem::path(SALAMANDER_SOURCE_DIR) / "tests" / "reference" / "materials";
  const fidelity::ImageMetrics* metricsOf[2] = {};
  fidelity::ImageMetrics metrics[2];
  const ReferenceKind kinds[2] = {ReferenceKind::None, ReferenceKind::PbrNeutral};
  const std::uint32_t tonemappers[2] = {shared::kTonemapNone, shared::kTonemapKhronosPbrNeutral};
  std::vector<bool> mask;
  for (int kind = 0; kind < 2; ++kind) {
    auto view = fidelity::readMaterialReference(folder, sharedDirectory(), reference, kinds[kind]);
    ASSERT_TRUE(view.ok()) << view.error().message;
    SKIP_WITHOUT_ASSET(view->model);
    auto image = output::readPng(view->image);
    ASSERT_TRUE(image.ok()) << image.error().message;
    if (kind == 0) mask = fidelity::modelMask(*image);  // tone mapping none, background off: the model's pixels
    auto renderer = fidelity::ModelRenderer::create(*suite.context, view->model, *suite.environment,
                                                    {image->width, image->height}, {.sampleViewerFiltering = true},
                                                    std::nullopt, reference.variant);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    renderer::RenderSettings settings = fidelity::referenceSettings(*view, tonemappers[kind]);
    settings.background = !reference.blackBackground;
    const output::ReadbackImage ours = (*renderer)->render(view->camera, settings);
    metrics[kind] = fidelity::compareLinear(fidelity::decodeGamma(ours), fidelity::decodeGamma(*image), mask);
    metricsOf[kind] = &metrics[kind];
    const std::string stem = reference.model + fidelity::projectReferenceSuffix(kinds[kind]);
    writeImage(outputDirectory() / "fidelity" / "materials" / (stem + ".png"), strip(*image, ours, mask));
    ASSERT_GT(metrics[kind].pixels, 0u) << "the reference mask is empty";
    EXPECT_GE(metrics[kind].psnr, fidelity::kPassPsnr)
        << stem << ": MAE " << metrics[kind].meanAbsoluteError << ", worst 1% " << metrics[kind].worstPercentError
        << "; reproduce with: salamander " << view->model.string()
        << " --headless --size " << image->width << "x" << image->height
        << " --env venice_sunset_1k.hdr --sample-viewer"
        << (reference.variant.empty() ? std::string{} : " --variant \"" + reference.variant + "\"") << " --camera \""
        << fidelity::cameraArgument(view->camera) << "\"";
  }
  std::printf("[fidelity] %s: PSNR %.2f dB (tone mapping none), %.2f dB (Khronos PBR Neutral) over %zu pixels\n",
              reference.model.c_str(), metricsOf[0]->psnr, metricsOf[1]->psnr, metricsOf[0]->pixels);
}

INSTANTIATE_TEST_SUITE_P(Fidelity, MaterialFidelityTest, ::testing::ValuesIn(fidelity::materialReferences()),
                         [](const ::testing::TestParamInfo<fidelity::MaterialReference>& parameter) {
                           return parameter.param.model;
                         });

INSTANTIATE_TEST_SUITE_P(Fidelity, FidelityTest, ::testing::ValuesIn(fidelity::referenceModelNames()),
                         [](const ::testing::TestParamInfo<std::string>& parameter) { return parameter.param; });

}  // namespace
}  // namespace salamander::test
