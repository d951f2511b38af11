// glTF images: encoded bytes are gathered while parsing (nothing is decoded then) and decoded afterwards on
// worker threads by scene/image_decoding.h: PNG with libspng, JPEG with libjpeg-turbo, WebP with libwebp,
// chosen by the file's content, within its size limits; every other format is refused. An image that is
// missing, refused or does not decode becomes an 8x8 magenta/black checker with Image::isFallback set and
// one warning: a broken texture must not stop a scene from loading.
//
// Declared type: where the glTF's mimeType (else the uri's file extension) names another format than the
// content has, the image is still decoded by its content, as browsers and so the Khronos Sample Viewer do,
// with one warning saying so (folded into the checker's warning when it does not decode either). Each
// image gives at most one warning.
//
// The worker that decodes an image also makes its mip chains, one per colour space the materials sample it
// in (scene/mip_chain.h): on the worker threads, in parallel, and once, since the cache stores them too.
//
// With the texture cache (texture_cache.h) a worker looks its image up before reading or decoding it and
// stores what it decoded with its chains. Fallback checkers are never cached, so a fixed file is picked up
// on the next load; nor is an image that decoded with a warning (a declared type that differs, damaged
// JPEG data), so that the warning comes on every load. An embedded image's type is checked before the
// lookup (its bytes are in memory); a file's extension is part of its cache identity and its content of
// its key, so a hit was stored without a warning. (Only a uri image whose glTF mimeType changed after its
// entry was stored is not checked again.)
#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <optional>
#include <system_error>
#include <thread>

#include "core/log.h"
#include "scene/fresh_memory.h"
#include "scene/gltf_internal.h"
#include "scene/image_decoding.h"
#include "scene/mip_chain.h"

namespace salamander::scene::gltf {
namespace {

using Clock = std::chrono::steady_clock;

// Reads a whole file; false with `problem` set when it is missing or unreadable.
bool readFile(const std::filesystem::path& path, std::vector<std::uint8_t>& bytes, std::string& problem) {
  std::error_code code;
  if (!std::filesystem::is_regular_file(path, code)) {
    problem = "file not found";
    return false;
  }
  std::ifstream stream(path, std::ios::binary);
  if (!stream) {
    problem = "file cannot be opened";
    return false;
  }
  stream.seekg(0, std::ios::end);
  const std::streamoff size = stream.tellg();
  stream.seekg(0, std::ios::beg);
  if (size < 0) {
    problem = "file cannot be read";
    return false;
  }
  bytes = freshBytes(static_cast<std::size_t>(size));
  if (size > 0 && !stream.read(reinterpret_cast<char*>(bytes.data()), size)) {
    problem = "file cannot be read";
    return false;
  }
  return true;
}

// Where the glTF declares another format than the content has: what it says, e.g. "the content is JPEG,
// its mimeType image/png says PNG"; empty when it declares nothing known or the same format.
std::string declaredTypeMismatch(const EncodedImage& image, ImageFormat content) {
  if (content == ImageFormat::Unknown) return {};
  ImageFormat declared = ImageFormat::Unknown;
  std::string declaredBy;
  if (!image.mimeType.empty()) {
    declared = imageFormatOfMimeType(image.mimeType);
    declaredBy = fmt::format("its mimeType {}", image.mimeType);
  } else if (!image.file.empty()) {
    const std::string extension = image.file.extension().string();
    declared = imageFormatOfExtension(extension);
    declaredBy = fmt::format("its file extension {}", displayPath(extension));
  }
  if (declared == ImageFormat::Unknown || declared == content) return {};
  return fmt::format("the content is {}, {} says {}", imageFormatName(content), declaredBy,
                     imageFormatName(declared));
}

// Decodes one image to RGBA8. On failure returns nothing and sets `problem`; `note` gets what a decoded
// image is warned about (empty when nothing). Each mentions a declared type that differs.
std::optional<Image> decode(EncodedImage& encoded, std::string& problem, std::string& note) {
  if (!encoded.problem.empty()) {
    problem = encoded.problem;
    return std::nullopt;
  }
  if (!encoded.file.empty() && !readFile(encoded.file, encoded.bytes, problem)) return std::nullopt;
  const std::string mismatch = declaredTypeMismatch(encoded, detectImageFormat(encoded.bytes));
  Result<DecodedImage> decoded = decodeImage(encoded.bytes);
  encoded.bytes = {};  // the encoded copy is not needed any more; free it early
  if (!decoded) {
    problem = mismatch.empty() ? decoded.error().message : fmt::format("{} ({})", decoded.error().message, mismatch);
    return std::nullopt;
  }
  DecodedImage& pixels = decoded.value();
  if (!mismatch.empty()) {
    note = fmt::format("{}; decoded as {} (by content, as browsers do)", mismatch, imageFormatName(pixels.format));
  }
  if (!pixels.note.empty()) note = note.empty() ? pixels.note : fmt::format("{}; {}", pixels.note, note);
  Image image;
  image.name = encoded.name;
  image.width = pixels.width;
  image.height = pixels.height;
  image.rgba8 = std::move(pixels.rgba8);
  return image;
}

}  // namespace

bool keepEncodedImage(tinygltf::Image* image, int /*imageIndex*/, std::string* /*error*/, std::string* /*warning*/,
                      int /*requestedWidth*/, int /*requestedHeight*/, const unsigned char* bytes, int size,
                      void* /*userData*/) {
  // The pre-pass checked that the bufferView behind `bytes` lies inside its buffer.
  if (bytes != nullptr && size > 0) image->image.assign(bytes, bytes + size);
  image->as_is = true;
  return true;  // decoding problems surface later as a checker plus a warning, never as a failed load
}

Image makeCheckerImage(std::string name) {
  constexpr std::uint32_t kSize = 8;
  Image image;
  image.name = std::move(name);
  image.width = kSize;
  image.height = kSize;
  image.isFallback = true;
  image.rgba8.resize(kSize * kSize * 4);
  for (std::uint32_t y = 0; y < kSize; ++y) {
    for (std::uint32_t x = 0; x < kSize; ++x) {
      const bool magenta = (x + y) % 2 == 0;
      std::uint8_t* texel = &image.rgba8[(y * kSize + x) * 4];
      texel[0] = magenta ? 255 : 0;
      texel[1] = 0;
      texel[2] = magenta ? 255 : 0;
      texel[3] = 255;
    }
  }
  return image;
}

std::vector<EncodedImage> collectImages(tinygltf::Model& model, JsonPrepass& prepass,
                                        const std::filesystem::path& baseDirectory,
                                        const std::filesystem::path& container) {
  std::vector<EncodedImage> images(model.images.size());
  for (std::size_t index = 0; index < model.images.size(); ++index) {
    tinygltf::Image& source = model.images[index];
    EncodedImage& encoded = images[index];
    encoded.name = source.name.empty() ? fmt::format("image {}", index) : source.name;
    const auto mimeType = prepass.imageMimeTypes.find(static_cast<int>(index));
    if (mimeType != prepass.imageMimeTypes.end()) encoded.mimeType = mimeType->second;
    const auto embedded = prepass.embeddedImages.find(static_cast<int>(index));
    if (embedded != prepass.embeddedImages.end()) {
      encoded.source = "data URI";
      if (encoded.mimeType.empty()) encoded.mimeType = embedded->second.mimeType;
      encoded.bytes = std::move(embedded->second.bytes);
      encoded.problem = embedded->second.problem;
      encoded.cacheIdentity = fmt::format("{}#image {}", displayPath(container), index);
    } else if (source.bufferView >= 0) {
      encoded.source = fmt::format("bufferView {}", source.bufferView);
      encoded.bytes = std::move(source.image);
      encoded.cacheIdentity = fmt::format("{}#image {}", displayPath(container), index);
    } else if (!source.uri.empty()) {
      const std::string relative = decodeUri(source.uri);
      encoded.file = baseDirectory / relative;
      encoded.source = displayPath(encoded.file);
      encoded.name = displayPath(std::filesystem::path(relative).filename());
    } else {
      encoded.source = "nowhere";
      encoded.problem = "the image has neither a uri nor a bufferView";
    }
    source.image = {};
  }
  return images;
}

// How one image's cache lookup and store went, gathered per image so that workers share nothing.
struct CacheOutcome {
  bool hit = false;
  bool written = false;
  std::string corruptProblem;  // the entry was unreadable (and has been rewritten when `written`)
  std::filesystem::path entry;  // set with corruptProblem, for the warning
  std::string writeProblem;
};

struct ImageDecoder::State {
  const TextureCache* cache = nullptr;
  TextureCacheRead cacheRead = TextureCacheRead::IntoMemory;
  std::atomic<std::size_t> keptOnDisk{0};  // hits read with KeepOnDisk so far
  std::vector<EncodedImage> encoded;
  std::vector<std::optional<Image>> decoded;
  std::vector<std::string> problems;  // why an image did not decode (it becomes the checker)
  std::vector<std::string> notes;     // what a decoded image is warned about (see decode())
  std::vector<CacheOutcome> cacheOutcomes;
  TextureCacheStatistics cacheStatistics;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> cancelled{false};
  Clock::time_point start;
  std::vector<Clock::time_point> finished;  // one per worker
  std::vector<std::thread> workers;         // declared last: joined before the rest is destroyed

  void work(std::size_t worker) {
    while (!cancelled.load(std::memory_order_relaxed)) {
      const std::size_t index = next.fetch_add(1);
      if (index >= encoded.size()) break;
      try {
        decoded[index] = decodeThroughCache(index);
        // Where decodeThroughCache did not (no cache or no key); a hit brings its chains, a miss made them.
        if (decoded[index] && !decoded[index]->cachedPixels) {
          generateMipChains(*decoded[index], encoded[index].colorSpaces);
        }
      } catch (const std::exception& exception) {  // e.g. std::bad_alloc for a huge image
        decoded[index].reset();
        problems[index] = fmt::format("decoding failed ({})", exception.what());
      }
    }
    finished[worker] = Clock::now();
  }

  std::optional<Image> decodeThroughCache(std::size_t index) {
    EncodedImage& image = encoded[index];
    if (image.unsampled) {  // a 1x1 white placeholder (see EncodedImage::unsampled)
      Image placeholder;
      placeholder.name = image.name;
      placeholder.width = 1;
      placeholder.height = 1;
      placeholder.rgba8 = {255, 255, 255, 255};
      image.bytes = {};
      return placeholder;
    }
    std::string& problem = problems[index];
    std::string& note = notes[index];
    if (cache == nullptr || !image.problem.empty()) return decode(image, problem, note);
    std::optional<TextureCacheKey> key;
    if (!image.cacheIdentity.empty()) {
      // In memory: a declared type that differs is seen now, and such an image is not cached (see the top).
      if (!declaredTypeMismatch(image, detectImageFormat(image.bytes)).empty()) return decode(image, problem, note);
      key = textureCacheKeyForBytes(image.cacheIdentity, image.bytes);
    } else if (!image.file.empty()) {
      key = textureCacheKeyForFile(image.file);  // nothing for a missing file: decode() reports it
    }
    if (!key) return decode(image, problem, note);
    key->colorSpaces = image.colorSpaces;
    CacheOutcome& outcome = cacheOutcomes[index];
    Image cached;
    TextureCacheRead mode = cacheRead;
    if (mode == TextureCacheRead::KeepOnDisk && keptOnDisk.fetch_add(1) >= kMaximumEntriesKeptOnDisk) {
      mode = TextureCacheRead::IntoMemory;  // (a miss also counts: the limit only has to hold, not be reached)
    }
    const TextureCacheLookup lookup = cache->read(*key, cached, &outcome.corruptProblem, mode);
    if (lookup == TextureCacheLookup::Hit) {
      cached.name = image.name;
      image.bytes = {};
      outcome.hit = true;
      return cached;
    }
    if (lookup == TextureCacheLookup::Corrupt) {
      outcome.entry = cache->entryPath(key->identity);
    } else {
      outcome.corruptProblem.clear();
    }
    std::optional<Image> result = decode(image, problem, note);
    if (!result) return result;
    generateMipChains(*result, image.colorSpaces);
    // Not with a note: its warning must come again on the next load, which a hit would skip.
    if (key->settled && note.empty()) outcome.written = cache->write(*key, *result, &outcome.writeProblem);
    return result;
  }

  void join() {
    for (std::thread& thread : workers) {
      if (thread.joinable()) thread.join();
    }
  }
};

ImageDecoder::ImageDecoder(std::vector<EncodedImage> images, unsigned threadCount, const TextureCache* cache,
                           TextureCacheRead cacheRead)
    : state_(std::make_unique<State>()) {
  State& state = *state_;
  state.cache = cache;
  state.cacheRead = cacheRead;
  state.encoded = std::move(images);
  state.decoded.resize(state.encoded.size());
  state.problems.resize(state.encoded.size());
  state.notes.resize(state.encoded.size());
  state.cacheOutcomes.resize(state.encoded.size());
  state.start = Clock::now();
  const std::size_t workerCount = std::min<std::size_t>(std::max(threadCount, 1u), state.encoded.size());
  state.finished.assign(workerCount, state.start);
  state.workers.reserve(workerCount);
  for (std::size_t worker = 0; worker < workerCount; ++worker) {
    try {
      state.workers.emplace_back([&state, worker] { state.work(worker); });
    } catch (const std::system_error&) {
      break;  // no more threads: the ones running share the work
    }
  }
  if (state.workers.empty() && workerCount > 0) state.work(0);  // not even one thread: decode here
}

ImageDecoder::~ImageDecoder() {
  if (!state_) return;
  state_->cancelled = true;
  state_->join();
}

double ImageDecoder::finish(std::vector<Image>& images, Warnings& warnings) {
  State& state = *state_;
  state.join();
  Clock::time_point end = state.start;
  for (const Clock::time_point& finished : state.finished) end = std::max(end, finished);

  TextureCacheStatistics& statistics = state.cacheStatistics;
  for (std::size_t index = 0; index < state.encoded.size(); ++index) {
    const CacheOutcome& outcome = state.cacheOutcomes[index];
    statistics.hits += outcome.hit ? 1 : 0;
    statistics.written += outcome.written ? 1 : 0;
    if (!outcome.corruptProblem.empty()) {
      ++statistics.corrupt;
      // Not a CpuScene warning: the scene is fine, only the cache was damaged (and is being repaired).
      log::warn("texture cache entry {} for image {} '{}' is ignored ({}){}", outcome.entry.string(), index,
                state.encoded[index].name, outcome.corruptProblem, outcome.written ? " and rewritten" : "");
    }
    if (!outcome.writeProblem.empty()) {
      if (statistics.writeFailures == 0) statistics.firstWriteProblem = outcome.writeProblem;
      ++statistics.writeFailures;
    }
  }
  if (statistics.writeFailures > 0) {
    log::warn("texture cache: {} of {} decoded images could not be stored ({}); loads stay uncached",
              statistics.writeFailures, state.encoded.size(), statistics.firstWriteProblem);
  }

  images.clear();
  images.reserve(state.encoded.size());
  for (std::size_t index = 0; index < state.encoded.size(); ++index) {
    const EncodedImage& encoded = state.encoded[index];
    if (state.decoded[index]) {
      if (!state.notes[index].empty()) {
        warnings.add(fmt::format("image {} '{}' ({}): {}", index, encoded.name, encoded.source, state.notes[index]));
      }
      images.push_back(std::move(*state.decoded[index]));
      continue;
    }
    warnings.add(fmt::format("image {} '{}' ({}): {}; using a magenta/black checker instead", index, encoded.name,
                             encoded.source, state.problems[index]));
    images.push_back(makeCheckerImage(encoded.name));
    generateMipChains(images.back(), encoded.colorSpaces);
  }
  return std::chrono::duration<double, std::milli>(end - state.start).count();
}

const TextureCacheStatistics& ImageDecoder::cacheStatistics() const { return state_->cacheStatistics; }

}  // namespace salamander::scene::gltf
