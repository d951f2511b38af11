// GpuContext: the instance, the chosen physical device, the logical device and its one graphics+compute
// queue, the validation messenger, the memory allocator and the deferred-destruction queue. Everything
// else in gpu/ takes a `GpuContext&`. It owns no per-frame state.
//
// Submission tracking: every queue submission signals the next value of one timeline semaphore
// (submit()). An object released while value V may still be in use is destroyed once the timeline has
// reached V (collectGarbage()); this serves frames in flight and load-time submissions alike.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "core/result.h"
#include "gpu/device_features.h"
#include "gpu/memory/device_allocator.h"

namespace salamander::gpu {

struct ContextOptions {
  bool validation = false;               // VK_LAYER_KHRONOS_validation
  bool synchronizationValidation = false;  // adds VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION
  bool bestPractices = false;            // adds VK_VALIDATION_FEATURE_ENABLE_BEST_PRACTICES
  std::string gpuName;                   // substring of the device name to prefer; empty: discrete first
  std::vector<std::string> instanceExtensions;  // e.g. what GLFW needs for a surface
  bool presentation = false;             // enables VK_KHR_swapchain
  std::uint64_t memoryCapBytes = 0;      // test option: allocator refuses beyond this (0: no cap)
  std::string applicationName = "salamander";
};

// Counts validation messages by severity; tests require errors == 0 and unexpectedWarnings == 0.
struct ValidationCounters {
  std::atomic<std::uint32_t> errors{0};
  std::atomic<std::uint32_t> warnings{0};  // warnings not on the allow-list
  std::atomic<std::uint32_t> allowedWarnings{0};
  std::atomic<std::uint32_t> infos{0};
};

// Optional capabilities, feature-detected at device creation.
struct DeviceCapabilities {
  bool memoryBudget = false;     // VK_EXT_memory_budget
  bool samplerAnisotropy = false;
  float maxAnisotropy = 1.0f;
  bool depthClamp = false;
  bool timestamps = false;       // graphics queue has timestampValidBits
  float timestampPeriodNs = 1.0f;
  std::uint32_t timestampValidBits = 0;
  std::string deviceName;
  std::string driverName;        // VkPhysicalDeviceDriverProperties::driverName + driverInfo
  std::uint32_t apiVersion = 0;
  bool isLavapipe = false;
  // Helper invocations (the extra lanes of a 2x2 quad on a triangle's edge) read storage buffers correctly.
  // False on lavapipe (Mesa 22.3), whose helper invocations read zeros: the material shaders then use
  // explicit gradients (shaders/lib/material.glsl).
  bool helperInvocationsReadStorage = true;
  // The visibility buffer path can run: geometryShader (gl_PrimitiveID in fragment shaders), storage
  // image extended formats, and storage support for every G-buffer format (albedo through an RGBA8_UNORM
  // view). Where false, the G-buffer is always rasterized (passes/visibility/visibility_pass.h).
  bool visibilityBuffer = false;
  // gl_PrimitiveID in fragment shaders (geometryShader): the rasterized G-buffer's --view meshlets.
  bool fragmentPrimitiveId = false;
};

class GpuContext {
 public:
  static Result<std::unique_ptr<GpuContext>> create(const ContextOptions& options);
  ~GpuContext();
  GpuContext(const GpuContext&) = delete;
  GpuContext& operator=(const GpuContext&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physicalDevice() const { return physicalDevice_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  std::uint32_t queueFamily() const { return queueFamily_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  const DeviceCapabilities& capabilities() const { return capabilities_; }
  // How the device is driven (Vulkan 1.3 or 1.2 + extensions; with or without buffer device address).
  const DeviceProfile& profile() const { return profile_; }
  DeviceAllocator& allocator() { return *allocator_; }
  const DeviceAllocator& allocator() const { return *allocator_; }
  const ValidationCounters& validation() const { return *validationCounters_; }
  // Shared so that messages emitted while the context is destroyed (leaked objects) can still be read.
  std::shared_ptr<const ValidationCounters> validationCounters() const { return validationCounters_; }

  // Gives a Vulkan object a debug name (no-op without debug utils).
  void setName(VkObjectType type, std::uint64_t handle, const std::string& name) const;
  template <typename Handle>
  void setName(Handle handle, VkObjectType type, const std::string& name) const {
    setName(type, reinterpret_cast<std::uint64_t>(handle), name);
  }
  PFN_vkCmdBeginDebugUtilsLabelEXT beginLabelFunction() const { return beginLabel_; }
  PFN_vkCmdEndDebugUtilsLabelEXT endLabelFunction() const { return endLabel_; }

  // Submits command buffers; waits on/signals the given binary semaphores (may be empty) and signals the
  // timeline's next value, which it returns. `passName` names the work for device-lost reports.
  std::uint64_t submit(const std::vector<VkCommandBuffer>& commandBuffers,
                       const std::vector<VkSemaphoreSubmitInfo>& waits,
                       const std::vector<VkSemaphoreSubmitInfo>& signals, const char* description);
  // The timeline value the next submit() will signal: work recorded now completes at this value.
  std::uint64_t nextSubmissionValue() const { return lastSubmitted_ + 1; }
  std::uint64_t completedValue() const;
  // Blocks until the timeline reaches `value`.
  void waitFor(std::uint64_t value) const;
  void waitIdle() const;

  // Records a one-shot command buffer, submits it and waits: load-time work only.
  void immediateSubmit(const std::function<void(VkCommandBuffer)>& record, const char* description);

  // Destroys `destroy` once everything submitted so far (and the submission being recorded) is done.
  void deferDestruction(std::function<void()> destroy);
  // Runs the deferred destructions whose submissions have completed. Called once per frame.
  void collectGarbage();

 private:
  GpuContext() = default;
  Status initialize(const ContextOptions& options);

  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physicalDevice_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  std::uint32_t queueFamily_ = 0;
  VkPhysicalDeviceProperties properties_{};
  DeviceCapabilities capabilities_;
  DeviceProfile profile_;
  std::unique_ptr<DeviceAllocator> allocator_;
  std::shared_ptr<ValidationCounters> validationCounters_ = std::make_shared<ValidationCounters>();
  VkSemaphore timeline_ = VK_NULL_HANDLE;
  std::uint64_t lastSubmitted_ = 0;
  VkCommandPool immediatePool_ = VK_NULL_HANDLE;
  PFN_vkSetDebugUtilsObjectNameEXT setObjectName_ = nullptr;
  PFN_vkCmdBeginDebugUtilsLabelEXT beginLabel_ = nullptr;
  PFN_vkCmdEndDebugUtilsLabelEXT endLabel_ = nullptr;

  struct PendingDestruction {
    std::uint64_t value;
    std::function<void()> destroy;
  };
  std::mutex garbageMutex_;
  std::vector<PendingDestruction> garbage_;
};

}  // namespace salamander::gpu
