#include "passes/skinning/skinning_pass.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "shared/skinning_types.h"

namespace salamander::passes {

Result<std::optional<SkinningPass>> SkinningPass::create(gpu::GpuContext& context, const upload::GpuScene& scene,
                                                         std::uint32_t framesInFlight) {
  const upload::GpuDeformation& deformation = scene.deformation;
  if (deformation.empty()) return std::optional<SkinningPass>{};
  SkinningPass pass;
  pass.scene_ = &scene;
  const VkShaderStageFlags compute = VK_SHADER_STAGE_COMPUTE_BIT;
  pass.table_ = gpu::DescriptorTable(context,
                                     {{shared::kSkinningVerticesBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, compute},
                                      {shared::kSkinningInfluencesBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, compute},
                                      {shared::kSkinningMorphDeltasBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, compute},
                                      {shared::kSkinningJobsBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, compute},
                                      {shared::kSkinningJointMatricesBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, compute},
                                      {shared::kSkinningWeightsBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, compute},
                                      {shared::kSkinningPreviousBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, compute}},
                                     framesInFlight, "skinning");
  pass.layout_ = gpu::createPipelineLayout(context, {pass.table_.layout()}, sizeof(shared::SkinningPushConstants),
                                           "skinning layout");
  auto pipeline = gpu::createComputePipeline(context, pass.layout_.get(), "skinning.comp", "skinning");
  if (!pipeline) return pipeline.error();
  pass.pipeline_ = std::move(pipeline).value();

  const VkDeviceSize jointBytes = std::max<VkDeviceSize>(2ull * deformation.jointMatrixCount * sizeof(glm::mat4), 64);
  const VkDeviceSize weightBytes = std::max<VkDeviceSize>(deformation.weightCount * sizeof(float), 16);
  for (std::uint32_t index = 0; index < framesInFlight; ++index) {
    Slot slot;
    auto joints = gpu::Buffer::create(context, {.size = jointBytes,
                                                .usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                                .memory = gpu::MemoryUsage::Upload,
                                                .category = gpu::MemoryCategory::Uniforms,
                                                .name = "joint matrices " + std::to_string(index)});
    if (!joints) return joints.error();
    slot.joints = std::move(joints).value();
    auto weights = gpu::Buffer::create(context, {.size = weightBytes,
                                                 .usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                                 .memory = gpu::MemoryUsage::Upload,
                                                 .category = gpu::MemoryCategory::Uniforms,
                                                 .name = "morph weights " + std::to_string(index)});
    if (!weights) return weights.error();
    slot.weights = std::move(weights).value();
    slot.set = pass.table_.allocate({gpu::bufferWrite(shared::kSkinningVerticesBinding, scene.vertices.handle()),
                                     gpu::bufferWrite(shared::kSkinningInfluencesBinding, deformation.influences.handle()),
                                     gpu::bufferWrite(shared::kSkinningMorphDeltasBinding, deformation.morphDeltas.handle()),
                                     gpu::bufferWrite(shared::kSkinningJobsBinding, deformation.jobs.handle()),
                                     gpu::bufferWrite(shared::kSkinningJointMatricesBinding, slot.joints.handle()),
                                     gpu::bufferWrite(shared::kSkinningWeightsBinding, slot.weights.handle()),
                                     gpu::bufferWrite(shared::kSkinningPreviousBinding,
                                                      deformation.previousPositions.handle())},
                                    "skinning set " + std::to_string(index));
    pass.slots_.push_back(std::move(slot));
  }
  return std::optional<SkinningPass>{std::move(pass)};
}

SkinningPass::Handles SkinningPass::addTo(frame::RenderGraph& graph, std::uint32_t slotIndex) {
  const upload::GpuDeformation& deformation = scene_->deformation;
  Slot& slot = slots_.at(slotIndex);
  const scene::DeformationFrame& pose = deformation.frame;
  if (!pose.jointMatrices.empty()) {
    const std::size_t matrixBytes = pose.jointMatrices.size() * sizeof(glm::mat4);
    std::memcpy(slot.joints.mapped(), pose.jointMatrices.data(), matrixBytes);
    std::memcpy(slot.joints.mapped() + matrixBytes, pose.jointNormalMatrices.data(), matrixBytes);
    slot.joints.flush();
  }
  if (!pose.weights.empty()) {
    std::memcpy(slot.weights.mapped(), pose.weights.data(), pose.weights.size() * sizeof(float));
    slot.weights.flush();
  }
  handles_.vertices = graph.importBuffer({.name = "scene vertices",
                                          .buffer = scene_->vertices.handle(),
                                          .initial = verticesState_});
  handles_.previousPositions = graph.importBuffer({.name = "previous positions",
                                                   .buffer = deformation.previousPositions.handle(),
                                                   .initial = previousState_});
  const shared::SkinningPushConstants push{.jobCount = deformation.jobCount,
                                           .jointMatrixCount = deformation.jointMatrixCount,
                                           .resetHistory = resetHistory_ ? 1u : 0u,
                                           .jobBase = 0};
  resetHistory_ = false;
  const VkDescriptorSet set = slot.set;
  const std::uint32_t groupsPerJob = (deformation.maxJobVertices + shared::kSkinningGroupSize - 1) / shared::kSkinningGroupSize;
  graph.addPass("skinning", {},
                {{handles_.vertices, frame::Use::StorageBufferReadWriteCompute},
                 {handles_.previousPositions, frame::Use::StorageBufferReadWriteCompute}},
                [this, set, push, groupsPerJob](VkCommandBuffer commandBuffer) {
                  vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.get());
                  vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.get(), 0, 1, &set, 0,
                                          nullptr);
                  // The guaranteed maxComputeWorkGroupCount[1] is 65535: one dispatch per 65535 jobs.
                  constexpr std::uint32_t kJobsPerDispatch = 65535;
                  for (std::uint32_t base = 0; base < push.jobCount; base += kJobsPerDispatch) {
                    shared::SkinningPushConstants chunk = push;
                    chunk.jobBase = base;
                    vkCmdPushConstants(commandBuffer, layout_.get(),
                                       VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT,
                                       0, sizeof(chunk), &chunk);
                    vkCmdDispatch(commandBuffer, groupsPerJob, std::min(kJobsPerDispatch, push.jobCount - base), 1);
                  }
                });
  return handles_;
}

void SkinningPass::finishFrame(const frame::RenderGraph& graph) {
  if (!handles_.vertices.valid()) return;
  verticesState_ = graph.finalState(handles_.vertices);
  previousState_ = graph.finalState(handles_.previousPositions);
  handles_ = {};
}

}  // namespace salamander::passes
