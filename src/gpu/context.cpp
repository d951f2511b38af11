#include "gpu/context.h"
#include "gpu/device_commands.h"
#include "gpu/device_features.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "core/check.h"
#include "core/log.h"

namespace salamander::gpu {

namespace {

// Validation warnings that are expected and harmless here, each with the reason it is allowed.
struct AllowedWarning {
  const char* messageIdName;
  const char* reason;
};
constexpr AllowedWarning kAllowedWarnings[] = {
    {"WARNING-CreateInstance-status-message", "informational status of the layer itself"},
    {"UNASSIGNED-BestPractices-vkCreateInstance-specialuse-extension-debugging",
     "debug utils is a debugging extension on purpose"},
    {"UNASSIGNED-BestPractices-vkCreateDevice-specialuse-extension", "optional extensions for debugging tools"},
    {"UNASSIGNED-BestPractices-vkAllocateMemory-small-allocation", "the allocator sub-allocates; few are small"},
    {"UNASSIGNED-BestPractices-vkBindMemory-small-dedicated-allocation",
     "dedicated allocations follow the driver's preference"},
    {"UNASSIGNED-BestPractices-vkBindBufferMemory-requirements-not-retrieved", "requirements are retrieved via *2"},
    {"UNASSIGNED-BestPractices-vkBindImageMemory-requirements-not-retrieved", "requirements are retrieved via *2"},
    {"UNASSIGNED-BestPractices-pipeline-stage-flags", "stage masks come from the render graph's use table"},
    {"UNASSIGNED-BestPractices-CreateDevice-PhysicalDeviceFeatures-not-retrieved", "features2 is used"},
    {"UNASSIGNED-BestPractices-vkCreateCommandPool-command-buffer-reset", "per-frame pools are reset whole"},
    {"UNASSIGNED-BestPractices-Error-Result", "expected VK_SUBOPTIMAL/OUT_OF_DATE results are handled"},
    {"UNASSIGNED-BestPractices-SemaphoreCount", "semaphores are reused per frame"},
    {"UNASSIGNED-BestPractices-ClearAttachment-ClearImage", "clears are load ops"},
    {"UNASSIGNED-BestPractices-vkCmdBeginRenderPass-attachment-clear", "clears are load ops"},
    {"BestPractices-vkEndCommandBuffer-VtxIndexOutOfBounds", "vertex pulling reads via buffer address"},
    {"UNASSIGNED-BestPractices-SpirvDeprecated_WorkgroupSize",
     "the shaders are SPIR-V 1.5 so that one set serves Vulkan 1.2 devices too (gpu/device_features.h); there a "
     "specialised workgroup size is the WorkgroupSize built-in, which only SPIR-V 1.6 replaced by LocalSizeId"},
    // Reliability (issue 7), found by tests/gpu/synchronization_validation_test.cpp (syncval reports no hazard):
    {"UNASSIGNED-BestPractices-ImageBarrierAccessLayout",
     "a heuristic, not a hazard, and wrong twice here: the Debian 12 layer (1.3.239) checks synchronization2 bits "
     "against its sync1 table, so SHADER_SAMPLED_READ in SHADER_READ_ONLY/DEPTH_READ_ONLY is flagged "
     "(KhronosGroup/Vulkan-ValidationLayers#5429); and the render graph's source masks name a resource's last write "
     "until the next one (src/frame/render_graph.h), which a later transition repeats although a barrier already "
     "made it available: redundant, not missing"},
};

// Driver messages (not the validation layer's) that are harmless, matched by text.
struct AllowedDriverMessage {
  const char* text;
  const char* reason;
};
constexpr AllowedDriverMessage kAllowedDriverMessages[] = {
    {"Decoration not allowed on struct members: SpvDecorationInvariant",
     "glslang puts GLSL's `invariant gl_Position` on the gl_PerVertex member; Mesa's SPIR-V reader notes it and "
     "honours it"},
};

VKAPI_ATTR VkBool32 VKAPI_CALL onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* counters = static_cast<ValidationCounters*>(user);
  const char* id = data->pMessageIdName ? data->pMessageIdName : "";
  if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
    ++counters->errors;
    log::error("validation: {}", data->pMessage);
  } else if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
    const bool allowed =
        std::any_of(std::begin(kAllowedWarnings), std::end(kAllowedWarnings),
                    [&](const AllowedWarning& warning) { return std::strcmp(warning.messageIdName, id) == 0; }) ||
        std::any_of(std::begin(kAllowedDriverMessages), std::end(kAllowedDriverMessages),
                    [&](const AllowedDriverMessage& message) { return std::strstr(data->pMessage, message.text) != nullptr; });
    if (allowed) {
      ++counters->allowedWarnings;
    } else {
      ++counters->warnings;
      log::warn("validation [{}]: {}", id, data->pMessage);
    }
  } else {
    ++counters->infos;
  }
  return VK_FALSE;
}


}  // namespace

Result<std::unique_ptr<GpuContext>> GpuContext::create(const ContextOptions& options) {
  std::unique_ptr<GpuContext> context(new GpuContext());
  auto status = context->initialize(options);
  if (!status) return status.error();
  return context;
}

Status GpuContext::initialize(const ContextOptions& options) {
  // --- instance
  std::vector<const char*> extensions = {VK_EXT_DEBUG_UTILS_EXTENSION_NAME};
  for (const std::string& extension : options.instanceExtensions) extensions.push_back(extension.c_str());
  std::vector<const char*> layers;
  if (options.validation) {
    std::uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> available(count);
    vkEnumerateInstanceLayerProperties(&count, available.data());
    const bool present = std::any_of(available.begin(), available.end(), [](const VkLayerProperties& layer) {
      return std::strcmp(layer.layerName, "VK_LAYER_KHRONOS_validation") == 0;
    });
    if (!present) return makeError("--validation: VK_LAYER_KHRONOS_validation is not installed (Debian: vulkan-validationlayers)");
    layers.push_back("VK_LAYER_KHRONOS_validation");
  }
  std::vector<VkValidationFeatureEnableEXT> enables;
  if (options.synchronizationValidation) enables.push_back(VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT);
  if (options.bestPractices) enables.push_back(VK_VALIDATION_FEATURE_ENABLE_BEST_PRACTICES_EXT);
  VkValidationFeaturesEXT validationFeatures{
      .sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT,
      .enabledValidationFeatureCount = static_cast<std::uint32_t>(enables.size()),
      .pEnabledValidationFeatures = enables.data(),
  };
  VkDebugUtilsMessengerCreateInfoEXT messengerInfo{
      .sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT,
      .messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT,
      .messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT,
      .pfnUserCallback = onValidationMessage,
      .pUserData = validationCounters_.get(),
  };
  VkApplicationInfo application{
      .sType = VK_STRUCTURE_TYPE_APPLICATION_INFO,
      .pApplicationName = options.applicationName.c_str(),
      .pEngineName = "salamander",
      .apiVersion = vulkan12Requested() ? VK_API_VERSION_1_2 : VK_API_VERSION_1_3,
  };
  // The messenger info in the instance's chain also reports instance creation and destruction; the
  // validation features go in the same chain (never in the standalone messenger's, whose pNext must be null).
  validationFeatures.pNext = &messengerInfo;
  VkInstanceCreateInfo instanceInfo{
      .sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO,
      .pNext = enables.empty() ? static_cast<const void*>(&messengerInfo) : &validationFeatures,
      .pApplicationInfo = &application,
      .enabledLayerCount = static_cast<std::uint32_t>(layers.size()),
      .ppEnabledLayerNames = layers.data(),
      .enabledExtensionCount = static_cast<std::uint32_t>(extensions.size()),
      .ppEnabledExtensionNames = extensions.data(),
  };
  if (VkResult result = vkCreateInstance(&instanceInfo, nullptr, &instance_); result != VK_SUCCESS) {
    instance_ = VK_NULL_HANDLE;
    return makeError("cannot create a Vulkan 1.3 instance ({}); is a Vulkan driver installed (Debian: mesa-vulkan-drivers)?",
                     detail::vulkanResultName(result));
  }
  auto createMessenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
  VK_CHECK(createMessenger(instance_, &messengerInfo, nullptr, &messenger_));
  setObjectName_ = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
      vkGetInstanceProcAddr(instance_, "vkSetDebugUtilsObjectNameEXT"));
  beginLabel_ = reinterpret_cast<PFN_vkCmdBeginDebugUtilsLabelEXT>(
      vkGetInstanceProcAddr(instance_, "vkCmdBeginDebugUtilsLabelEXT"));
  endLabel_ = reinterpret_cast<PFN_vkCmdEndDebugUtilsLabelEXT>(
      vkGetInstanceProcAddr(instance_, "vkCmdEndDebugUtilsLabelEXT"));

  // --- physical device: --gpu substring first, then discrete, integrated, anything (CPU last).
  std::uint32_t deviceCount = 0;
  vkEnumeratePhysicalDevices(instance_, &deviceCount, nullptr);
  std::vector<VkPhysicalDevice> devices(deviceCount);
  vkEnumeratePhysicalDevices(instance_, &deviceCount, devices.data());
  if (devices.empty()) return makeError("no Vulkan device found (Debian: mesa-vulkan-drivers provides lavapipe)");
  auto score = [&](VkPhysicalDevice device) {
    VkPhysicalDeviceProperties properties;
    vkGetPhysicalDeviceProperties(device, &properties);
    int value = 0;
    if (!options.gpuName.empty() && std::string(properties.deviceName).find(options.gpuName) != std::string::npos) value += 100;
    if (properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU) value += 10;
    if (properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU) value += 5;
    return value;
  };
  std::stable_sort(devices.begin(), devices.end(), [&](auto a, auto b) { return score(a) > score(b); });
  physicalDevice_ = devices.front();
  vkGetPhysicalDeviceProperties(physicalDevice_, &properties_);
  if (!options.gpuName.empty() && score(physicalDevice_) < 100) {
    return makeError("--gpu {}: no device's name contains it (found {})", options.gpuName, properties_.deviceName);
  }
  auto profile = chooseDeviceProfile(physicalDevice_);
  if (!profile) return profile.error();
  profile_ = *profile;

  // --- queue: one family with graphics + compute (graphics implies transfer).
  std::uint32_t familyCount = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physicalDevice_, &familyCount, nullptr);
  std::vector<VkQueueFamilyProperties> families(familyCount);
  vkGetPhysicalDeviceQueueFamilyProperties(physicalDevice_, &familyCount, families.data());
  const auto family = std::find_if(families.begin(), families.end(), [](const VkQueueFamilyProperties& properties) {
    return (properties.queueFlags & (VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT)) ==
           (VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT);
  });
  if (family == families.end()) return makeError("'{}' has no graphics+compute queue", properties_.deviceName);
  queueFamily_ = static_cast<std::uint32_t>(family - families.begin());

  // --- capabilities and device
  const auto available = deviceExtensions(physicalDevice_);
  std::vector<const char*> enabledExtensions;
  if (options.presentation) {
    if (!hasExtension(available, VK_KHR_SWAPCHAIN_EXTENSION_NAME)) {
      return makeError("'{}' cannot present (no VK_KHR_swapchain); use --headless", properties_.deviceName);
    }
    enabledExtensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  }
  capabilities_.memoryBudget = hasExtension(available, VK_EXT_MEMORY_BUDGET_EXTENSION_NAME);
  if (capabilities_.memoryBudget) enabledExtensions.push_back(VK_EXT_MEMORY_BUDGET_EXTENSION_NAME);

  FeatureChain supported(profile_.core13);
  vkGetPhysicalDeviceFeatures2(physicalDevice_, &supported.features);
  if (!profile_.core13) {
    for (const char* extension : kVulkan12Extensions) enabledExtensions.push_back(extension);
  }
  capabilities_.samplerAnisotropy = supported.features.features.samplerAnisotropy;
  capabilities_.maxAnisotropy = properties_.limits.maxSamplerAnisotropy;
  capabilities_.depthClamp = supported.features.features.depthClamp;
  capabilities_.fragmentPrimitiveId = supported.features.features.geometryShader;
  capabilities_.visibilityBuffer = supported.features.features.geometryShader &&
                                   supported.features.features.shaderStorageImageExtendedFormats;
  // The ids are rendered and sampled; the G-buffer targets are rendered (raster path) or stored (resolve).
  const VkFormatFeatureFlags rendered = VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT;
  const std::pair<VkFormat, VkFormatFeatureFlags> needs[] = {
      {VK_FORMAT_R32_UINT, rendered | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT},
      {VK_FORMAT_R8G8B8A8_UNORM, rendered | VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT},
      {VK_FORMAT_R8G8_UNORM, rendered | VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT},
      {VK_FORMAT_B10G11R11_UFLOAT_PACK32, rendered | VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT}};
  for (const auto& [format, needed] : needs) {
    VkFormatProperties formatProperties{};
    vkGetPhysicalDeviceFormatProperties(physicalDevice_, format, &formatProperties);
    if ((formatProperties.optimalTilingFeatures & needed) != needed) capabilities_.visibilityBuffer = false;
  }
  capabilities_.timestampValidBits = family->timestampValidBits;
  capabilities_.timestamps = family->timestampValidBits > 0 && properties_.limits.timestampPeriod > 0.0f;
  capabilities_.timestampPeriodNs = properties_.limits.timestampPeriod;
  capabilities_.deviceName = properties_.deviceName;
  capabilities_.apiVersion = properties_.apiVersion;
  VkPhysicalDeviceDriverProperties driver{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 properties2{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, .pNext = &driver};
  vkGetPhysicalDeviceProperties2(physicalDevice_, &properties2);
  capabilities_.driverName = std::string(driver.driverName) + " " + driver.driverInfo;
  capabilities_.isLavapipe = driver.driverID == VK_DRIVER_ID_MESA_LLVMPIPE;
  // SALAMANDER_HELPER_INVOCATIONS=untrusted forces the lavapipe-safe material sampling anywhere (to compare
  // both on a driver where the fast path is the default).
  const char* helpers = std::getenv("SALAMANDER_HELPER_INVOCATIONS");
  capabilities_.helperInvocationsReadStorage =
      !capabilities_.isLavapipe && !(helpers != nullptr && std::string(helpers) == "untrusted");

  FeatureChain enabled(profile_.core13);
  enableFeatures(supported, profile_, enabled);
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo{
      .sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO,
      .queueFamilyIndex = queueFamily_,
      .queueCount = 1,
      .pQueuePriorities = &priority,
  };
  VkDeviceCreateInfo deviceInfo{
      .sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO,
      .pNext = &enabled.features,
      .queueCreateInfoCount = 1,
      .pQueueCreateInfos = &queueInfo,
      .enabledExtensionCount = static_cast<std::uint32_t>(enabledExtensions.size()),
      .ppEnabledExtensionNames = enabledExtensions.data(),
  };
  if (VkResult result = vkCreateDevice(physicalDevice_, &deviceInfo, nullptr, &device_); result != VK_SUCCESS) {
    device_ = VK_NULL_HANDLE;
    return makeError("cannot create a device on '{}' ({})", properties_.deviceName, detail::vulkanResultName(result));
  }
  loadDeviceCommands(device_, profile_.core13);
  vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);
  setName(queue_, VK_OBJECT_TYPE_QUEUE, "graphics+compute queue");

  VkSemaphoreTypeCreateInfo timelineType{
      .sType = VK_STRUCTURE_TYPE_SEMAPHORE_TYPE_CREATE_INFO,
      .semaphoreType = VK_SEMAPHORE_TYPE_TIMELINE,
      .initialValue = 0,
  };
  VkSemaphoreCreateInfo semaphoreInfo{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO, .pNext = &timelineType};
  VK_CHECK(vkCreateSemaphore(device_, &semaphoreInfo, nullptr, &timeline_));
  setName(timeline_, VK_OBJECT_TYPE_SEMAPHORE, "submission timeline");
  VkCommandPoolCreateInfo poolInfo{
      .sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
      .flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT,
      .queueFamilyIndex = queueFamily_,
  };
  VK_CHECK(vkCreateCommandPool(device_, &poolInfo, nullptr, &immediatePool_));
  setName(immediatePool_, VK_OBJECT_TYPE_COMMAND_POOL, "immediate submit pool");

  allocator_ = std::make_unique<DeviceAllocator>(
      physicalDevice_, device_,
      AllocatorOptions{.capBytes = options.memoryCapBytes,
                       .bufferDeviceAddress = profile_.bufferDeviceAddress,
                       .memoryBudget = capabilities_.memoryBudget});
  log::info("GPU: {} ({}), Vulkan {}.{}.{}{}", properties_.deviceName, capabilities_.driverName,
            VK_API_VERSION_MAJOR(properties_.apiVersion), VK_API_VERSION_MINOR(properties_.apiVersion),
            VK_API_VERSION_PATCH(properties_.apiVersion),
            profile_.core13 ? (profile_.bufferDeviceAddress ? "" : ", without buffer device address")
                            : (profile_.bufferDeviceAddress ? ", driven as Vulkan 1.2 + extensions"
                                                            : ", driven as Vulkan 1.2 + extensions without buffer device address"));
  return success();
}

GpuContext::~GpuContext() {
  if (device_ != VK_NULL_HANDLE) {
    // Idle device: nothing can be in use any more, so every deferred destruction runs now.
    waitIdle();
    for (PendingDestruction& pending : garbage_) pending.destroy();
    garbage_.clear();
    allocator_.reset();
    vkDestroyCommandPool(device_, immediatePool_, nullptr);
    vkDestroySemaphore(device_, timeline_, nullptr);
    vkDestroyDevice(device_, nullptr);
  }
  if (messenger_ != VK_NULL_HANDLE) {
    auto destroyMessenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    destroyMessenger(instance_, messenger_, nullptr);
  }
  if (instance_ != VK_NULL_HANDLE) vkDestroyInstance(instance_, nullptr);
}

void GpuContext::setName(VkObjectType type, std::uint64_t handle, const std::string& name) const {
  if (!setObjectName_ || handle == 0) return;
  VkDebugUtilsObjectNameInfoEXT info{
      .sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT,
      .objectType = type,
      .objectHandle = handle,
      .pObjectName = name.c_str(),
  };
  setObjectName_(device_, &info);
}

std::uint64_t GpuContext::submit(const std::vector<VkCommandBuffer>& commandBuffers,
                                 const std::vector<VkSemaphoreSubmitInfo>& waits,
                                 const std::vector<VkSemaphoreSubmitInfo>& signals, const char* description) {
  std::vector<VkCommandBufferSubmitInfo> buffers;
  for (VkCommandBuffer commandBuffer : commandBuffers) {
    buffers.push_back({.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO, .commandBuffer = commandBuffer});
  }
  std::vector<VkSemaphoreSubmitInfo> allSignals = signals;
  const std::uint64_t value = ++lastSubmitted_;
  allSignals.push_back({
      .sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO,
      .semaphore = timeline_,
      .value = value,
      .stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
  });
  VkSubmitInfo2 submitInfo{
      .sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2,
      .waitSemaphoreInfoCount = static_cast<std::uint32_t>(waits.size()),
      .pWaitSemaphoreInfos = waits.data(),
      .commandBufferInfoCount = static_cast<std::uint32_t>(buffers.size()),
      .pCommandBufferInfos = buffers.data(),
      .signalSemaphoreInfoCount = static_cast<std::uint32_t>(allSignals.size()),
      .pSignalSemaphoreInfos = allSignals.data(),
  };
  const VkResult result = gpu::deviceCommands().queueSubmit2(queue_, 1, &submitInfo, VK_NULL_HANDLE);
  if (result == VK_ERROR_DEVICE_LOST) {
    log::error("device lost while submitting {}", description);
  }
  VK_CHECK(result);
  return value;
}

std::uint64_t GpuContext::completedValue() const {
  std::uint64_t value = 0;
  VK_CHECK(vkGetSemaphoreCounterValue(device_, timeline_, &value));
  return value;
}

void GpuContext::waitFor(std::uint64_t value) const {
  VkSemaphoreWaitInfo waitInfo{
      .sType = VK_STRUCTURE_TYPE_SEMAPHORE_WAIT_INFO,
      .semaphoreCount = 1,
      .pSemaphores = &timeline_,
      .pValues = &value,
  };
  const VkResult result = vkWaitSemaphores(device_, &waitInfo, UINT64_MAX);
  if (result == VK_ERROR_DEVICE_LOST) log::error("device lost while waiting for submission {}", value);
  VK_CHECK(result);
}

void GpuContext::waitIdle() const { VK_CHECK(vkDeviceWaitIdle(device_)); }

void GpuContext::immediateSubmit(const std::function<void(VkCommandBuffer)>& record, const char* description) {
  VkCommandBufferAllocateInfo allocateInfo{
      .sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
      .commandPool = immediatePool_,
      .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
      .commandBufferCount = 1,
  };
  VkCommandBuffer commandBuffer = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateCommandBuffers(device_, &allocateInfo, &commandBuffer));
  setName(commandBuffer, VK_OBJECT_TYPE_COMMAND_BUFFER, description);
  VkCommandBufferBeginInfo beginInfo{
      .sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
      .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT,
  };
  VK_CHECK(vkBeginCommandBuffer(commandBuffer, &beginInfo));
  record(commandBuffer);
  VK_CHECK(vkEndCommandBuffer(commandBuffer));
  waitFor(submit({commandBuffer}, {}, {}, description));
  vkFreeCommandBuffers(device_, immediatePool_, 1, &commandBuffer);
  collectGarbage();
}

void GpuContext::deferDestruction(std::function<void()> destroy) {
  std::lock_guard lock(garbageMutex_);
  garbage_.push_back({nextSubmissionValue(), std::move(destroy)});
}

void GpuContext::collectGarbage() {
  const std::uint64_t completed = completedValue();
  std::vector<PendingDestruction> ready;
  {
    std::lock_guard lock(garbageMutex_);
    auto split = std::stable_partition(garbage_.begin(), garbage_.end(),
                                       [&](const PendingDestruction& pending) { return pending.value > completed; });
    std::move(split, garbage_.end(), std::back_inserter(ready));
    garbage_.erase(split, garbage_.end());
  }
  for (PendingDestruction& pending : ready) pending.destroy();
}

}  // namespace salamander::gpu
