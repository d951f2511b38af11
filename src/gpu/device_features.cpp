#include "gpu/device_features.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace salamander::gpu {
namespace {

// The value of SALAMANDER_DEVICE_PROFILE, empty when unset.
std::string requestedProfile() {
  const char* requested = std::getenv("SALAMANDER_DEVICE_PROFILE");
  return requested != nullptr ? requested : "";
}

}  // namespace

std::vector<VkExtensionProperties> deviceExtensions(VkPhysicalDevice device) {
  std::uint32_t count = 0;
  vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr);
  std::vector<VkExtensionProperties> extensions(count);
  vkEnumerateDeviceExtensionProperties(device, nullptr, &count, extensions.data());
  return extensions;
}

bool hasExtension(const std::vector<VkExtensionProperties>& extensions, const char* name) {
  return std::any_of(extensions.begin(), extensions.end(),
                     [&](const VkExtensionProperties& extension) { return std::strcmp(extension.extensionName, name) == 0; });
}

bool vulkan12Requested() { return requestedProfile().rfind("vulkan12", 0) == 0; }

FeatureChain::FeatureChain(bool core13) {
  features.pNext = &vulkan12;
  if (core13) {
    vulkan12.pNext = &vulkan13;
  } else {
    vulkan12.pNext = &dynamicRendering;
    dynamicRendering.pNext = &synchronization2;
    synchronization2.pNext = &maintenance4;
    maintenance4.pNext = &extendedDynamicState;
  }
}

Result<DeviceProfile> chooseDeviceProfile(VkPhysicalDevice device) {
  VkPhysicalDeviceProperties properties;
  vkGetPhysicalDeviceProperties(device, &properties);
  const std::string forced = requestedProfile();
  if (!forced.empty() && forced != "vulkan12" && forced != "no-bda" && forced != "vulkan12-no-bda") {
    return makeError("SALAMANDER_DEVICE_PROFILE={}: expected vulkan12, no-bda or vulkan12-no-bda", forced);
  }
  DeviceProfile profile;
  profile.core13 = properties.apiVersion >= VK_API_VERSION_1_3 && !vulkan12Requested();
  auto missing = [&](const std::string& what) {
    return makeError("the Vulkan device '{}' lacks the required feature {}", properties.deviceName, what);
  };
  if (properties.apiVersion < VK_API_VERSION_1_2) return missing("Vulkan 1.2 (1.3 preferred)");
  if (!profile.core13) {
    const std::vector<VkExtensionProperties> available = deviceExtensions(device);
    for (const char* extension : kVulkan12Extensions) {
      if (!hasExtension(available, extension)) return missing(std::string("Vulkan 1.3 or ") + extension);
    }
  }
  FeatureChain supported(profile.core13);
  vkGetPhysicalDeviceFeatures2(device, &supported.features);
  const bool dynamicRendering = profile.core13 ? supported.vulkan13.dynamicRendering : supported.dynamicRendering.dynamicRendering;
  const bool synchronization2 =
      profile.core13 ? supported.vulkan13.synchronization2 : supported.synchronization2.synchronization2;
  const bool maintenance4 = profile.core13 ? supported.vulkan13.maintenance4 : supported.maintenance4.maintenance4;
  const bool extendedDynamicState = profile.core13 || supported.extendedDynamicState.extendedDynamicState;
  if (!dynamicRendering) return missing("dynamicRendering");
  if (!synchronization2) return missing("synchronization2");
  if (!maintenance4) return missing("maintenance4");
  if (!extendedDynamicState) return missing("extendedDynamicState");
  if (!supported.vulkan12.scalarBlockLayout) return missing("scalarBlockLayout");
  if (!supported.vulkan12.timelineSemaphore) return missing("timelineSemaphore");
  if (!supported.vulkan12.separateDepthStencilLayouts) return missing("separateDepthStencilLayouts");
  if (!supported.features.features.shaderInt64) return missing("shaderInt64");
  profile.bufferDeviceAddress = supported.vulkan12.bufferDeviceAddress && forced.find("no-bda") == std::string::npos;
  return profile;
}

void enableFeatures(const FeatureChain& supported, const DeviceProfile& profile, FeatureChain& enabled) {
  if (profile.core13) {
    enabled.vulkan13.dynamicRendering = VK_TRUE;
    enabled.vulkan13.synchronization2 = VK_TRUE;
    enabled.vulkan13.maintenance4 = VK_TRUE;  // LocalSizeId (specialised workgroup sizes), relaxed interface matching
  } else {
    enabled.dynamicRendering.dynamicRendering = VK_TRUE;
    enabled.synchronization2.synchronization2 = VK_TRUE;
    enabled.maintenance4.maintenance4 = VK_TRUE;
    enabled.extendedDynamicState.extendedDynamicState = VK_TRUE;
  }
  enabled.vulkan12.bufferDeviceAddress = profile.bufferDeviceAddress ? VK_TRUE : VK_FALSE;
  enabled.vulkan12.scalarBlockLayout = VK_TRUE;
  enabled.vulkan12.timelineSemaphore = VK_TRUE;
  enabled.vulkan12.separateDepthStencilLayouts = VK_TRUE;
  enabled.vulkan12.hostQueryReset = supported.vulkan12.hostQueryReset;
  enabled.features.features.shaderInt64 = VK_TRUE;
  enabled.features.features.samplerAnisotropy = supported.features.features.samplerAnisotropy;
  enabled.features.features.depthClamp = supported.features.features.depthClamp;
  enabled.features.features.fragmentStoresAndAtomics = supported.features.features.fragmentStoresAndAtomics;
  // The visibility buffer path (passes/visibility): gl_PrimitiveID in a fragment shader needs the Geometry
  // capability, and its resolve writes the RG8 and B10G11R11 G-buffer targets as storage images.
  enabled.features.features.geometryShader = supported.features.features.geometryShader;
  enabled.features.features.shaderStorageImageExtendedFormats =
      supported.features.features.shaderStorageImageExtendedFormats;
}

}  // namespace salamander::gpu
