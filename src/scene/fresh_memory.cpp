#include "scene/fresh_memory.h"

#include <sys/mman.h>

namespace salamander::scene {

void prepareForFilling(void* data, std::size_t size) {
  auto advise = [data, size](std::uintptr_t alignment, int advice) {
    const auto begin = (reinterpret_cast<std::uintptr_t>(data) + alignment - 1) & ~(alignment - 1);
    const auto end = (reinterpret_cast<std::uintptr_t>(data) + size) & ~(alignment - 1);
    if (end > begin) (void)::madvise(reinterpret_cast<void*>(begin), end - begin, advice);
  };
  advise(std::uintptr_t{2} << 20, MADV_HUGEPAGE);
#ifdef MADV_POPULATE_WRITE
  advise(std::uintptr_t{4096}, MADV_POPULATE_WRITE);
#endif
}

std::vector<std::uint8_t> freshBytes(std::size_t size) {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(size);  // allocated, not yet touched
  prepareForFilling(bytes.data(), bytes.capacity());
  bytes.resize(size);
  return bytes;
}

}  // namespace salamander::scene
