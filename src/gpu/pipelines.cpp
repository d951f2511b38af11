#include "gpu/pipelines.h"

#include <cstdlib>
#include <cstring>

#include "core/check.h"
#include "core/files.h"

namespace salamander::gpu {

namespace {

struct ShaderModule {
  VkDevice device;
  VkShaderModule module = VK_NULL_HANDLE;
  ~ShaderModule() {
    if (module) vkDestroyShaderModule(device, module, nullptr);
  }
};

// The vertex stages that draw the scene pull vertices through their buffer device address; a device
// without it gets their variant that reads them from the frame set's vertex binding (see
// gpu/device_features.h).
std::string shaderVariant(const GpuContext& context, const std::string& fileName) {
  if (context.profile().bufferDeviceAddress) return fileName;
  if (fileName == "scene.vert") return "scene_no_bda.vert";
  if (fileName == "shadow.vert") return "shadow_no_bda.vert";
  if (fileName == "visibility.vert") return "visibility_no_bda.vert";
  return fileName;
}

Result<VkShaderModule> createShaderModule(GpuContext& context, const std::string& fileName) {
  auto code = loadSpirv(shaderVariant(context, fileName));
  if (!code) return code.error();
  VkShaderModuleCreateInfo info{
      .sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO,
      .codeSize = code->size() * sizeof(std::uint32_t),
      .pCode = code->data(),
  };
  VkShaderModule module = VK_NULL_HANDLE;
  VK_CHECK(vkCreateShaderModule(context.device(), &info, nullptr, &module));
  context.setName(module, VK_OBJECT_TYPE_SHADER_MODULE, fileName);
  return module;
}

struct Specialization {
  std::vector<VkSpecializationMapEntry> entries;
  VkSpecializationInfo info{};
  explicit Specialization(const std::vector<std::uint32_t>& values) {
    for (std::uint32_t index = 0; index < values.size(); ++index) {
      entries.push_back({.constantID = index, .offset = index * 4u, .size = 4});
    }
    info = {.mapEntryCount = static_cast<std::uint32_t>(entries.size()),
            .pMapEntries = entries.data(),
            .dataSize = values.size() * 4,
            .pData = values.data()};
  }
};

}  // namespace

std::filesystem::path shaderDirectory() {
  if (const char* overridden = std::getenv("SALAMANDER_SHADER_DIR")) return overridden;
  // Next to the executable first (a relocated build, the GPU machine), then the build tree.
  std::error_code code;
  const auto executable = std::filesystem::read_symlink("/proc/self/exe", code);
  if (!code) {
    for (auto candidate : {executable.parent_path() / "shaders", executable.parent_path().parent_path() / "shaders"}) {
      if (std::filesystem::is_directory(candidate, code)) return candidate;
    }
  }
  return SALAMANDER_SHADER_DIR;
}

Result<std::vector<std::uint32_t>> loadSpirv(const std::string& shaderFileName) {
  const auto path = shaderDirectory() / (shaderFileName + ".spv");
  auto bytes = readBinaryFile(path);
  if (!bytes) return bytes.error();
  if (bytes->empty() || bytes->size() % 4 != 0) return makeError("{}: not a SPIR-V module", path.string());
  std::vector<std::uint32_t> words(bytes->size() / 4);
  std::memcpy(words.data(), bytes->data(), bytes->size());
  if (words[0] != 0x07230203u) return makeError("{}: not a SPIR-V module (bad magic)", path.string());
  return words;
}

UniquePipelineLayout createPipelineLayout(GpuContext& context, const std::vector<VkDescriptorSetLayout>& setLayouts,
                                          std::uint32_t pushConstantBytes, const std::string& name) {
  VkPushConstantRange range{
      .stageFlags = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT,
      .offset = 0,
      .size = pushConstantBytes,
  };
  VkPipelineLayoutCreateInfo info{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
      .setLayoutCount = static_cast<std::uint32_t>(setLayouts.size()),
      .pSetLayouts = setLayouts.data(),
      .pushConstantRangeCount = pushConstantBytes ? 1u : 0u,
      .pPushConstantRanges = &range,
  };
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreatePipelineLayout(context.device(), &info, nullptr, &layout));
  context.setName(layout, VK_OBJECT_TYPE_PIPELINE_LAYOUT, name);
  return UniquePipelineLayout(context, layout, vkDestroyPipelineLayout);
}

Result<UniquePipeline> createGraphicsPipeline(GpuContext& context, const GraphicsPipelineDescription& description) {
  auto vertex = createShaderModule(context, description.vertexShader);
  if (!vertex) return vertex.error();
  ShaderModule vertexModule{context.device(), *vertex};
  ShaderModule fragmentModule{context.device()};
  if (!description.fragmentShader.empty()) {
    auto fragment = createShaderModule(context, description.fragmentShader);
    if (!fragment) return fragment.error();
    fragmentModule.module = *fragment;
  }
  Specialization specialization(description.specialization);
  std::vector<VkPipelineShaderStageCreateInfo> stages = {{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
      .stage = VK_SHADER_STAGE_VERTEX_BIT,
      .module = vertexModule.module,
      .pName = "main",
      .pSpecializationInfo = &specialization.info,
  }};
  if (fragmentModule.module) {
    stages.push_back({
        .sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
        .stage = VK_SHADER_STAGE_FRAGMENT_BIT,
        .module = fragmentModule.module,
        .pName = "main",
        .pSpecializationInfo = &specialization.info,
    });
  }
  VkPipelineVertexInputStateCreateInfo vertexInput{.sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  VkPipelineInputAssemblyStateCreateInfo inputAssembly{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO,
      .topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST,
  };
  VkPipelineViewportStateCreateInfo viewport{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO, .viewportCount = 1, .scissorCount = 1};
  VkPipelineRasterizationStateCreateInfo rasterization{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO,
      .depthClampEnable = description.depthClamp && context.capabilities().depthClamp,
      .polygonMode = VK_POLYGON_MODE_FILL,
      .cullMode = VK_CULL_MODE_NONE,
      .frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE,
      .depthBiasEnable = description.depthBias,
      .lineWidth = 1.0f,
  };
  VkPipelineMultisampleStateCreateInfo multisample{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO,
      .rasterizationSamples = VK_SAMPLE_COUNT_1_BIT,
  };
  VkPipelineDepthStencilStateCreateInfo depthStencil{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO,
      .depthTestEnable = description.depthTest,
      .depthWriteEnable = description.depthWrite,
      .depthCompareOp = description.depthCompare,
  };
  std::vector<VkPipelineColorBlendAttachmentState> blendAttachments(
      description.colorFormats.size(),
      {.blendEnable = VK_FALSE,
       .colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                         VK_COLOR_COMPONENT_A_BIT});
  if (description.alphaBlend && !blendAttachments.empty()) {
    blendAttachments[0].blendEnable = VK_TRUE;
    blendAttachments[0].srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
    blendAttachments[0].dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    blendAttachments[0].colorBlendOp = VK_BLEND_OP_ADD;
    blendAttachments[0].srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    blendAttachments[0].dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    blendAttachments[0].alphaBlendOp = VK_BLEND_OP_ADD;
  }
  VkPipelineColorBlendStateCreateInfo colorBlend{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO,
      .attachmentCount = static_cast<std::uint32_t>(blendAttachments.size()),
      .pAttachments = blendAttachments.data(),
  };
  std::vector<VkDynamicState> dynamicStates = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR,
                                               VK_DYNAMIC_STATE_CULL_MODE, VK_DYNAMIC_STATE_FRONT_FACE};
  if (description.depthBias) dynamicStates.push_back(VK_DYNAMIC_STATE_DEPTH_BIAS);
  VkPipelineDynamicStateCreateInfo dynamic{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO,
      .dynamicStateCount = static_cast<std::uint32_t>(dynamicStates.size()),
      .pDynamicStates = dynamicStates.data(),
  };
  VkPipelineRenderingCreateInfo rendering{
      .sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO,
      .colorAttachmentCount = static_cast<std::uint32_t>(description.colorFormats.size()),
      .pColorAttachmentFormats = description.colorFormats.data(),
      .depthAttachmentFormat = description.depthFormat,
  };
  VkGraphicsPipelineCreateInfo info{
      .sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO,
      .pNext = &rendering,
      .stageCount = static_cast<std::uint32_t>(stages.size()),
      .pStages = stages.data(),
      .pVertexInputState = &vertexInput,
      .pInputAssemblyState = &inputAssembly,
      .pViewportState = &viewport,
      .pRasterizationState = &rasterization,
      .pMultisampleState = &multisample,
      .pDepthStencilState = &depthStencil,
      .pColorBlendState = &colorBlend,
      .pDynamicState = &dynamic,
      .layout = description.layout,
  };
  VkPipeline pipeline = VK_NULL_HANDLE;
  VK_CHECK(vkCreateGraphicsPipelines(context.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
  context.setName(pipeline, VK_OBJECT_TYPE_PIPELINE, description.name);
  return UniquePipeline(context, pipeline, vkDestroyPipeline);
}

Result<UniquePipeline> createComputePipeline(GpuContext& context, VkPipelineLayout layout,
                                             const std::string& shaderFileName, const std::string& name,
                                             const std::vector<std::uint32_t>& specialization) {
  auto module = createShaderModule(context, shaderFileName);
  if (!module) return module.error();
  ShaderModule computeModule{context.device(), *module};
  Specialization constants(specialization);
  VkComputePipelineCreateInfo info{
      .sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO,
      .stage = {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                .stage = VK_SHADER_STAGE_COMPUTE_BIT,
                .module = computeModule.module,
                .pName = "main",
                .pSpecializationInfo = &constants.info},
      .layout = layout,
  };
  VkPipeline pipeline = VK_NULL_HANDLE;
  VK_CHECK(vkCreateComputePipelines(context.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
  context.setName(pipeline, VK_OBJECT_TYPE_PIPELINE, name);
  return UniquePipeline(context, pipeline, vkDestroyPipeline);
}

}  // namespace salamander::gpu
