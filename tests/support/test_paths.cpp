#include "support/test_paths.h"

#include <cstdlib>

namespace salamander::test {

std::filesystem::path sharedDirectory() {
  if (const char* overridden = std::getenv("SALAMANDER_SHARED_DIR")) return overridden;
  std::filesystem::path compiled = SALAMANDER_SHARED_DIR;
  std::error_code code;
  return std::filesystem::is_directory(compiled, code) ? compiled : std::filesystem::path{};
}

std::filesystem::path assetPath(const std::string& relative) {
  const auto shared = sharedDirectory();
  return shared.empty() ? std::filesystem::path{} : shared / "assets" / relative;
}

std::filesystem::path outputDirectory() {
  std::filesystem::path directory = SALAMANDER_TEST_OUTPUT_DIR;
  std::filesystem::create_directories(directory);
  return directory;
}

}  // namespace salamander::test
