// Negative scale (issue 13): a node whose world matrix mirrors (determinant < 0) must show the same surface
// as the mirror image of its mesh made on the CPU. The test writes glTF files (through the real loader) of
// a single-sided, textured, normal-mapped model: a UV sphere with an asymmetric base colour and a strong,
// asymmetric normal map (a constant tilt up the image, so a bitangent of the wrong sign shows at once),
// plus a single-sided trapezoid fin (open geometry: culled wrongly, it vanishes from the image and from the
// shadow map). One copy stands unmirrored; beside it two nodes scale it by (-1, 1, 1) and (-1, -1, -1)
// (each also turned about +Y), over a floor, with the sun casting their shadows.
//
// The twin scene replaces the two mirrored nodes by unmirrored nodes (same translation and rotation) of
// meshes mirrored on the CPU: positions, normals and tangents multiplied by the scale, tangent w negated
// (the mirrored surface's frame has the other handedness: MikkTSpace on the mirrored mesh gives -w) and
// every triangle's winding reversed. That is the same surface, so both scenes must give the same pixels:
// through both G-buffer paths (raster and visibility), with the shadow pass on, with supplied tangents and
// with generated (MikkTSpace) tangents, with a BLEND material (the forward pass), and double-sided seen from
// behind (the fins' back faces: gl_FrontFacing and the resolve's facing must follow the flipped front
// face). Final image and G-buffer normal view. Since the mirroring
// scales are +-1, the world positions are bit-identical in both scenes; what may differ is the rounding of
// attribute interpolation, whose vertex order the reversed winding changes.
//
// Controls that the comparison can fail: the twin whose tangents keep their w (the frame the Khronos
// Sample Viewer builds for a mirrored node, see lib/transforms.glsl) differs clearly, and the mirrored
// nodes' shadows darken the floor where the sun projects them. Images go to build/test-output/negative_scale_*.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "output/image_file.h"
#include "renderer/camera.h"
#include "scene/gltf_loader.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"
#include "support/test_paths.h"

namespace salamander::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr float kPi = 3.14159265358979323846f;

// --- the model, in object space

struct ModelVertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f};
  glm::vec4 tangent{0.0f};  // xyz along +u, w: B = w * cross(N, T) points up the image (towards -v)
  glm::vec2 uv{0.0f};
};

struct ModelPrimitive {
  std::vector<ModelVertex> vertices;
  std::vector<std::uint32_t> indices;
  int material = 0;
};

using ModelMesh = std::vector<ModelPrimitive>;

// Orders every triangle counter-clockwise around its vertices' normals (glTF's front face) and drops the
// degenerate ones (the sphere's pole quads).
void windAroundNormals(ModelPrimitive& primitive) {
  std::vector<std::uint32_t> wound;
  for (std::size_t first = 0; first + 3 <= primitive.indices.size(); first += 3) {
    std::uint32_t a = primitive.indices[first], b = primitive.indices[first + 1], c = primitive.indices[first + 2];
    const std::vector<ModelVertex>& v = primitive.vertices;
    const glm::vec3 face = glm::cross(v[b].position - v[a].position, v[c].position - v[a].position);
    if (glm::dot(face, face) < 1e-14f) continue;
    if (glm::dot(face, v[a].normal + v[b].normal + v[c].normal) < 0.0f) std::swap(b, c);
    wound.insert(wound.end(), {a, b, c});
  }
  primitive.indices = std::move(wound);
}

// A UV sphere of radius 0.5: u = longitude / 2 pi, v = colatitude / pi (v = 0 at the +Y pole: the image's
// top), analytic tangents along dP/du, w from the glTF rule (here +1 everywhere).
ModelPrimitive sphere(int material) {
  constexpr int kRings = 18;
  constexpr int kSegments = 36;
  ModelPrimitive primitive{.material = material};
  for (int ring = 0; ring <= kRings; ++ring) {
    const float theta = kPi * static_cast<float>(ring) / kRings;
    for (int segment = 0; segment <= kSegments; ++segment) {
      const float phi = 2.0f * kPi * static_cast<float>(segment) / kSegments;
      const glm::vec3 direction{std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi)};
      const glm::vec3 alongU{-std::sin(phi), 0.0f, -std::cos(phi)};
      const glm::vec3 alongV{std::cos(theta) * std::cos(phi), -std::sin(theta), -std::cos(theta) * std::sin(phi)};
      const float handedness = glm::dot(glm::cross(direction, alongU), -alongV) > 0.0f ? 1.0f : -1.0f;
      primitive.vertices.push_back({.position = 0.5f * direction,
                                    .normal = direction,
                                    .tangent = glm::vec4(alongU, handedness),
                                    .uv = {static_cast<float>(segment) / kSegments, static_cast<float>(ring) / kRings}});
    }
  }
  for (int ring = 0; ring < kRings; ++ring) {
    for (int segment = 0; segment < kSegments; ++segment) {
      const auto at = [](int r, int s) { return static_cast<std::uint32_t>(r * (kSegments + 1) + s); };
      primitive.indices.insert(primitive.indices.end(), {at(ring, segment), at(ring + 1, segment), at(ring + 1, segment + 1),
                                                         at(ring, segment), at(ring + 1, segment + 1), at(ring, segment + 1)});
    }
  }
  windAroundNormals(primitive);
  return primitive;
}

// A single-sided trapezoid sticking out of the sphere's +X side, facing +Z (towards the camera and the sun),
// uv: u along +X, v down the fin.
ModelPrimitive fin(int material) {
  ModelPrimitive primitive{.material = material};
  const glm::vec2 corners[4] = {{0.35f, -0.25f}, {1.0f, -0.1f}, {1.0f, 0.3f}, {0.35f, 0.42f}};
  for (const glm::vec2& corner : corners) {
    primitive.vertices.push_back({.position = {corner.x, corner.y, 0.05f},
                                  .normal = {0.0f, 0.0f, 1.0f},
                                  .tangent = {1.0f, 0.0f, 0.0f, 1.0f},
                                  .uv = {(corner.x - 0.35f) / 0.65f, 1.0f - (corner.y + 0.25f) / 0.67f}});
  }
  primitive.indices = {0, 1, 2, 0, 2, 3};
  windAroundNormals(primitive);
  return primitive;
}

ModelPrimitive floorQuad(int material) {
  ModelPrimitive primitive{.material = material};
  for (const glm::vec2& corner : {glm::vec2{-6, -6}, glm::vec2{6, -6}, glm::vec2{6, 6}, glm::vec2{-6, 6}}) {
    primitive.vertices.push_back({.position = {corner.x, 0.0f, corner.y}, .normal = {0, 1, 0}, .uv = (corner + 6.0f) / 12.0f});
  }
  primitive.indices = {0, 1, 2, 0, 2, 3};
  windAroundNormals(primitive);
  return primitive;
}

// The mesh mirrored on the CPU by `scale` (every component +-1, an odd number of -1): the same surface a
// node with that scale shows. Winding reversed; w negated unless `keepHandedness` (the control).
ModelMesh mirroredOnCpu(const ModelMesh& mesh, const glm::vec3& scale, bool keepHandedness) {
  ModelMesh result = mesh;
  for (ModelPrimitive& primitive : result) {
    for (ModelVertex& vertex : primitive.vertices) {
      vertex.position *= scale;
      vertex.normal *= scale;
      vertex.tangent = glm::vec4(glm::vec3(vertex.tangent) * scale, keepHandedness ? vertex.tangent.w : -vertex.tangent.w);
    }
    for (std::size_t first = 0; first + 3 <= primitive.indices.size(); first += 3) {
      std::swap(primitive.indices[first + 1], primitive.indices[first + 2]);
    }
  }
  return result;
}

// --- textures: 8-bit RGBA, 128 x 64

constexpr std::uint32_t kTextureWidth = 128;
constexpr std::uint32_t kTextureHeight = 64;

// Cells whose colour changes along u and v differently, with a diagonal stripe: no symmetry.
std::vector<std::uint8_t> baseColorTexels() {
  std::vector<std::uint8_t> texels;
  for (std::uint32_t y = 0; y < kTextureHeight; ++y) {
    for (std::uint32_t x = 0; x < kTextureWidth; ++x) {
      const std::uint32_t cellX = x / 16, cellY = y / 16;
      const bool stripe = (x + 2 * y) % 40 < 6;
      const float red = stripe ? 0.95f : 0.15f + 0.1f * static_cast<float>(cellX);
      const float green = stripe ? 0.9f : 0.2f + 0.2f * static_cast<float>(cellY);
      const float blue = ((cellX + cellY) % 2 == 0) ? 0.75f : 0.25f;
      for (float value : {red, green, blue, 1.0f}) texels.push_back(static_cast<std::uint8_t>(value * 255.0f + 0.5f));
    }
  }
  return texels;
}

// Tangent-space normals: x a sine across u, y a constant tilt up the image plus a sawtooth along v.
std::vector<std::uint8_t> normalTexels() {
  std::vector<std::uint8_t> texels;
  for (std::uint32_t y = 0; y < kTextureHeight; ++y) {
    for (std::uint32_t x = 0; x < kTextureWidth; ++x) {
      const float u = (static_cast<float>(x) + 0.5f) / kTextureWidth;
      const float v = (static_cast<float>(y) + 0.5f) / kTextureHeight;
      const float tiltX = 0.45f * std::sin(2.0f * kPi * 6.0f * u);
      const float tiltY = 0.4f + 0.3f * (v * 5.0f - std::floor(v * 5.0f) - 0.5f);
      const glm::vec3 normal = glm::normalize(glm::vec3(tiltX, tiltY, 1.0f));
      for (float value : {normal.x, normal.y, normal.z}) {
        texels.push_back(static_cast<std::uint8_t>((value * 0.5f + 0.5f) * 255.0f + 0.5f));
      }
      texels.push_back(255);
    }
  }
  return texels;
}

// --- the glTF files

enum class Mirroring {
  NodeScale,                // the two mirrored nodes scale the model
  CpuTwin,                  // they show meshes mirrored on the CPU (mirroredOnCpu), unscaled
  CpuTwinKeepingHandedness  // the same with the tangents' w kept (always supplied): the control
};

struct Variant {
  std::string name;
  bool suppliedTangents = true;  // false: no TANGENT attribute, the loader generates them (MikkTSpace)
  bool blend = false;            // the model's materials alphaMode BLEND
  bool doubleSided = false;      // the model's materials double-sided, and the camera behind the models,
                                 // where it sees the fins' back sides (gl_FrontFacing false)
};

// The three model nodes: translation, rotation about +Y (radians) and the mirroring scale.
struct ModelNode {
  glm::vec3 translation;
  float turn;
  glm::vec3 scale;
};
const ModelNode kModelNodes[3] = {{{0.0f, 0.75f, 0.0f}, 0.35f, {1, 1, 1}},
                                  {{-1.75f, 0.75f, 0.1f}, 0.45f, {-1, 1, 1}},
                                  {{1.75f, 0.75f, -0.1f}, 2.6f, {-1, -1, -1}}};

class GltfWriter {
 public:
  Json document = Json::object();
  std::vector<std::uint8_t> bin;

  int accessor(const void* data, std::size_t bytes, int componentType, std::size_t count, const char* type,
               int target, const Json& extra = Json::object()) {
    while (bin.size() % 4 != 0) bin.push_back(0);
    const std::size_t offset = bin.size();
    bin.resize(offset + bytes);
    std::memcpy(bin.data() + offset, data, bytes);
    document["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}, {"target", target}});
    Json entry = {{"bufferView", document["bufferViews"].size() - 1},
                  {"componentType", componentType},
                  {"count", count},
                  {"type", type}};
    entry.update(extra);
    document["accessors"].push_back(entry);
    return static_cast<int>(document["accessors"].size()) - 1;
  }

  void mesh(const std::string& name, const ModelMesh& mesh, bool withTangents) {
    constexpr int kFloat = 5126, kUnsignedInt = 5125, kArrayBuffer = 34962, kElementArrayBuffer = 34963;
    Json primitives = Json::array();
    for (const ModelPrimitive& primitive : mesh) {
      std::vector<glm::vec3> positions, normals;
      std::vector<glm::vec4> tangents;
      std::vector<glm::vec2> uvs;
      glm::vec3 minimum(1e30f), maximum(-1e30f);
      for (const ModelVertex& vertex : primitive.vertices) {
        positions.push_back(vertex.position);
        normals.push_back(vertex.normal);
        tangents.push_back(vertex.tangent);
        uvs.push_back(vertex.uv);
        minimum = glm::min(minimum, vertex.position);
        maximum = glm::max(maximum, vertex.position);
      }
      const std::size_t count = positions.size();
      Json attributes = {
          {"POSITION", accessor(positions.data(), count * 12, kFloat, count, "VEC3", kArrayBuffer,
                                {{"min", {minimum.x, minimum.y, minimum.z}}, {"max", {maximum.x, maximum.y, maximum.z}}})},
          {"NORMAL", accessor(normals.data(), count * 12, kFloat, count, "VEC3", kArrayBuffer)},
          {"TEXCOORD_0", accessor(uvs.data(), count * 8, kFloat, count, "VEC2", kArrayBuffer)}};
      if (withTangents) attributes["TANGENT"] = accessor(tangents.data(), count * 16, kFloat, count, "VEC4", kArrayBuffer);
      const int indices = accessor(primitive.indices.data(), primitive.indices.size() * 4, kUnsignedInt,
                                   primitive.indices.size(), "SCALAR", kElementArrayBuffer);
      primitives.push_back({{"attributes", attributes}, {"indices", indices}, {"material", primitive.material}});
    }
    document["meshes"].push_back({{"name", name}, {"primitives", primitives}});
  }
};

Json material(const std::string& name, glm::vec4 factor, float metallic, float roughness, bool textured,
              const Variant& variant) {
  Json pbr = {{"baseColorFactor", {factor.r, factor.g, factor.b, factor.a}},
              {"metallicFactor", metallic},
              {"roughnessFactor", roughness}};
  Json entry = {{"name", name}};
  if (textured) {
    pbr["baseColorTexture"] = {{"index", 0}};
    entry["normalTexture"] = {{"index", 1}};
  }
  entry["pbrMetallicRoughness"] = pbr;
  if (textured && variant.blend) entry["alphaMode"] = "BLEND";
  if (textured && variant.doubleSided) entry["doubleSided"] = true;
  return entry;
}

// Writes <directory>/<file> (+ .bin and the two textures) and returns its path.
fs::path writeScene(const fs::path& directory, const std::string& file, const Variant& variant, Mirroring mirroring) {
  const ModelMesh model = {sphere(0), fin(1)};
  GltfWriter writer;
  writer.document["asset"] = {{"version", "2.0"}, {"generator", "salamander negative_scale_test"}};
  writer.document["materials"] = {
      material("sphere", {1.0f, 1.0f, 1.0f, variant.blend ? 0.55f : 1.0f}, 0.0f, 0.45f, true, variant),
      material("fin", {1.0f, 0.8f, 0.6f, variant.blend ? 0.7f : 1.0f}, 0.3f, 0.6f, true, variant),
      material("floor", {0.6f, 0.6f, 0.6f, 1.0f}, 0.0f, 0.9f, false, variant)};
  writer.document["samplers"] = {{{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 10497}, {"wrapT", 10497}}};
  writer.document["images"] = {{{"uri", "base_color.png"}}, {{"uri", "normal.png"}}};
  writer.document["textures"] = {{{"source", 0}, {"sampler", 0}}, {{"source", 1}, {"sampler", 0}}};
  writer.mesh("model", model, variant.suppliedTangents);
  writer.mesh("floor", {floorQuad(2)}, false);
  Json nodes = {{{"name", "floor"}, {"mesh", 1}}};
  for (std::size_t index = 0; index < 3; ++index) {
    const ModelNode& placement = kModelNodes[index];
    const bool mirrored = placement.scale != glm::vec3(1.0f);
    Json node = {{"name", "model " + std::to_string(index)},
                 {"mesh", 0},
                 {"translation", {placement.translation.x, placement.translation.y, placement.translation.z}},
                 {"rotation", {0.0f, std::sin(placement.turn / 2.0f), 0.0f, std::cos(placement.turn / 2.0f)}}};
    if (mirrored && mirroring == Mirroring::NodeScale) {
      node["scale"] = {placement.scale.x, placement.scale.y, placement.scale.z};
    } else if (mirrored) {
      node["mesh"] = writer.document["meshes"].size();
      // The control supplies its tangents in every variant: generated ones would get the mirrored w.
      const bool control = mirroring == Mirroring::CpuTwinKeepingHandedness;
      writer.mesh("model mirrored on the CPU " + std::to_string(index), mirroredOnCpu(model, placement.scale, control),
                  variant.suppliedTangents || control);
    }
    nodes.push_back(node);
  }
  writer.document["nodes"] = nodes;
  writer.document["scenes"] = {{{"nodes", {0, 1, 2, 3}}}};
  writer.document["scene"] = 0;
  const std::string binName = fs::path(file).stem().string() + ".bin";
  writer.document["buffers"] = {{{"uri", binName}, {"byteLength", writer.bin.size()}}};

  std::ofstream(directory / binName, std::ios::binary)
      .write(reinterpret_cast<const char*>(writer.bin.data()), static_cast<std::streamsize>(writer.bin.size()));
  std::ofstream(directory / file) << writer.document.dump(1);
  EXPECT_TRUE(output::writePng(directory / "base_color.png", kTextureWidth, kTextureHeight, baseColorTexels()).ok());
  EXPECT_TRUE(output::writePng(directory / "normal.png", kTextureWidth, kTextureHeight, normalTexels()).ok());
  return directory / file;
}

// --- rendering and comparing

struct Difference {
  double mean[3] = {0.0, 0.0, 0.0};  // per channel, in code values
  int largest = 0;
  std::size_t pixelsOverOne = 0;  // pixels with a channel differing by more than one code value
};

Difference compare(const output::ReadbackImage& a, const output::ReadbackImage& b) {
  Difference difference;
  const double pixels = double(a.width) * a.height;
  for (std::size_t pixel = 0; pixel < a.rgba8.size() / 4; ++pixel) {
    int worst = 0;
    for (std::size_t channel = 0; channel < 3; ++channel) {
      const int delta = std::abs(int(a.rgba8[pixel * 4 + channel]) - int(b.rgba8[pixel * 4 + channel]));
      difference.mean[channel] += delta / pixels;
      worst = std::max(worst, delta);
    }
    difference.largest = std::max(difference.largest, worst);
    if (worst > 1) ++difference.pixelsOverOne;
  }
  return difference;
}

// |a - b| x 16, for looking at.
void saveDifference(const output::ReadbackImage& a, const output::ReadbackImage& b, const std::string& name) {
  output::ReadbackImage difference = a;
  for (std::size_t index = 0; index < a.rgba8.size(); ++index) {
    difference.rgba8[index] =
        index % 4 == 3 ? 255 : static_cast<std::uint8_t>(std::min(255, 16 * std::abs(int(a.rgba8[index]) - int(b.rgba8[index]))));
  }
  saveForInspection(difference, name);
}

double luminance(const output::ReadbackImage& image, int centerX, int centerY, int radius) {
  double sum = 0.0;
  int count = 0;
  for (int y = centerY - radius; y <= centerY + radius; ++y) {
    for (int x = centerX - radius; x <= centerX + radius; ++x) {
      if (x < 0 || y < 0 || x >= int(image.width) || y >= int(image.height)) continue;
      const glm::vec3 color = pixelFromSrgb(image, static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y));
      sum += 0.2126 * color.r + 0.7152 * color.g + 0.0722 * color.b;
      ++count;
    }
  }
  return count == 0 ? 0.0 : sum / count;
}

class NegativeScaleTest : public GpuTest {
 protected:
  static constexpr VkExtent2D kExtent{320, 200};

  void SetUp() override {
    GpuTest::SetUp();
    if (HasFatalFailure()) return;
    auto baked = passes::bakeEnvironment(context(), testSky(), fastEnvironmentSettings());
    ASSERT_TRUE(baked.ok()) << baked.error().message;
    environment_ = std::make_unique<passes::Environment>(std::move(baked).value());
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    directory_ = fs::path(::testing::TempDir()) / "salamander_negative_scale" / info->name();
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }

  void TearDown() override {
    environment_.reset();
    GpuTest::TearDown();
  }

  static renderer::CameraState camera(const Variant& variant) {
    renderer::CameraState camera;
    camera.eye = {variant.doubleSided ? 0.6f : 0.0f, 2.1f, variant.doubleSided ? -5.0f : 5.0f};
    camera.target = {0.0f, 0.45f, 0.0f};
    camera.yfov = glm::radians(45.0f);
    camera.znear = 0.1f;
    camera.zfar = 40.0f;
    return camera;
  }

  // The sun from the right and a little in front, so that the shadows fall beside the models on the floor.
  static renderer::RenderSettings settings() {
    renderer::RenderSettings settings;
    settings.sun.azimuthDegrees = 70.0f;
    settings.sun.elevationDegrees = 35.0f;
    settings.exposureEv = -1.0f;
    return settings;
  }

  struct Renders {
    // [path][view]: path 0 raster, 1 visibility; view 0 final, 1 normal.
    output::ReadbackImage images[2][2];
    output::ReadbackImage withoutShadows;  // raster, final view, shadows off
  };

  // Loads `path` and renders it through both G-buffer paths.
  Renders render(const fs::path& file, const Variant& variant) {
    Renders renders;
    auto loaded = scene::loadGltf(file, {.useTextureCache = false, .useGeometryCache = false});
    EXPECT_TRUE(loaded.ok()) << (loaded.ok() ? "" : loaded.error().message);
    if (!loaded) return renders;
    EXPECT_TRUE(loaded->warnings.empty()) << loaded->warnings.front();
    auto uploaded = upload::GpuScene::upload(context(), *loaded);
    EXPECT_TRUE(uploaded.ok()) << (uploaded.ok() ? "" : uploaded.error().message);
    if (!uploaded) return renders;
    const upload::GpuScene scene = std::move(uploaded).value();
    auto session = output::HeadlessSession::create(context(), scene, *environment_,
                                                   {.extent = kExtent, .format = VK_FORMAT_R8G8B8A8_SRGB, .shadowResolution = 1024});
    EXPECT_TRUE(session.ok()) << (session.ok() ? "" : session.error().message);
    if (!session) return renders;
    renderer::Renderer& renderer = (*session)->renderer();
    EXPECT_TRUE(renderer.visibilityAvailable() || !context().capabilities().isLavapipe);
    for (int path = 0; path < 2; ++path) {
      for (int view = 0; view < 2; ++view) {
        renderer::RenderSettings settings = this->settings();
        settings.gbuffer = path == 0 ? renderer::GBufferPath::Raster : renderer::GBufferPath::Visibility;
        settings.debugView = view == 0 ? shared::kViewFinal : shared::kViewNormal;
        renders.images[path][view] = (*session)->render(2, camera(variant), settings);
      }
    }
    renderer::RenderSettings settings = this->settings();
    settings.shadows = false;
    renders.withoutShadows = (*session)->render(2, camera(variant), settings);
    return renders;
  }

  // Renders the mirrored scene and its twins and checks that the mirrored nodes show the twin's surface.
  void check(const Variant& variant) {
    const Renders mirrored = render(writeScene(directory_, "mirrored.gltf", variant, Mirroring::NodeScale), variant);
    const Renders twin = render(writeScene(directory_, "twin.gltf", variant, Mirroring::CpuTwin), variant);
    const Renders control =
        render(writeScene(directory_, "control.gltf", variant, Mirroring::CpuTwinKeepingHandedness), variant);
    ASSERT_FALSE(mirrored.images[0][0].rgba8.empty());
    ASSERT_FALSE(twin.images[0][0].rgba8.empty());
    ASSERT_FALSE(control.images[0][0].rgba8.empty());
    const char* pathNames[2] = {"raster", "visibility"};
    const char* viewNames[2] = {"final", "normal"};
    // A BLEND model is not in the G-buffer: its normal view shows the floor alone.
    const int views = variant.blend ? 1 : 2;
    for (int path = 0; path < 2; ++path) {
      for (int view = 0; view < views; ++view) {
        const std::string name = "negative_scale_" + variant.name + "_" + pathNames[path] + "_" + viewNames[view];
        SCOPED_TRACE(name);
        const output::ReadbackImage& image = mirrored.images[path][view];
        const output::ReadbackImage& reference = twin.images[path][view];
        saveForInspection(image, name + "_mirrored");
        saveForInspection(reference, name + "_twin");
        saveDifference(image, reference, name + "_difference_x16");
        const Difference difference = compare(image, reference);
        const Difference controlDifference = compare(image, control.images[path][view]);
        std::printf("%s: mirrored node vs CPU twin: mean (1/255) %.4f %.4f %.4f, largest %d, %zu pixels > 1; "
                    "vs twin keeping w: mean %.3f %.3f %.3f\n",
                    name.c_str(), difference.mean[0], difference.mean[1], difference.mean[2], difference.largest,
                    difference.pixelsOverOne, controlDifference.mean[0], controlDifference.mean[1], controlDifference.mean[2]);
        // On lavapipe the images are identical but for one code value at a few pixels (the visibility path's
        // barycentrics, computed from the corners in the other order). The bounds leave room for that
        // rounding; every fault this guards against moved the means by >= 0.19 and some pixel by >= 129
        // (the shadow pass without the mirrored front face), the pre-fix normals and handedness by 2-10.
        for (int channel = 0; channel < 3; ++channel) {
          EXPECT_LT(difference.mean[channel], 0.05) << "channel " << channel;
        }
        EXPECT_LE(difference.largest, 2);
        // The control: the handedness shows (the normal map tilts the other way on both mirrored models);
        // measured 4.8 to 11 over the three channels.
        EXPECT_GT(controlDifference.mean[0] + controlDifference.mean[1] + controlDifference.mean[2], 3.0);
        if (path == 0 && view == 0) saveDifference(image, control.images[path][view], name + "_control_difference_x16");
      }
    }
    if (variant.blend) return;  // BLEND draws cast no shadow
    // Every model's sphere shadows the floor where the sun projects its centre.
    const renderer::CameraState view = camera(variant);
    const glm::mat4 viewProjection =
        view.projection(float(kExtent.width) / float(kExtent.height)) * view.view();
    const glm::vec3 towardsSun = [] {
      const renderer::SunSettings sun = settings().sun;
      const float azimuth = glm::radians(sun.azimuthDegrees), elevation = glm::radians(sun.elevationDegrees);
      return glm::vec3(std::cos(elevation) * std::sin(azimuth), std::sin(elevation), std::cos(elevation) * std::cos(azimuth));
    }();
    saveForInspection(mirrored.withoutShadows, "negative_scale_" + variant.name + "_raster_final_no_shadows");
    for (const ModelNode& node : kModelNodes) {
      const glm::vec3 shadow = node.translation - towardsSun * (node.translation.y / towardsSun.y);
      const glm::vec4 clip = viewProjection * glm::vec4(shadow, 1.0f);
      const int x = static_cast<int>((clip.x / clip.w * 0.5f + 0.5f) * float(kExtent.width));
      const int y = static_cast<int>((clip.y / clip.w * 0.5f + 0.5f) * float(kExtent.height));
      const double lit = luminance(mirrored.withoutShadows, x, y, 2);
      const double shadowed = luminance(mirrored.images[0][0], x, y, 2);
      std::printf("shadow of the model at x = %.2f: pixel (%d, %d), luminance %.4f shadowed, %.4f without shadows\n",
                  node.translation.x, x, y, shadowed, lit);
      EXPECT_LT(shadowed, 0.6 * lit) << "the model at x = " << node.translation.x << " casts no shadow at (" << x << ", " << y << ")";
    }
  }

  std::unique_ptr<passes::Environment> environment_;
  fs::path directory_;
};

TEST_F(NegativeScaleTest, SuppliedTangentsShowTheCpuMirroredSurface) { check({.name = "supplied"}); }
TEST_F(NegativeScaleTest, GeneratedTangentsShowTheCpuMirroredSurface) {
  check({.name = "generated", .suppliedTangents = false});
}
TEST_F(NegativeScaleTest, BlendedMaterialShowsTheCpuMirroredSurface) { check({.name = "blend", .blend = true}); }
TEST_F(NegativeScaleTest, DoubleSidedBackFacesShowTheCpuMirroredSurface) {
  check({.name = "double_sided", .doubleSided = true});
}

}  // namespace
}  // namespace salamander::test
