// Filling new memory fast. First-touch page faults, not the writes themselves, dominate filling hundreds of MiB
// of fresh process memory (several times the copy itself on a virtual machine, where each 4 KiB fault traps;
// docs/PERF.md, "Scene load"): a decoded texture, its mip chains and a texture cache entry read into memory
// are each MiBs that are written once, right after they are allocated.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace salamander::scene {

// For a fresh allocation that is about to be filled: asks for transparent huge pages over the 2 MiB-aligned
// part of it (one fault instead of 512; this kernel's THP mode is "madvise"), then pre-faults the whole range
// in one system call (MADV_POPULATE_WRITE, Linux 5.14). Both are advice: an older kernel ignores them, and
// any range is safe to pass.
void prepareForFilling(void* data, std::size_t size);

// `size` bytes (zero), their storage prepared as above before anything touched it.
std::vector<std::uint8_t> freshBytes(std::size_t size);

}  // namespace salamander::scene
