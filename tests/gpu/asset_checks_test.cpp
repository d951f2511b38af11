// Pixel checks where a model's README states what correct looks like, rendered on lavapipe with
// validation on. Each check samples the render at positions projected from the model's own geometry, and
// where a failure mode is easy to produce (a flipped UV axis, a transposed rotation, a flipped green
// channel, ignored tangent handedness) the same check is run on the broken input and must fail, so that a
// passing check means something. Renders go to <build>/test-output/check_*.png.
//   TextureCoordinateTest  UV (0,0) is the image's top-left: albedo matches the texture, not its flips.
//   OrientationTest        every arrow points at (hides) its target; colours sit where the screenshot has them.
//   AlphaBlendModeTest     OPAQUE ignores alpha, MASK cuts at 0.25 / default 0.5 / 0.75, BLEND mixes by alpha.
//   NormalTangent*         normal-mapped cells shade like the real geometry next to them.
// (EmissiveStrengthTest, TextureLinearInterpolationTest and vertex colours: asset_render_test.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <vector>
#include <optional>
#include <string>

#include "output/image_file.h"
#include "renderer/camera.h"
#include "scene/gltf_loader.h"
#include "scene/hdr_image.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"
#include "support/test_paths.h"

namespace salamander::test {
namespace {

using output::ReadbackImage;

renderer::RenderSettings viewSettings(std::uint32_t view) {
  renderer::RenderSettings settings = linearSettings();
  settings.debugView = view;
  return settings;
}

renderer::CameraState lookAt(glm::vec3 eye, glm::vec3 target, float yfovDegrees) {
  renderer::CameraState camera;
  camera.eye = eye;
  camera.target = target;
  camera.yfov = glm::radians(yfovDegrees);
  camera.znear = 0.05f;
  return camera;
}

// The pixel (x right, y down, continuous) that `world` projects to.
glm::vec2 toPixel(const renderer::CameraState& camera, VkExtent2D extent, glm::vec3 world) {
  const float aspect = static_cast<float>(extent.width) / static_cast<float>(extent.height);
  const glm::vec4 clip = camera.projection(aspect) * camera.view() * glm::vec4(world, 1.0f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;  // Vulkan: y points down already
  return {(ndc.x * 0.5f + 0.5f) * extent.width, (ndc.y * 0.5f + 0.5f) * extent.height};
}

glm::vec3 sample(const ReadbackImage& image, glm::vec2 pixel) {
  const auto x = static_cast<std::uint32_t>(std::clamp(pixel.x, 0.0f, image.width - 1.0f));
  const auto y = static_cast<std::uint32_t>(std::clamp(pixel.y, 0.0f, image.height - 1.0f));
  return pixelLinear(image, x, y);
}

float meanAbsolute(glm::vec3 difference) {
  return (std::abs(difference.r) + std::abs(difference.g) + std::abs(difference.b)) / 3.0f;
}

// The scene without the instances whose node name satisfies `drop`.
scene::CpuScene withoutNodes(const scene::CpuScene& scene, const std::function<bool(const std::string&)>& drop) {
  scene::CpuScene copy = scene;
  std::erase_if(copy.instances, [&](const scene::MeshInstance& instance) {
    return drop(scene.nodes.at(static_cast<std::size_t>(instance.node)).name);
  });
  return copy;
}

const scene::MeshInstance* instanceOf(const scene::CpuScene& scene, const std::string& nodeName) {
  for (const scene::MeshInstance& instance : scene.instances) {
    if (scene.nodes.at(static_cast<std::size_t>(instance.node)).name == nodeName) return &instance;
  }
  return nullptr;
}

class AssetChecksTest : public GpuTest {
 protected:
  std::optional<scene::CpuScene> load(const std::filesystem::path& path) {
    auto loaded = scene::loadGltf(path);
    EXPECT_TRUE(loaded.ok()) << loaded.error().message;
    if (!loaded) return std::nullopt;
    return std::move(loaded).value();
  }
  TestRender prepare(const scene::CpuScene& scene, VkExtent2D extent) {
    return prepareRender(context(), scene, testSky(),
                         extent);
  }
  // One render of `scene` (uploaded just for it).
  ReadbackImage renderOnce(const scene::CpuScene& scene, VkExtent2D extent, const renderer::CameraState& camera,
                           const renderer::RenderSettings& settings, const std::string& name) {
    TestRender render = prepare(scene, extent);
    EXPECT_TRUE(render.session);
    if (!render.session) return {};
    ReadbackImage image = render.session->render(1, camera, settings);
    saveForInspection(image, "check_" + name);
    return image;
  }
};

// --- TextureCoordinateTest: each quad's albedo must be its factor times the texture at the quad's own
// UVs, read with (0,0) at the image's top-left. The template is nearly symmetric (checker corners and
// crosses everywhere); the labels are not, so a V (or U) flip shows up as a much larger error.
TEST_F(AssetChecksTest, TextureCoordinateOriginIsTheImageTopLeft) {
  const auto path = assetPath("TextureCoordinateTest/glTF/TextureCoordinateTest.gltf");
  SKIP_WITHOUT_ASSET(path);
  auto scene = load(path);
  ASSERT_TRUE(scene);
  const VkExtent2D extent{320, 320};
  const renderer::CameraState camera = lookAt({0.0f, 0.0f, 3.2f}, {0.0f, 0.0f, 0.0f}, 45.0f);
  const ReadbackImage albedo = renderOnce(*scene, extent, camera, viewSettings(shared::kViewAlbedo), "uv_albedo");
  ASSERT_EQ(albedo.width, extent.width);

  for (const char* nodeName : {"TopLeftObj", "TopRightObj", "BottomLeftObj", "BottomRightObj"}) {
    SCOPED_TRACE(nodeName);
    const scene::MeshInstance* instance = instanceOf(*scene, nodeName);
    ASSERT_NE(instance, nullptr);
    const scene::Primitive& primitive = scene->meshes.at(static_cast<std::size_t>(instance->mesh)).primitives.at(0);
    const scene::Material& material = scene->materials.at(static_cast<std::size_t>(primitive.material));
    const scene::Texture& texture = scene->textures.at(static_cast<std::size_t>(material.baseColor.texture));
    const scene::Image& image = scene->images.at(static_cast<std::size_t>(texture.image));
    // The texture as the shader sees it: sRGB-decoded, averaged over about one pixel's footprint.
    auto expected = [&](glm::vec2 uv) {
      glm::vec3 sum(0.0f);
      const int centerX = static_cast<int>(uv.x * image.width);
      const int centerY = static_cast<int>(uv.y * image.height);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const auto x = static_cast<std::size_t>(std::clamp(centerX + dx, 0, static_cast<int>(image.width) - 1));
          const auto y = static_cast<std::size_t>(std::clamp(centerY + dy, 0, static_cast<int>(image.height) - 1));
          const std::uint8_t* texel = &image.rgba8[(y * image.width + x) * 4];
          sum += glm::vec3(output::srgbToLinear(texel[0] / 255.0f), output::srgbToLinear(texel[1] / 255.0f),
                           output::srgbToLinear(texel[2] / 255.0f));
        }
      }
      return glm::vec3(material.baseColorFactor) * sum / 9.0f;
    };
    // Sample the quad's two triangles at barycentric grid points. Where the texture as glTF reads it and a
    // flipped reading differ (the labels, mostly), the render must be closer to the glTF reading.
    std::size_t samples = 0;
    double error = 0.0;
    std::size_t decided[2] = {0, 0};  // V flip, U flip: samples where the two readings differ
    std::size_t won[2] = {0, 0};      // ... and the render is closer to the glTF reading
    for (std::uint32_t triangle = 0; triangle < primitive.indexCount / 3; ++triangle) {
      const std::uint32_t* corners = &scene->indices[primitive.firstIndex + triangle * 3];
      const scene::Vertex* vertex[3];
      for (int corner = 0; corner < 3; ++corner) vertex[corner] = &scene->vertices[primitive.vertexOffset + corners[corner]];
      constexpr int kSteps = 60;
      for (int a = 1; a < kSteps; ++a) {
        for (int b = 1; a + b < kSteps; ++b) {
          const float wa = static_cast<float>(a) / kSteps;
          const float wb = static_cast<float>(b) / kSteps;
          const float wc = 1.0f - wa - wb;
          const glm::vec3 local = vertex[0]->position * wa + vertex[1]->position * wb + vertex[2]->position * wc;
          const glm::vec2 uv = glm::vec2(vertex[0]->uv0x, vertex[0]->uv0y) * wa +
                               glm::vec2(vertex[1]->uv0x, vertex[1]->uv0y) * wb +
                               glm::vec2(vertex[2]->uv0x, vertex[2]->uv0y) * wc;
          const glm::vec3 actual = sample(albedo, toPixel(camera, extent, glm::vec3(instance->world * glm::vec4(local, 1.0f))));
          const glm::vec3 correct = expected(uv);
          error += meanAbsolute(actual - correct);
          ++samples;
          const glm::vec3 flips[2] = {expected({uv.x, 1.0f - uv.y}), expected({1.0f - uv.x, uv.y})};
          for (int flip = 0; flip < 2; ++flip) {
            if (meanAbsolute(flips[flip] - correct) < 0.15f) continue;
            ++decided[flip];
            won[flip] += meanAbsolute(actual - correct) < meanAbsolute(actual - flips[flip]) ? 1 : 0;
          }
        }
      }
    }
    ASSERT_GT(samples, 1000u);
    error /= static_cast<double>(samples);
    std::printf("%s: mean error %.4f; closer to the glTF reading than to a V flip at %zu of %zu, a U flip %zu of %zu\n",
                nodeName, error, won[0], decided[0], won[1], decided[1]);
    EXPECT_LT(error, 0.03) << "the albedo does not match the texture at the quad's UVs";
    for (int flip = 0; flip < 2; ++flip) {
      ASSERT_GT(decided[flip], 20u) << "too few samples tell the readings apart";
      EXPECT_GT(won[flip], decided[flip] * 8 / 10) << (flip == 0 ? "V" : "U") << " looks flipped";
    }
  }
}

// --- OrientationTest

// Centroids (in [0,1]^2 of the image) of the pixels of each arrow colour; nothing where a colour is absent.
struct ColourCentroids {
  std::optional<glm::vec2> red, green, blue;
};

ColourCentroids colourCentroids(const ReadbackImage& image, bool fromSrgb) {
  glm::dvec2 sums[3]{};
  std::size_t counts[3]{};
  for (std::uint32_t y = 0; y < image.height; ++y) {
    for (std::uint32_t x = 0; x < image.width; ++x) {
      const glm::vec3 color = fromSrgb ? pixelFromSrgb(image, x, y) : pixelLinear(image, x, y);
      const float peak = std::max({color.r, color.g, color.b});
      if (peak < 0.03f) continue;
      for (int channel = 0; channel < 3; ++channel) {
        // A pure arrow colour: its channel over three times each other one.
        const float other = std::max(color[(channel + 1) % 3], color[(channel + 2) % 3]);
        if (color[channel] == peak && color[channel] > 3.0f * other) {
          sums[channel] += glm::dvec2(x + 0.5, y + 0.5);
          ++counts[channel];
        }
      }
    }
  }
  ColourCentroids result;
  std::optional<glm::vec2>* outputs[3] = {&result.red, &result.green, &result.blue};
  const std::size_t minimum = image.width * image.height / 400;  // ignore stray reflections
  for (int channel = 0; channel < 3; ++channel) {
    if (counts[channel] < minimum) continue;
    const glm::dvec2 mean = sums[channel] / static_cast<double>(counts[channel]);
    *outputs[channel] = glm::vec2(mean.x / image.width, mean.y / image.height);
  }
  return result;
}

// Per arrow colour: how far (pixels) the centre of the colour's target lies off the line of the arrow of
// that colour (the principal axis of its pixels). `targets` and `cube` are renders of the targets on the cube and of the bare cube
// (their difference is the targets' footprint), `arrows` of the arrows without targets. Colours whose
// target is (nearly) out of view are left out.
std::vector<double> targetDistancesToArrows(const ReadbackImage& targets, const ReadbackImage& cube,
                                            const ReadbackImage& arrows, const std::vector<glm::vec3>& colours) {
  const auto matches = [](glm::vec3 pixel, glm::vec3 colour) { return meanAbsolute(pixel - colour) < 0.08f; };
  std::vector<double> distances;
  for (const glm::vec3& colour : colours) {
    glm::dvec2 sum(0.0);
    std::size_t count = 0;
    std::vector<glm::dvec2> arrowPixels;
    for (std::uint32_t y = 0; y < targets.height; ++y) {
      for (std::uint32_t x = 0; x < targets.width; ++x) {
        const glm::dvec2 centre(x + 0.5, y + 0.5);
        const glm::vec3 target = pixelLinear(targets, x, y);
        if (matches(target, colour) && meanAbsolute(target - pixelLinear(cube, x, y)) > 0.02f) {
          sum += centre;
          ++count;
        }
        if (matches(pixelLinear(arrows, x, y), colour)) arrowPixels.push_back(centre);
      }
    }
    if (count < 20 || arrowPixels.size() < 20) continue;
    // The arrow's axis on screen: the principal direction of its pixels through their centre.
    glm::dvec2 arrowCentre(0.0);
    for (const glm::dvec2& pixel : arrowPixels) arrowCentre += pixel;
    arrowCentre /= static_cast<double>(arrowPixels.size());
    double xx = 0.0, xy = 0.0, yy = 0.0;
    for (const glm::dvec2& pixel : arrowPixels) {
      const glm::dvec2 offset = pixel - arrowCentre;
      xx += offset.x * offset.x;
      xy += offset.x * offset.y;
      yy += offset.y * offset.y;
    }
    const double angle = 0.5 * std::atan2(2.0 * xy, xx - yy);
    const glm::dvec2 axis(std::cos(angle), std::sin(angle));
    const glm::dvec2 toTarget = sum / static_cast<double>(count) - arrowCentre;
    const double offAxis = std::abs(toTarget.x * axis.y - toTarget.y * axis.x);  // off the axis line
    distances.push_back(offAxis);
  }
  return distances;
}

// The README: "if each colored arrow points directly at a target of the same color, the test passes". The
// targets are baked in world space; with the node rotations right each arrow's tip pokes into its target,
// with rotations transposed (the README's OrientationTestFail.png) the targets stand beside the arrows.
TEST_F(AssetChecksTest, OrientationArrowsPointAtTheirTargetsAndMatchTheScreenshot) {
  const auto path = assetPath("OrientationTest/glTF/OrientationTest.gltf");
  const auto screenshotPath = assetPath("OrientationTest/screenshot/screenshot.png");
  SKIP_WITHOUT_ASSET(path);
  SKIP_WITHOUT_ASSET(screenshotPath);
  auto scene = load(path);
  ASSERT_TRUE(scene);
  const auto startsWith = [](const std::string& prefix) {
    return [prefix](const std::string& name) { return name.rfind(prefix, 0) == 0; };
  };
  std::vector<glm::vec3> arrowColours;
  for (const scene::Material& material : scene->materials) {
    if (material.name.rfind("Mat", 0) == 0) arrowColours.emplace_back(material.baseColorFactor);
  }
  ASSERT_EQ(arrowColours.size(), 6u);
  // The failure the README shows: every arrow's rotation transposed (rotated the other way).
  scene::CpuScene transposed = *scene;
  for (scene::MeshInstance& instance : transposed.instances) {
    if (scene->nodes.at(static_cast<std::size_t>(instance.node)).name.rfind("Arrow", 0) != 0) continue;
    const glm::vec3 translation(instance.world[3]);
    glm::mat4 rotation = glm::transpose(glm::mat4(glm::mat3(instance.world)));
    rotation[3] = glm::vec4(translation, 1.0f);
    instance.world = rotation;
  }
  const scene::CpuScene targetsOnCube = withoutNodes(*scene, startsWith("Arrow"));
  const scene::CpuScene bareCube = withoutNodes(targetsOnCube, startsWith("Target"));

  const VkExtent2D extent{320, 320};
  const float distance = scene->bounds.radius() / std::sin(glm::radians(22.5f));
  // Two opposite corner views see all six faces.
  const glm::vec3 corner = glm::normalize(glm::vec3(1.0f, 0.75f, 1.25f));
  const renderer::CameraState front = lookAt(scene->bounds.center() + corner * distance, scene->bounds.center(), 45.0f);
  const renderer::CameraState back = lookAt(scene->bounds.center() - corner * distance, scene->bounds.center(), 45.0f);
  const renderer::RenderSettings albedo = viewSettings(shared::kViewAlbedo);
  std::size_t arrowsSeen = 0;
  for (const auto& [cornerCamera, view] : {std::pair{front, "front"}, std::pair{back, "back"}}) {
    SCOPED_TRACE(view);
    const renderer::CameraState camera = cornerCamera;  // a structured binding cannot be captured (clang 14)
    const std::string suffix = std::string("_") + view;
    const ReadbackImage targets = renderOnce(targetsOnCube, extent, camera, albedo, "orientation_targets" + suffix);
    const ReadbackImage cube = renderOnce(bareCube, extent, camera, albedo, "orientation_cube" + suffix);
    const auto distances = [&](const scene::CpuScene& withArrows, const std::string& name) {
      const ReadbackImage arrows =
          renderOnce(withoutNodes(withArrows, startsWith("Target")), extent, camera, albedo, name + suffix);
      return targetDistancesToArrows(targets, cube, arrows, arrowColours);
    };
    const std::vector<double> correct = distances(*scene, "orientation_arrows");
    const std::vector<double> broken = distances(transposed, "orientation_transposed_arrows");
    ASSERT_EQ(correct.size(), 3u) << "each corner view shows three arrows with their targets";
    ASSERT_EQ(broken.size(), correct.size());
    for (std::size_t arrow = 0; arrow < correct.size(); ++arrow) {
      std::printf("%s arrow %zu: target centre %.1f px off the arrow's line (transposed rotations: %.1f px)\n", view,
                  arrow, correct[arrow], broken[arrow]);
      EXPECT_LT(correct[arrow], 2.5) << "an arrow does not point at its target";
      EXPECT_GT(broken[arrow], correct[arrow] + 3.0) << "the check cannot see transposed rotations";
    }
    arrowsSeen += correct.size();
  }
  EXPECT_EQ(arrowsSeen, 6u);

// Against the screenshot (from the +X+Y+Z corner): the red (X), green (Y) and blue (Z) arrows sit in
  // the same parts of the image, on the right, top and left faces.
  auto screenshot = output::readPng(screenshotPath);
  ASSERT_TRUE(screenshot.ok()) << screenshot.error().message;
  const ColourCentroids expected = colourCentroids(*screenshot, true);
  const ReadbackImage lit = renderOnce(*scene, extent, front, linearSettings(), "orientation_lit");
  const ColourCentroids actual = colourCentroids(lit, false);
  const std::pair<std::optional<glm::vec2>, std::optional<glm::vec2>> pairs[] = {
      {expected.red, actual.red}, {expected.green, actual.green}, {expected.blue, actual.blue}};
  const char* names[] = {"red", "green", "blue"};
  for (int colour = 0; colour < 3; ++colour) {
    SCOPED_TRACE(names[colour]);
    ASSERT_TRUE(pairs[colour].first) << "not found in the screenshot";
    ASSERT_TRUE(pairs[colour].second) << "not found in the render";
    std::printf("%s arrow: screenshot (%.2f, %.2f), render (%.2f, %.2f)\n", names[colour], pairs[colour].first->x,
                pairs[colour].first->y, pairs[colour].second->x, pairs[colour].second->y);
    EXPECT_LT(glm::distance(*pairs[colour].first, *pairs[colour].second), 0.1f);
  }
}

// --- AlphaBlendModeTest. Five panels share one texture: a black frame around an alpha ramp (0 at the
// top, 1 at the bottom) of blue/yellow stripes. Three albedo renders, compared row by row inside the
// frame: the model (M), the model without the panels (N, the wall behind) and the model with every
// material OPAQUE (O). A MASK panel must equal N where alpha < cutoff and differ where alpha > cutoff; OPAQUE must
// differ everywhere; BLEND must lie between, at |M - N| / |O - N| = alpha (blending "over").
TEST_F(AssetChecksTest, AlphaModesCutOffAndBlendAsTheReadmeSays) {
  const auto path = assetPath("AlphaBlendModeTest/glTF/AlphaBlendModeTest.gltf");
  SKIP_WITHOUT_ASSET(path);
  auto scene = load(path);
  ASSERT_TRUE(scene);
  const auto isPanel = [](const std::string& name) { return name.rfind("Test", 0) == 0; };
  scene::CpuScene allOpaque = *scene;
  for (scene::Material& material : allOpaque.materials) material.alphaMode = scene::AlphaMode::Opaque;
  const VkExtent2D extent{480, 160};
  const renderer::CameraState camera = lookAt({0.0f, 1.05f, 8.5f}, {0.0f, 1.05f, 0.0f}, 30.0f);
  const renderer::RenderSettings albedo = viewSettings(shared::kViewAlbedo);
  const ReadbackImage model = renderOnce(*scene, extent, camera, albedo, "alpha_modes");
  const ReadbackImage wall = renderOnce(withoutNodes(*scene, isPanel), extent, camera, albedo, "alpha_modes_no_panels");
  const ReadbackImage opaque = renderOnce(allOpaque, extent, camera, albedo, "alpha_modes_all_opaque");
  ASSERT_EQ(model.width, extent.width);
  ASSERT_EQ(wall.width, extent.width);
  ASSERT_EQ(opaque.width, extent.width);

  // The panel quad maps v 0.05 (top, y 1.97) to 0.985 (bottom, y 0.10); u 0.125..0.675 across x -0.55..0.55.
  const scene::MeshInstance* reference = instanceOf(*scene, "TestOpaque");
  ASSERT_NE(reference, nullptr);
  const scene::Primitive& quad = scene->meshes.at(static_cast<std::size_t>(reference->mesh)).primitives.at(0);
  const scene::Material& panelMaterial = scene->materials.at(static_cast<std::size_t>(quad.material));
  const scene::Image& labels = scene->images.at(static_cast<std::size_t>(
      scene->textures.at(static_cast<std::size_t>(panelMaterial.baseColor.texture)).image));
  const float uCenter = 0.45f;  // inside the ramp, left of the check marks
  auto alphaAt = [&](float v) {
    const auto x = static_cast<std::size_t>(uCenter * labels.width);
    const auto y = static_cast<std::size_t>(std::clamp(v, 0.0f, 0.999f) * labels.height);
    return labels.rgba8[(y * labels.width + x) * 4 + 3] / 255.0f;
  };
  auto worldY = [](float v) { return 1.97f - (v - 0.05f) / 0.935f * 1.87f; };

  struct Panel {
    const char* node;
    std::optional<float> cutoff;  // MASK
    bool blend = false;
  };
  const Panel panels[] = {{"TestOpaque"}, {"TestBlend", std::nullopt, true}, {"TestCutoff25", 0.25f},
                          {"TestCutoffDefault", 0.5f}, {"TestCutoff75", 0.75f}};
  for (const Panel& panel : panels) {
    SCOPED_TRACE(panel.node);
    const scene::MeshInstance* instance = instanceOf(*scene, panel.node);
    ASSERT_NE(instance, nullptr);
    const float centerX = instance->world[3].x;
    const scene::Material& material = scene->materials.at(static_cast<std::size_t>(
        scene->meshes.at(static_cast<std::size_t>(instance->mesh)).primitives.at(0).material));
    if (panel.cutoff) {
      EXPECT_EQ(material.alphaMode, scene::AlphaMode::Mask);
      EXPECT_FLOAT_EQ(material.alphaCutoff, *panel.cutoff) << "the default cutoff is 0.5";
    }
    std::size_t rowsChecked = 0;
    // Rows from 12% to 88% down the ramp (texels 114..906 of 1024), away from the frame's mip blur.
    for (float t = 0.12f; t <= 0.88f; t += 0.02f) {
      const float v = (114.0f + t * (906.0f - 114.0f)) / 1024.0f;
      const float alpha = alphaAt(v);
      const float row = toPixel(camera, extent, {centerX, worldY(v), 0.0f}).y;
      // The ramp spans x -0.25..0.5 around the panel's centre (u 0.27..0.65), the labels left of it;
      // keep a few pixels off its black frame, which minification blurs into the ramp.
      const float left = toPixel(camera, extent, {centerX - 0.15f, 0.0f, 0.0f}).x;
      const float right = toPixel(camera, extent, {centerX + 0.35f, 0.0f, 0.0f}).x;
      double toWall = 0.0;
      double opaqueToWall = 0.0;
      for (float x = left; x <= right; x += 1.0f) {
        const glm::vec3 behind = sample(wall, {x, row});
        toWall += meanAbsolute(sample(model, {x, row}) - behind);

        opaqueToWall += meanAbsolute(sample(opaque, {x, row}) - behind);
      }
      const double columns = std::floor(right - left) + 1.0;
      toWall /= columns;
      opaqueToWall /= columns;
      SCOPED_TRACE(::testing::Message() << "alpha " << alpha);
      ASSERT_GT(opaqueToWall, 0.05) << "the panel's stripes do not stand out from the wall behind";
      if (panel.blend) {
        EXPECT_NEAR(toWall / opaqueToWall, alpha, 0.12) << "BLEND is not 'over' by the texture's alpha";
      } else if (!panel.cutoff) {
        EXPECT_GT(toWall, 0.8 * opaqueToWall) << "OPAQUE must ignore alpha";
      } else if (alpha < *panel.cutoff - 0.04f) {
        EXPECT_LT(toWall, 0.01) << "MASK shows texels below the cutoff";
      } else if (alpha > *panel.cutoff + 0.04f) {
        EXPECT_GT(toWall, 0.8 * opaqueToWall) << "MASK hides texels above the cutoff";
      }
      ++rowsChecked;
    }
    EXPECT_GE(rowsChecked, 30u);
  }
}

// --- NormalTangentTest / NormalTangentMirrorTest: rows of cells, each row one real hemisphere (left)
// next to flat quads whose normal map bakes the same hemisphere under different UV orientations (rotated;
// in the Mirror test also V- and U-mirrored with supplied tangents). Correct tangents make every
// normal-mapped cell shade like its real neighbour (the README's criterion; the failure screenshots show
// mapped cells lit from another side). Checked in the world-normal view, and with a sun from a known side
// (IBL off): the bright side of each bump must be the sun's side, real and mapped alike.
struct CellLayout {
  float realX;
  std::vector<float> mappedX;
};

struct TangentModel {
  const char* path;
  std::vector<CellLayout> columns;  // rows at y = -0.8, -0.4, 0, 0.4, 0.8
};

// Pixel centre of the bump near `nominal`: the centroid of tilted normals (flat cell areas face +Z).
glm::vec2 bumpCenter(const ReadbackImage& normals, glm::vec2 nominal, float radiusPixels) {
  glm::dvec2 sum(0.0);
  std::size_t count = 0;
  const int reach = static_cast<int>(radiusPixels * 1.4f);
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const glm::vec2 pixel = nominal + glm::vec2(dx, dy);
      const glm::vec3 normal = sample(normals, pixel) * 2.0f - 1.0f;
      if (normal.z < 0.985f && normal.z > 0.2f) {
        sum += glm::dvec2(pixel);
        ++count;
      }
    }
  }
  return count < 8 ? nominal : glm::vec2(sum / static_cast<double>(count));
}

struct TangentVerdict {
  std::size_t matching = 0;  // mapped cells whose normals match the real cell's within 25 degrees
  std::size_t litCorrectly = 0;  // cells (real and mapped) bright on the sun's side, both sun directions
  std::size_t mappedCells = 0;
  std::size_t cells = 0;
};

TangentVerdict judgeTangents(const TangentModel& model, const ReadbackImage& normals, const ReadbackImage& sideLit,
                             const ReadbackImage& topLit, const renderer::CameraState& camera, VkExtent2D extent) {
  TangentVerdict verdict;
  const float pixelsPerUnit = toPixel(camera, extent, {1.0f, 0.0f, 0.0f}).x - toPixel(camera, extent, {0.0f, 0.0f, 0.0f}).x;
  const float radius = 0.055f * pixelsPerUnit;  // about half way out on a bump of radius 0.1
  auto luminance = [](glm::vec3 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; };
  auto litFromTheSunsSides = [&](glm::vec2 center) {
    const bool side = luminance(sample(sideLit, center + glm::vec2(radius, 0.0f))) >
                      luminance(sample(sideLit, center - glm::vec2(radius, 0.0f)));
    const bool top = luminance(sample(topLit, center - glm::vec2(0.0f, radius))) >
                     luminance(sample(topLit, center + glm::vec2(0.0f, radius)));
    return side && top;
  };
  for (float rowY : {-0.8f, -0.4f, 0.0f, 0.4f, 0.8f}) {
    for (const CellLayout& column : model.columns) {
      const glm::vec2 real = bumpCenter(normals, toPixel(camera, extent, {column.realX, rowY, 0.0f}), 0.1f * pixelsPerUnit);
      ++verdict.cells;
      verdict.litCorrectly += litFromTheSunsSides(real) ? 1 : 0;
      for (const float mappedX : column.mappedX) {
        const glm::vec2 mapped = bumpCenter(normals, toPixel(camera, extent, {mappedX, rowY, 0.0f}), 0.1f * pixelsPerUnit);
        // The direction each normal leans (its image-plane part) is what decides which side of a bump
        // is lit; compare it around the bump. A flipped Y turns it by 180 degrees above and below the
        // centre and 90 on the diagonals: 90 on average.
        float meanTurn = 0.0f;
        for (int direction = 0; direction < 8; ++direction) {
          const float angle = glm::radians(45.0f * direction);
          const glm::vec2 offset = radius * glm::vec2(std::cos(angle), std::sin(angle));
          const glm::vec3 a = sample(normals, real + offset) * 2.0f - 1.0f;
          const glm::vec3 b = sample(normals, mapped + offset) * 2.0f - 1.0f;
          float turn = std::abs(std::atan2(a.y, a.x) - std::atan2(b.y, b.x));
          if (turn > 3.14159265f) turn = 2.0f * 3.14159265f - turn;
          meanTurn += glm::degrees(turn) / 8.0f;
        }
        if (std::getenv("SALAMANDER_DEBUG_TANGENT")) std::printf("row %.1f real %.3f mapped %.3f mean turn %.1f deg\n", rowY, column.realX, mappedX, meanTurn);
        ++verdict.mappedCells;
        ++verdict.cells;
        verdict.matching += meanTurn < 30.0f ? 1 : 0;
        verdict.litCorrectly += litFromTheSunsSides(mapped) ? 1 : 0;
      }
    }
  }
  return verdict;
}

class NormalTangentCheck : public AssetChecksTest {
 protected:
  TangentVerdict run(const TangentModel& model, const scene::CpuScene& scene, const std::string& name) {
    const VkExtent2D extent{384, 288};
    const renderer::CameraState camera = lookAt({0.0f, -0.12f, 3.0f}, {0.0f, -0.12f, 0.0f}, 45.0f);
    TestRender render = prepare(scene, extent);
    EXPECT_TRUE(render.session);
    if (!render.session) return {};
    const ReadbackImage normals = render.session->render(1, camera, viewSettings(shared::kViewNormal));
    renderer::RenderSettings lit = linearSettings();
    lit.imageBasedLighting = false;
    lit.shadows = false;
    lit.sun = {.enabled = true, .azimuthDegrees = 90.0f, .elevationDegrees = 10.0f, .illuminanceLux = 3.0f};
    const ReadbackImage sideLit = render.session->render(1, camera, lit);  // sun from +X (the right)
    lit.sun.azimuthDegrees = 0.0f;
    lit.sun.elevationDegrees = 55.0f;
    const ReadbackImage topLit = render.session->render(1, camera, lit);  // sun from above the viewer
    saveForInspection(normals, "check_" + name + "_normals");
    saveForInspection(sideLit, "check_" + name + "_sun_right");
    saveForInspection(topLit, "check_" + name + "_sun_top");
    const TangentVerdict verdict = judgeTangents(model, normals, sideLit, topLit, camera, extent);
    std::printf("%s: %zu of %zu mapped cells match the geometry, %zu of %zu cells lit from the sun's sides\n",
                name.c_str(), verdict.matching, verdict.mappedCells, verdict.litCorrectly, verdict.cells);
    return verdict;
  }

  // Renders the model as the file has it and expects every mapped cell (`mappedCells` of them) to shade
  // like the geometry and every cell to be lit from the sun's side.
  TangentVerdict expectCorrect(const TangentModel& model, const scene::CpuScene& scene, const std::string& name,
                               std::size_t mappedCells) {
    const TangentVerdict correct = run(model, scene, name);
    EXPECT_EQ(correct.mappedCells, mappedCells);
    EXPECT_EQ(correct.matching, correct.mappedCells);
    EXPECT_EQ(correct.litCorrectly, correct.cells);
    return correct;
  }
};

// The failure of incorrect-flipped-y.png: the normal map's green channel inverted.
scene::CpuScene withFlippedGreen(const scene::CpuScene& scene) {
  scene::CpuScene copy = scene;
  for (const scene::Material& material : scene.materials) {
    if (material.normal.texture < 0) continue;
    const int image = scene.textures.at(static_cast<std::size_t>(material.normal.texture)).image;
    scene::Image& normalMap = copy.images.at(static_cast<std::size_t>(image));
    for (std::size_t green = 1; green < normalMap.rgba8.size(); green += 4) {
      normalMap.rgba8[green] = 255 - normalMap.rgba8[green];
    }
    normalMap.mipChains = {};  // made from the unflipped pixels; the uploader makes them again from these
  }
  return copy;
}

TEST_F(NormalTangentCheck, GeneratedTangentsShadeLikeTheGeometry) {
  const TangentModel model{"NormalTangentTest/glTF/NormalTangentTest.gltf",
                           {{-0.96f, {-0.64f}}, {-0.16f, {0.16f}}, {0.64f, {0.96f}}}};
  const auto path = assetPath(model.path);
  SKIP_WITHOUT_ASSET(path);
  auto scene = load(path);
  ASSERT_TRUE(scene);
  const TangentVerdict correct = expectCorrect(model, *scene, "normal_tangent", 15);
  const TangentVerdict flipped = run(model, withFlippedGreen(*scene), "normal_tangent_flipped_y");
  EXPECT_EQ(flipped.matching, 0u) << "the check does not see a flipped green channel";
  EXPECT_LE(flipped.litCorrectly, correct.cells - flipped.mappedCells) << "the lit check does not see it either";
}

TEST_F(NormalTangentCheck, SuppliedMirroredTangentsShadeLikeTheGeometry) {
  // Per group: Geometry, then Normal, V Mirror and U Mirror cells.
  const TangentModel model{"NormalTangentMirrorTest/glTF/NormalTangentMirrorTest.gltf",
                           {{-1.275f, {-0.955f, -0.629f, -0.291f}}, {0.30f, {0.62f, 0.94f, 1.264f}}}};
  const auto path = assetPath(model.path);
  SKIP_WITHOUT_ASSET(path);
  auto scene = load(path);
  ASSERT_TRUE(scene);
  const TangentVerdict correct = expectCorrect(model, *scene, "normal_tangent_mirror", 30);
  // supplied-tangents-ignored.png: the handedness (w) dropped, so the mirrored cells' bitangents flip.
  scene::CpuScene ignored = *scene;
  for (scene::Vertex& vertex : ignored.vertices) vertex.tangent.w = 1.0f;
  const TangentVerdict broken = run(model, ignored, "normal_tangent_mirror_handedness_ignored");
  EXPECT_LE(broken.matching, correct.mappedCells - 20u) << "the check does not see ignored handedness";
}

}  // namespace
}  // namespace salamander::test
