// Texture cache entries on disk (see texture_cache.h for the contract). POSIX I/O: fstat on the open
// descriptor gives the size of the very file being read even while another process renames a new entry
// into place, and futimens refreshes an entry's time on a hit for least-recently-used trimming.
#include "scene/texture_cache.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "scene/cache_file.h"
#include "scene/fresh_memory.h"
#include "scene/mip_chain.h"

namespace salamander::scene {
namespace {

using cache_file::FileDescriptor;
using cache_file::get;
using cache_file::kTemporaryMarker;
using cache_file::put;
using cache_file::readExactly;
using cache_file::systemMessage;

// Entry layout, little-endian as the machine that wrote it (a cache is never shared across machines):
//   magic[8] version:u32 identityLength:u32 sourceSize:u64 sourceStamp:u64 width:u32 height:u32
//   colorSpaces:u32 reserved:u32 (0) pixelChecksum:u64 headerChecksum:u64 | identity bytes |
//   level 0 (width*height*4 bytes) | levels 1.. of the sRGB chain if bit 0 of colorSpaces is set |
//   levels 1.. of the linear chain if bit 1 is set (mip_chain.h gives the sizes)
// pixelChecksum covers every byte after the identity, headerChecksum everything before it plus the
// identity. magic and version stay at these offsets in every future version, so an entry of another version
// is recognised as such (stale, not corrupt).
constexpr char kMagic[8] = {'S', 'A', 'L', 'T', 'E', 'X', 'C', '\x1a'};
constexpr std::size_t kHeaderBytes = 64;
constexpr std::size_t kHeaderChecksumOffset = 56;
constexpr std::uint32_t kMaximumIdentityBytes = 1u << 16;
// A level 0 larger than this (a 16k x 16k image) is not something this program wrote.
constexpr std::uint64_t kMaximumPixelBytes = 1ull << 30;
constexpr std::size_t kReadChunkBytes = 256u << 10;
constexpr const char* kEntryExtension = ".tex";

struct Header {
  std::uint32_t version = 0;
  std::uint32_t identityLength = 0;
  std::uint64_t sourceSize = 0;
  std::uint64_t sourceStamp = 0;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::uint32_t colorSpaces = 0;
  std::uint32_t reserved = 0;
  std::uint64_t pixelChecksum = 0;
  std::uint64_t headerChecksum = 0;
};

void encodeHeader(const Header& header, std::uint8_t* bytes) {
  std::memcpy(bytes, kMagic, sizeof(kMagic));
  put(bytes, 8, header.version);
  put(bytes, 12, header.identityLength);
  put(bytes, 16, header.sourceSize);
  put(bytes, 24, header.sourceStamp);
  put(bytes, 32, header.width);
  put(bytes, 36, header.height);
  put(bytes, 40, header.colorSpaces);
  put(bytes, 44, header.reserved);
  put(bytes, 48, header.pixelChecksum);
  put(bytes, kHeaderChecksumOffset, header.headerChecksum);
}

Header decodeHeader(const std::uint8_t* bytes) {
  return {.version = get<std::uint32_t>(bytes, 8),
          .identityLength = get<std::uint32_t>(bytes, 12),
          .sourceSize = get<std::uint64_t>(bytes, 16),
          .sourceStamp = get<std::uint64_t>(bytes, 24),
          .width = get<std::uint32_t>(bytes, 32),
          .height = get<std::uint32_t>(bytes, 36),
          .colorSpaces = get<std::uint32_t>(bytes, 40),
          .reserved = get<std::uint32_t>(bytes, 44),
          .pixelChecksum = get<std::uint64_t>(bytes, 48),
          .headerChecksum = get<std::uint64_t>(bytes, kHeaderChecksumOffset)};
}

std::uint64_t headerChecksumOf(const std::uint8_t* headerBytes, std::string_view identity) {
  std::vector<std::uint8_t> covered(headerBytes, headerBytes + kHeaderChecksumOffset);
  covered.insert(covered.end(), identity.begin(), identity.end());
  return textureCacheChecksum(covered);
}

constexpr std::uint64_t kPrime1 = 0x9E3779B185EBCA87ull;
constexpr std::uint64_t kPrime2 = 0xC2B2AE3D27D4EB4Full;

// textureCacheChecksum over data arriving in pieces (any split gives the same value), so that read()
// can checksum each chunk while it is still in the cache. Four independent multiply-rotate lanes over
// 8-byte words keep several multiplies in flight: it runs at memory speed.
class StreamingChecksum {
 public:
  void update(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return;  // data may be null then (an empty vector), which memcpy must not see
    total_ += size;
    if (pendingSize_ > 0) {
      const std::size_t taken = std::min(size, kBlock - pendingSize_);
      std::memcpy(pending_ + pendingSize_, data, taken);
      pendingSize_ += taken;
      data += taken;
      size -= taken;
      if (pendingSize_ < kBlock) return;
      block(pending_);
      pendingSize_ = 0;
    }
    for (; size >= kBlock; data += kBlock, size -= kBlock) block(data);
    std::memcpy(pending_, data, size);
    pendingSize_ = size;
  }

  [[nodiscard]] std::uint64_t finish() const {
    std::uint64_t lanes[4] = {lanes_[0], lanes_[1], lanes_[2], lanes_[3]};
    for (std::size_t index = 0; index < pendingSize_; ++index) {
      lanes[0] = std::rotl(lanes[0] ^ (pending_[index] * kPrime1), 11) * kPrime2;
    }
    std::uint64_t hash = total_ * kPrime1;
    for (const std::uint64_t lane : lanes) hash = std::rotl(hash ^ (lane * kPrime2), 27) * kPrime1 + kPrime2;
    hash ^= hash >> 33;
    hash *= kPrime2;
    hash ^= hash >> 29;
    hash *= kPrime1;
    hash ^= hash >> 32;
    return hash;
  }

 private:
  static constexpr std::size_t kBlock = 32;
  void block(const std::uint8_t* data) {
    for (std::size_t lane = 0; lane < 4; ++lane) {
      const std::uint64_t word = get<std::uint64_t>(data, lane * 8);
      lanes_[lane] = std::rotl(lanes_[lane] + word * kPrime2, 31) * kPrime1;
    }
  }

  std::uint64_t lanes_[4] = {kPrime1, kPrime2, ~kPrime1, ~kPrime2};
  std::uint8_t pending_[kBlock] = {};
  std::size_t pendingSize_ = 0;
  std::uint64_t total_ = 0;
};

}  // namespace

CachedPixels::CachedPixels(FileDescriptor file, std::filesystem::path path, std::uint32_t width, std::uint32_t height,
                           ColorSpaces colorSpaces, std::uint64_t levelZeroOffset)
    : file_(std::move(file)),
      path_(std::move(path)),
      width_(width),
      height_(height),
      colorSpaces_(colorSpaces),
      levelZeroOffset_(levelZeroOffset) {}

std::uint64_t CachedPixels::levelsBytes() const {
  return std::uint64_t{width_} * height_ * 4 + mipChainBytes(width_, height_);
}

bool CachedPixels::readLevels(ColorSpace space, std::span<std::uint8_t> destination, std::string& problem) const {
  const std::uint64_t levelZeroBytes = std::uint64_t{width_} * height_ * 4;
  const std::uint64_t chainBytes = mipChainBytes(width_, height_);
  if (!holds(space) || destination.size() != levelZeroBytes + chainBytes) {
    problem = fmt::format("texture cache entry {}: no {} chain of {} bytes to read", path_.string(),
                          space == ColorSpace::Srgb ? "sRGB" : "linear", destination.size());
    return false;
  }
  // The entry's chains follow level 0 in ColorSpace order (see the layout above).
  std::uint64_t chainOffset = levelZeroOffset_ + levelZeroBytes;
  if (space == ColorSpace::Linear && holds(ColorSpace::Srgb)) chainOffset += chainBytes;
  errno = 0;  // a short file leaves it alone
  if (!cache_file::readExactlyAt(file_.get(), levelZeroOffset_, destination.data(), levelZeroBytes) ||
      !cache_file::readExactlyAt(file_.get(), chainOffset, destination.data() + levelZeroBytes, chainBytes)) {
    problem = fmt::format("texture cache entry {} cannot be read any more ({})", path_.string(),
                          errno != 0 ? systemMessage(errno) : "it is shorter than when it was verified");
    return false;
  }
  return true;
}

bool CachedPixels::load(Image& image, std::string& problem) const {
  Image loaded;
  loaded.name = image.name;
  loaded.width = width_;
  loaded.height = height_;
  std::vector<std::uint8_t> levels(static_cast<std::size_t>(levelsBytes()));
  const std::size_t levelZeroBytes = std::size_t{width_} * height_ * 4;
  for (const ColorSpace space : {ColorSpace::Srgb, ColorSpace::Linear}) {
    if (!holds(space)) continue;
    if (!readLevels(space, levels, problem)) return false;
    loaded.rgba8.assign(levels.begin(), levels.begin() + static_cast<std::ptrdiff_t>(levelZeroBytes));
    loaded.mipChain(space).assign(levels.begin() + static_cast<std::ptrdiff_t>(levelZeroBytes), levels.end());
  }
  if (colorSpaces_ == 0) {  // level 0 alone
    loaded.rgba8.resize(levelZeroBytes);
    if (!cache_file::readExactlyAt(file_.get(), levelZeroOffset_, loaded.rgba8.data(), levelZeroBytes)) {
      problem = fmt::format("texture cache entry {} cannot be read any more", path_.string());
      return false;
    }
  }
  image = std::move(loaded);
  return true;
}

std::uint64_t textureCacheChecksum(std::span<const std::uint8_t> bytes) {
  StreamingChecksum checksum;
  checksum.update(bytes.data(), bytes.size());
  return checksum.finish();
}

std::optional<TextureCacheKey> textureCacheKeyForFile(const std::filesystem::path& path) {
  std::error_code code;
  std::filesystem::path absolute = std::filesystem::absolute(path, code);
  if (code) return std::nullopt;
  absolute = absolute.lexically_normal();
  struct stat status {};
  if (::stat(absolute.c_str(), &status) != 0 || !S_ISREG(status.st_mode)) return std::nullopt;
  const std::uint64_t stamp = static_cast<std::uint64_t>(status.st_mtim.tv_sec) * 1'000'000'000ull +
                              static_cast<std::uint64_t>(status.st_mtim.tv_nsec);
  struct timespec now {};
  ::clock_gettime(CLOCK_REALTIME, &now);  // the clock file times come from
  const std::uint64_t nowNanoseconds =
      static_cast<std::uint64_t>(now.tv_sec) * 1'000'000'000ull + static_cast<std::uint64_t>(now.tv_nsec);
  return TextureCacheKey{.identity = absolute.string(),
                         .sourceSize = static_cast<std::uint64_t>(status.st_size),
                         .sourceStamp = stamp,
                         .settled = stamp + kTextureCacheSettleNanoseconds <= nowNanoseconds};
}

TextureCacheKey textureCacheKeyForBytes(std::string identity, std::span<const std::uint8_t> encoded) {
  return {.identity = std::move(identity), .sourceSize = encoded.size(), .sourceStamp = textureCacheChecksum(encoded)};
}

std::filesystem::path TextureCache::defaultDirectory() {
  auto variable = [](const char* name) -> std::string {
    const char* value = std::getenv(name);
    return value == nullptr ? std::string() : std::string(value);
  };
  if (const std::string override = variable("SALAMANDER_CACHE_DIR"); !override.empty()) {
    return std::filesystem::path(override) / "textures";
  }
  // XDG Base Directory: a relative XDG_CACHE_HOME is invalid and must be ignored.
  if (const std::string xdg = variable("XDG_CACHE_HOME"); !xdg.empty() && std::filesystem::path(xdg).is_absolute()) {
    return std::filesystem::path(xdg) / "salamander" / "textures";
  }
  if (const std::string home = variable("HOME"); !home.empty()) {
    return std::filesystem::path(home) / ".cache" / "salamander" / "textures";
  }
  return {};
}

std::filesystem::path TextureCache::entryPath(const std::string& identity) const {
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(identity.data());
  return directory_ / fmt::format("{:016x}{}", textureCacheChecksum({bytes, identity.size()}), kEntryExtension);
}

TextureCacheLookup TextureCache::read(const TextureCacheKey& key, Image& image, std::string* problem,
                                      TextureCacheRead mode) const {
  auto corrupt = [problem](std::string why) {
    if (problem != nullptr) *problem = std::move(why);
    return TextureCacheLookup::Corrupt;
  };
  const std::filesystem::path path = entryPath(key.identity);
  FileDescriptor file(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (file.get() < 0) {
    if (errno == ENOENT) return TextureCacheLookup::Miss;
    return corrupt(fmt::format("cannot be opened ({})", systemMessage(errno)));
  }
  struct stat status {};
  if (::fstat(file.get(), &status) != 0) return corrupt(fmt::format("cannot be examined ({})", systemMessage(errno)));
  const std::uint64_t fileBytes = static_cast<std::uint64_t>(status.st_size);

  std::uint8_t headerBytes[kHeaderBytes];
  if (fileBytes < kHeaderBytes || !readExactly(file.get(), headerBytes, kHeaderBytes)) {
    return corrupt(fmt::format("shorter than its {}-byte header ({} bytes)", kHeaderBytes, fileBytes));
  }
  if (std::memcmp(headerBytes, kMagic, sizeof(kMagic)) != 0) return corrupt("not a texture cache entry");
  const Header header = decodeHeader(headerBytes);
  if (header.version != kTextureCacheFormatVersion) return TextureCacheLookup::Stale;
  if (header.identityLength > kMaximumIdentityBytes || kHeaderBytes + header.identityLength > fileBytes) {
    return corrupt("truncated inside its header");
  }
  std::string identity(header.identityLength, '\0');
  if (!readExactly(file.get(), reinterpret_cast<std::uint8_t*>(identity.data()), identity.size())) {
    return corrupt("truncated inside its header");
  }
  if (headerChecksumOf(headerBytes, identity) != header.headerChecksum) return corrupt("header checksum mismatch");
  // A sound entry for something else: another version of the source, or (rarely) a file-name collision.
  if (identity != key.identity || header.sourceSize != key.sourceSize || header.sourceStamp != key.sourceStamp) {
    return TextureCacheLookup::Stale;
  }
  if ((header.colorSpaces & ~std::uint32_t{kAllColorSpaces}) != 0 || header.reserved != 0) {
    return corrupt(fmt::format("unknown colour spaces {:#x} or reserved field {:#x}", header.colorSpaces,
                               header.reserved));
  }
  // A sound entry without a chain now wanted (the image is sampled in another colour space than before).
  if ((key.colorSpaces & ~header.colorSpaces) != 0) return TextureCacheLookup::Stale;
  const std::uint64_t levelZeroBytes = std::uint64_t{header.width} * header.height * 4;
  if (header.width == 0 || header.height == 0 || levelZeroBytes > kMaximumPixelBytes) {
    return corrupt(fmt::format("implausible size {}x{}", header.width, header.height));
  }
  const std::uint64_t chainBytes = mipChainBytes(header.width, header.height);
  std::uint64_t expectedBytes = kHeaderBytes + header.identityLength + levelZeroBytes;
  for (std::size_t space = 0; space < kColorSpaceCount; ++space) {
    if ((header.colorSpaces >> space) & 1u) expectedBytes += chainBytes;
  }
  if (fileBytes != expectedBytes) {
    return corrupt(fmt::format("{} bytes where a {}x{} entry with colour spaces {:#x} has {}", fileBytes, header.width,
                               header.height, header.colorSpaces, expectedBytes));
  }
  // Read through a small buffer that stays in the CPU cache, checksumming each chunk there and (IntoMemory)
  // appending it to capacity reserved up front: the pixels are written once, never zero-filled first.
  std::vector<std::uint8_t> chunk(std::min<std::size_t>(kReadChunkBytes, static_cast<std::size_t>(levelZeroBytes)));
  StreamingChecksum checksum;
  const std::uint64_t levelZeroOffset = kHeaderBytes + header.identityLength;
  if (mode == TextureCacheRead::KeepOnDisk) {
    for (std::uint64_t remaining = fileBytes - levelZeroOffset; remaining > 0;) {
      const std::size_t size = static_cast<std::size_t>(std::min<std::uint64_t>(remaining, chunk.size()));
      if (!readExactly(file.get(), chunk.data(), size)) return corrupt("truncated while reading");
      checksum.update(chunk.data(), size);
      remaining -= size;
    }
    if (checksum.finish() != header.pixelChecksum) return corrupt("pixel checksum mismatch");
    (void)::futimens(file.get(), nullptr);  // as below
    image.width = header.width;
    image.height = header.height;
    image.rgba8 = {};
    image.mipChains = {};
    image.isFallback = false;
    image.cachedPixels = std::make_shared<const CachedPixels>(std::move(file), path, header.width, header.height,
                                                              static_cast<ColorSpaces>(header.colorSpaces),
                                                              levelZeroOffset);
    return TextureCacheLookup::Hit;
  }
  auto readLevels = [&](std::vector<std::uint8_t>& pixels, std::uint64_t bytes) {
    pixels.reserve(static_cast<std::size_t>(bytes));
    prepareForFilling(pixels.data(), pixels.capacity());
    for (std::uint64_t remaining = bytes; remaining > 0;) {
      const std::size_t size = static_cast<std::size_t>(std::min<std::uint64_t>(remaining, chunk.size()));
      if (!readExactly(file.get(), chunk.data(), size)) return false;
      checksum.update(chunk.data(), size);
      pixels.insert(pixels.end(), chunk.begin(), chunk.begin() + static_cast<std::ptrdiff_t>(size));
      remaining -= size;
    }
    return true;
  };
  std::vector<std::uint8_t> levelZero;
  std::array<std::vector<std::uint8_t>, kColorSpaceCount> chains;
  if (!readLevels(levelZero, levelZeroBytes)) return corrupt("truncated while reading");
  for (std::size_t space = 0; space < kColorSpaceCount; ++space) {
    if (((header.colorSpaces >> space) & 1u) != 0 && !readLevels(chains[space], chainBytes)) {
      return corrupt("truncated while reading");
    }
  }
  if (checksum.finish() != header.pixelChecksum) return corrupt("pixel checksum mismatch");

  // Refresh the entry's time so that trim() evicts the least recently *used* entries. Failure is harmless.
  (void)::futimens(file.get(), nullptr);
  image.width = header.width;
  image.height = header.height;
  image.rgba8 = std::move(levelZero);
  image.mipChains = std::move(chains);
  image.isFallback = false;
  image.cachedPixels.reset();
  return TextureCacheLookup::Hit;
}

bool TextureCache::write(const TextureCacheKey& key, const Image& image, std::string* problem) const {
  auto fail = [problem](std::string why) {
    if (problem != nullptr) *problem = std::move(why);
    return false;
  };
  const std::uint64_t levelZeroBytes = std::uint64_t{image.width} * image.height * 4;
  if (image.width == 0 || image.height == 0 || image.rgba8.size() != levelZeroBytes ||
      levelZeroBytes > kMaximumPixelBytes || key.identity.size() > kMaximumIdentityBytes ||
      (key.colorSpaces & ~kAllColorSpaces) != 0) {
    return fail("not a cacheable image");
  }
  // The payload in entry order: level 0, then the chains of key.colorSpaces.
  std::vector<std::span<const std::uint8_t>> payload{image.rgba8};
  for (const ColorSpace space : {ColorSpace::Srgb, ColorSpace::Linear}) {
    if ((key.colorSpaces & colorSpaceBit(space)) == 0) continue;
    if (image.mipChain(space).size() != mipChainBytes(image.width, image.height)) {
      return fail("a mip chain the key asks for is missing");
    }
    payload.emplace_back(image.mipChain(space));
  }
  StreamingChecksum pixelChecksum;
  for (const std::span<const std::uint8_t> part : payload) pixelChecksum.update(part.data(), part.size());

  Header header{.version = kTextureCacheFormatVersion,
                .identityLength = static_cast<std::uint32_t>(key.identity.size()),
                .sourceSize = key.sourceSize,
                .sourceStamp = key.sourceStamp,
                .width = image.width,
                .height = image.height,
                .colorSpaces = key.colorSpaces,
                .pixelChecksum = pixelChecksum.finish()};
  std::vector<std::uint8_t> head(kHeaderBytes);
  encodeHeader(header, head.data());
  header.headerChecksum = headerChecksumOf(head.data(), key.identity);
  encodeHeader(header, head.data());
  head.insert(head.end(), key.identity.begin(), key.identity.end());

  payload.insert(payload.begin(), head);  // the entry: header + identity, then the pixels
  std::string why;
  return cache_file::publish(entryPath(key.identity), payload, why) || fail(std::move(why));
}

std::uint64_t TextureCache::trim(std::uint64_t limitBytes) const {
  struct Entry {
    std::filesystem::path path;
    std::uint64_t bytes;
    std::filesystem::file_time_type time;
  };
  std::vector<Entry> entries;
  std::uint64_t total = 0;
  std::uint64_t freed = 0;
  std::error_code code;
  const auto now = std::filesystem::file_time_type::clock::now();
  for (std::filesystem::directory_iterator iterator(directory_, code), end; !code && iterator != end;
       iterator.increment(code)) {
    std::error_code entryCode;
    if (!iterator->is_regular_file(entryCode)) continue;
    const std::string name = iterator->path().filename().string();
    const std::uint64_t bytes = iterator->file_size(entryCode);
    const auto time = iterator->last_write_time(entryCode);
    if (entryCode) continue;
    if (name.find(kTemporaryMarker) != std::string::npos) {
      // A writer still running renames within milliseconds; older temporaries belong to crashed writers.
      if (now - time > std::chrono::minutes(1) && std::filesystem::remove(iterator->path(), entryCode)) freed += bytes;
      continue;
    }
    if (!name.ends_with(kEntryExtension)) continue;
    entries.push_back({iterator->path(), bytes, time});
    total += bytes;
  }
  if (total <= limitBytes) return freed;
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.time < b.time; });
  for (const Entry& entry : entries) {
    if (total <= limitBytes) break;
    std::error_code removeCode;
    if (std::filesystem::remove(entry.path, removeCode)) {
      total -= entry.bytes;
      freed += entry.bytes;
    }
  }
  return freed;
}

}  // namespace salamander::scene
