// The peak resident memory of this process (Linux: VmHWM in /proc/self/status, reset through
// /proc/self/clear_refs), for tests that bound what loading a bad file may allocate: a small file must never
// make the loader touch much more memory than the data it holds.
#pragma once

#include <cstdint>
#include <fstream>
#include <string>

namespace salamander::test {

// The bound each bad input's load is held to (issue 13): far above what any small file needs, far below
// what a count or a header the file cannot back would ask for.
inline constexpr std::uint64_t kBadInputPeakGrowthLimit = std::uint64_t{64} << 20;

inline std::uint64_t peakResidentBytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stoull(line.substr(6)) * 1024;  // in kB
  }
  return 0;
}

// Starts a measurement: the peak becomes the current resident size. Returns that size.
inline std::uint64_t resetPeakResident() {
  std::ofstream("/proc/self/clear_refs") << "5";
  return peakResidentBytes();
}

// How far the peak rose above `baseline` (a resetPeakResident() result).
inline std::uint64_t peakGrowthSince(std::uint64_t baseline) {
  const std::uint64_t peak = peakResidentBytes();
  return peak > baseline ? peak - baseline : 0;
}

}  // namespace salamander::test
