#include "stats/capture.h"

#include <dlfcn.h>

#include <chrono>
#include <utility>

#include <renderdoc_app.h>

#include "core/check.h"

namespace salamander::stats {

namespace {

// The capture's base path without ".rdc": RenderDoc's template, to which it appends "_frameN.rdc".
std::string pathTemplateFor(const std::filesystem::path& outputPath) {
  std::filesystem::path base = outputPath;
  if (base.extension() == ".rdc") base.replace_extension();
  return base.string();
}

}  // namespace

bool RenderDocCapture::loaded() {
  void* library = dlopen("librenderdoc.so", RTLD_NOW | RTLD_NOLOAD);
  if (library != nullptr) dlclose(library);  // drops only the reference taken here
  return library != nullptr;
}

const char* RenderDocCapture::unsupportedDeviceHint() {
  return "under RenderDoc: it presents devices without bufferDeviceAddressCaptureReplay (lavapipe is one) as "
         "Vulkan 1.2 without buffer device address; Salamander then needs Vulkan 1.2 with VK_KHR_dynamic_rendering, "
         "VK_KHR_synchronization2, VK_KHR_maintenance4, VK_KHR_copy_commands2 and VK_EXT_extended_dynamic_state";
}

Result<RenderDocCapture> RenderDocCapture::attach(const std::filesystem::path& outputPath) {
  // RTLD_NOLOAD: only a library that is already mapped (injected by RenderDoc) is returned.
  void* library = dlopen("librenderdoc.so", RTLD_NOW | RTLD_NOLOAD);
  if (library == nullptr) return makeError("not running under RenderDoc (librenderdoc.so is not loaded)");
  auto getApi = reinterpret_cast<pRENDERDOC_GetAPI>(dlsym(library, "RENDERDOC_GetAPI"));
  if (getApi == nullptr) return makeError("librenderdoc.so is loaded but has no RENDERDOC_GetAPI");
  RENDERDOC_API_1_6_0* api = nullptr;
  if (getApi(eRENDERDOC_API_Version_1_6_0, reinterpret_cast<void**>(&api)) != 1 || api == nullptr) {
    return makeError("RenderDoc does not provide in-app API 1.6.0");
  }
  RenderDocCapture capture;
  capture.api_ = api;
  capture.outputPath_ = std::filesystem::absolute(outputPath);
  if (capture.outputPath_.has_parent_path()) {
    std::error_code code;
    std::filesystem::create_directories(capture.outputPath_.parent_path(), code);
  }
  api->SetCaptureFilePathTemplate(pathTemplateFor(capture.outputPath_).c_str());
  // RenderDoc's default capture keys include F12, the window's screenshot key: keep only Print Screen.
  RENDERDOC_InputButton captureKey = eRENDERDOC_Key_PrtScrn;
  api->SetCaptureKeys(&captureKey, 1);
  return capture;
}

RenderDocCapture::RenderDocCapture(RenderDocCapture&& other) noexcept { *this = std::move(other); }

RenderDocCapture& RenderDocCapture::operator=(RenderDocCapture&& other) noexcept {
  if (this != &other) {
    api_ = std::exchange(other.api_, nullptr);
    outputPath_ = std::move(other.outputPath_);
    capturing_ = std::exchange(other.capturing_, false);
    beginTime_ = other.beginTime_;
  }
  return *this;
}

std::string RenderDocCapture::apiVersion() const {
  if (api_ == nullptr) return {};
  int major = 0, minor = 0, patch = 0;
  api_->GetAPIVersion(&major, &minor, &patch);
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch);
}

void RenderDocCapture::begin(VkInstance instance) {
  if (api_ == nullptr) return;
  SALAMANDER_CHECK(!capturing_, "a RenderDoc capture is already in progress");
  // The window handle is null: the headless path has none, and with one window and one device RenderDoc
  // matches the device alone.
  // File times have coarse resolution on some file systems: a second of slack.
  beginTime_ = std::filesystem::file_time_type::clock::now() - std::chrono::seconds(1);
  api_->StartFrameCapture(RENDERDOC_DEVICEPOINTER_FROM_VKINSTANCE(instance), nullptr);
  capturing_ = true;
}

Result<std::filesystem::path> RenderDocCapture::end(VkInstance instance) {
  if (api_ == nullptr) return makeError("not running under RenderDoc");
  SALAMANDER_CHECK(capturing_, "RenderDocCapture::end() without begin()");
  capturing_ = false;
  const std::uint32_t capturesBefore = api_->GetNumCaptures();
  if (api_->EndFrameCapture(RENDERDOC_DEVICEPOINTER_FROM_VKINSTANCE(instance), nullptr) != 1) {
    return makeError("RenderDoc reported an error ending the capture");
  }
  // EndFrameCapture writes the file before it returns. RenderDoc 1.24 does not list in-app captures in
  // GetNumCaptures(), so the file is also looked for by its template: TEMPLATE_capture.rdc or
  // TEMPLATE_frameN.rdc, written since begin().
  std::filesystem::path written;
  const std::uint32_t captures = api_->GetNumCaptures();
  std::uint32_t length = 0;
  if (captures > capturesBefore && api_->GetCapture(captures - 1, nullptr, &length, nullptr) == 1 && length > 0) {
    std::string name(length, '\0');
    api_->GetCapture(captures - 1, name.data(), &length, nullptr);
    written = name.c_str();
  } else {
    const std::filesystem::path base = pathTemplateFor(outputPath_);
    std::error_code code;
    for (const auto& entry : std::filesystem::directory_iterator(base.parent_path(), code)) {
      const std::string name = entry.path().filename().string();
      const std::string prefix = base.filename().string() + "_";
      if (!entry.is_regular_file() || name.rfind(prefix, 0) != 0 || entry.path().extension() != ".rdc") continue;
      const auto time = entry.last_write_time(code);
      if (time >= beginTime_ && (written.empty() || time >= std::filesystem::last_write_time(written, code))) {
        written = entry.path();
      }
    }
  }
  if (written.empty()) return makeError("RenderDoc wrote no capture next to {}", outputPath_.string());
  std::error_code code;
  if (written != outputPath_) {
    std::filesystem::rename(written, outputPath_, code);
    if (code) return makeError("cannot move the capture {} to {}: {}", written.string(), outputPath_.string(), code.message());
  }
  return outputPath_;
}

}  // namespace salamander::stats
