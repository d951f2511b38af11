#include "ui/overlay.h"

#include <atomic>

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>

#include "core/check.h"
#include "core/log.h"
#include "output/image_file.h"

namespace salamander::ui {

void linkImguiStbImplementation();  // imgui_stb.cpp

namespace {

std::atomic<bool> overlayExists{false};

bool isSrgb(VkFormat format) {
  return format == VK_FORMAT_B8G8R8A8_SRGB || format == VK_FORMAT_R8G8B8A8_SRGB || format == VK_FORMAT_A8B8G8R8_SRGB_PACK32;
}

// ImGui's colours are sRGB-encoded values meant to be written as they are. An sRGB attachment encodes
// what the shader writes, so the style is decoded first (blending then happens in linear space).
void decodeStyleColours(ImGuiStyle& style) {
  for (ImVec4& colour : style.Colors) {
    colour.x = output::srgbToLinear(colour.x);
    colour.y = output::srgbToLinear(colour.y);
    colour.z = output::srgbToLinear(colour.z);
  }
}

void checkImguiVulkanResult(VkResult result) {
  if (result != VK_SUCCESS) ::salamander::detail::vulkanCheckFailed(result, "ImGui Vulkan backend", __FILE__, __LINE__);
}

}  // namespace

Result<std::unique_ptr<Overlay>> Overlay::create(gpu::GpuContext& context, const OverlayOptions& options) {
  SALAMANDER_CHECK(!overlayExists.exchange(true), "only one Overlay may exist (ImGui has one global context)");
  std::unique_ptr<Overlay> overlay(new Overlay(context));
  auto status = overlay->initialize(options);
  if (!status) return status.error();
  return overlay;
}

Status Overlay::initialize(const OverlayOptions& options) {
  SALAMANDER_CHECK(options.framesInFlight >= 2, "ImGui's Vulkan backend needs at least two frame buffers");
  options_ = options;
  linkImguiStbImplementation();
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  imguiContext_ = true;
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini in the working directory
  io.LogFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 4.0f;
  ImGui::GetStyle().Colors[ImGuiCol_WindowBg].w = 0.85f;
  if (isSrgb(options.outputFormat)) decodeStyleColours(ImGui::GetStyle());

  // The backend needs a pool for its font texture's descriptor set.
  const VkDescriptorPoolSize poolSize{.type = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, .descriptorCount = 4};
  const VkDescriptorPoolCreateInfo poolInfo{
      .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
      .flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT,
      .maxSets = 4,
      .poolSizeCount = 1,
      .pPoolSizes = &poolSize,
  };
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorPool(context_.device(), &poolInfo, nullptr, &pool));
  context_.setName(pool, VK_OBJECT_TYPE_DESCRIPTOR_POOL, "overlay descriptor pool");
  descriptorPool_ = gpu::UniqueDescriptorPool(context_, pool, vkDestroyDescriptorPool);

  // Load and store in the layout the graph gives ColorAttachmentReadWrite: no transition inside the pass.
  const VkImageLayout layout = frame::accessState(frame::Use::ColorAttachmentReadWrite).layout;
  const VkAttachmentDescription attachment{
      .format = options.outputFormat,
      .samples = VK_SAMPLE_COUNT_1_BIT,
      .loadOp = VK_ATTACHMENT_LOAD_OP_LOAD,
      .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
      .stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE,
      .stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE,
      .initialLayout = layout,
      .finalLayout = layout,
  };
  const VkAttachmentReference reference{.attachment = 0, .layout = layout};
  const VkSubpassDescription subpass{
      .pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS,
      .colorAttachmentCount = 1,
      .pColorAttachments = &reference,
  };
  const VkRenderPassCreateInfo renderPassInfo{
      .sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO,
      .attachmentCount = 1,
      .pAttachments = &attachment,
      .subpassCount = 1,
      .pSubpasses = &subpass,
  };
  VkRenderPass renderPass = VK_NULL_HANDLE;
  VK_CHECK(vkCreateRenderPass(context_.device(), &renderPassInfo, nullptr, &renderPass));
  context_.setName(renderPass, VK_OBJECT_TYPE_RENDER_PASS, "overlay render pass");
  renderPass_ = gpu::Unique<VkRenderPass>(context_, renderPass, vkDestroyRenderPass);

  if (options.window != nullptr) {
    // Installs ImGui's GLFW callbacks, which chain to the ones output::Window installed before.
    if (!ImGui_ImplGlfw_InitForVulkan(options.window, true)) return makeError("ImGui's GLFW backend failed to start");
    platformBackend_ = true;
  }
  ImGui_ImplVulkan_InitInfo info{};
  info.Instance = context_.instance();
  info.PhysicalDevice = context_.physicalDevice();
  info.Device = context_.device();
  info.QueueFamily = context_.queueFamily();
  info.Queue = context_.queue();
  info.DescriptorPool = pool;
  info.Subpass = 0;
  info.MinImageCount = 2;
  info.ImageCount = options.framesInFlight;  // buffer ring indexed per RenderDrawData call = per frame
  info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  info.CheckVkResultFn = checkImguiVulkanResult;
  if (!ImGui_ImplVulkan_Init(&info, renderPass)) return makeError("ImGui's Vulkan backend failed to start");
  rendererBackend_ = true;
  context_.immediateSubmit([](VkCommandBuffer commandBuffer) { ImGui_ImplVulkan_CreateFontsTexture(commandBuffer); },
                           "overlay font upload");
  ImGui_ImplVulkan_DestroyFontUploadObjects();
  return success();
}

Overlay::~Overlay() {
  context_.waitIdle();
  framebuffers_.clear();
  if (rendererBackend_) ImGui_ImplVulkan_Shutdown();
  if (platformBackend_) ImGui_ImplGlfw_Shutdown();
  if (imguiContext_) ImGui::DestroyContext();
  overlayExists = false;
}

void Overlay::newFrame(VkExtent2D displayExtent, float seconds) {
  // A frame that was started but never drawn (the swapchain went out of date) is closed first.
  if (frameStarted_) ImGui::EndFrame();
  ImGui_ImplVulkan_NewFrame();
  if (platformBackend_) {
    ImGui_ImplGlfw_NewFrame();
  } else {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(displayExtent.width), static_cast<float>(displayExtent.height));
    io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  }
  ImGui::GetIO().DeltaTime = seconds > 0.0f ? seconds : 1.0f / 60.0f;
  ImGui::NewFrame();
  frameStarted_ = true;
}

bool Overlay::capturesKeyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }
bool Overlay::capturesMouse() const { return ImGui::GetIO().WantCaptureMouse; }

VkFramebuffer Overlay::framebufferFor(VkImageView view, VkExtent2D extent) {
  for (const CachedFramebuffer& cached : framebuffers_) {
    if (cached.view == view && cached.extent.width == extent.width && cached.extent.height == extent.height) {
      return cached.framebuffer.get();
    }
  }
  // More views than any swapchain has means stale entries are piling up; they belong to no live frame
  // (frames in flight only use current views), so they are dropped.
  if (framebuffers_.size() >= 16) framebuffers_.clear();
  const VkFramebufferCreateInfo info{
      .sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO,
      .renderPass = renderPass_.get(),
      .attachmentCount = 1,
      .pAttachments = &view,
      .width = extent.width,
      .height = extent.height,
      .layers = 1,
  };
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  VK_CHECK(vkCreateFramebuffer(context_.device(), &info, nullptr, &framebuffer));
  context_.setName(framebuffer, VK_OBJECT_TYPE_FRAMEBUFFER, "overlay framebuffer " + std::to_string(framebuffers_.size()));
  framebuffers_.push_back({view, extent, gpu::Unique<VkFramebuffer>(context_, framebuffer, vkDestroyFramebuffer)});
  return framebuffer;
}

void Overlay::releaseFramebuffers() { framebuffers_.clear(); }

void Overlay::addTo(frame::RenderGraph& graph, const passes::TargetImage& output, VkExtent2D extent) {
  SALAMANDER_CHECK(frameStarted_, "Overlay::addTo() without newFrame()");
  SALAMANDER_CHECK(output.format == options_.outputFormat, "overlay output format differs from the one it was made for");
  frameStarted_ = false;
  ImGui::Render();
  ImDrawData* drawData = ImGui::GetDrawData();
  const VkFramebuffer framebuffer = framebufferFor(output.view, extent);
  const VkRenderPass renderPass = renderPass_.get();
  graph.addPass("overlay", {{output.handle, frame::Use::ColorAttachmentReadWrite}}, {},
                [drawData, framebuffer, renderPass, extent](VkCommandBuffer commandBuffer) {
                  const VkRenderPassBeginInfo begin{
                      .sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO,
                      .renderPass = renderPass,
                      .framebuffer = framebuffer,
                      .renderArea = {.extent = extent},
                  };
                  vkCmdBeginRenderPass(commandBuffer, &begin, VK_SUBPASS_CONTENTS_INLINE);
                  ImGui_ImplVulkan_RenderDrawData(drawData, commandBuffer);
                  vkCmdEndRenderPass(commandBuffer);
                });
}

}  // namespace salamander::ui
