// glTF images: encoded bytes are gathered while parsing (nothing is decoded then) and decoded afterwards on
// worker threads, PNG/JPEG (and the rest stb_image knows) with stb_image, WebP with libwebp. An image that is
// missing or does not decode becomes an 8x8 magenta/black checker with Image::isFallback set and one warning:
// a broken texture must not stop a scene from loading.
//
// The worker that decodes an image also makes its mip chains, one per colour space the materials sample it
// in (scene/mip_chain.h): on the worker threads, in parallel, and once, since the cache stores them too.
//
// With the texture cache (texture_cache.h) a worker looks its image up before reading or decoding it and
// stores what it decoded with its chains; fallback checkers are never cached, so a fixed file is picked up
// on the next load.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <climits>
#include <fstream>
#include <optional>
#include <system_error>
#include <thread>

#include <stb_image.h>
#include <webp/decode.h>

#include "core/log.h"
#include "scene/gltf_internal.h"
#include "scene/image_guards.h"
#include "scene/mip_chain.h"

namespace salamander::scene::gltf {
namespace {

using Clock = std::chrono::steady_clock;

bool isWebp(const std::vector<std::uint8_t>& bytes) {
  return bytes.size() >= 12 && std::equal(bytes.begin(), bytes.begin() + 4, "RIFF") &&
         std::equal(bytes.begin() + 8, bytes.begin() + 12, "WEBP");
}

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
  bytes.resize(static_cast<std::size_t>(size));
  if (size > 0 && !stream.read(reinterpret_cast<char*>(bytes.data()), size)) {
    problem = "file cannot be read";
    return false;
  }
  return true;
}

// Decodes one image to RGBA8; on failure returns nothing and sets `problem`.
std::optional<Image> decode(EncodedImage& encoded, std::string& problem) {
  if (!encoded.problem.empty()) {
    problem = encoded.problem;
    return std::nullopt;
  }
  if (!encoded.file.empty() && !readFile(encoded.file, encoded.bytes, problem)) return std::nullopt;
  if (encoded.bytes.empty()) {
    problem = "no image data";
    return std::nullopt;
  }
  Image image;
  image.name = encoded.name;
  int width = 0;
  int height = 0;
  if (isWebp(encoded.bytes)) {
    std::uint8_t* pixels = WebPDecodeRGBA(encoded.bytes.data(), encoded.bytes.size(), &width, &height);
    if (pixels == nullptr) {
      problem = "not a decodable WebP image";
      return std::nullopt;
    }
    image.rgba8.assign(pixels, pixels + static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    WebPFree(pixels);
  } else {
    if (encoded.bytes.size() > static_cast<std::size_t>(INT_MAX)) {
      problem = "image file is too large";
      return std::nullopt;
    }
    if (auto jpegProblem = jpegStructureProblem(encoded.bytes)) {
      problem = *jpegProblem;
      return std::nullopt;
    }
    if (auto cleaned = pngWithoutEmptyDataChunks(encoded.bytes)) encoded.bytes = std::move(*cleaned);
    int channels = 0;
    stbi_uc* pixels = stbi_load_from_memory(encoded.bytes.data(), static_cast<int>(encoded.bytes.size()), &width,
                                            &height, &channels, 4);
    if (pixels == nullptr) {
      const char* reason = stbi_failure_reason();
      problem = fmt::format("not a decodable image ({})", reason != nullptr ? reason : "unknown format");
      return std::nullopt;
    }
    image.rgba8.assign(pixels, pixels + static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    stbi_image_free(pixels);
  }
  if (width <= 0 || height <= 0) {
    problem = "image has no pixels";
    return std::nullopt;
  }
  image.width = static_cast<std::uint32_t>(width);
  image.height = static_cast<std::uint32_t>(height);
  encoded.bytes = {};  // the encoded copy is not needed any more; free it early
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
    const auto embedded = prepass.embeddedImages.find(static_cast<int>(index));
    if (embedded != prepass.embeddedImages.end()) {
      encoded.source = "data URI";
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
  std::vector<std::string> problems;
  std::vector<CacheOutcome> cacheOutcomes;
  TextureCacheStatistics cacheStatistics;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> cancelled{false};
  Clock::time_point start;
  std::vector<Clock::time_point> finished;  // one per worker
  std::vector<std::thread> workers;         // declared last: joined before the rest is destroyed

  void work(std::size_t worker) {
    // Another module could set stb's global vertical flip; glTF images are never flipped.
    stbi_set_flip_vertically_on_load_thread(0);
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
    if (cache == nullptr || !image.problem.empty()) return decode(image, problems[index]);
    std::optional<TextureCacheKey> key;
    if (!image.cacheIdentity.empty()) {
      key = textureCacheKeyForBytes(image.cacheIdentity, image.bytes);
    } else if (!image.file.empty()) {
      key = textureCacheKeyForFile(image.file);  // nothing for a missing file: decode() reports it
    }
    if (!key) return decode(image, problems[index]);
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
    std::optional<Image> result = decode(image, problems[index]);
    if (!result) return result;
    generateMipChains(*result, image.colorSpaces);
    if (key->settled) outcome.written = cache->write(*key, *result, &outcome.writeProblem);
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
    if (state.decoded[index]) {
      images.push_back(std::move(*state.decoded[index]));
      continue;
    }
    const EncodedImage& encoded = state.encoded[index];
    warnings.add(fmt::format("image {} '{}' ({}): {}; using a magenta/black checker instead", index, encoded.name,
                             encoded.source, state.problems[index]));
    images.push_back(makeCheckerImage(encoded.name));
    generateMipChains(images.back(), encoded.colorSpaces);
  }
  return std::chrono::duration<double, std::milli>(end - state.start).count();
}

const TextureCacheStatistics& ImageDecoder::cacheStatistics() const { return state_->cacheStatistics; }

}  // namespace salamander::scene::gltf
