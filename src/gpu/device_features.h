// Which Vulkan the device is driven with, and the feature structs that query and enable it.
//
// Salamander needs what Vulkan 1.3 made core (dynamic rendering, synchronization2, maintenance4, extended
// dynamic state, copy_commands2) and, for the seed's vertex pulling, bufferDeviceAddress. A device that
// reports Vulkan 1.3 is driven through core 1.3. A device that reports 1.2 but has those extensions is
// driven through them: RenderDoc 1.24 presents lavapipe that way, since it hides bufferDeviceAddress (and
// with it Vulkan 1.3) where the driver lacks bufferDeviceAddressCaptureReplay. Without
// bufferDeviceAddress the vertex stage reads the vertices from a storage-buffer binding instead
// (shaders/lib/scene_vertex.glsl); everything else is the same.
//
// SALAMANDER_DEVICE_PROFILE=vulkan12 | no-bda | vulkan12-no-bda makes a capable device behave like such a
// device, so that tests cover those paths on any driver.
#pragma once

#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "core/result.h"

namespace salamander::gpu {

struct DeviceProfile {
  bool core13 = true;               // false: Vulkan 1.2 + the extensions of kVulkan12Extensions
  bool bufferDeviceAddress = true;  // false: vertices from a descriptor
};

// The extensions a Vulkan 1.2 device needs (all promoted to 1.3 core).
inline constexpr const char* kVulkan12Extensions[] = {
    VK_KHR_DYNAMIC_RENDERING_EXTENSION_NAME, VK_KHR_SYNCHRONIZATION_2_EXTENSION_NAME,
    VK_KHR_MAINTENANCE_4_EXTENSION_NAME, VK_KHR_COPY_COMMANDS_2_EXTENSION_NAME,
    VK_EXT_EXTENDED_DYNAMIC_STATE_EXTENSION_NAME};

// Feature structs chained for one profile. Not copyable: the chain points into the object.
struct FeatureChain {
  explicit FeatureChain(bool core13);
  FeatureChain(const FeatureChain&) = delete;
  FeatureChain& operator=(const FeatureChain&) = delete;

  VkPhysicalDeviceFeatures2 features{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  VkPhysicalDeviceVulkan12Features vulkan12{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceVulkan13Features vulkan13{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  // Vulkan 1.2 profile only (they must not be chained for a 1.3 device next to vulkan13):
  VkPhysicalDeviceDynamicRenderingFeatures dynamicRendering{
      .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DYNAMIC_RENDERING_FEATURES};
  VkPhysicalDeviceSynchronization2Features synchronization2{
      .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SYNCHRONIZATION_2_FEATURES};
  VkPhysicalDeviceMaintenance4Features maintenance4{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_4_FEATURES};
  VkPhysicalDeviceExtendedDynamicStateFeaturesEXT extendedDynamicState{
      .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_EXTENDED_DYNAMIC_STATE_FEATURES_EXT};
};

std::vector<VkExtensionProperties> deviceExtensions(VkPhysicalDevice device);
bool hasExtension(const std::vector<VkExtensionProperties>& extensions, const char* name);

// SALAMANDER_DEVICE_PROFILE asks for the Vulkan 1.2 profile: the instance is then created for Vulkan 1.2 as
// well, as an application written for 1.2 would be (the extensions are then not "promoted" ones).
bool vulkan12Requested();

// The profile for `device` (SALAMANDER_DEVICE_PROFILE applied), or an error naming what is missing.
Result<DeviceProfile> chooseDeviceProfile(VkPhysicalDevice device);

// Fills `enabled` with what Salamander turns on, given what the device supports (`supported`, queried with
// a chain built for the same profile).
void enableFeatures(const FeatureChain& supported, const DeviceProfile& profile, FeatureChain& enabled);

}  // namespace salamander::gpu
