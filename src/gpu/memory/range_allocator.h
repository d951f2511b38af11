// RangeAllocator: the bookkeeping half of the GPU memory allocator, with no Vulkan in it so that it is
// unit-tested without a GPU. It sub-allocates one block of `capacity` bytes into aligned ranges.
// Strategy: a free list kept sorted by offset (adjacent free ranges are always merged), best-fit search.
// Invariants: allocated ranges never overlap; every returned offset is a multiple of its alignment;
// freeing everything restores a single free range of the whole capacity.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace salamander::gpu {

struct Range {
  std::uint64_t offset = 0;
  std::uint64_t size = 0;
};

class RangeAllocator {
 public:
  explicit RangeAllocator(std::uint64_t capacity);

  // alignment must be a power of two (>= 1). Returns nullopt when no free range can hold it.
  // The returned range's size is exactly `size`; padding needed for alignment stays free.
  std::optional<Range> allocate(std::uint64_t size, std::uint64_t alignment);
  // `range` must be exactly what allocate returned and not yet freed (checked, always on: aborts otherwise).
  void free(Range range);

  [[nodiscard]] std::uint64_t capacity() const { return capacity_; }
  [[nodiscard]] std::uint64_t usedBytes() const { return usedBytes_; }
  [[nodiscard]] std::uint32_t allocationCount() const { return allocationCount_; }
  [[nodiscard]] std::uint64_t largestFreeRange() const;
  [[nodiscard]] std::size_t freeRangeCount() const { return freeRanges_.size(); }
  [[nodiscard]] bool empty() const { return allocationCount_ == 0; }
  [[nodiscard]] const std::vector<Range>& freeRanges() const { return freeRanges_; }

 private:
  std::uint64_t capacity_;
  std::uint64_t usedBytes_ = 0;
  std::uint32_t allocationCount_ = 0;
  std::vector<Range> freeRanges_;  // sorted by offset, never adjacent, never empty-sized
  std::vector<Range> liveRanges_;  // sorted by offset; lets free() verify its argument
};

}  // namespace salamander::gpu
