// What many test files need and used to write for themselves: a fresh scratch folder per test, and
// EXPECT_CONTAINS (gmock is not linked into the test binaries).
#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

// `text` contains `part`; on failure both are printed.
#define EXPECT_CONTAINS(text, part)                                                                 \
  do {                                                                                              \
    const std::string containsText_ = (text);                                                       \
    EXPECT_NE(containsText_.find(part), std::string::npos) << '"' << containsText_ << "\" lacks \"" \
                                                           << (part) << '"';                        \
  } while (false)

namespace salamander::test {

// An empty folder for the running test, TempDir()/<group>/<suite>.<test>: removed first if an earlier run
// left it, so a test always starts from nothing.
inline std::filesystem::path scratchDirectory(const std::string& group) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path directory = std::filesystem::path(::testing::TempDir()) / group /
                                          (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(directory);
  std::filesystem::create_directories(directory);
  return directory;
}

}  // namespace salamander::test
