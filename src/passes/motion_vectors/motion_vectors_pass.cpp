#include "passes/motion_vectors/motion_vectors_pass.h"

#include <vector>

#include "gpu/device_commands.h"
#include "gpu/upload.h"
#include "passes/common/recording.h"
#include "shared/bindings.h"
#include "shared/frame_types.h"
#include "shared/temporal_types.h"

namespace salamander::passes {

bool MotionVectorsPass::supported(gpu::GpuContext& context) {
  VkFormatProperties properties{};
  vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), kFormat, &properties);
  const VkFormatFeatureFlags needed =
      VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT;
  return (properties.optimalTilingFeatures & needed) == needed;
}

Result<MotionVectorsPass> MotionVectorsPass::create(gpu::GpuContext& context, const SharedLayouts& layouts,
                                                    const upload::GpuScene& scene) {
  if (!supported(context)) return makeError("the device cannot write R16G16_SFLOAT storage images");
  MotionVectorsPass pass;
  pass.context_ = &context;
  pass.scene_ = &scene;
  pass.sampler_ = gpu::createSampler(context, {.magFilter = VK_FILTER_NEAREST,
                                               .minFilter = VK_FILTER_NEAREST,
                                               .mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                               .addressU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                               .addressV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                               .maxLod = 0.0f,
                                               .name = "motion vectors depth sampler"});
  const VkShaderStageFlags compute = VK_SHADER_STAGE_COMPUTE_BIT;
  pass.cameraTable_ = gpu::DescriptorTable(
      context,
      {{shared::kCameraMotionDepthBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, compute},
       {shared::kCameraMotionTargetBinding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, compute},
       {shared::kMotionViewHdrBinding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, compute}},
      2, "camera motion");
  pass.objectTable_ = gpu::DescriptorTable(
      context, {{shared::kObjectMotionPreviousBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT}}, 1,
      "object motion");
  pass.cameraLayout_ = gpu::createPipelineLayout(context, {layouts.frame, pass.cameraTable_.layout()}, 0,
                                                 "camera motion layout");
  pass.objectLayout_ = gpu::createPipelineLayout(context, {layouts.frame, pass.objectTable_.layout()},
                                                 sizeof(shared::ObjectMotionPushConstants), "object motion layout");
  auto camera = gpu::createComputePipeline(context, pass.cameraLayout_.get(), "camera_motion.comp", "camera motion");
  if (!camera) return camera.error();
  pass.cameraPipeline_ = std::move(camera).value();
  auto view = gpu::createComputePipeline(context, pass.cameraLayout_.get(), "motion_view.comp", "motion view");
  if (!view) return view.error();
  pass.viewPipeline_ = std::move(view).value();
  auto object = gpu::createGraphicsPipeline(context, {.name = "object motion",
                                                      .vertexShader = "object_motion.vert",
                                                      .fragmentShader = "object_motion.frag",
                                                      .layout = pass.objectLayout_.get(),
                                                      .colorFormats = {kFormat},
                                                      .depthFormat = VK_FORMAT_D32_SFLOAT,
                                                      .depthTest = true,
                                                      .depthWrite = false,
                                                      .depthCompare = VK_COMPARE_OP_EQUAL});
  if (!object) return object.error();
  pass.objectPipeline_ = std::move(object).value();
  VkBuffer previous = scene.deformation.previousPositions.handle();
  if (previous == VK_NULL_HANDLE) {
    auto placeholder = gpu::Buffer::create(context, {.size = 16,
                                                     .usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                                     .memory = gpu::MemoryUsage::DeviceLocal,
                                                     .category = gpu::MemoryCategory::Other,
                                                     .name = "object motion previous positions placeholder"});
    if (!placeholder) return placeholder.error();
    pass.placeholder_ = std::move(placeholder).value();
    previous = pass.placeholder_.handle();
  }
  pass.objectSet_ = pass.objectTable_.allocate({gpu::bufferWrite(shared::kObjectMotionPreviousBinding, previous)},
                                               "object motion set");
  return pass;
}

void MotionVectorsPass::release() {
  for (gpu::Image& image : images_) image = gpu::Image();
  lastStates_ = {};
  extent_ = {};
  depthView_ = VK_NULL_HANDLE;
  hdrView_ = VK_NULL_HANDLE;
  previousValid_ = false;
}

Status MotionVectorsPass::allocate(const FrameTargets& targets) {
  release();
  for (std::uint32_t index = 0; index < 2; ++index) {
    auto image = gpu::Image::create(*context_, {.format = kFormat,
                                                .extent = targets.extent,
                                                .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                                         VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                                         VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                                .category = gpu::MemoryCategory::RenderTargets,
                                                .name = "motion vectors " + std::to_string(index)});
    if (!image) return image.error();
    images_[index] = std::move(image).value();
  }
  extent_ = targets.extent;
  depthView_ = targets.depth.view;
  hdrView_ = targets.hdr.view;
  for (std::uint32_t index = 0; index < 2; ++index) {
    const std::vector<gpu::DescriptorWrite> writes = {
        gpu::imageWrite(shared::kCameraMotionDepthBinding, targets.depth.view, sampler_.get(),
                        frame::accessState(frame::Use::SampledDepthCompute).layout),
        gpu::imageWrite(shared::kCameraMotionTargetBinding, images_[index].view(), VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL),
        gpu::imageWrite(shared::kMotionViewHdrBinding, targets.hdr.view, VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL)};
    if (cameraSets_[index] == VK_NULL_HANDLE) {
      cameraSets_[index] = cameraTable_.allocate(writes, "camera motion set " + std::to_string(index));
    } else {
      cameraTable_.update(cameraSets_[index], writes);
    }
  }
  return success();
}

Result<MotionVectorsPass::Targets> MotionVectorsPass::addTo(frame::RenderGraph& graph, const FrameTargets& targets,
                                                           const PassFrame& frame,
                                                           std::span<const upload::GpuDraw* const> movedDraws) {
  if (targets.extent.width != extent_.width || targets.extent.height != extent_.height ||
      targets.depth.view != depthView_ || targets.hdr.view != hdrView_) {
    SALAMANDER_TRY(allocate(targets));
  }
  current_ ^= 1u;
  const std::uint32_t current = current_;
  const std::uint32_t previous = current ^ 1u;
  for (std::uint32_t index = 0; index < 2; ++index) {
    frame::AccessState initial = lastStates_[index];
    // This frame's target is fully rewritten; the previous one keeps what the previous frame wrote.
    if (index == current) initial.layout = VK_IMAGE_LAYOUT_UNDEFINED;
    handles_[index] = graph.importImage({.name = images_[index].name(), .image = images_[index].handle(),
                                         .range = images_[index].fullRange(), .initial = initial});
  }
  ran_ = true;
  // The previous target never written (just allocated) is in TAA's descriptor set, unused: give it a
  // layout and contents once (zeros; previousValid is false).
  if (lastStates_[previous].layout == VK_IMAGE_LAYOUT_UNDEFINED) {
    graph.addPass("motion vectors clear", {{handles_[previous], frame::Use::TransferDestination}}, {},
                  [image = images_[previous].handle()](VkCommandBuffer commandBuffer) {
                    const VkClearColorValue zero{};
                    const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
                    vkCmdClearColorImage(commandBuffer, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero, 1, &range);
                  });
  }
  graph.addPass("camera motion",
                {{targets.depth.handle, frame::Use::SampledDepthCompute},
                 {handles_[current], frame::Use::StorageWriteCompute}},
                {}, [this, current, &frame, extent = targets.extent](VkCommandBuffer commandBuffer) {
                  vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, cameraPipeline_.get());
                  const VkDescriptorSet sets[2] = {frame.frameSet, cameraSets_[current]};
                  vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, cameraLayout_.get(), 0, 2,
                                          sets, 0, nullptr);
                  vkCmdDispatch(commandBuffer, (extent.width + 7) / 8, (extent.height + 7) / 8, 1);
                });
  if (!movedDraws.empty()) {
    std::vector<frame::BufferUse> buffers = vertexReads(frame, frame::Use::StorageBufferReadGraphics);
    if (frame.previousPositions.valid()) buffers.push_back({frame.previousPositions, frame::Use::StorageBufferReadGraphics});
    std::vector<const upload::GpuDraw*> draws(movedDraws.begin(), movedDraws.end());
    graph.addPass(
        "object motion",
        {{targets.depth.handle, frame::Use::DepthAttachmentRead}, {handles_[current], frame::Use::ColorAttachmentReadWrite}},
        buffers, [this, current, draws = std::move(draws), &frame, &targets](VkCommandBuffer commandBuffer) {
          beginRendering(commandBuffer, targets.extent, {{images_[current].view(), std::nullopt}},
                         DepthAttachment{.view = targets.depth.view, .readOnly = true});
          vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, objectPipeline_.get());
          const VkDescriptorSet sets[2] = {frame.frameSet, objectSet_};
          vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, objectLayout_.get(), 0, 2, sets, 0,
                                  nullptr);
          vkCmdBindIndexBuffer(commandBuffer, scene_->indices.handle(), 0, VK_INDEX_TYPE_UINT32);
          const upload::GpuDeformation& deformation = scene_->deformation;
          for (const upload::GpuDraw* draw : draws) {
            gpu::deviceCommands().setCullMode(commandBuffer, draw->doubleSided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT);
            gpu::deviceCommands().setFrontFace(commandBuffer,
                                               draw->mirrored ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE);
            const glm::mat4& before = draw->previousWorld;
            const bool deformed = !deformation.empty() && draw->vertexOffset >= 0 &&
                                  static_cast<std::uint32_t>(draw->vertexOffset) >= deformation.firstPosedVertex;
            const shared::ObjectMotionPushConstants push{
                .model = draw->world,
                .previousModelRow0 = {before[0][0], before[1][0], before[2][0], before[3][0]},
                .previousModelRow1 = {before[0][1], before[1][1], before[2][1], before[3][1]},
                .previousModelRow2 = {before[0][2], before[1][2], before[2][2], before[3][2]},
                .deformed = deformed ? 1u : 0u,
                .firstPosedVertex = deformation.firstPosedVertex,
                .padding0 = 0,
                .padding1 = 0};
            vkCmdPushConstants(commandBuffer, objectLayout_.get(),
                               VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT, 0,
                               sizeof(push), &push);
            vkCmdDrawIndexed(commandBuffer, draw->indexCount, 1, draw->firstIndex, draw->vertexOffset, 0);
          }
          endRendering(commandBuffer);
        });
  }
  auto describe = [&](std::uint32_t index) {
    return TargetImage{.handle = handles_[index], .image = images_[index].handle(), .view = images_[index].view(),
                       .storageView = images_[index].view(), .format = kFormat};
  };
  const Targets result{.current = describe(current), .previous = describe(previous), .previousValid = previousValid_,
                       .index = current};
  previousValid_ = true;
  return result;
}

void MotionVectorsPass::addView(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame) const {
  const std::uint32_t current = current_;
  graph.addPass("motion view",
                {{handles_[current], frame::Use::StorageReadWriteCompute}, {targets.hdr.handle, frame::Use::StorageWriteCompute}},
                {}, [this, current, &frame, extent = targets.extent](VkCommandBuffer commandBuffer) {
                  vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, viewPipeline_.get());
                  const VkDescriptorSet sets[2] = {frame.frameSet, cameraSets_[current]};
                  vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, cameraLayout_.get(), 0, 2,
                                          sets, 0, nullptr);
                  vkCmdDispatch(commandBuffer, (extent.width + 7) / 8, (extent.height + 7) / 8, 1);
                });
}

void MotionVectorsPass::finishFrame(const frame::RenderGraph& graph) {
  if (!ran_) return;
  for (std::uint32_t index = 0; index < 2; ++index) lastStates_[index] = graph.finalState(handles_[index]);
  handles_ = {};
  ran_ = false;
}

VkDeviceSize MotionVectorsPass::bytes() const {
  VkDeviceSize total = 0;
  for (const gpu::Image& image : images_) {
    if (image) total += image.sizeInMemory();
  }
  return total;
}

}  // namespace salamander::passes
