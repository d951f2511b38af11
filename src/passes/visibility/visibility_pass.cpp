#include "passes/visibility/visibility_pass.h"

#include <algorithm>
#include <bit>
#include <cstring>

#include "gpu/upload.h"
#include "passes/common/material_pipeline.h"
#include "passes/common/recording.h"
#include "shared/bindings.h"
#include "shared/visibility_types.h"

namespace salamander::passes {

namespace {

constexpr VkShaderStageFlags kPushStages =
    VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;

std::uint32_t tilesAlong(std::uint32_t pixels) {
  return (pixels + shared::kVisibilityTileSize - 1) / shared::kVisibilityTileSize;
}

// The draw table's entries, in GpuDraw::drawIndex order; one empty entry for an empty scene, so that the
// descriptors stay valid.
std::vector<shared::DrawData> drawTableOf(const upload::GpuScene& scene) {
  std::vector<shared::DrawData> draws;
  draws.reserve(std::max<std::size_t>(scene.opaqueDraws.size(), 1));
  for (const upload::GpuDraw& draw : scene.opaqueDraws) {
    draws.push_back({.model = draw.world,
                     .firstIndex = draw.firstIndex,
                     .vertexOffset = draw.vertexOffset,
                     .materialIndex = draw.material,
                     .flags = draw.mirrored ? shared::kDrawMirrored : 0u});
  }
  if (draws.empty()) draws.push_back({});
  return draws;
}

}  // namespace

Result<VisibilityIdLayout> visibilityIdLayout(const upload::GpuScene& scene) {
  const std::uint64_t draws = scene.opaqueDraws.size();
  // drawBits holds every index below `draws` and leaves the all-ones index unused, so that no id equals
  // kVisibilityNone; at least one bit, so that the primitive shift stays below 32.
  const std::uint32_t drawBits = std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::bit_width(draws)));
  if (drawBits >= 32) return makeError("visibility ids: {} opaque draws do not fit 32 bits", draws);
  const std::uint32_t primitiveBits = 32 - drawBits;
  std::uint64_t mostTriangles = 0;
  for (const upload::GpuDraw& draw : scene.opaqueDraws) mostTriangles = std::max<std::uint64_t>(mostTriangles, draw.indexCount / 3);
  if (mostTriangles > (std::uint64_t{1} << primitiveBits)) {
    return makeError("visibility ids: {} draws leave {} bits for primitives, but a draw has {} triangles", draws,
                     primitiveBits, mostTriangles);
  }
  return VisibilityIdLayout{.primitiveBits = primitiveBits};
}

Result<VisibilityPass> VisibilityPass::create(gpu::GpuContext& context, const SharedLayouts& layouts,
                                              const upload::GpuScene& scene, std::uint32_t framesInFlight) {
  auto ids = visibilityIdLayout(scene);
  if (!ids) return ids.error();
  VisibilityPass pass;
  pass.context_ = &context;
  pass.scene_ = &scene;
  pass.ids_ = *ids;
  pass.materialCount_ = static_cast<std::uint32_t>(scene.materialSets.size());

  const std::vector<shared::DrawData> draws = drawTableOf(scene);
  auto drawTable = gpu::Buffer::create(context, {.size = draws.size() * sizeof(shared::DrawData),
                                                 .usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                 .category = gpu::MemoryCategory::Geometry,
                                                 .name = "visibility draw table"});
  if (!drawTable) return drawTable.error();
  pass.drawTable_ = std::move(drawTable).value();
  {
    gpu::Uploader uploader(context, pass.drawTable_.size());
    SALAMANDER_TRY(uploader.uploadBuffer(
        pass.drawTable_, 0, {reinterpret_cast<const std::uint8_t*>(draws.data()), draws.size() * sizeof(shared::DrawData)}));
  }
  // Animated scenes: one host-visible copy of the table per frame in flight, which a frame fills and copies
  // into the table when the transforms changed (addTo). Static scenes have none.
  pass.tableVersion_ = scene.transformVersion();
  if (scene.hasMovingOpaqueDraws()) {
    for (std::uint32_t slot = 0; slot < framesInFlight; ++slot) {
      auto staging = gpu::Buffer::create(context, {.size = pass.drawTable_.size(),
                                                   .usage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                                   .memory = gpu::MemoryUsage::Upload,
                                                   .category = gpu::MemoryCategory::Uniforms,
                                                   .name = "visibility draw table staging " + std::to_string(slot)});
      if (!staging) return staging.error();
      pass.tableStaging_.push_back(std::move(staging).value());
    }
  }
  // One bin per material plus the background bin (pixels without a surface).
  auto bins = gpu::Buffer::create(
      context, {.size = (VkDeviceSize{pass.materialCount_} + 1) * sizeof(shared::MaterialBin),
                .usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT |
                         VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                .category = gpu::MemoryCategory::RenderTargets,
                .name = "visibility material bins"});
  if (!bins) return bins.error();
  pass.bins_ = std::move(bins).value();

  const VkShaderStageFlags compute = VK_SHADER_STAGE_COMPUTE_BIT;
  pass.setTable_ = gpu::DescriptorTable(context,
                                        {{shared::kVisibilityImageBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, compute},
                                         {shared::kDrawTableBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, compute},
                                         {shared::kSceneIndicesBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, compute},
                                         {shared::kSceneVerticesBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, compute},
                                         {shared::kMaterialBinsBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, compute},
                                         {shared::kMaterialTilesBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, compute},
                                         {shared::kAlbedoStorageBinding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, compute},
                                         {shared::kNormalStorageBinding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, compute},
                                         {shared::kParametersStorageBinding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, compute},
                                         {shared::kEmissiveStorageBinding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, compute}},
                                        1, "visibility");

  pass.idSampler_ = gpu::createTexelSampler(context, "visibility id sampler");

  // Raster: the depth prepass's layout, plus the id output.
  pass.rasterLayout_ = gpu::createPipelineLayout(context, {layouts.frame, layouts.material},
                                                 sizeof(shared::DrawPushConstants), "visibility raster layout");
  const std::uint32_t explicitGradients = materialSpecialization(context).front();
  gpu::GraphicsPipelineDescription description{
      .name = "visibility (opaque)",
      .vertexShader = "visibility.vert",
      .fragmentShader = "visibility.frag",
      .layout = pass.rasterLayout_.get(),
      .colorFormats = {VK_FORMAT_R32_UINT},
      .depthFormat = VK_FORMAT_D32_SFLOAT,
      .depthTest = true,
      .depthWrite = true,
      .depthCompare = VK_COMPARE_OP_GREATER,
      .specialization = {explicitGradients, ids->primitiveBits},
  };
  auto opaque = gpu::createGraphicsPipeline(context, description);
  if (!opaque) return opaque.error();
  pass.opaquePipeline_ = std::move(opaque).value();
  description.name = "visibility (alpha mask)";
  description.vertexShader = "scene.vert";  // the mask needs the texture coordinates and colours
  description.fragmentShader = "visibility_mask.frag";
  auto mask = gpu::createGraphicsPipeline(context, description);
  if (!mask) return mask.error();
  pass.maskPipeline_ = std::move(mask).value();

  // Compute: one layout for the four steps (set 1, the material textures, is bound by the resolve only).
  pass.computeLayout_ = gpu::createPipelineLayout(context, {layouts.frame, layouts.material, pass.setTable_.layout()},
                                                  sizeof(shared::VisibilityPushConstants), "visibility compute layout");
  struct Step {
    gpu::UniquePipeline* pipeline;
    const char* shader;
    const char* name;
  };
  const Step steps[] = {{&pass.countPipeline_, "material_count.comp", "material count"},
                        {&pass.offsetsPipeline_, "material_offsets.comp", "material offsets"},
                        {&pass.scatterPipeline_, "material_scatter.comp", "material scatter"},
                        {&pass.resolvePipeline_, "material_resolve.comp", "material resolve"}};
  for (const Step& step : steps) {
    // constant 0: the resolve has no implicit derivatives, so it always samples with explicit gradients.
    auto pipeline = gpu::createComputePipeline(context, pass.computeLayout_.get(), step.shader, step.name, {1u});
    if (!pipeline) return pipeline.error();
    *step.pipeline = std::move(pipeline).value();
  }
  return pass;
}

Status VisibilityPass::bindTargets(const FrameTargets& targets) {
  const std::uint32_t tiles = tilesAlong(targets.extent.width) * tilesAlong(targets.extent.height);
  // A tile enters the list once per distinct bin it shows: at most one per pixel.
  const std::uint32_t perTile = std::min(shared::kVisibilityTileSize * shared::kVisibilityTileSize, materialCount_ + 1);
  tileCapacity_ = tiles * perTile;
  auto list = gpu::Buffer::create(*context_, {.size = VkDeviceSize{tileCapacity_} * sizeof(std::uint32_t),
                                              .usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                              .category = gpu::MemoryCategory::RenderTargets,
                                              .name = "visibility material tiles"});
  if (!list) return list.error();
  tiles_ = std::move(list).value();
  tilesState_ = {};
  const VkImageLayout storage = frame::accessState(frame::Use::StorageWriteCompute).layout;
  const std::vector<gpu::DescriptorWrite> writes = {
      gpu::imageWrite(shared::kVisibilityImageBinding, targets.visibility.view, idSampler_.get(),
                      frame::accessState(frame::Use::SampledCompute).layout),
      gpu::bufferWrite(shared::kDrawTableBinding, drawTable_.handle()),
      gpu::bufferWrite(shared::kSceneIndicesBinding, scene_->indices.handle()),
      gpu::bufferWrite(shared::kSceneVerticesBinding, scene_->vertices.handle()),
      gpu::bufferWrite(shared::kMaterialBinsBinding, bins_.handle()),
      gpu::bufferWrite(shared::kMaterialTilesBinding, tiles_.handle()),
      gpu::imageWrite(shared::kAlbedoStorageBinding, targets.albedo.storageView, VK_NULL_HANDLE, storage),
      gpu::imageWrite(shared::kNormalStorageBinding, targets.normal.storageView, VK_NULL_HANDLE, storage),
      gpu::imageWrite(shared::kParametersStorageBinding, targets.parameters.storageView, VK_NULL_HANDLE, storage),
      gpu::imageWrite(shared::kEmissiveStorageBinding, targets.emissive.storageView, VK_NULL_HANDLE, storage),
  };
  if (set_ == VK_NULL_HANDLE) {
    set_ = setTable_.allocate(writes, "visibility set");
  } else {
    setTable_.update(set_, writes);
  }
  return success();
}

void VisibilityPass::addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame) {
  using frame::Use;
  binsHandle_ = graph.importBuffer({.name = "visibility material bins", .buffer = bins_.handle(), .initial = binsState_});
  tilesHandle_ = graph.importBuffer({.name = "visibility material tiles", .buffer = tiles_.handle(), .initial = tilesState_});
  visibleMaterials_.clear();
  for (const upload::GpuDraw* draw : frame.opaqueDraws) visibleMaterials_.push_back(draw->material);
  std::sort(visibleMaterials_.begin(), visibleMaterials_.end());
  visibleMaterials_.erase(std::unique(visibleMaterials_.begin(), visibleMaterials_.end()), visibleMaterials_.end());
  visibleMaterials_.push_back(materialCount_);  // the background bin

  // Animated scenes: the draw table follows the draws' transforms. The table is shared by the frames in
  // flight: the graph orders this copy after the previous frame's resolve read it (drawTableState_), and the
  // staging copy it reads belongs to this frame's slot, whose previous frame has completed.
  const bool tableMoves = !tableStaging_.empty();
  drawTableHandle_ = {};
  if (tableMoves) {
    drawTableHandle_ = graph.importBuffer({.name = "visibility draw table", .buffer = drawTable_.handle(),
                                           .initial = drawTableState_});
  }
  if (tableMoves && scene_->transformVersion() != tableVersion_) {
    tableVersion_ = scene_->transformVersion();
    const gpu::Buffer& staging = tableStaging_.at(frame.slot);
    const std::vector<shared::DrawData> draws = drawTableOf(*scene_);
    std::memcpy(staging.mapped(), draws.data(), draws.size() * sizeof(shared::DrawData));
    staging.flush();
    // Host writes before the submission are visible to it: the staging copy needs no barrier of its own.
    const frame::BufferHandle stagingHandle =
        graph.importBuffer({.name = "visibility draw table staging", .buffer = staging.handle()});
    graph.addPass("visibility draw table", {}, {{stagingHandle, Use::TransferSource}, {drawTableHandle_, Use::TransferDestination}},
                  [this, &staging](VkCommandBuffer commandBuffer) {
                    const VkBufferCopy region{0, 0, drawTable_.size()};
                    vkCmdCopyBuffer(commandBuffer, staging.handle(), drawTable_.handle(), 1, &region);
                  });
  }

  graph.addPass("visibility", {{targets.depth.handle, Use::DepthAttachmentWrite}, {targets.visibility.handle, Use::ColorAttachmentWrite}},
                vertexReads(frame, Use::StorageBufferReadGraphics), [this, &targets, &frame](VkCommandBuffer commandBuffer) {
                  VkClearColorValue none{};
                  none.uint32[0] = shared::kVisibilityNone;
                  beginRendering(commandBuffer, targets.extent, {{targets.visibility.view, none}},
                                 DepthAttachment{.view = targets.depth.view, .clear = 0.0f});
                  vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, rasterLayout_.get(),
                                          shared::kFrameSet, 1, &frame.frameSet, 0, nullptr);
                  std::vector<const upload::GpuDraw*> opaque;
                  std::vector<const upload::GpuDraw*> masked;
                  for (const upload::GpuDraw* draw : frame.opaqueDraws) {
                    (draw->alphaMode == scene::AlphaMode::Mask ? masked : opaque).push_back(draw);
                  }
                  vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, opaquePipeline_.get());
                  drawScene(commandBuffer, rasterLayout_.get(), *frame.scene, opaque, MaterialBinding::None);
                  vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, maskPipeline_.get());
                  drawScene(commandBuffer, rasterLayout_.get(), *frame.scene, masked, MaterialBinding::Textures);
                  endRendering(commandBuffer);
                });

  graph.addPass("material bins reset", {}, {{binsHandle_, Use::TransferDestination}},
                [this](VkCommandBuffer commandBuffer) { vkCmdFillBuffer(commandBuffer, bins_.handle(), 0, VK_WHOLE_SIZE, 0); });

  const shared::VisibilityPushConstants constants{.materialIndex = 0,
                                                  .materialCount = materialCount_,
                                                  .primitiveBits = ids_.primitiveBits,
                                                  .tileCapacity = tileCapacity_};
  auto bindCompute = [this, constants](VkCommandBuffer commandBuffer, VkPipeline pipeline) {
    vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
    vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, computeLayout_.get(), shared::kVisibilitySet,
                            1, &set_, 0, nullptr);
    vkCmdPushConstants(commandBuffer, computeLayout_.get(), kPushStages, 0, sizeof(constants), &constants);
  };
  // Every compute step binds set 2, which holds the draw table: where the table moves, each declares reading
  // it (synchronization validation counts the descriptors a pipeline uses, not only what the resolve reads).
  // Likewise the posed vertices the resolve reads, where the skinning pass wrote them.
  auto withTable = [this, tableMoves, &frame](std::vector<frame::BufferUse> uses) {
    if (tableMoves) uses.push_back({drawTableHandle_, frame::Use::StorageBufferReadCompute});
    return vertexReads(frame, frame::Use::StorageBufferReadCompute, std::move(uses));
  };
  const std::uint32_t columns = tilesAlong(targets.extent.width);
  const std::uint32_t rows = tilesAlong(targets.extent.height);
  graph.addPass("material count", {{targets.visibility.handle, Use::SampledCompute}},
                withTable({{binsHandle_, Use::StorageBufferReadWriteCompute}}),
                [this, bindCompute, columns, rows](VkCommandBuffer commandBuffer) {
                  bindCompute(commandBuffer, countPipeline_.get());
                  vkCmdDispatch(commandBuffer, columns, rows, 1);
                });
  graph.addPass("material offsets", {}, withTable({{binsHandle_, Use::StorageBufferReadWriteCompute}}),
                [this, bindCompute](VkCommandBuffer commandBuffer) {
                  bindCompute(commandBuffer, offsetsPipeline_.get());
                  vkCmdDispatch(commandBuffer, 1, 1, 1);
                });
  graph.addPass("material scatter", {{targets.visibility.handle, Use::SampledCompute}},
                withTable({{binsHandle_, Use::StorageBufferReadWriteCompute}, {tilesHandle_, Use::StorageBufferWriteCompute}}),
                [this, bindCompute, columns, rows](VkCommandBuffer commandBuffer) {
                  bindCompute(commandBuffer, scatterPipeline_.get());
                  vkCmdDispatch(commandBuffer, columns, rows, 1);
                });

  std::vector<frame::ImageUse> resolved = {{targets.visibility.handle, Use::SampledCompute}};
  for (const TargetImage* target : {&targets.albedo, &targets.normal, &targets.parameters, &targets.emissive}) {
    resolved.push_back({target->handle, Use::StorageWriteCompute});
  }
  graph.addPass("material resolve", resolved,
                withTable({{binsHandle_, Use::IndirectCommandRead},
                           {binsHandle_, Use::StorageBufferReadCompute},
                           {tilesHandle_, Use::StorageBufferReadCompute}}),
                [this, &frame, constants](VkCommandBuffer commandBuffer) {
                  vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, resolvePipeline_.get());
                  const VkDescriptorSet frameSet = frame.frameSet;
                  vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, computeLayout_.get(),
                                          shared::kFrameSet, 1, &frameSet, 0, nullptr);
                  vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, computeLayout_.get(),
                                          shared::kVisibilitySet, 1, &set_, 0, nullptr);
                  // The visible materials, then the background bin (index materialCount_; it samples no
                  // texture, but set 1 is part of the pipeline's interface: any material's set will do).
                  for (std::uint32_t material : visibleMaterials_) {
                    const VkDescriptorSet textures = frame.scene->materialSets[material == materialCount_ ? 0 : material];
                    vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, computeLayout_.get(),
                                            shared::kMaterialSet, 1, &textures, 0, nullptr);
                    shared::VisibilityPushConstants perMaterial = constants;
                    perMaterial.materialIndex = material;
                    vkCmdPushConstants(commandBuffer, computeLayout_.get(), kPushStages, 0, sizeof(perMaterial), &perMaterial);
                    vkCmdDispatchIndirect(commandBuffer, bins_.handle(), VkDeviceSize{material} * sizeof(shared::MaterialBin));
                  }
                });
}

void VisibilityPass::finishFrame(const frame::RenderGraph& graph) {
  binsState_ = graph.finalState(binsHandle_);
  tilesState_ = graph.finalState(tilesHandle_);
  if (drawTableHandle_.valid()) drawTableState_ = graph.finalState(drawTableHandle_);
}

}  // namespace salamander::passes
