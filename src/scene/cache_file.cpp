#include "scene/cache_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <system_error>

#include <fmt/format.h>

namespace salamander::scene::cache_file {

FileDescriptor::~FileDescriptor() {
  if (descriptor_ >= 0) ::close(descriptor_);
}

FileDescriptor& FileDescriptor::operator=(FileDescriptor&& other) noexcept {
  if (this != &other) {
    if (descriptor_ >= 0) ::close(descriptor_);
    descriptor_ = std::exchange(other.descriptor_, -1);
  }
  return *this;
}

bool FileDescriptor::close() {
  const int descriptor = descriptor_;
  descriptor_ = -1;
  return descriptor < 0 || ::close(descriptor) == 0;
}

bool readExactly(int descriptor, void* destination, std::size_t size) {
  auto* bytes = static_cast<std::uint8_t*>(destination);
  while (size > 0) {
    const ssize_t count = ::read(descriptor, bytes, size);
    if (count < 0 && errno == EINTR) continue;
    if (count <= 0) return false;
    bytes += count;
    size -= static_cast<std::size_t>(count);
  }
  return true;
}

bool readExactlyAt(int descriptor, std::uint64_t offset, void* destination, std::size_t size) {
  auto* bytes = static_cast<std::uint8_t*>(destination);
  while (size > 0) {
    const ssize_t count = ::pread(descriptor, bytes, size, static_cast<off_t>(offset));
    if (count < 0 && errno == EINTR) continue;
    if (count <= 0) return false;
    bytes += count;
    offset += static_cast<std::uint64_t>(count);
    size -= static_cast<std::size_t>(count);
  }
  return true;
}

bool writeExactly(int descriptor, const void* source, std::size_t size) {
  const auto* bytes = static_cast<const std::uint8_t*>(source);
  while (size > 0) {
    const ssize_t count = ::write(descriptor, bytes, size);
    if (count < 0 && errno == EINTR) continue;
    if (count <= 0) return false;
    bytes += count;
    size -= static_cast<std::size_t>(count);
  }
  return true;
}

std::string systemMessage(int error) { return std::generic_category().message(error); }

bool publish(const std::filesystem::path& path, std::span<const std::span<const std::uint8_t>> parts,
             std::string& problem) {
  std::error_code code;
  std::filesystem::create_directories(path.parent_path(), code);
  if (code) {
    problem = fmt::format("cannot create {} ({})", path.parent_path().string(), code.message());
    return false;
  }
  // A name no other writer (thread or process) uses; the rename makes the entry appear whole.
  static std::atomic<std::uint64_t> counter{0};
  const std::filesystem::path temporary =
      fmt::format("{}{}{}-{}", path.string(), kTemporaryMarker, ::getpid(), counter.fetch_add(1));
  FileDescriptor file(::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644));
  if (file.get() < 0) {
    problem = fmt::format("cannot create {} ({})", temporary.string(), systemMessage(errno));
    return false;
  }
  bool written = true;
  for (const std::span<const std::uint8_t> part : parts) {
    written = written && writeExactly(file.get(), part.data(), part.size());
  }
  const int writeError = errno;
  if (!file.close() || !written) {
    ::unlink(temporary.c_str());
    problem = fmt::format("cannot write {} ({})", temporary.string(), systemMessage(writeError));
    return false;
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int renameError = errno;
    ::unlink(temporary.c_str());
    problem = fmt::format("cannot rename into {} ({})", path.string(), systemMessage(renameError));
    return false;
  }
  return true;
}

}  // namespace salamander::scene::cache_file
