// The libFuzzer entry points every target shares: a private scratch folder per process, logging off (the
// loaders warn on nearly every mutated input, which would drown libFuzzer's output and slow it down), and
// abort() when an input breaks the contract of fuzz_inputs.h, so that libFuzzer saves it as a crash.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <spdlog/spdlog.h>

#include "fuzz/fuzz_inputs.h"

namespace salamander::fuzz {

inline std::filesystem::path& scratchDirectory() {
  static std::filesystem::path directory;
  return directory;
}

inline void initializeFuzzer() {
  spdlog::set_level(spdlog::level::off);
  scratchDirectory() = std::filesystem::temp_directory_path() / ("salamander-fuzz-" + std::to_string(getpid()));
  std::filesystem::create_directories(scratchDirectory());
  std::atexit([] {
    std::error_code ignored;
    std::filesystem::remove_all(scratchDirectory(), ignored);
  });
}

inline int fuzzOneInput(Target target, const std::uint8_t* data, std::size_t size) {
  const std::string problem = runInput(target, {data, size}, scratchDirectory());
  if (!problem.empty()) {
    std::fprintf(stderr, "salamander fuzz (%s): contract violated: %s\n", targetName(target), problem.c_str());
    std::abort();
  }
  return 0;
}

}  // namespace salamander::fuzz

// Defines the two libFuzzer entry points for one target.
#define SALAMANDER_FUZZ_TARGET(target)                                                     \
  extern "C" int LLVMFuzzerInitialize(int*, char***) {                                     \
    ::salamander::fuzz::initializeFuzzer();                                                \
    return 0;                                                                              \
  }                                                                                        \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {      \
    return ::salamander::fuzz::fuzzOneInput(target, data, size);                           \
  }
