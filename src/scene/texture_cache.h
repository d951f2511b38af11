// Texture cache: decoded RGBA8 images with their mip chains stored on disk so that loading the same scene
// again skips image decoding and mip generation (the dominant costs of loading a large scene: Sponza's 69
// full-size JPG/PNG textures).
//
// What is cached: mip 0 exactly as the decoder produced it, and levels 1.. for each colour space the key
// asks for (TextureCacheKey::colorSpaces; the sRGB and the linear chain of one image differ, see
// scene/mip_chain.h). The uploader copies every level as it is, so a hit leaves no per-texel work at all.
//
// Where: one file per image in <cache directory>/textures/, the directory being $SALAMANDER_CACHE_DIR when
// set, else $XDG_CACHE_HOME/salamander, else ~/.cache/salamander. An entry's file name is a hash of the
// image's identity (its absolute source path; "<container path>#image N" for images embedded in a .glb,
// .bin or data URI), so a changed source overwrites its old entry instead of leaving an orphan.
//
// Validity: the header repeats the identity and records the format version, the source's size and stamp
// (a file's modification time; for embedded images a hash of the encoded bytes), the colour spaces of the
// chains it holds and checksums of header and pixels (one over every level of every chain). An entry whose
// key differs is stale (the source changed), as is one without a chain the key asks for (the image is now
// also sampled in another colour space): it is re-decoded and rewritten with the key's chains. An
// entry that is short, truncated, of another format or whose checksum fails is corrupt: it is ignored with
// one warning and rewritten. Reading a cache entry never crashes and never fails a load.
//
// Concurrency: entries are written to a temporary file and renamed into place, so several processes (or
// the decoder's worker threads) may share a cache directory; a reader sees a whole old or new entry.
//
// A hit's pixels come into memory (TextureCacheRead::IntoMemory) or stay in the entry, verified, for the
// uploader to read straight into staging (KeepOnDisk, CachedPixels below; what the app asks for).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>

#include "scene/cache_file.h"
#include "scene/cpu_scene.h"

namespace salamander::scene {

// Bumped whenever the entry layout or the decoded content of a given source can change (decoder
// settings, channel order): entries of another version are ignored and rewritten.
// 2: mip chains per colour space after level 0 (1 held level 0 only).
// 3: PNG decoded by libspng and JPEG by libjpeg-turbo instead of stb_image (JPEG pixels differ slightly:
//    another IDCT and chroma upsampling), so entries stb_image decoded are not reused.
inline constexpr std::uint32_t kTextureCacheFormatVersion = 3;

// Past this total size, loadGltf deletes the least recently used entries (see TextureCache::trim).
inline constexpr std::uint64_t kTextureCacheDefaultLimitBytes = 4ull << 30;

// A source file modified less than this long ago is not stored (see TextureCacheKey::settled).
inline constexpr std::uint64_t kTextureCacheSettleNanoseconds = 2'000'000'000;

struct TextureCacheKey {
  std::string identity;           // absolute source path, or "<container path>#image N"
  std::uint64_t sourceSize = 0;   // bytes of the encoded source
  std::uint64_t sourceStamp = 0;  // modification time (ns) of a file; hash of the encoded bytes otherwise
  // False for a file modified within the last kTextureCacheSettleNanoseconds. File times are coarse
  // (a few ms on Linux, 2 s on FAT), so a file rewritten with the same size right after it was read could
  // keep its size and time; entries are therefore written only for sources that have settled (the same
  // "racy timestamp" reasoning git applies to its index). Reading is always safe: an entry was written
  // after its source settled, so any later change to the source gives it a newer time.
  bool settled = true;
  // The mip chains wanted (Image::mipChains): read() takes an entry only if it holds each of them, write()
  // stores exactly these (the image must have them).
  ColorSpaces colorSpaces = 0;
};

// The key of an image file; nothing when the file cannot be examined (the decoder then reports why).
std::optional<TextureCacheKey> textureCacheKeyForFile(const std::filesystem::path& path);
// The key of an encoded image held in memory (embedded in the glTF container).
TextureCacheKey textureCacheKeyForBytes(std::string identity, std::span<const std::uint8_t> encoded);

// A 64-bit checksum (not cryptographic) fast enough to run over every cached pixel: four independent
// multiply-rotate lanes over 8-byte words.
std::uint64_t textureCacheChecksum(std::span<const std::uint8_t> bytes);

// The pixels of a verified texture cache entry, left on disk for the uploader to read straight into its
// staging memory (TextureCacheRead::KeepOnDisk). Why: a cached load spent more time filling fresh process
// memory with the entries' pixels (the kernel zeroing every new page, then the copy) than reading them,
// and the uploader copied them once more into staging (docs/PERF.md, "Scene load").
// Invariant: the entry's file stays open for this object's life. Entries are replaced by rename and never
// written in place, so the bytes read here are the bytes TextureCache::read verified, even if the entry is
// replaced or trimmed meanwhile. Reads use pread: several threads may read one object at once.
class CachedPixels {
 public:
  CachedPixels(cache_file::FileDescriptor file, std::filesystem::path path, std::uint32_t width,
               std::uint32_t height, ColorSpaces colorSpaces, std::uint64_t levelZeroOffset);

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] std::uint32_t width() const { return width_; }
  [[nodiscard]] std::uint32_t height() const { return height_; }
  [[nodiscard]] ColorSpaces colorSpaces() const { return colorSpaces_; }  // the chains the entry holds
  [[nodiscard]] bool holds(ColorSpace space) const { return (colorSpaces_ & colorSpaceBit(space)) != 0; }
  // Level 0 followed by one chain: what one GPU texture of the image is made from.
  [[nodiscard]] std::uint64_t levelsBytes() const;

  // Reads level 0 and then the chain of `space` (which the entry must hold) into `destination`, exactly
  // levelsBytes() long. False with `problem` (naming the entry) on an I/O error, e.g. a file shortened
  // in place by someone else since it was verified; `destination` is then partly written.
  bool readLevels(ColorSpace space, std::span<std::uint8_t> destination, std::string& problem) const;
  // Level 0 and every chain the entry holds into `image` (pixels in memory, cachedPixels reset), for
  // callers that need the pixels themselves. False with `problem` as above; `image` is then unchanged.
  bool load(Image& image, std::string& problem) const;

 private:
  cache_file::FileDescriptor file_;
  std::filesystem::path path_;
  std::uint32_t width_;
  std::uint32_t height_;
  ColorSpaces colorSpaces_;
  std::uint64_t levelZeroOffset_;
};

// At most this many CachedPixels of one load (each an open file; the usual limit is 1024 per process).
inline constexpr std::size_t kMaximumEntriesKeptOnDisk = 256;

// What TextureCache::read does with the pixels of a hit.
enum class TextureCacheRead {
  IntoMemory,  // Image::rgba8 and mipChains
  KeepOnDisk,  // Image::cachedPixels, after checksumming every byte (the entry's file stays open)
};

enum class TextureCacheLookup {
  Hit,      // `image` filled with the cached pixels
  Miss,     // no entry
  Stale,    // an entry for another version of the source (or of the format): to be rewritten
  Corrupt,  // an unreadable entry: ignored (the caller warns) and to be rewritten
};

class TextureCache {
 public:
  explicit TextureCache(std::filesystem::path directory) : directory_(std::move(directory)) {}

  // <base>/textures from the environment (see the top of this file); empty when no base can be found.
  static std::filesystem::path defaultDirectory();

  [[nodiscard]] const std::filesystem::path& directory() const { return directory_; }
  [[nodiscard]] std::filesystem::path entryPath(const std::string& identity) const;

  // Looks `key` up. On Hit, `image` gets width, height, pixels and the entry's mip chains (those of
  // key.colorSpaces, and any other the entry holds; its name is left alone): in memory, or with KeepOnDisk
  // as Image::cachedPixels, checked the same way. On Corrupt, `problem` (if given) says what was wrong.
  // Safe on any file content.
  TextureCacheLookup read(const TextureCacheKey& key, Image& image, std::string* problem = nullptr,
                          TextureCacheRead mode = TextureCacheRead::IntoMemory) const;

  // Stores `image` (RGBA8, non-empty, with the mip chains of key.colorSpaces) under `key`, replacing any
  // entry. Returns false with `problem` set when the directory or file cannot be written; the cache is an
  // optimisation, so callers go on.
  // Callers skip keys that have not settled (TextureCacheKey::settled); write() itself does not check.
  bool write(const TextureCacheKey& key, const Image& image, std::string* problem = nullptr) const;

  // Deletes the least recently used entries (by modification time: read() refreshes it on every hit)
  // until the entries total at most `limitBytes`. Also removes temporary files left by a crashed writer
  // once they are older than a minute. Returns the number of bytes freed.
  std::uint64_t trim(std::uint64_t limitBytes) const;

 private:
  std::filesystem::path directory_;
};

}  // namespace salamander::scene
