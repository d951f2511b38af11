// RenderDoc in-app capture (`--capture FILE.rdc`). Attaches to RenderDoc only when the process already
// runs under it (renderdoccmd capture, or the RenderDoc UI): librenderdoc.so is looked up with
// RTLD_NOLOAD, as RenderDoc's API documentation asks, so a normal run never loads it. Without RenderDoc
// every call is a no-op and attach() says why, so callers report it and carry on.
//
// One capture: begin() before recording the chosen frame, end() after submitting it. end() renames the
// file RenderDoc wrote (RenderDoc appends "_frameN.rdc" to its path template) to exactly the requested
// path, so scripts can open FILE.rdc.
#pragma once

#include <filesystem>
#include <string>

#include <vulkan/vulkan.h>

#include "core/result.h"

struct RENDERDOC_API_1_6_0;

namespace salamander::stats {

class RenderDocCapture {
 public:
  // Looks for an already-loaded RenderDoc. Fails (as a value) with "not running under RenderDoc" when it
  // is not loaded, or with the reason when its API cannot be obtained. `outputPath` is the .rdc to produce.
  static Result<RenderDocCapture> attach(const std::filesystem::path& outputPath);

  // Whether RenderDoc is loaded into this process (nothing is loaded by asking).
  static bool loaded();
  // What to tell a user whose device could not be created under RenderDoc: RenderDoc 1.24 reports Vulkan
  // 1.2 and no bufferDeviceAddress on drivers without bufferDeviceAddressCaptureReplay (e.g. lavapipe).
  static const char* unsupportedDeviceHint();

  RenderDocCapture() = default;
  RenderDocCapture(RenderDocCapture&& other) noexcept;
  RenderDocCapture& operator=(RenderDocCapture&& other) noexcept;
  RenderDocCapture(const RenderDocCapture&) = delete;
  RenderDocCapture& operator=(const RenderDocCapture&) = delete;
  ~RenderDocCapture() = default;  // the library stays loaded: RenderDoc owns it

  [[nodiscard]] bool attached() const { return api_ != nullptr; }
  [[nodiscard]] bool capturing() const { return capturing_; }
  // RenderDoc's API version, e.g. "1.6.0" (empty when not attached).
  [[nodiscard]] std::string apiVersion() const;

  // Starts capturing every Vulkan call made through `instance`'s devices. No-op when not attached.
  void begin(VkInstance instance);
  // Ends the capture begun on `instance` and moves the file to the requested path. Returns that path.
  // Fails when RenderDoc reports an error or wrote no file. Must follow begin() (checked).
  Result<std::filesystem::path> end(VkInstance instance);

 private:
  RENDERDOC_API_1_6_0* api_ = nullptr;
  std::filesystem::path outputPath_;
  bool capturing_ = false;
  std::filesystem::file_time_type beginTime_{};
};

}  // namespace salamander::stats
