#include "upload/gpu_scene.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <cstring>
#include <map>

#include <glm/gtc/packing.hpp>

#include "core/check.h"
#include "core/log.h"
#include "gpu/upload.h"
#include "scene/mip_chain.h"
#include "scene/texture_cache.h"
#include "shared/bindings.h"
#include "upload/material_extensions.h"
#include "upload/material_samplers.h"
#include "upload/sheen_lut.h"

namespace salamander::upload {

namespace {

using shared::MaterialData;

// `slotAnisotropy(slot)`: the shader anisotropy of that slot's sampler (0 for a slot without texture).
template <typename SlotAnisotropy>
MaterialData toShared(const scene::Material& material, const SlotAnisotropy& slotAnisotropy) {
  MaterialData data{
      .baseColorFactor = material.baseColorFactor,
      .emissiveFactor = material.emissiveFactor * material.emissiveStrength,
      .metallicFactor = material.metallicFactor,
      .roughnessFactor = material.roughnessFactor,
      .normalScale = material.normalScale,
      .occlusionStrength = material.occlusionStrength,
      .alphaCutoff = material.alphaCutoff,
      .alphaMode = static_cast<std::uint32_t>(material.alphaMode),
      .doubleSided = material.doubleSided ? 1u : 0u,
      .textureFlags = 0,
      .padding = 0,
  };
  const scene::TextureSlot* slots[5] = {&material.baseColor, &material.metallicRoughness, &material.normal,
                                        &material.occlusion, &material.emissive};
  const std::uint32_t flags[5] = {shared::kHasBaseColorTexture, shared::kHasMetallicRoughnessTexture,
                                  shared::kHasNormalTexture, shared::kHasOcclusionTexture, shared::kHasEmissiveTexture};
  for (int slot = 0; slot < 5; ++slot) {
    data.transforms[slot] = textureTransformData(*slots[slot], slotAnisotropy(*slots[slot]));
    if (slots[slot]->texture >= 0) data.textureFlags |= flags[slot];
  }
  return data;
}

template <typename T>
std::span<const std::uint8_t> bytesOf(const std::vector<T>& values) {
  return {reinterpret_cast<const std::uint8_t*>(values.data()), values.size() * sizeof(T)};
}

// The levels of one GPU texture of an image: its size and the uploader's StagingFill writing mip 0 and then
// the chain of one colour space. Pixels left in a texture cache entry are read from it straight into
// staging (scene/texture_cache.h); an entry that cannot be read any more (changed in place since it was
// verified) gives magenta with a warning, as an undecodable file gives a checker: a broken texture never
// fails a load. Pixels in memory are copied, their chain made here if nobody made it (images from
// elsewhere than the glTF loader). The fill refers to `image` and `held`, which must outlive the upload.
struct TextureLevels {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  gpu::Uploader::StagingFill fill;
};

TextureLevels textureLevels(const scene::Image& image, scene::ColorSpace space, scene::Image& held) {
  if (image.cachedPixels && image.cachedPixels->holds(space)) {
    return {image.width, image.height, [&image, space](std::span<std::uint8_t> staging) {
              std::string problem;
              if (!image.cachedPixels->readLevels(space, staging, problem)) {
                log::warn("image '{}': {}; the texture shows magenta instead", image.name, problem);
                const std::uint8_t magenta[4] = {255, 0, 255, 255};
                for (std::size_t texel = 0; texel + 4 <= staging.size(); texel += 4) {
                  std::memcpy(staging.data() + texel, magenta, 4);
                }
              }
              return success();
            }};
  }
  const scene::Image* source = &image;
  if (image.cachedPixels) {  // an entry without this colour space's chain: into memory, the chain made below
    held.name = image.name;
    if (std::string problem; !image.cachedPixels->load(held, problem)) {
      log::warn("image '{}': {}; the texture shows magenta instead", image.name, problem);
      held = scene::Image{.name = image.name, .width = 1, .height = 1, .rgba8 = {255, 0, 255, 255}, .isFallback = true};
    }
    source = &held;
  }
  if (source->mipChain(space).size() != scene::mipChainBytes(source->width, source->height)) {
    held.mipChain(space) = scene::generateMipChain(source->width, source->height, source->rgba8, space);
  }
  const std::span<const std::uint8_t> levelZero = source->rgba8;
  const std::span<const std::uint8_t> chain =
      held.mipChain(space).empty() ? std::span<const std::uint8_t>(source->mipChain(space)) : held.mipChain(space);
  SALAMANDER_CHECK(levelZero.size() == std::uint64_t{source->width} * source->height * 4,
                   "a texture's level 0 does not match its size");
  return {source->width, source->height, [levelZero, chain](std::span<std::uint8_t> staging) {
            std::memcpy(staging.data(), levelZero.data(), levelZero.size());
            if (!chain.empty()) std::memcpy(staging.data() + levelZero.size(), chain.data(), chain.size());
            return success();
          }};
}

// The defaults an extension slot without texture samples: white (linear or sRGB) or the flat normal.
struct DefaultTextures {
  std::uint32_t whiteLinear = 0;
  std::uint32_t whiteSrgb = 0;
  std::uint32_t flatNormal = 0;
};

// The KHR_materials_* half of every material (upload/material_extensions.h): the extension table and one
// set-3 descriptor set per material table entry. `textureFor(slot, srgb, fallback)` gives a slot's texture
// (index into scene.textures) and glTF sampler, creating the texture on first use.
template <typename SlotAnisotropy, typename TextureFor>
Status uploadExtensions(gpu::GpuContext& context, gpu::Uploader& uploader,
                        const std::vector<scene::Material>& materials, const SlotAnisotropy& slotAnisotropy, DefaultTextures defaults, const TextureFor& textureFor,
                        bool sampleViewer, GpuScene& scene) {
  std::vector<shared::MaterialExtensionData> data;
  for (const scene::Material& material : materials) data.push_back(toExtensionData(material, slotAnisotropy));
  auto buffer = gpu::Buffer::create(context, {.size = data.size() * sizeof(shared::MaterialExtensionData),
                                              .usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                                       VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                              .category = gpu::MemoryCategory::Geometry,
                                              .name = "material extension table"});
  if (!buffer) return buffer.error();
  scene.materialExtensions = std::move(buffer).value();
  SALAMANDER_TRY(uploader.uploadBuffer(scene.materialExtensions, 0, bytesOf(data)));
  // The sheen tables, only for a scene with a sheen material (the binding gets the white default otherwise).
  VkImageView sheenView = scene.textures[defaults.whiteLinear].view();
  if (std::any_of(materials.begin(), materials.end(), [](const scene::Material& m) { return m.extensions.sheen; })) {
    // Under the viewer's convention, its sheen (upload/sheen_lut.h says how and why).
    const std::vector<glm::vec2> table =
        sheenLookupTable(kSheenLutSize, sampleViewer ? SheenConvention::SampleViewer : SheenConvention::Physical);
    std::vector<std::uint16_t> halves;
    for (const glm::vec2& entry : table) {
      halves.push_back(static_cast<std::uint16_t>(glm::packHalf1x16(entry.x)));
      halves.push_back(static_cast<std::uint16_t>(glm::packHalf1x16(entry.y)));
    }
    auto image = gpu::Image::create(context, {.format = VK_FORMAT_R16G16_SFLOAT,
                                              .extent = {kSheenLutSize, kSheenLutSize},
                                              .mipLevels = 1,
                                              .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                              .category = gpu::MemoryCategory::Textures,
                                              .name = "sheen tables"});
    if (!image) return image.error();
    SALAMANDER_TRY(uploader.uploadImage(*image, bytesOf(halves)));
    scene.textures.push_back(std::move(image).value());
    sheenView = scene.textures.back().view();
  }
  // Clamped, not repeated: the tables' edges are cos 0 / 1 and roughness 0 / 1.
  scene.samplers.push_back(gpu::createSampler(context, {.addressU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                                        .addressV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                                        .maxLod = 0.0f,
                                                        .name = "sheen table sampler"}));
  const VkSampler sheenSampler = scene.samplers.back().get();
  scene.extensionTable = gpu::DescriptorTable(context, extensionSetBindings(),
                                              static_cast<std::uint32_t>(materials.size()), "material extensions");
  for (const scene::Material& material : materials) {
    std::vector<gpu::DescriptorWrite> writes = {
        gpu::bufferWrite(shared::kExtensionTableBinding, scene.materialExtensions.handle())};
    const auto slots = scene::extensionTextureSlots(material);
    for (std::uint32_t index = 0; index < slots.size(); ++index) {
      const bool srgb = slots[index].colorSpace == scene::ColorSpace::Srgb;
      const std::uint32_t binding = extensionTextureBinding(index);
      const std::uint32_t fallback = binding == shared::kClearcoatNormalTextureBinding
                                         ? defaults.flatNormal
                                         : (srgb ? defaults.whiteSrgb : defaults.whiteLinear);
      auto texture = textureFor(*slots[index].slot, srgb, fallback);
      if (!texture) return texture.error();
      const std::size_t sampler = texture->second < 0 ? 0 : static_cast<std::size_t>(texture->second) + 1;
      writes.push_back(gpu::imageWrite(binding, scene.textures[texture->first].view(),
                                       scene.samplers.at(sampler).get(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL));
    }
    writes.push_back(gpu::imageWrite(shared::kSheenLutBinding, sheenView, sheenSampler,
                                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL));
    scene.extensionSets.push_back(scene.extensionTable.allocate(writes, "material extensions " + material.name));
  }
  return success();
}

}  // namespace

Result<GpuScene> GpuScene::upload(gpu::GpuContext& context, const scene::CpuScene& cpu, const UploadOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  GpuScene gpuScene;
  gpu::Uploader uploader(context);

  // --- geometry. Empty scenes still get one-element buffers so that descriptors stay valid. The deformed
  // instances' posed vertices follow the file's (upload/gpu_deformation.h).
  const scene::DeformationLayout deformationLayout = scene::layoutDeformation(cpu);
  auto plan = planDeformation(cpu, deformationLayout, static_cast<std::uint32_t>(cpu.vertices.size()));
  if (!plan) return plan.error();
  {
    const std::size_t vertexBytes =
        std::max<std::size_t>(cpu.vertices.size() + plan->outputVertexCount, 1) * sizeof(scene::Vertex);
    auto vertices = gpu::Buffer::create(context, {.size = vertexBytes,
                                                  // TRANSFER_SRC: the posed vertices can be read back (tests, tools).
                                                  .usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                                           VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                                  .category = gpu::MemoryCategory::Geometry,
                                                  .name = cpu.name + " vertices"});
    if (!vertices) return vertices.error();
    gpuScene.vertices = std::move(vertices).value();
    const std::size_t indexBytes = std::max<std::size_t>(cpu.indices.size(), 1) * sizeof(std::uint32_t);
    auto indices = gpu::Buffer::create(context, {.size = indexBytes,
                                                 .usage = VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                                          VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                 .category = gpu::MemoryCategory::Geometry,
                                                 .name = cpu.name + " indices"});
    if (!indices) return indices.error();
    gpuScene.indices = std::move(indices).value();
    SALAMANDER_TRY(uploader.uploadBuffer(gpuScene.vertices, 0, bytesOf(cpu.vertices)));
    SALAMANDER_TRY(uploader.uploadBuffer(gpuScene.indices, 0, bytesOf(cpu.indices)));
  }
  const std::vector<std::uint32_t> instanceFirstJob = plan->instanceFirstJob;
  std::vector<std::uint32_t> jobOutputs;
  for (const shared::DeformJob& job : plan->jobs) jobOutputs.push_back(job.outputVertex);
  {
    scene::DeformationFrame posed;
    if (options.deformation == nullptr && !deformationLayout.empty()) {
      scene::poseDeformation(cpu, deformationLayout, {}, posed);
    }
    auto deformation = uploadDeformation(context, uploader, cpu, deformationLayout, std::move(plan).value(),
                                         options.deformation != nullptr ? *options.deformation : posed,
                                         gpuScene.vertices);
    if (!deformation) return deformation.error();
    gpuScene.deformation = std::move(deformation).value();
  }

  // --- textures: one GPU image per (image, colour space) actually used by a material slot, every mip
  // copied from the CPU (mips 1.. from scene::Image::mipChains; nothing is generated on the device).
  const std::uint8_t white[4] = {255, 255, 255, 255};
  const std::uint8_t flatNormal[4] = {128, 128, 255, 255};
  // Level 0 and the chain come from `fill`, which writes them straight into staging memory.
  auto createTextureFrom = [&](std::uint32_t width, std::uint32_t height, std::uint64_t laterLevelsBytes,
                               const gpu::Uploader::StagingFill& fill, bool srgb,
                               const std::string& name) -> Result<std::uint32_t> {
    const VkExtent2D extent{width, height};
    SALAMANDER_CHECK(gpu::mipCountFor(extent) == scene::mipLevelCount(width, height) &&
                         laterLevelsBytes == scene::mipChainBytes(width, height),
                     "a texture's mip chain does not match its size");
    auto image = gpu::Image::create(context, {.format = srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM,
                                              .extent = extent,
                                              .mipLevels = gpu::mipCountFor(extent),
                                              .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                              .category = gpu::MemoryCategory::Textures,
                                              .name = name});
    if (!image) return image.error();
    SALAMANDER_TRY(uploader.uploadImage(*image, std::uint64_t{width} * height * 4, laterLevelsBytes, fill));
    gpuScene.textures.push_back(std::move(image).value());
    return static_cast<std::uint32_t>(gpuScene.textures.size() - 1);
  };
  auto createTexture = [&](std::uint32_t width, std::uint32_t height, std::span<const std::uint8_t> levelZero,
                           std::span<const std::uint8_t> laterLevels, bool srgb,
                           const std::string& name) -> Result<std::uint32_t> {
    SALAMANDER_CHECK(levelZero.size() == std::uint64_t{width} * height * 4, "a texture's level 0 does not match its size");
    return createTextureFrom(width, height, laterLevels.size(), [&](std::span<std::uint8_t> staging) {
      std::memcpy(staging.data(), levelZero.data(), levelZero.size());
      if (!laterLevels.empty()) std::memcpy(staging.data() + levelZero.size(), laterLevels.data(), laterLevels.size());
      return success();
    }, srgb, name);
  };
  auto whiteSrgb = createTexture(1, 1, white, {}, true, "default white (sRGB)");
  if (!whiteSrgb) return whiteSrgb.error();
  auto whiteLinear = createTexture(1, 1, white, {}, false, "default white");
  if (!whiteLinear) return whiteLinear.error();
  auto normalDefault = createTexture(1, 1, flatNormal, {}, false, "default flat normal");
  if (!normalDefault) return normalDefault.error();

  std::map<std::pair<int, bool>, std::uint32_t> imageTextures;
  auto textureFor = [&](const scene::TextureSlot& slot, bool srgb, std::uint32_t fallback) -> Result<std::pair<std::uint32_t, int>> {
    if (slot.texture < 0) return std::pair<std::uint32_t, int>{fallback, -1};
    const scene::Texture& texture = cpu.textures.at(static_cast<std::size_t>(slot.texture));
    if (texture.image < 0) return std::pair<std::uint32_t, int>{fallback, texture.sampler};
    const auto key = std::make_pair(texture.image, srgb);
    if (auto found = imageTextures.find(key); found != imageTextures.end()) {
      return std::pair<std::uint32_t, int>{found->second, texture.sampler};
    }
    const scene::Image& image = cpu.images.at(static_cast<std::size_t>(texture.image));
    scene::Image held;
    const TextureLevels levels = textureLevels(image, srgb ? scene::ColorSpace::Srgb : scene::ColorSpace::Linear, held);
    auto created = createTextureFrom(levels.width, levels.height, scene::mipChainBytes(levels.width, levels.height),
                                     levels.fill, srgb, image.name);
    if (!created) return created.error();
    imageTextures[key] = *created;
    return std::pair<std::uint32_t, int>{*created, texture.sampler};
  };

  // --- samplers: [0] the default (a texture without sampler), then one per glTF sampler; the mapping and
  // both conventions in upload/material_samplers.h.
  const FilteringConvention convention =
      options.sampleViewerFiltering ? FilteringConvention::SampleViewer : FilteringConvention::Gltf;
  std::vector<float> shaderAnisotropy;  // MaterialSampler::shaderAnisotropy, per entry of gpuScene.samplers
  auto createMaterialSampler = [&](const scene::Sampler& sampler, std::string name) {
    MaterialSampler mapped = materialSampler(sampler, convention);
    mapped.description.name = std::move(name);
    gpuScene.samplers.push_back(gpu::createSampler(context, mapped.description));
    shaderAnisotropy.push_back(mapped.shaderAnisotropy);
  };
  createMaterialSampler(scene::Sampler{}, "default material sampler");
  for (std::size_t index = 0; index < cpu.samplers.size(); ++index) {
    createMaterialSampler(cpu.samplers[index], "sampler " + std::to_string(index));
  }

  // --- materials: the file's, then the glTF default material last.
  std::vector<scene::Material> materials = cpu.materials;
  materials.push_back(scene::Material{.name = "default material"});
  std::vector<MaterialData> materialData;
  auto slotAnisotropy = [&](const scene::TextureSlot& slot) {
    if (slot.texture < 0) return 0.0f;
    const int sampler = cpu.textures.at(static_cast<std::size_t>(slot.texture)).sampler;
    return shaderAnisotropy.at(sampler < 0 ? 0 : static_cast<std::size_t>(sampler) + 1);
  };
  for (const scene::Material& material : materials) materialData.push_back(toShared(material, slotAnisotropy));
  auto materialBuffer = gpu::Buffer::create(context, {.size = materialData.size() * sizeof(MaterialData),
                                                      .usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                      .category = gpu::MemoryCategory::Geometry,
                                                      .name = cpu.name + " material table"});
  if (!materialBuffer) return materialBuffer.error();
  gpuScene.materials = std::move(materialBuffer).value();
  SALAMANDER_TRY(uploader.uploadBuffer(gpuScene.materials, 0, bytesOf(materialData)));

  // --- meshlet ids, one per triangle (at least one entry: a buffer is never empty).
  std::vector<std::uint32_t> meshletIds = cpu.meshlets.triangleMeshlets;
  if (meshletIds.size() != cpu.indices.size() / 3) meshletIds.assign(cpu.indices.size() / 3, 0u);
  if (meshletIds.empty()) meshletIds.push_back(0u);
  auto meshletBuffer = gpu::Buffer::create(context, {.size = meshletIds.size() * sizeof(std::uint32_t),
                                                     .usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                     .category = gpu::MemoryCategory::Geometry,
                                                     .name = cpu.name + " meshlet ids"});
  if (!meshletBuffer) return meshletBuffer.error();
  gpuScene.meshletIds = std::move(meshletBuffer).value();
  SALAMANDER_TRY(uploader.uploadBuffer(gpuScene.meshletIds, 0, bytesOf(meshletIds)));

  // Compute too: the visibility path's material resolve samples the same sets (passes/visibility).
  const VkShaderStageFlags fragment = VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;
  gpuScene.materialTable = gpu::DescriptorTable(
      context,
      {{shared::kBaseColorTextureBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fragment},
       {shared::kMetallicRoughnessTextureBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fragment},
       {shared::kNormalTextureBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fragment},
       {shared::kOcclusionTextureBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fragment},
       {shared::kEmissiveTextureBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fragment}},
      static_cast<std::uint32_t>(materials.size()), "material textures");
  for (const scene::Material& material : materials) {
    // The slots in scene::materialTextureSlots' order, which also gives each one's colour space.
    const std::uint32_t bindings[5] = {shared::kBaseColorTextureBinding, shared::kMetallicRoughnessTextureBinding,
                                       shared::kNormalTextureBinding, shared::kOcclusionTextureBinding,
                                       shared::kEmissiveTextureBinding};
    const std::uint32_t fallbacks[5] = {*whiteSrgb, *whiteLinear, *normalDefault, *whiteLinear, *whiteSrgb};
    const auto slots = scene::materialTextureSlots(material);
    std::vector<gpu::DescriptorWrite> writes;
    for (std::size_t index = 0; index < slots.size(); ++index) {
      const bool srgb = slots[index].colorSpace == scene::ColorSpace::Srgb;
      auto texture = textureFor(*slots[index].slot, srgb, fallbacks[index]);
      if (!texture) return texture.error();
      const std::size_t sampler = texture->second < 0 ? 0 : static_cast<std::size_t>(texture->second) + 1;
      writes.push_back(gpu::imageWrite(bindings[index], gpuScene.textures[texture->first].view(),
                                       gpuScene.samplers.at(sampler).get(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL));
    }
    gpuScene.materialSets.push_back(gpuScene.materialTable.allocate(writes, "material " + material.name));
  }
  SALAMANDER_TRY(uploadExtensions(context, uploader, materials, slotAnisotropy,
                                  {*whiteLinear, *whiteSrgb, *normalDefault}, textureFor,
                                  options.sampleViewerFiltering, gpuScene));
  uploader.flush();

  // --- draws
  const std::uint32_t defaultMaterial = static_cast<std::uint32_t>(materials.size() - 1);
  std::vector<bool> moving(cpu.instances.size(), false);
  for (const std::uint32_t instance : options.movingInstances) {
    SALAMANDER_CHECK(instance < cpu.instances.size(), "a moving instance is out of range");
    moving[instance] = true;
  }
  for (std::uint32_t instanceIndex = 0; instanceIndex < cpu.instances.size(); ++instanceIndex) {
    const scene::MeshInstance& instance = cpu.instances[instanceIndex];
    const scene::Mesh& mesh = cpu.meshes.at(static_cast<std::size_t>(instance.mesh));
    std::uint32_t job = instanceFirstJob[instanceIndex];
    for (const scene::Primitive& primitive : mesh.primitives) {
      if (primitive.indexCount == 0) continue;
      // A deformed instance draws its posed vertices (its jobs follow its drawn primitives in order).
      const bool deformed = job != std::numeric_limits<std::uint32_t>::max();
      const std::int32_t vertexOffset =
          static_cast<std::int32_t>(deformed ? jobOutputs.at(job++) : primitive.vertexOffset);
      const std::uint32_t materialIndex =
          primitive.material < 0 ? defaultMaterial : static_cast<std::uint32_t>(primitive.material);
      const scene::Material& material = materials[materialIndex];
      GpuDraw draw{
          .firstIndex = primitive.firstIndex,
          .indexCount = primitive.indexCount,
          .vertexOffset = vertexOffset,
          .material = materialIndex,
          .world = instance.world,
          .previousWorld = instance.world,
          .worldBounds = deformed ? instance.deformedBounds : primitive.bounds.transformed(instance.world),
          .objectBounds = primitive.bounds,
          .instance = instanceIndex,
          .doubleSided = material.doubleSided,
          .mirrored = instance.mirrored,
          .alphaMode = material.alphaMode,
          .shadingExtensions = material.extensions.any(),
      };
      const DrawList kind = material.alphaMode == scene::AlphaMode::Blend ? DrawList::Blend
                            : material.extensions.transmission   ? DrawList::Transmission
                                                                 : DrawList::Opaque;
      std::vector<GpuDraw>& list = gpuScene.drawList(kind);
      draw.drawIndex = static_cast<std::uint32_t>(list.size());
      if (moving[instanceIndex]) {
        gpuScene.movingDraws_.push_back({.list = kind, .index = draw.drawIndex});
        gpuScene.movingOpaqueDraws_ = gpuScene.movingOpaqueDraws_ || kind == DrawList::Opaque;
      }
      list.push_back(draw);
    }
  }
  gpuScene.lights = cpu.lights;
  gpuScene.cameras = cpu.cameras;
  gpuScene.bounds = cpu.bounds;
  gpuScene.statistics = {.nodes = cpu.nodes.size(),
                         .primitives = cpu.primitiveCount(),
                         .triangles = cpu.triangleCount(),
                         .materials = cpu.materials.size(),
                         .textures = cpu.textures.size(),
                         .uploadedBytes = uploader.bytesUploaded(),
                         .movingDraws = gpuScene.movingDraws_.size()};
  gpuScene.timings.uploadMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  log::info("uploaded '{}': {} draws ({} blended, {} transmissive), {} textures, {:.1f} MiB in {:.0f} ms", cpu.name,
            gpuScene.opaqueDraws.size() + gpuScene.blendDraws.size() + gpuScene.transmissionDraws.size(),
            gpuScene.blendDraws.size(), gpuScene.transmissionDraws.size(), gpuScene.textures.size(),
            static_cast<double>(uploader.bytesUploaded()) / (1024.0 * 1024.0), gpuScene.timings.uploadMs);
  return gpuScene;
}

std::vector<GpuDraw>& GpuScene::drawList(DrawList list) {
  switch (list) {
    case DrawList::Blend: return blendDraws;
    case DrawList::Transmission: return transmissionDraws;
    case DrawList::Opaque: break;
  }
  return opaqueDraws;
}

void GpuScene::updateTransforms(const scene::CpuScene& scene) {
  for (const DrawReference& reference : movingDraws_) {
    GpuDraw& draw = drawList(reference.list)[reference.index];
    const glm::mat4& world = scene.instances.at(draw.instance).world;
    draw.previousWorld = draw.world;
    draw.world = world;
    draw.mirrored = glm::determinant(world) < 0.0f;
    const scene::MeshInstance& instance = scene.instances.at(draw.instance);
    draw.worldBounds = instance.deformed ? instance.deformedBounds : draw.objectBounds.transformed(world);
  }
  bounds = scene.bounds;
  ++transformVersion_;
}

void GpuScene::updateDeformation(const scene::DeformationFrame& frame) {
  if (deformation.empty()) return;
  SALAMANDER_CHECK(frame.jointMatrices.size() == deformation.jointMatrixCount &&
                       frame.jointNormalMatrices.size() == deformation.jointMatrixCount &&
                       frame.weights.size() == deformation.weightCount,
                   "a deformation pose of another layout");
  deformation.frame = frame;
  ++deformation.version;
}

}  // namespace salamander::upload
