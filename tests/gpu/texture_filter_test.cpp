// glTF texture filters, by pixels (lavapipe, validation on): every combination of magFilter NEAREST /
// LINEAR / missing and minFilter NEAREST, LINEAR, the four *_MIPMAP_* modes or missing, and a texture
// without sampler, written as a glTF file and loaded through the real loader, renders what OpenGL's
// definitions give (upload/material_samplers.h), through both G-buffer paths (the rasterized one's
// explicit gradients and the visibility resolve's analytic ones), magnified 2x (lambda -1), minified 4x
// (lambda 2), minified 2^1.3 x (lambda 1.3: MIPMAP_NEAREST picks level 1, MIPMAP_LINEAR mixes levels 1 and
// 2 by 0.3) and stretched 4:1 (also rotated 90 degrees) and 32:1 (lambda 2 and 5 from the major axis). And
// with the Sample Viewer's convention, what that convention says the viewer renders (its anisotropic taps
// on the stretched footprints).
//
// Setup: each sampler's plane (8 x 8 m, uv 0..1) fills a 64 x 64 image seen straight down, so a pixel
// centre (x + 1/2, y + 1/2) sees uv ((x + 1/2) / 64, (y + 1/2) / 64); KHR_texture_transform (scale, rotation,
// offset) then gives every pixel the same known footprint in texels of the 64 x 64 texture (Scale). The
// texture is hashed noise (every texel, channel and mip level differs), its mips the chain the loader
// makes (scene/mip_chain.h, tested on its own). The --view albedo debug view outputs the G-buffer's
// base colour (no lighting). Expected values follow from GL's formulas here, in linear light; a pixel
// counts where the expected value changes by less than 0.02 under a shift of 0.02 texels (as bilinear
// filtering does everywhere; not on a texel boundary that a nearest filter resolves by rounding).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <optional>

#include <fmt/format.h>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "output/image_file.h"
#include "scene/gltf_loader.h"
#include "scene/mip_chain.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"
#include "support/test_paths.h"

namespace salamander::test {
namespace {

constexpr int kNearest = 9728, kLinear = 9729;
constexpr int kNearestMipmapNearest = 9984, kLinearMipmapNearest = 9985;
constexpr int kNearestMipmapLinear = 9986, kLinearMipmapLinear = 9987;
constexpr std::uint32_t kTextureSize = 64;
constexpr std::uint32_t kImageSize = 64;
constexpr float kPlaneHalfSize = 4.0f;
constexpr float kPlaneSpacing = 20.0f;
// In linear light: the G-buffer's sRGB 8-bit step is up to 0.009 near white; lavapipe's bilinear weights and
// coordinates are fixed point (0.014 seen at 32 texels a pixel).
constexpr double kTolerance = 0.016;
constexpr double kLambdaError = 0.06;  // how much lower lavapipe's level of detail may be than log2(rho)

struct Combination {
  std::optional<int> magFilter;  // nullopt: missing from the file
  std::optional<int> minFilter;
  bool hasSampler = true;
  [[nodiscard]] std::string name() const {
    auto text = [](std::optional<int> filter) {
      if (!filter) return std::string("missing");
      switch (*filter) {
        case kNearest: return std::string("NEAREST");
        case kLinear: return std::string("LINEAR");
        case kNearestMipmapNearest: return std::string("NEAREST_MIPMAP_NEAREST");
        case kLinearMipmapNearest: return std::string("LINEAR_MIPMAP_NEAREST");
        case kNearestMipmapLinear: return std::string("NEAREST_MIPMAP_LINEAR");
        default: return std::string("LINEAR_MIPMAP_LINEAR");
      }
    };
    return hasSampler ? "mag " + text(magFilter) + " min " + text(minFilter) : "no sampler";
  }
};

std::vector<Combination> allCombinations() {
  std::vector<Combination> combinations;
  for (const std::optional<int> magnification : {std::optional<int>(kNearest), std::optional<int>(kLinear),
                                                 std::optional<int>()}) {
    for (const std::optional<int> minification :
         {std::optional<int>(kNearest), std::optional<int>(kLinear), std::optional<int>(kNearestMipmapNearest),
          std::optional<int>(kLinearMipmapNearest), std::optional<int>(kNearestMipmapLinear),
          std::optional<int>(kLinearMipmapLinear), std::optional<int>()}) {
      combinations.push_back({magnification, minification});
    }
  }
  combinations.push_back({std::nullopt, std::nullopt, false});
  return combinations;
}

// A KHR_texture_transform: scale (x, y), rotation 0 or 90 degrees, offset. The transform is
// uv' = offset + R * (x u, y v) with R (90 degrees) taking (a, b) to (b, -a) (the extension's rotation, as
// the loader's unit test checks), so a pixel's gradients in texels are (x, 0) and (0, y), or rotated
// (0, -x) along the image's x and (y, 0) along its y: rho = max(x, y) either way.
struct Scale {
  double x;
  double y;
  bool rotated;
  double offsetTexels;  // keeps the exact scales' sample points off texel boundaries
  const char* name;
  [[nodiscard]] glm::dvec2 gradientX() const { return rotated ? glm::dvec2(0.0, -x) : glm::dvec2(x, 0.0); }
  [[nodiscard]] glm::dvec2 gradientY() const { return rotated ? glm::dvec2(y, 0.0) : glm::dvec2(0.0, y); }
  [[nodiscard]] glm::dvec2 uvAt(std::uint32_t pixelX, std::uint32_t pixelY) const {  // at the pixel's centre
    const glm::dvec2 texels = gradientX() * (pixelX + 0.5) + gradientY() * (pixelY + 0.5) + offsetTexels;
    return texels / static_cast<double>(kTextureSize);
  }
};
// The last three stretch the footprint 4:1 and 32:1, where the viewer's anisotropic filter differs from GL's
// isotropic one (4 taps at lambda 0; 16 taps, its maximum, at lambda 1), the last one rotated: its major
// axis runs along v.
const std::array<Scale, 6> kScales = {{{0.5, 0.5, false, 0.1, "magnified 2x"},
                                       {4.0, 4.0, false, 0.3, "minified 4x"},
                                       {std::exp2(1.3), std::exp2(1.3), false, 0.3, "minified 2^1.3x"},
                                       {4.0, 1.0, false, 0.3, "stretched 4:1"},
                                       {32.0, 1.0, false, 0.3, "stretched 32:1"},
                                       {4.0, 1.0, true, 0.3, "stretched 4:1, rotated 90 degrees"}}};

// What GL does with a combination: missing filters as the loader's contract says (LINEAR,
// LINEAR_MIPMAP_LINEAR); `viewer`: the Sample Viewer's convention (its anisotropic, hence bilinear,
// filtering where magFilter is not NEAREST and minFilter blends levels).
struct Filtering {
  bool magNearest = false;
  bool minNearest = false;
  bool mipmaps = true;
  bool mipLinear = true;
  bool viewerAnisotropic = false;  // the viewer's anisotropic filter (upload/material_samplers.h)
};

Filtering filteringOf(const Combination& combination, bool viewer) {
  const int magnification = combination.magFilter.value_or(kLinear);
  const int minification = combination.minFilter.value_or(kLinearMipmapLinear);
  Filtering filtering;
  filtering.magNearest = magnification == kNearest;
  filtering.minNearest = minification == kNearest || minification == kNearestMipmapNearest ||
                         minification == kNearestMipmapLinear;
  filtering.mipmaps = minification != kNearest && minification != kLinear;
  filtering.mipLinear = minification == kNearestMipmapLinear || minification == kLinearMipmapLinear;
  if (viewer && !filtering.magNearest && filtering.mipmaps && filtering.mipLinear) {
    filtering.minNearest = false;
    filtering.viewerAnisotropic = true;
  }
  return filtering;
}

// The texture's chain in linear light (sRGB decoded), level 0 first.
struct Level {
  std::uint32_t size = 0;
  std::vector<glm::dvec3> texels;
  [[nodiscard]] glm::dvec3 at(long long x, long long y) const {  // REPEAT
    const auto wrap = [&](long long value) { return static_cast<std::size_t>(((value % size) + size) % size); };
    return texels[wrap(y) * size + wrap(x)];
  }
  [[nodiscard]] glm::dvec3 nearest(double u, double v) const {
    return at(static_cast<long long>(std::floor(u * size)), static_cast<long long>(std::floor(v * size)));
  }
  [[nodiscard]] glm::dvec3 bilinear(double u, double v) const {
    const double x = u * size - 0.5;
    const double y = v * size - 0.5;
    const auto x0 = static_cast<long long>(std::floor(x));
    const auto y0 = static_cast<long long>(std::floor(y));
    const double a = x - std::floor(x);
    const double b = y - std::floor(y);
    return (1 - a) * (1 - b) * at(x0, y0) + a * (1 - b) * at(x0 + 1, y0) + (1 - a) * b * at(x0, y0 + 1) +
           a * b * at(x0 + 1, y0 + 1);
  }
  [[nodiscard]] glm::dvec3 sample(double u, double v, bool nearestFilter) const {
    return nearestFilter ? nearest(u, v) : bilinear(u, v);
  }
};

std::vector<std::uint8_t> noiseTexture() {
  std::vector<std::uint8_t> rgba(std::size_t{kTextureSize} * kTextureSize * 4);
  std::uint32_t state = 12345u;
  for (std::size_t index = 0; index < rgba.size(); ++index) {
    state = state * 1664525u + 1013904223u;  // a fixed LCG: the same texture every run
    rgba[index] = index % 4 == 3 ? 255 : static_cast<std::uint8_t>(state >> 24);
  }
  return rgba;
}

std::vector<Level> linearChain(const std::vector<std::uint8_t>& levelZero) {
  std::vector<Level> levels;
  auto decode = [&](const std::uint8_t* rgba, std::uint32_t size) {
    Level level{.size = size};
    for (std::size_t texel = 0; texel < std::size_t{size} * size; ++texel) {
      level.texels.emplace_back(scene::srgbToLinear(rgba[texel * 4]), scene::srgbToLinear(rgba[texel * 4 + 1]),
                                scene::srgbToLinear(rgba[texel * 4 + 2]));
    }
    levels.push_back(std::move(level));
  };
  decode(levelZero.data(), kTextureSize);
  const std::vector<std::uint8_t> chain =
      scene::generateMipChain(kTextureSize, kTextureSize, levelZero, scene::ColorSpace::Srgb);
  for (const scene::MipLevel& level : scene::mipLevelsBelowZero(kTextureSize, kTextureSize)) {
    decode(chain.data() + level.offset, level.width);
  }
  return levels;
}

// OpenGL ES 3.0, section 3.8.10, at level of detail lambda.
glm::dvec3 expectedTexel(const std::vector<Level>& levels, const Filtering& filtering, double lambda, double u, double v) {
  if (lambda <= 0.0) return levels[0].sample(u, v, filtering.magNearest);
  if (!filtering.mipmaps) return levels[0].sample(u, v, filtering.minNearest);
  const double last = static_cast<double>(levels.size() - 1);
  if (!filtering.mipLinear) {
    const double level = lambda <= 0.5 ? 0.0 : std::min(std::ceil(lambda + 0.5) - 1.0, last);
    return levels[static_cast<std::size_t>(level)].sample(u, v, filtering.minNearest);
  }
  const double first = std::min(std::floor(lambda), last);
  const double second = std::min(first + 1.0, last);
  const double weight = lambda - std::floor(lambda);
  return (1.0 - weight) * levels[static_cast<std::size_t>(first)].sample(u, v, filtering.minNearest) +
         weight * levels[static_cast<std::size_t>(second)].sample(u, v, filtering.minNearest);
}

// The viewer's anisotropic filter (SwiftShader's) for the footprint (x, 0), (0, y) texels: a = min(major^2 /
// area, 16), round(a) equal trilinear taps spread over the major axis at lambda = log2(major / a) + error.
glm::dvec3 expectedAnisotropic(const std::vector<Level>& levels, const Scale& scale, double lambdaError, double u,
                               double v) {
  const double major = std::max(scale.x, scale.y);
  const double anisotropy = std::min(major * major / (scale.x * scale.y), 16.0);
  const int taps = static_cast<int>(std::nearbyint(anisotropy));
  const glm::dvec2 axis = (scale.x >= scale.y ? scale.gradientX() : scale.gradientY()) / static_cast<double>(kTextureSize);
  const Filtering trilinear{.magNearest = false, .minNearest = false, .mipmaps = true, .mipLinear = true};
  glm::dvec3 sum(0.0);
  for (int tap = 0; tap < taps; ++tap) {
    const double along = (tap + 0.5) / taps - 0.5;
    sum += expectedTexel(levels, trilinear, std::log2(major / anisotropy) + lambdaError, u + axis.x * along,
                         v + axis.y * along);
  }
  return sum / static_cast<double>(taps);
}

// The expected linear colours of a 64 x 64 render at lambda = log2(rho) + lambdaError, NaN where a 0.02-texel
// shift changes them by 0.02 or more.
std::vector<glm::dvec3> expectedImage(const std::vector<Level>& levels, const Filtering& filtering, const Scale& scale,
                                      double lambdaError = 0.0) {
  const double lambda = std::log2(std::max(scale.x, scale.y)) + lambdaError;
  std::vector<glm::dvec3> image(std::size_t{kImageSize} * kImageSize);
  const double shift = 0.02 / kTextureSize;
  for (std::uint32_t y = 0; y < kImageSize; ++y) {
    for (std::uint32_t x = 0; x < kImageSize; ++x) {
      const glm::dvec2 uv = scale.uvAt(x, y);
      const double u = uv.x;
      const double v = uv.y;
      auto codes = [&](double atU, double atV) {
        return filtering.viewerAnisotropic ? expectedAnisotropic(levels, scale, lambdaError, atU, atV)
                                           : expectedTexel(levels, filtering, lambda, atU, atV);
      };
      const glm::dvec3 centre = codes(u, v);
      bool stable = true;
      for (const glm::dvec2 offset : {glm::dvec2(shift, 0), glm::dvec2(-shift, 0), glm::dvec2(0, shift),
                                      glm::dvec2(0, -shift)}) {
        const glm::dvec3 moved = codes(u + offset.x, v + offset.y);
        stable = stable && glm::all(glm::lessThan(glm::abs(moved - centre), glm::dvec3(0.02)));
      }
      image[std::size_t{y} * kImageSize + x] = stable ? centre : glm::dvec3(std::nan(""));
    }
  }
  return image;
}

// How far (linear) the render is outside the range of two expected images (the same image twice: from it),
// over the pixels stable in both, and how many there were.
struct Comparison {
  double worst = 0.0;
  std::size_t pixels = 0;
  std::size_t over = 0;  // pixels beyond the tolerance
};

Comparison compare(const std::vector<glm::dvec3>& low, const std::vector<glm::dvec3>& high,
                   const std::vector<glm::dvec3>& actual) {
  Comparison comparison;
  for (std::size_t pixel = 0; pixel < low.size(); ++pixel) {
    if (std::isnan(low[pixel].r) || std::isnan(high[pixel].r)) continue;
    const glm::dvec3 minimum = glm::min(low[pixel], high[pixel]);
    const glm::dvec3 maximum = glm::max(low[pixel], high[pixel]);
    const glm::dvec3 difference = glm::max(glm::max(minimum - actual[pixel], actual[pixel] - maximum), glm::dvec3(0.0));
    const double largest = std::max({difference.r, difference.g, difference.b});
    comparison.worst = std::max(comparison.worst, largest);
    comparison.over += largest > kTolerance ? 1 : 0;
    ++comparison.pixels;
  }
  return comparison;
}

// One plane per (combination, scale), placed kPlaneSpacing apart along +X, in a glTF file with its texture.
std::filesystem::path writeScene(const std::vector<Combination>& combinations) {
  const std::filesystem::path folder = outputDirectory() / "texture_filters";
  std::filesystem::create_directories(folder);
  EXPECT_TRUE(output::writePng(folder / "noise.png", kTextureSize, kTextureSize, noiseTexture()).ok());

  // One plane facing +Y: positions, normals, uvs, indices.
  const float h = kPlaneHalfSize;
  const std::array<float, 12> positions = {-h, 0, -h, h, 0, -h, h, 0, h, -h, 0, h};
  const std::array<float, 12> normals = {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0};
  const std::array<float, 8> uvs = {0, 0, 1, 0, 1, 1, 0, 1};
  const std::array<std::uint16_t, 6> indices = {0, 2, 1, 0, 3, 2};
  std::vector<char> bytes;
  auto append = [&](const void* data, std::size_t size) {
    bytes.insert(bytes.end(), static_cast<const char*>(data), static_cast<const char*>(data) + size);
  };
  append(positions.data(), sizeof(positions));
  append(normals.data(), sizeof(normals));
  append(uvs.data(), sizeof(uvs));
  append(indices.data(), sizeof(indices));
  std::ofstream(folder / "planes.bin", std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));

  using nlohmann::json;
  json gltf = {{"asset", {{"version", "2.0"}}},
               {"extensionsUsed", {"KHR_texture_transform"}},
               {"buffers", {{{"uri", "planes.bin"}, {"byteLength", bytes.size()}}}},
               {"bufferViews", {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 48}},
                                {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 48}},
                                {{"buffer", 0}, {"byteOffset", 96}, {"byteLength", 32}},
                                {{"buffer", 0}, {"byteOffset", 128}, {"byteLength", 12}}}},
               {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"},
                               {"min", {-h, 0, -h}}, {"max", {h, 0, h}}},
                              {{"bufferView", 1}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}},
                              {{"bufferView", 2}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}},
                              {{"bufferView", 3}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}}}},
               {"images", {{{"uri", "noise.png"}}}}};
  json samplers = json::array(), textures = json::array(), materials = json::array(), meshes = json::array(),
       nodes = json::array(), roots = json::array();
  for (const Combination& combination : combinations) {
    json texture = {{"source", 0}};
    if (combination.hasSampler) {
      json sampler = json::object();
      if (combination.magFilter) sampler["magFilter"] = *combination.magFilter;
      if (combination.minFilter) sampler["minFilter"] = *combination.minFilter;
      texture["sampler"] = samplers.size();
      samplers.push_back(sampler);
    }
    const std::size_t textureIndex = textures.size();
    textures.push_back(texture);
    for (const Scale& scale : kScales) {
      const json transform = {{"scale", {scale.x, scale.y}},
                              {"rotation", scale.rotated ? 1.5707963267948966 : 0.0},
                              {"offset", {scale.offsetTexels / kTextureSize, scale.offsetTexels / kTextureSize}}};
      materials.push_back({{"pbrMetallicRoughness",
                            {{"baseColorTexture", {{"index", textureIndex}, {"extensions", {{"KHR_texture_transform", transform}}}}},
                             {"metallicFactor", 0.0}}}});
      meshes.push_back({{"primitives", {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}}},
                                         {"indices", 3}, {"material", materials.size() - 1}}}}});
      roots.push_back(nodes.size());
      nodes.push_back({{"mesh", meshes.size() - 1}, {"translation", {kPlaneSpacing * nodes.size(), 0.0, 0.0}}});
    }
  }
  gltf["samplers"] = samplers;
  gltf["textures"] = textures;
  gltf["materials"] = materials;
  gltf["meshes"] = meshes;
  gltf["nodes"] = nodes;
  gltf["scenes"] = {{{"nodes", roots}}};
  gltf["scene"] = 0;
  std::ofstream(folder / "planes.gltf") << gltf.dump(1);
  return folder / "planes.gltf";
}

// Straight down onto plane `index`, which then fills the image exactly (8 m at 45 degrees).
renderer::CameraState cameraOver(std::size_t index) {
  const float x = kPlaneSpacing * static_cast<float>(index);
  renderer::CameraState camera;
  camera.eye = {x, kPlaneHalfSize / std::tan(0.5f * camera.yfov), 0.0f};
  camera.target = {x, 0.0f, 0.0f};
  camera.up = {0.0f, 0.0f, -1.0f};
  camera.znear = 1.0f;
  camera.zfar = 20.0f;
  return camera;
}

class TextureFilterTest : public GpuTest {
 protected:
  void checkConvention(bool viewer) {
    const std::vector<Combination> combinations = allCombinations();
    const std::filesystem::path file = writeScene(combinations);
    auto scene = scene::loadGltf(file, {.decodeThreads = 1, .useTextureCache = false, .useGeometryCache = false});
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    EXPECT_TRUE(scene->warnings.empty()) << scene->warnings.front();
    const std::vector<Level> levels = linearChain(noiseTexture());
    TestRender render = prepareRender(context(), *scene, scene::makeUniformEnvironment(glm::vec3(1.0f)),
                                      {kImageSize, kImageSize}, VK_FORMAT_R32G32B32A32_SFLOAT,
                                      fastEnvironmentSettings(), {.sampleViewerFiltering = viewer});
    ASSERT_TRUE(render.session);
    const bool visibility = render.session->renderer().visibilityAvailable();
    ASSERT_TRUE(visibility || !context().capabilities().isLavapipe) << "lavapipe runs the visibility path";

    for (std::size_t combinationIndex = 0; combinationIndex < combinations.size(); ++combinationIndex) {
      const Combination& combination = combinations[combinationIndex];
      const Filtering filtering = filteringOf(combination, viewer);
      for (std::size_t scaleIndex = 0; scaleIndex < kScales.size(); ++scaleIndex) {
        const Scale& scale = kScales[scaleIndex];
        const std::vector<glm::dvec3> expected = expectedImage(levels, filtering, scale);
        // lavapipe approximates log2 (lambda 1.265 for 1.3: level 2 weighs 0.265, not 0.3), as GL allows.
        const std::vector<glm::dvec3> lowLambda = expectedImage(levels, filtering, scale, -kLambdaError);
        const std::vector<glm::dvec3> highLambda = expectedImage(levels, filtering, scale, 0.01);
        // What the other filterings would give here: the render must be told apart from each that differs.
        std::vector<std::vector<glm::dvec3>> alternatives;
        for (const bool magNearest : {false, true}) {
          for (const bool minNearest : {false, true}) {
            for (const int mips : {0, 1, 2}) {
              const Filtering other{.magNearest = magNearest, .minNearest = minNearest, .mipmaps = mips > 0,
                                    .mipLinear = mips == 2};
              alternatives.push_back(expectedImage(levels, other, scale));
            }
          }
        }
        const std::size_t node = combinationIndex * kScales.size() + scaleIndex;
        // Salamander's own convention turns on the hardware's anisotropic filtering where the device has it
        // (not lavapipe), which is implementation-defined on elongated footprints: nothing to compare with.
        const bool hardwareAnisotropy = !viewer && !context().capabilities().isLavapipe &&
                                        context().capabilities().samplerAnisotropy && filtering.mipmaps &&
                                        !filtering.minNearest;
        if (hardwareAnisotropy && scale.x != scale.y) continue;
        for (const renderer::GBufferPath path : {renderer::GBufferPath::Raster, renderer::GBufferPath::Visibility}) {
          if (path == renderer::GBufferPath::Visibility && !visibility) continue;
          const std::string what = fmt::format("{}, {}, {} path{}", combination.name(), scale.name,
                                               renderer::gbufferPathName(path), viewer ? ", viewer's convention" : "");
          SCOPED_TRACE(what);
          renderer::RenderSettings settings = linearSettings();
          settings.debugView = shared::kViewAlbedo;
          settings.gbuffer = path;
          const output::ReadbackImage image = render.session->render(1, cameraOver(node), settings);
          std::vector<glm::dvec3> actual;
          for (std::uint32_t y = 0; y < kImageSize; ++y) {
            for (std::uint32_t x = 0; x < kImageSize; ++x) {
              actual.emplace_back(pixelLinear(image, x, y));
            }
          }
          const Comparison comparison = compare(lowLambda, highLambda, actual);
          EXPECT_GT(comparison.pixels, kImageSize * kImageSize / 2) << "too few pixels off texel boundaries";
          EXPECT_EQ(comparison.over, 0u) << "worst " << comparison.worst << " over " << comparison.pixels << " pixels";
          // Every filtering whose expected image differs (on a tenth of the pixels by 0.05) is rejected.
          for (const std::vector<glm::dvec3>& alternative : alternatives) {
            std::size_t differing = 0;
            for (std::size_t pixel = 0; pixel < expected.size(); ++pixel) {
              if (std::isnan(expected[pixel].r) || std::isnan(alternative[pixel].r)) continue;
              const glm::dvec3 difference = glm::abs(expected[pixel] - alternative[pixel]);
              differing += std::max({difference.r, difference.g, difference.b}) > 0.05 ? 1 : 0;
            }
            if (differing < expected.size() / 10) continue;
            EXPECT_GT(compare(alternative, alternative, actual).over, differing / 2) << "an alternative filtering matches too";
          }
          if (combinationIndex == 0 || scaleIndex == 2) {
            saveForInspection(image, fmt::format("texture_filters_{}_{}{}", node,
                                                 renderer::gbufferPathName(path), viewer ? "_viewer" : ""));
          }
        }
      }
    }
  }
};

TEST_F(TextureFilterTest, EveryGltfFilterCombinationFollowsTheGlDefinitions) { checkConvention(false); }

TEST_F(TextureFilterTest, TheSampleViewerConventionFiltersLikeTheViewer) { checkConvention(true); }

}  // namespace
}  // namespace salamander::test
