#include "gpu/memory/range_allocator.h"

#include <algorithm>

#include "core/check.h"

namespace salamander::gpu {

namespace {
std::uint64_t alignUp(std::uint64_t value, std::uint64_t alignment) {
  return (value + alignment - 1) & ~(alignment - 1);
}
}  // namespace

RangeAllocator::RangeAllocator(std::uint64_t capacity) : capacity_(capacity) {
  if (capacity > 0) freeRanges_.push_back({0, capacity});
}

std::optional<Range> RangeAllocator::allocate(std::uint64_t size, std::uint64_t alignment) {
  SALAMANDER_CHECK(alignment != 0 && (alignment & (alignment - 1)) == 0, "alignment must be a power of two");
  if (size == 0 || size > capacity_) return std::nullopt;
  // Best fit: the free range that leaves the least slack once aligned.
  std::size_t best = freeRanges_.size();
  std::uint64_t bestSlack = UINT64_MAX;
  for (std::size_t index = 0; index < freeRanges_.size(); ++index) {
    const Range& candidate = freeRanges_[index];
    const std::uint64_t alignedOffset = alignUp(candidate.offset, alignment);
    const std::uint64_t end = candidate.offset + candidate.size;
    if (alignedOffset >= end || end - alignedOffset < size) continue;
    const std::uint64_t slack = candidate.size - size;
    if (slack < bestSlack) {
      bestSlack = slack;
      best = index;
      if (slack == 0) break;
    }
  }
  if (best == freeRanges_.size()) return std::nullopt;

  const Range chosen = freeRanges_[best];
  const std::uint64_t alignedOffset = alignUp(chosen.offset, alignment);
  const Range result{alignedOffset, size};
  // Split the chosen free range into the padding before and the remainder after the allocation.
  std::vector<Range> pieces;
  if (alignedOffset > chosen.offset) pieces.push_back({chosen.offset, alignedOffset - chosen.offset});
  const std::uint64_t resultEnd = alignedOffset + size;
  const std::uint64_t chosenEnd = chosen.offset + chosen.size;
  if (chosenEnd > resultEnd) pieces.push_back({resultEnd, chosenEnd - resultEnd});
  freeRanges_.erase(freeRanges_.begin() + static_cast<std::ptrdiff_t>(best));
  freeRanges_.insert(freeRanges_.begin() + static_cast<std::ptrdiff_t>(best), pieces.begin(), pieces.end());

  const auto live = std::lower_bound(liveRanges_.begin(), liveRanges_.end(), result.offset,
                                     [](const Range& range, std::uint64_t offset) { return range.offset < offset; });
  liveRanges_.insert(live, result);
  usedBytes_ += size;
  ++allocationCount_;
  return result;
}

void RangeAllocator::free(Range range) {
  const auto live = std::lower_bound(liveRanges_.begin(), liveRanges_.end(), range.offset,
                                     [](const Range& candidate, std::uint64_t offset) { return candidate.offset < offset; });
  SALAMANDER_CHECK(live != liveRanges_.end() && live->offset == range.offset && live->size == range.size,
                   "RangeAllocator::free of a range that is not allocated");
  liveRanges_.erase(live);
  usedBytes_ -= range.size;
  --allocationCount_;

  // Insert into the sorted free list, merging with the neighbours it touches.
  auto next = std::lower_bound(freeRanges_.begin(), freeRanges_.end(), range.offset,
                               [](const Range& candidate, std::uint64_t offset) { return candidate.offset < offset; });
  const bool mergesPrevious = next != freeRanges_.begin() &&
                              std::prev(next)->offset + std::prev(next)->size == range.offset;
  const bool mergesNext = next != freeRanges_.end() && range.offset + range.size == next->offset;
  if (mergesPrevious && mergesNext) {
    std::prev(next)->size += range.size + next->size;
    freeRanges_.erase(next);
  } else if (mergesPrevious) {
    std::prev(next)->size += range.size;
  } else if (mergesNext) {
    next->offset = range.offset;
    next->size += range.size;
  } else {
    freeRanges_.insert(next, range);
  }
}

std::uint64_t RangeAllocator::largestFreeRange() const {
  std::uint64_t largest = 0;
  for (const Range& range : freeRanges_) largest = std::max(largest, range.size);
  return largest;
}

}  // namespace salamander::gpu
