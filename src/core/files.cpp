#include "core/files.h"

#include <cerrno>
#include <cstring>
#include <fstream>

namespace salamander {

namespace {
// Files larger than this are refused: nothing Salamander reads is this large, and a bogus size must not
// turn into an unbounded allocation.
constexpr std::uintmax_t kMaxFileBytes = 4ull << 30;
}  // namespace

Result<std::vector<std::uint8_t>> readBinaryFile(const std::filesystem::path& path) {
  std::error_code code;
  if (!std::filesystem::is_regular_file(path, code)) {
    return makeError("{}: no such file", path.string());
  }
  const std::uintmax_t size = std::filesystem::file_size(path, code);
  if (code) return makeError("{}: cannot read size: {}", path.string(), code.message());
  if (size > kMaxFileBytes) return makeError("{}: file is too large ({} bytes)", path.string(), size);
  std::ifstream stream(path, std::ios::binary);
  if (!stream) return makeError("{}: cannot open: {}", path.string(), std::strerror(errno));
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  stream.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
  if (!stream) return makeError("{}: read failed", path.string());
  return bytes;
}

Result<std::string> readTextFile(const std::filesystem::path& path) {
  auto bytes = readBinaryFile(path);
  if (!bytes) return bytes.error();
  return std::string(bytes->begin(), bytes->end());
}

Status writeTextFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream stream(path, std::ios::binary);
  if (!stream) return makeError("{}: cannot open for writing: {}", path.string(), std::strerror(errno));
  stream << text;
  if (!stream) return makeError("{}: write failed", path.string());
  return success();
}

}  // namespace salamander
