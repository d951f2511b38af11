#include "passes/common/recording.h"
#include "gpu/device_commands.h"

#include "shared/bindings.h"
#include "shared/material_extension_types.h"

namespace salamander::passes {

void beginRendering(VkCommandBuffer commandBuffer, VkExtent2D extent, const std::vector<ColorAttachment>& colors,
                    std::optional<DepthAttachment> depth, std::uint32_t layerCount) {
  std::vector<VkRenderingAttachmentInfo> colorInfos;
  for (const ColorAttachment& color : colors) {
    VkRenderingAttachmentInfo info{
        .sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
        .imageView = color.view,
        .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
        .loadOp = color.clear ? VK_ATTACHMENT_LOAD_OP_CLEAR
                  : color.discardPrevious ? VK_ATTACHMENT_LOAD_OP_DONT_CARE
                                          : VK_ATTACHMENT_LOAD_OP_LOAD,
        .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
    };
    if (color.clear) info.clearValue.color = *color.clear;
    colorInfos.push_back(info);
  }
  VkRenderingAttachmentInfo depthInfo{};
  if (depth) {
    depthInfo = {
        .sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
        .imageView = depth->view,
        .imageLayout = depth->readOnly ? VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL : VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
        .loadOp = depth->clear ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD,
        .storeOp = depth->readOnly ? VK_ATTACHMENT_STORE_OP_NONE : VK_ATTACHMENT_STORE_OP_STORE,
    };
    if (depth->clear) depthInfo.clearValue.depthStencil = {*depth->clear, 0};
  }
  VkRenderingInfo rendering{
      .sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
      .renderArea = {{0, 0}, extent},
      .layerCount = layerCount,
      .colorAttachmentCount = static_cast<std::uint32_t>(colorInfos.size()),
      .pColorAttachments = colorInfos.data(),
      .pDepthAttachment = depth ? &depthInfo : nullptr,
  };
  gpu::deviceCommands().beginRendering(commandBuffer, &rendering);
  const VkViewport viewport{0.0f, 0.0f, static_cast<float>(extent.width), static_cast<float>(extent.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, extent};
  vkCmdSetViewport(commandBuffer, 0, 1, &viewport);
  vkCmdSetScissor(commandBuffer, 0, 1, &scissor);
  gpu::deviceCommands().setCullMode(commandBuffer, VK_CULL_MODE_NONE);
  gpu::deviceCommands().setFrontFace(commandBuffer, VK_FRONT_FACE_COUNTER_CLOCKWISE);
}

void endRendering(VkCommandBuffer commandBuffer) { gpu::deviceCommands().endRendering(commandBuffer); }

void drawScene(VkCommandBuffer commandBuffer, VkPipelineLayout layout, const upload::GpuScene& scene,
               std::span<const upload::GpuDraw* const> draws, MaterialBinding materials, std::uint32_t cascadeIndex) {
  if (draws.empty()) return;
  vkCmdBindIndexBuffer(commandBuffer, scene.indices.handle(), 0, VK_INDEX_TYPE_UINT32);
  std::uint32_t boundMaterial = UINT32_MAX;
  VkCullModeFlags cullMode = VK_CULL_MODE_FLAG_BITS_MAX_ENUM;
  VkFrontFace frontFace = VK_FRONT_FACE_MAX_ENUM;
  for (const upload::GpuDraw* draw : draws) {
    const VkCullModeFlags wantedCull = draw->doubleSided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT;
    if (wantedCull != cullMode) gpu::deviceCommands().setCullMode(commandBuffer, cullMode = wantedCull);
    const VkFrontFace wantedFront = draw->mirrored ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE;
    if (wantedFront != frontFace) gpu::deviceCommands().setFrontFace(commandBuffer, frontFace = wantedFront);
    if (materials != MaterialBinding::None && draw->material != boundMaterial) {
      boundMaterial = draw->material;
      VkDescriptorSet set = scene.materialSets[draw->material];
      vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, shared::kMaterialSet, 1, &set, 0,
                              nullptr);
      if (materials == MaterialBinding::TexturesAndExtensions) {
        VkDescriptorSet extensions = scene.extensionSets[draw->material];
        vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, shared::kExtensionSet, 1,
                                &extensions, 0, nullptr);
      }
    }
    const shared::DrawPushConstants push{
        .model = draw->world,
        .vertexAddress = scene.vertices.address(),
        .materialIndex = draw->material,
        .cascadeIndex = cascadeIndex,
        .drawIndex = draw->drawIndex,
        .firstTriangle = draw->firstIndex / 3,
    };
    vkCmdPushConstants(commandBuffer, layout,
                       VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT, 0,
                       sizeof(push), &push);
    vkCmdDrawIndexed(commandBuffer, draw->indexCount, 1, draw->firstIndex, draw->vertexOffset, 0);
  }
}

}  // namespace salamander::passes
