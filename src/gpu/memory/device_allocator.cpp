#include "gpu/memory/device_allocator.h"

#include <algorithm>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

#include <fmt/format.h>

#include "core/check.h"

namespace salamander::gpu {

namespace {

// Asks the kernel for transparent huge pages over a freshly mapped host-visible block (Linux only; a hint:
// failure, e.g. a driver mapping that is not ordinary memory or a kernel without THP, is ignored). Why: on
// lavapipe (the CPU driver this project's tests and the 2-core machine use) image memory is plain host
// memory, and its first touch by vkCmdCopyBufferToImage is dominated by 4 KiB page faults and kernel page
// zeroing; with 2 MiB pages a Sponza upload drops from ~1.1 s to ~0.65 s (docs/PERF.md, "Scene load").
// With THP mode "madvise" (common) nothing happens without this call; on a discrete GPU the mapping is
// usually device memory or driver-owned pages, where the advice fails or does nothing.
void adviseHugePages(void* pointer, VkDeviceSize size) {
#if defined(__linux__)
  if (pointer == nullptr || size == 0) return;
  const long pageSize = sysconf(_SC_PAGESIZE);
  if (pageSize <= 0) return;
  const auto page = static_cast<std::uintptr_t>(pageSize);
  const auto begin = reinterpret_cast<std::uintptr_t>(pointer);
  const std::uintptr_t end = begin + static_cast<std::uintptr_t>(size);
  const std::uintptr_t alignedBegin = (begin + page - 1) & ~(page - 1);
  const std::uintptr_t alignedEnd = end & ~(page - 1);
  if (alignedEnd <= alignedBegin) return;
  (void)madvise(reinterpret_cast<void*>(alignedBegin), alignedEnd - alignedBegin, MADV_HUGEPAGE);
#else
  (void)pointer;
  (void)size;
#endif
}

}  // namespace

const char* categoryName(MemoryCategory category) {
  switch (category) {
    case MemoryCategory::Textures: return "textures";
    case MemoryCategory::Geometry: return "geometry";
    case MemoryCategory::RenderTargets: return "render targets";
    case MemoryCategory::Staging: return "staging";
    case MemoryCategory::Uniforms: return "uniforms";
    case MemoryCategory::Other: return "other";
    case MemoryCategory::Count: break;
  }
  return "?";
}

DeviceAllocator::DeviceAllocator(VkPhysicalDevice physicalDevice, VkDevice device, const AllocatorOptions& options)
    : physicalDevice_(physicalDevice), device_(device), options_(options) {
  vkGetPhysicalDeviceMemoryProperties(physicalDevice_, &memoryProperties_);
  heapBlockBytes_.assign(memoryProperties_.memoryHeapCount, 0);
  heapUsedBytes_.assign(memoryProperties_.memoryHeapCount, 0);
}

DeviceAllocator::~DeviceAllocator() {
  for (Block& block : blocks_) {
    if (block.memory == VK_NULL_HANDLE) continue;
    SALAMANDER_CHECK(block.ranges->empty(), "GPU memory leaked: a block still has live allocations at shutdown");
    vkFreeMemory(device_, block.memory, nullptr);
  }
  SALAMANDER_CHECK(dedicatedCount_ == 0, "GPU memory leaked: dedicated allocations alive at shutdown");
}

Result<std::uint32_t> DeviceAllocator::chooseMemoryType(std::uint32_t typeBits, MemoryUsage usage) const {
  // Preferred property sets per usage, best first; the first type that matches any wins.
  std::vector<VkMemoryPropertyFlags> preferences;
  switch (usage) {
    case MemoryUsage::DeviceLocal:
      preferences = {VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0};
      break;
    case MemoryUsage::Upload:
      preferences = {VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT};
      break;
    case MemoryUsage::Readback:
      preferences = {VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_CACHED_BIT |
                         VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                     VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT};
      break;
  }
  for (VkMemoryPropertyFlags wanted : preferences) {
    for (std::uint32_t type = 0; type < memoryProperties_.memoryTypeCount; ++type) {
      if (!(typeBits & (1u << type))) continue;
      if ((memoryProperties_.memoryTypes[type].propertyFlags & wanted) == wanted) return type;
    }
  }
  return makeError("no Vulkan memory type fits (type bits 0x{:x}, usage {})", typeBits, static_cast<int>(usage));
}

Result<VkDeviceMemory> DeviceAllocator::allocateMemory(VkDeviceSize size, std::uint32_t memoryType,
                                                       const AllocationRequest& request, bool dedicated) {
  if (options_.capBytes != 0 && totalBytes_ + size > options_.capBytes) {
    return makeError("GPU memory exhausted: {} MiB requested with {} MiB of the {} MiB cap in use", size >> 20,
                     totalBytes_ >> 20, options_.capBytes >> 20);
  }
  VkMemoryAllocateFlagsInfo flagsInfo{
      .sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO,
      .flags = VkMemoryAllocateFlags(options_.bufferDeviceAddress && request.kind == ResourceKind::Buffer
                                         ? VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT
                                         : 0),
  };
  VkMemoryDedicatedAllocateInfo dedicatedInfo{
      .sType = VK_STRUCTURE_TYPE_MEMORY_DEDICATED_ALLOCATE_INFO,
      .pNext = &flagsInfo,
      .image = request.dedicatedImage,
      .buffer = request.dedicatedBuffer,
  };
  const bool useDedicatedInfo =
      dedicated && (request.dedicatedImage != VK_NULL_HANDLE || request.dedicatedBuffer != VK_NULL_HANDLE);
  VkMemoryAllocateInfo info{
      .sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
      .pNext = useDedicatedInfo ? static_cast<const void*>(&dedicatedInfo) : &flagsInfo,
      .allocationSize = size,
      .memoryTypeIndex = memoryType,
  };
  VkDeviceMemory memory = VK_NULL_HANDLE;
  const VkResult result = vkAllocateMemory(device_, &info, nullptr, &memory);
  if (result != VK_SUCCESS) {
    return makeError("vkAllocateMemory of {} MiB failed ({})", size >> 20,
                     result == VK_ERROR_OUT_OF_DEVICE_MEMORY ? "out of device memory" : "out of host memory");
  }
  totalBytes_ += size;
  heapBlockBytes_[memoryProperties_.memoryTypes[memoryType].heapIndex] += size;
  return memory;
}

Result<Allocation> DeviceAllocator::allocate(const AllocationRequest& request) {
  std::lock_guard lock(mutex_);
  auto memoryType = chooseMemoryType(request.requirements.memoryTypeBits, request.usage);
  if (!memoryType) return memoryType.error();
  const VkMemoryPropertyFlags flags = memoryProperties_.memoryTypes[*memoryType].propertyFlags;
  const bool hostVisible = flags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
  const std::uint32_t heap = memoryProperties_.memoryTypes[*memoryType].heapIndex;
  const VkDeviceSize size = request.requirements.size;

  Allocation allocation{
      .size = size,
      .memoryType = *memoryType,
      .category = request.category,
      .coherent = (flags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0,
  };
  const bool dedicated = request.prefersDedicated || size >= options_.blockSize / 2;
  if (dedicated) {
    auto memory = allocateMemory(size, *memoryType, request, true);
    if (!memory) return memory.error();
    allocation.memory = *memory;
    allocation.block = -1;
    if (hostVisible) {
      void* pointer = nullptr;
      VK_CHECK(vkMapMemory(device_, allocation.memory, 0, VK_WHOLE_SIZE, 0, &pointer));
      adviseHugePages(pointer, size);
      allocation.mapped = static_cast<std::uint8_t*>(pointer);
    }
    ++dedicatedCount_;
  } else {
    std::optional<Range> range;
    std::size_t blockIndex = 0;
    for (; blockIndex < blocks_.size(); ++blockIndex) {
      Block& block = blocks_[blockIndex];
      if (block.memory == VK_NULL_HANDLE || block.memoryType != *memoryType || block.kind != request.kind) continue;
      range = block.ranges->allocate(size, request.requirements.alignment);
      if (range) break;
    }
    if (!range) {
      auto memory = allocateMemory(options_.blockSize, *memoryType, request, false);
      if (!memory) return memory.error();
      Block block{.memory = *memory, .memoryType = *memoryType, .kind = request.kind,
                  .ranges = std::make_unique<RangeAllocator>(options_.blockSize)};
      if (hostVisible) {
        void* pointer = nullptr;
        VK_CHECK(vkMapMemory(device_, block.memory, 0, VK_WHOLE_SIZE, 0, &pointer));
        adviseHugePages(pointer, options_.blockSize);
        block.mapped = static_cast<std::uint8_t*>(pointer);
      }
      // Reuse a released slot so block indices stay small and stable.
      blockIndex = std::find_if(blocks_.begin(), blocks_.end(), [](const Block& b) { return b.memory == VK_NULL_HANDLE; }) -
                   blocks_.begin();
      if (blockIndex == blocks_.size()) blocks_.push_back(std::move(block));
      else blocks_[blockIndex] = std::move(block);
      range = blocks_[blockIndex].ranges->allocate(size, request.requirements.alignment);
      SALAMANDER_CHECK(range.has_value(), "a fresh block could not hold an allocation smaller than half of it");
    }
    const Block& block = blocks_[blockIndex];
    allocation.memory = block.memory;
    allocation.offset = range->offset;
    allocation.block = static_cast<std::int32_t>(blockIndex);
    allocation.mapped = block.mapped ? block.mapped + range->offset : nullptr;
  }
  CategoryReport& category = categories_[static_cast<std::size_t>(request.category)];
  category.usedBytes += size;
  ++category.allocationCount;
  heapUsedBytes_[heap] += size;
  return allocation;
}

void DeviceAllocator::free(const Allocation& allocation) {
  if (!allocation.valid()) return;
  std::lock_guard lock(mutex_);
  const std::uint32_t heap = memoryProperties_.memoryTypes[allocation.memoryType].heapIndex;
  CategoryReport& category = categories_[static_cast<std::size_t>(allocation.category)];
  category.usedBytes -= allocation.size;
  --category.allocationCount;
  heapUsedBytes_[heap] -= allocation.size;
  if (allocation.block < 0) {
    vkFreeMemory(device_, allocation.memory, nullptr);
    totalBytes_ -= allocation.size;
    heapBlockBytes_[heap] -= allocation.size;
    --dedicatedCount_;
    return;
  }
  Block& block = blocks_.at(static_cast<std::size_t>(allocation.block));
  SALAMANDER_CHECK(block.memory == allocation.memory, "allocation freed into the wrong block");
  block.ranges->free({allocation.offset, allocation.size});
  if (block.ranges->empty()) {
    // Empty blocks are returned to the driver: keeps the long-run memory flat and the report honest.
    vkFreeMemory(device_, block.memory, nullptr);
    totalBytes_ -= options_.blockSize;
    heapBlockBytes_[heap] -= options_.blockSize;
    block = Block{};
  }
}

MemoryReport DeviceAllocator::report() const {
  std::lock_guard lock(mutex_);
  MemoryReport report;
  report.categories = categories_;
  report.dedicatedCount = dedicatedCount_;
  report.totalBytes = totalBytes_;
  VkPhysicalDeviceMemoryBudgetPropertiesEXT budget{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MEMORY_BUDGET_PROPERTIES_EXT};
  if (options_.memoryBudget) {
    VkPhysicalDeviceMemoryProperties2 properties{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MEMORY_PROPERTIES_2,
                                                 .pNext = &budget};
    vkGetPhysicalDeviceMemoryProperties2(physicalDevice_, &properties);
  }
  for (std::uint32_t heap = 0; heap < memoryProperties_.memoryHeapCount; ++heap) {
    report.heaps.push_back({
        .size = memoryProperties_.memoryHeaps[heap].size,
        .flags = memoryProperties_.memoryHeaps[heap].flags,
        .blockBytes = heapBlockBytes_[heap],
        .usedBytes = heapUsedBytes_[heap],
        .budgetBytes = options_.memoryBudget ? budget.heapBudget[heap] : 0,
        .driverUsageBytes = options_.memoryBudget ? budget.heapUsage[heap] : 0,
    });
  }
  VkDeviceSize freeInBlocks = 0;
  for (const Block& block : blocks_) {
    if (block.memory == VK_NULL_HANDLE) continue;
    ++report.blockCount;
    report.blockBytes += block.ranges->capacity();
    report.blockUsedBytes += block.ranges->usedBytes();
    report.largestFreeRange = std::max(report.largestFreeRange, block.ranges->largestFreeRange());
    freeInBlocks += block.ranges->capacity() - block.ranges->usedBytes();
  }
  for (const CategoryReport& category : categories_) report.allocationCount += category.allocationCount;
  report.fragmentation =
      freeInBlocks == 0 ? 0.0 : 1.0 - static_cast<double>(report.largestFreeRange) / static_cast<double>(freeInBlocks);
  return report;
}

std::string MemoryReport::format() const {
  auto mebibytes = [](VkDeviceSize bytes) { return static_cast<double>(bytes) / (1024.0 * 1024.0); };
  std::string text;
  for (std::size_t heap = 0; heap < heaps.size(); ++heap) {
    const HeapReport& report = heaps[heap];
    text += fmt::format("  heap {} ({}): {:.1f} MiB in allocator memory, {:.1f} MiB used of {:.0f} MiB", heap,
                        report.flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT ? "device-local" : "host",
                        mebibytes(report.blockBytes), mebibytes(report.usedBytes), mebibytes(report.size));
    if (report.budgetBytes) text += fmt::format(", budget {:.0f} MiB", mebibytes(report.budgetBytes));
    text += "\n";
  }
  for (std::size_t category = 0; category < categories.size(); ++category) {
    if (categories[category].allocationCount == 0) continue;
    text += fmt::format("  {:<15} {:>9.2f} MiB in {} allocations\n",
                        categoryName(static_cast<MemoryCategory>(category)), mebibytes(categories[category].usedBytes),
                        categories[category].allocationCount);
  }
  text += fmt::format("  {} blocks ({:.1f} MiB, {:.1f} MiB used, largest free range {:.1f} MiB, fragmentation {:.0f}%), "
                      "{} dedicated allocations, {:.1f} MiB total\n",
                      blockCount, mebibytes(blockBytes), mebibytes(blockUsedBytes), mebibytes(largestFreeRange),
                      fragmentation * 100.0, dedicatedCount, mebibytes(totalBytes));
  return text;
}

}  // namespace salamander::gpu
