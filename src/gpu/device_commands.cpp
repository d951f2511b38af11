#include "gpu/device_commands.h"

#include "core/check.h"

namespace salamander::gpu {
namespace {

DeviceCommands commands;
bool loaded = false;

template <typename Function>
Function load(VkDevice device, bool core13, const char* coreName, const char* extensionName) {
  const char* name = core13 ? coreName : extensionName;
  auto function = reinterpret_cast<Function>(vkGetDeviceProcAddr(device, name));
  SALAMANDER_CHECK(function != nullptr, "the device has no entry point for a command it reported");
  return function;
}

}  // namespace

void loadDeviceCommands(VkDevice device, bool core13) {
  commands = {
      .beginRendering = load<PFN_vkCmdBeginRendering>(device, core13, "vkCmdBeginRendering", "vkCmdBeginRenderingKHR"),
      .endRendering = load<PFN_vkCmdEndRendering>(device, core13, "vkCmdEndRendering", "vkCmdEndRenderingKHR"),
      .pipelineBarrier2 =
          load<PFN_vkCmdPipelineBarrier2>(device, core13, "vkCmdPipelineBarrier2", "vkCmdPipelineBarrier2KHR"),
      .writeTimestamp2 =
          load<PFN_vkCmdWriteTimestamp2>(device, core13, "vkCmdWriteTimestamp2", "vkCmdWriteTimestamp2KHR"),
      .blitImage2 = load<PFN_vkCmdBlitImage2>(device, core13, "vkCmdBlitImage2", "vkCmdBlitImage2KHR"),
      .queueSubmit2 = load<PFN_vkQueueSubmit2>(device, core13, "vkQueueSubmit2", "vkQueueSubmit2KHR"),
      .setCullMode = load<PFN_vkCmdSetCullMode>(device, core13, "vkCmdSetCullMode", "vkCmdSetCullModeEXT"),
      .setFrontFace = load<PFN_vkCmdSetFrontFace>(device, core13, "vkCmdSetFrontFace", "vkCmdSetFrontFaceEXT"),
  };
  loaded = true;
}

const DeviceCommands& deviceCommands() {
  SALAMANDER_CHECK(loaded, "Vulkan commands used before a device was created");
  return commands;
}

}  // namespace salamander::gpu
