// The Vulkan 1.3 commands Salamander records, through one table: their core names on a Vulkan 1.3 device,
// their extension names (KHR / EXT) on a Vulkan 1.2 device that has the extensions. The second case is
// what RenderDoc 1.24 presents on drivers without bufferDeviceAddressCaptureReplay, lavapipe among them
// (it hides Vulkan 1.3, which requires bufferDeviceAddress); see GpuContext::initialize.
//
// The table is process-wide: GpuContext fills it when it creates its device, and every context of a
// process is created the same way (the choice depends only on the driver and on
// SALAMANDER_DEVICE_PROFILE, see context.h), so the pointers suit every live device.
#pragma once

#include <vulkan/vulkan.h>

namespace salamander::gpu {

struct DeviceCommands {
  PFN_vkCmdBeginRendering beginRendering = nullptr;
  PFN_vkCmdEndRendering endRendering = nullptr;
  PFN_vkCmdPipelineBarrier2 pipelineBarrier2 = nullptr;
  PFN_vkCmdWriteTimestamp2 writeTimestamp2 = nullptr;
  PFN_vkCmdBlitImage2 blitImage2 = nullptr;
  PFN_vkQueueSubmit2 queueSubmit2 = nullptr;
  PFN_vkCmdSetCullMode setCullMode = nullptr;
  PFN_vkCmdSetFrontFace setFrontFace = nullptr;
};

// Loads the table for `device`; `core13`: the device was created as Vulkan 1.3 (else 1.2 + extensions).
void loadDeviceCommands(VkDevice device, bool core13);

// The table; aborts if no device has loaded it yet.
const DeviceCommands& deviceCommands();

}  // namespace salamander::gpu
