// The GPU allocator's bookkeeping without a GPU: random allocate/free sequences keep ranges disjoint and
// aligned, and freeing everything gives the whole block back as one free range.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "gpu/memory/range_allocator.h"

namespace salamander::gpu {
namespace {

bool overlaps(const Range& a, const Range& b) { return a.offset < b.offset + b.size && b.offset < a.offset + a.size; }

void expectConsistent(const RangeAllocator& allocator, const std::vector<Range>& live) {
  std::uint64_t used = 0;
  for (std::size_t i = 0; i < live.size(); ++i) {
    used += live[i].size;
    ASSERT_LE(live[i].offset + live[i].size, allocator.capacity());
    for (std::size_t j = i + 1; j < live.size(); ++j) ASSERT_FALSE(overlaps(live[i], live[j])) << i << " and " << j;
    for (const Range& free : allocator.freeRanges()) ASSERT_FALSE(overlaps(live[i], free)) << "live range in the free list";
  }
  EXPECT_EQ(allocator.usedBytes(), used);
  EXPECT_EQ(allocator.allocationCount(), live.size());
  // The free list is sorted, never adjacent (always merged), and free + used = capacity.
  std::uint64_t freeBytes = 0;
  const auto& freeRanges = allocator.freeRanges();
  for (std::size_t index = 0; index < freeRanges.size(); ++index) {
    freeBytes += freeRanges[index].size;
    ASSERT_GT(freeRanges[index].size, 0u);
    if (index > 0) {
      ASSERT_LT(freeRanges[index - 1].offset + freeRanges[index - 1].size, freeRanges[index].offset);
    }
  }
  EXPECT_EQ(freeBytes + used, allocator.capacity());
}

TEST(RangeAllocator, RandomSequencesStayDisjointAlignedAndReturnEverything) {
  for (std::uint32_t seed = 1; seed <= 8; ++seed) {
    std::mt19937_64 random(seed);
    RangeAllocator allocator(1ull << 24);
    std::vector<Range> live;
    std::vector<std::uint64_t> alignments;
    for (int step = 0; step < 4000; ++step) {
      const bool allocate = live.empty() || random() % 100 < 60;
      if (allocate) {
        const std::uint64_t alignment = 1ull << (random() % 13);  // 1 .. 4096
        const std::uint64_t size = 1 + random() % (random() % 8 == 0 ? 1ull << 20 : 1ull << 12);
        const auto range = allocator.allocate(size, alignment);
        if (!range) continue;  // full: allowed, the invariants still hold
        ASSERT_EQ(range->offset % alignment, 0u) << "alignment " << alignment;
        ASSERT_EQ(range->size, size);
        live.push_back(*range);
      } else {
        const std::size_t index = random() % live.size();
        allocator.free(live[index]);
        live.erase(live.begin() + static_cast<std::ptrdiff_t>(index));
      }
      if (step % 500 == 0) expectConsistent(allocator, live);
    }
    expectConsistent(allocator, live);
    std::shuffle(live.begin(), live.end(), random);
    for (const Range& range : live) allocator.free(range);
    EXPECT_TRUE(allocator.empty());
    ASSERT_EQ(allocator.freeRangeCount(), 1u) << "everything merges back into one range";
    EXPECT_EQ(allocator.largestFreeRange(), allocator.capacity());
  }
}

TEST(RangeAllocator, BestFitReusesTheSmallestHole) {
  RangeAllocator allocator(1024);
  const auto a = allocator.allocate(100, 1);
  const auto b = allocator.allocate(10, 1);
  const auto c = allocator.allocate(50, 1);
  const auto d = allocator.allocate(10, 1);
  ASSERT_TRUE(a && b && c && d);
  allocator.free(*a);  // hole of 100 at 0
  allocator.free(*c);  // hole of 50 at 110
  const auto fit = allocator.allocate(40, 1);
  ASSERT_TRUE(fit);
  EXPECT_EQ(fit->offset, c->offset) << "the 50-byte hole is the best fit for 40 bytes";
}

TEST(RangeAllocator, RefusesWhatDoesNotFit) {
  RangeAllocator allocator(256);
  EXPECT_FALSE(allocator.allocate(257, 1));
  EXPECT_FALSE(allocator.allocate(0, 1));
  const auto first = allocator.allocate(200, 1);
  ASSERT_TRUE(first);
  EXPECT_FALSE(allocator.allocate(100, 1));
  // Alignment padding counts: 56 bytes are free at offset 200, but 64-aligned leaves only 0 at 256.
  EXPECT_FALSE(allocator.allocate(40, 64));
  EXPECT_TRUE(allocator.allocate(40, 8));
}

TEST(RangeAllocatorDeathTest, FreeingAnUnknownRangeAborts) {
  RangeAllocator allocator(256);
  const auto range = allocator.allocate(16, 1);
  ASSERT_TRUE(range);
  EXPECT_DEATH(allocator.free({range->offset + 1, 16}), "not allocated");
}

}  // namespace
}  // namespace salamander::gpu
