// Where tests find ../shared (assets, references) and where they write images for a human to look at.
#pragma once

#include <filesystem>
#include <string>

namespace salamander::test {

// ../shared as CI lays it out, or SALAMANDER_SHARED_DIR from the environment. Empty when absent.
std::filesystem::path sharedDirectory();
// sharedDirectory()/assets/<relative>, or empty when ../shared is absent.
std::filesystem::path assetPath(const std::string& relative);
// build/test-output, created on first use.
std::filesystem::path outputDirectory();

}  // namespace salamander::test

// Skips the current test with a clear message when ../shared (or the named file in it) is absent.
#define SKIP_WITHOUT_ASSET(path)                                                             \
  do {                                                                                       \
    if ((path).empty() || !std::filesystem::exists(path)) {                                  \
      GTEST_SKIP() << "needs ../shared/assets (absent in a fresh clone): " << (path).string(); \
    }                                                                                        \
  } while (false)
