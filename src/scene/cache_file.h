// What the on-disk caches (texture_cache, geometry_cache) share: fixed-offset fields in an entry's
// header, whole reads and writes on a descriptor, and publishing an entry by rename (readers see a whole
// old or new entry, never a partial one). POSIX; no Vulkan.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <span>
#include <string>
#include <utility>

namespace salamander::scene::cache_file {

// Part of every temporary file name (trim() skips and cleans up such files).
inline constexpr const char* kTemporaryMarker = ".tmp-";

template <typename T>
void put(std::uint8_t* bytes, std::size_t offset, T value) {
  std::memcpy(bytes + offset, &value, sizeof(T));
}

template <typename T>
T get(const std::uint8_t* bytes, std::size_t offset) {
  T value{};
  std::memcpy(&value, bytes + offset, sizeof(T));
  return value;
}

// Closes the descriptor on every return path. Move-only: one owner per open file.
class FileDescriptor {
 public:
  explicit FileDescriptor(int descriptor) : descriptor_(descriptor) {}
  ~FileDescriptor();
  FileDescriptor(FileDescriptor&& other) noexcept : descriptor_(std::exchange(other.descriptor_, -1)) {}
  FileDescriptor& operator=(FileDescriptor&& other) noexcept;
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  [[nodiscard]] int get() const { return descriptor_; }
  // Closes now and reports whether the close succeeded (a failed close can mean lost writes).
  bool close();

 private:
  int descriptor_;
};

// Reads exactly `size` bytes; false on an error or a short file.
bool readExactly(int descriptor, void* destination, std::size_t size);
// The same at `offset`, leaving the file position alone (pread): safe from several threads at once.
bool readExactlyAt(int descriptor, std::uint64_t offset, void* destination, std::size_t size);
bool writeExactly(int descriptor, const void* source, std::size_t size);
std::string systemMessage(int error);

// Writes `parts` in order to a temporary file beside `path` (a name no other thread or process uses) and
// renames it to `path`. Creates `path`'s folder. On failure: false, nothing left behind, and `problem`
// says what failed, naming the file.
bool publish(const std::filesystem::path& path, std::span<const std::span<const std::uint8_t>> parts,
             std::string& problem);

}  // namespace salamander::scene::cache_file
