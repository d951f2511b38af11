// DeviceAllocator: the project's GPU memory allocator (Vulkan Memory Allocator is not packaged for Debian
// 12). Large blocks per (memory type, resource kind) are sub-allocated by RangeAllocator; big resources
// and those the driver prefers dedicated get their own VkDeviceMemory. Buffers and images never share a
// block, so bufferImageGranularity can never be violated. Host-visible blocks stay persistently mapped.
// Thread-safe (one mutex): textures upload from worker threads.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "core/result.h"
#include "gpu/memory/range_allocator.h"

namespace salamander::gpu {

enum class MemoryUsage : std::uint8_t {
  DeviceLocal,  // GPU only
  Upload,       // host-visible + coherent, written sequentially by the CPU (staging, uniforms)
  Readback,     // host-visible, cached if possible (readback of rendered images)
};

enum class MemoryCategory : std::uint8_t { Textures, Geometry, RenderTargets, Staging, Uniforms, Other, Count };
const char* categoryName(MemoryCategory category);

enum class ResourceKind : std::uint8_t { Buffer, Image };

struct Allocation {
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize offset = 0;
  VkDeviceSize size = 0;
  std::uint8_t* mapped = nullptr;  // non-null for host-visible memory
  std::uint32_t memoryType = 0;
  std::int32_t block = -1;  // index of the block, -1 for a dedicated allocation
  MemoryCategory category = MemoryCategory::Other;
  bool coherent = true;
  [[nodiscard]] bool valid() const { return memory != VK_NULL_HANDLE; }
};

struct AllocationRequest {
  VkMemoryRequirements requirements{};
  bool prefersDedicated = false;  // from VkMemoryDedicatedRequirements
  MemoryUsage usage = MemoryUsage::DeviceLocal;
  MemoryCategory category = MemoryCategory::Other;
  ResourceKind kind = ResourceKind::Buffer;
  VkBuffer dedicatedBuffer = VK_NULL_HANDLE;  // passed to VkMemoryDedicatedAllocateInfo when dedicated
  VkImage dedicatedImage = VK_NULL_HANDLE;
};

struct HeapReport {
  VkDeviceSize size = 0;
  VkMemoryHeapFlags flags = 0;
  VkDeviceSize blockBytes = 0;      // bytes in VkDeviceMemory objects made by this allocator
  VkDeviceSize usedBytes = 0;       // bytes handed out
  VkDeviceSize budgetBytes = 0;     // VK_EXT_memory_budget, 0 when unavailable
  VkDeviceSize driverUsageBytes = 0;  // VK_EXT_memory_budget process usage, 0 when unavailable
};

struct CategoryReport {
  VkDeviceSize usedBytes = 0;
  std::uint32_t allocationCount = 0;
};

struct MemoryReport {
  std::vector<HeapReport> heaps;
  std::array<CategoryReport, static_cast<std::size_t>(MemoryCategory::Count)> categories{};
  std::uint32_t blockCount = 0;
  std::uint32_t dedicatedCount = 0;
  std::uint32_t allocationCount = 0;
  VkDeviceSize blockBytes = 0;
  VkDeviceSize blockUsedBytes = 0;
  VkDeviceSize largestFreeRange = 0;  // over all blocks
  VkDeviceSize totalBytes = 0;        // blocks + dedicated
  // 1 - largestFreeRange / free bytes in blocks; 0 when nothing is free.
  double fragmentation = 0.0;
  [[nodiscard]] std::string format() const;  // a human-readable table
};

struct AllocatorOptions {
  VkDeviceSize blockSize = 64ull << 20;
  std::uint64_t capBytes = 0;  // 0: none. Test option to force memory exhaustion.
  bool bufferDeviceAddress = true;
  bool memoryBudget = false;
};

class DeviceAllocator {
 public:
  DeviceAllocator(VkPhysicalDevice physicalDevice, VkDevice device, const AllocatorOptions& options);
  ~DeviceAllocator();  // every allocation must have been freed (checked)
  DeviceAllocator(const DeviceAllocator&) = delete;
  DeviceAllocator& operator=(const DeviceAllocator&) = delete;

  // Fails (as a value) when no memory type fits, the device is out of memory, or the cap is reached.
  Result<Allocation> allocate(const AllocationRequest& request);
  void free(const Allocation& allocation);
  [[nodiscard]] MemoryReport report() const;

 private:
  struct Block {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    std::uint32_t memoryType = 0;
    ResourceKind kind = ResourceKind::Buffer;
    std::uint8_t* mapped = nullptr;
    std::unique_ptr<RangeAllocator> ranges;
  };
  Result<std::uint32_t> chooseMemoryType(std::uint32_t typeBits, MemoryUsage usage) const;
  Result<VkDeviceMemory> allocateMemory(VkDeviceSize size, std::uint32_t memoryType,
                                        const AllocationRequest& request, bool dedicated);

  VkPhysicalDevice physicalDevice_;
  VkDevice device_;
  AllocatorOptions options_;
  VkPhysicalDeviceMemoryProperties memoryProperties_{};
  mutable std::mutex mutex_;
  std::vector<Block> blocks_;  // a freed-empty block is released and its slot reused
  std::array<CategoryReport, static_cast<std::size_t>(MemoryCategory::Count)> categories_{};
  std::vector<VkDeviceSize> heapBlockBytes_;
  std::vector<VkDeviceSize> heapUsedBytes_;
  std::uint32_t dedicatedCount_ = 0;
  VkDeviceSize totalBytes_ = 0;
};

}  // namespace salamander::gpu
