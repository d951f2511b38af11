// RenderDoc in-app capture (stats::RenderDocCapture).
//   - Without RenderDoc: attaching fails with a message (the application prints it and continues).
//   - Under RenderDoc (tests/capture/check_capture.py runs this binary through `renderdoccmd capture`
//     with SALAMANDER_CAPTURE_TEST_OUTPUT set): a frame with the renderer's pass labels and G-buffer
//     image names is captured through the class, and the script inspects the .rdc. This frame is made
//     with plain Vulkan on purpose: RenderDoc 1.24 hides Vulkan 1.3 and bufferDeviceAddress on drivers
//     without bufferDeviceAddressCaptureReplay (lavapipe), which gpu::GpuContext requires, so the real
//     renderer can only be captured on other drivers (the script tries that first).
#include <gtest/gtest.h>

#include <dlfcn.h>

#include <cstdlib>
#include <vector>

#include "stats/capture.h"

namespace salamander::test {
namespace {

bool underRenderDoc() {
  void* library = dlopen("librenderdoc.so", RTLD_NOW | RTLD_NOLOAD);
  if (library != nullptr) dlclose(library);
  return library != nullptr;
}

TEST(CaptureTest, WithoutRenderDocAttachingFailsWithAMessage) {
  if (underRenderDoc()) GTEST_SKIP() << "this test process runs under RenderDoc";
  auto capture = stats::RenderDocCapture::attach("unused.rdc");
  ASSERT_FALSE(capture.ok());
  EXPECT_NE(capture.error().message.find("not running under RenderDoc"), std::string::npos) << capture.error().message;
  // Attaching must not have loaded the library as a side effect (RTLD_NOLOAD).
  EXPECT_FALSE(underRenderDoc());
  stats::RenderDocCapture detached;
  EXPECT_FALSE(detached.attached());
  detached.begin(VK_NULL_HANDLE);  // a no-op without RenderDoc
  EXPECT_FALSE(detached.capturing());
}

// Minimal Vulkan objects for the capture, destroyed in reverse order.
struct PlainVulkan {
  VkInstance instance = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  VkCommandPool pool = VK_NULL_HANDLE;
  std::vector<VkImage> images;
  std::vector<VkDeviceMemory> memory;
  ~PlainVulkan() {
    if (device != VK_NULL_HANDLE) {
      vkDeviceWaitIdle(device);
      for (VkImage image : images) vkDestroyImage(device, image, nullptr);
      for (VkDeviceMemory block : memory) vkFreeMemory(device, block, nullptr);
      if (pool != VK_NULL_HANDLE) vkDestroyCommandPool(device, pool, nullptr);
      vkDestroyDevice(device, nullptr);
    }
    if (instance != VK_NULL_HANDLE) vkDestroyInstance(instance, nullptr);
  }
};

TEST(CaptureTest, CapturesPassLabelsAndImageNamesUnderRenderDoc) {
  const char* output = std::getenv("SALAMANDER_CAPTURE_TEST_OUTPUT");
  if (!underRenderDoc() || output == nullptr) {
    GTEST_SKIP() << "runs under renderdoccmd from tests/capture/check_capture.py (ctest renderdoc_capture)";
  }
  auto capture = stats::RenderDocCapture::attach(output);
  ASSERT_TRUE(capture.ok()) << capture.error().message;

  PlainVulkan vulkan;
  const char* extensions[] = {VK_EXT_DEBUG_UTILS_EXTENSION_NAME};
  const VkApplicationInfo application{.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO,
                                      .pApplicationName = "salamander capture test",
                                      .apiVersion = VK_API_VERSION_1_2};
  const VkInstanceCreateInfo instanceInfo{.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO,
                                          .pApplicationInfo = &application,
                                          .enabledExtensionCount = 1,
                                          .ppEnabledExtensionNames = extensions};
  ASSERT_EQ(vkCreateInstance(&instanceInfo, nullptr, &vulkan.instance), VK_SUCCESS);
  std::uint32_t count = 1;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  vkEnumeratePhysicalDevices(vulkan.instance, &count, &physical);
  ASSERT_NE(physical, VK_NULL_HANDLE);
  const float priority = 1.0f;
  const VkDeviceQueueCreateInfo queueInfo{.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO,
                                          .queueFamilyIndex = 0,
                                          .queueCount = 1,
                                          .pQueuePriorities = &priority};
  const VkDeviceCreateInfo deviceInfo{.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO,
                                      .queueCreateInfoCount = 1,
                                      .pQueueCreateInfos = &queueInfo};
  ASSERT_EQ(vkCreateDevice(physical, &deviceInfo, nullptr, &vulkan.device), VK_SUCCESS);
  vkGetDeviceQueue(vulkan.device, 0, 0, &vulkan.queue);
  auto setName = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
      vkGetInstanceProcAddr(vulkan.instance, "vkSetDebugUtilsObjectNameEXT"));
  auto beginLabel = reinterpret_cast<PFN_vkCmdBeginDebugUtilsLabelEXT>(
      vkGetInstanceProcAddr(vulkan.instance, "vkCmdBeginDebugUtilsLabelEXT"));
  auto endLabel = reinterpret_cast<PFN_vkCmdEndDebugUtilsLabelEXT>(
      vkGetInstanceProcAddr(vulkan.instance, "vkCmdEndDebugUtilsLabelEXT"));
  ASSERT_TRUE(setName && beginLabel && endLabel);

  // The renderer's G-buffer image names (renderer/render_targets.cpp), as colour images to clear.
  const char* imageNames[] = {"gbuffer albedo", "gbuffer normal", "gbuffer roughness-metallic", "depth"};
  VkPhysicalDeviceMemoryProperties memoryProperties;
  vkGetPhysicalDeviceMemoryProperties(physical, &memoryProperties);
  for (const char* name : imageNames) {
    const VkImageCreateInfo imageInfo{.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO,
                                      .imageType = VK_IMAGE_TYPE_2D,
                                      .format = VK_FORMAT_R8G8B8A8_UNORM,
                                      .extent = {16, 16, 1},
                                      .mipLevels = 1,
                                      .arrayLayers = 1,
                                      .samples = VK_SAMPLE_COUNT_1_BIT,
                                      .tiling = VK_IMAGE_TILING_OPTIMAL,
                                      .usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_SAMPLED_BIT};
    VkImage image = VK_NULL_HANDLE;
    ASSERT_EQ(vkCreateImage(vulkan.device, &imageInfo, nullptr, &image), VK_SUCCESS);
    vulkan.images.push_back(image);
    VkMemoryRequirements requirements;
    vkGetImageMemoryRequirements(vulkan.device, image, &requirements);
    std::uint32_t type = 0;
    while (type < memoryProperties.memoryTypeCount && !(requirements.memoryTypeBits & (1u << type))) ++type;
    const VkMemoryAllocateInfo allocateInfo{.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
                                            .allocationSize = requirements.size,
                                            .memoryTypeIndex = type};
    VkDeviceMemory block = VK_NULL_HANDLE;
    ASSERT_EQ(vkAllocateMemory(vulkan.device, &allocateInfo, nullptr, &block), VK_SUCCESS);
    vulkan.memory.push_back(block);
    ASSERT_EQ(vkBindImageMemory(vulkan.device, image, block, 0), VK_SUCCESS);
    const VkDebugUtilsObjectNameInfoEXT nameInfo{.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT,
                                                 .objectType = VK_OBJECT_TYPE_IMAGE,
                                                 .objectHandle = reinterpret_cast<std::uint64_t>(image),
                                                 .pObjectName = name};
    setName(vulkan.device, &nameInfo);
  }
  const VkCommandPoolCreateInfo poolInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO, .queueFamilyIndex = 0};
  ASSERT_EQ(vkCreateCommandPool(vulkan.device, &poolInfo, nullptr, &vulkan.pool), VK_SUCCESS);
  const VkCommandBufferAllocateInfo allocateInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                                 .commandPool = vulkan.pool,
                                                 .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                                 .commandBufferCount = 1};
  VkCommandBuffer commandBuffer = VK_NULL_HANDLE;
  ASSERT_EQ(vkAllocateCommandBuffers(vulkan.device, &allocateInfo, &commandBuffer), VK_SUCCESS);

  capture->begin(vulkan.instance);
  EXPECT_TRUE(capture->capturing());
  const VkCommandBufferBeginInfo beginInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  ASSERT_EQ(vkBeginCommandBuffer(commandBuffer, &beginInfo), VK_SUCCESS);
  const char* passLabels[] = {"shadow cascades", "depth prepass", "gbuffer", "lighting", "skybox", "tonemap"};
  const VkImageSubresourceRange range{.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT, .levelCount = 1, .layerCount = 1};
  std::size_t pass = 0;
  for (const char* label : passLabels) {
    const VkDebugUtilsLabelEXT labelInfo{.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT, .pLabelName = label};
    beginLabel(commandBuffer, &labelInfo);
    // One action per pass so that every label encloses work.
    const VkImage image = vulkan.images[pass++ % vulkan.images.size()];
    const VkImageMemoryBarrier toTransfer{.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER,
                                          .srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT,
                                          .dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT,
                                          .oldLayout = VK_IMAGE_LAYOUT_UNDEFINED,
                                          .newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                          .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                          .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                          .image = image,
                                          .subresourceRange = range};
    vkCmdPipelineBarrier(commandBuffer, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr,
                         0, nullptr, 1, &toTransfer);
    const VkClearColorValue colour{.float32 = {0.25f, 0.5f, 0.75f, 1.0f}};
    vkCmdClearColorImage(commandBuffer, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &colour, 1, &range);
    endLabel(commandBuffer);
  }
  ASSERT_EQ(vkEndCommandBuffer(commandBuffer), VK_SUCCESS);
  const VkSubmitInfo submitInfo{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO, .commandBufferCount = 1,
                                .pCommandBuffers = &commandBuffer};
  ASSERT_EQ(vkQueueSubmit(vulkan.queue, 1, &submitInfo, VK_NULL_HANDLE), VK_SUCCESS);
  ASSERT_EQ(vkQueueWaitIdle(vulkan.queue), VK_SUCCESS);
  auto written = capture->end(vulkan.instance);
  ASSERT_TRUE(written.ok()) << written.error().message;
  EXPECT_EQ(written->filename(), std::filesystem::path(output).filename()) << "the capture is moved to the requested name";
  EXPECT_TRUE(std::filesystem::exists(*written));
  EXPECT_FALSE(capture->capturing());
}

}  // namespace
}  // namespace salamander::test
