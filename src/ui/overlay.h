// The statistics and controls overlay (Dear ImGui 1.86, Debian's libimgui-dev). It is recorded as its own
// frame-graph pass named "overlay" that blends onto the tone-mapped output (ColorAttachmentReadWrite),
// so the graph orders it after tonemap and before present/readback, and the GPU timer times it.
//
// ImGui 1.86's Vulkan backend predates dynamic rendering: its pipeline is built for a VkRenderPass. The
// overlay owns a one-subpass render pass whose attachment stays in the layout the graph gives
// ColorAttachmentReadWrite (load + store, initial = final layout), so the render pass adds no transition
// of its own; all ordering comes from the graph's barriers. Framebuffers are cached per output view and
// must be released whenever views are destroyed (swapchain recreation): releaseFramebuffers().
//
// ImGui has one global context, so at most one Overlay exists at a time (checked). With a window the
// GLFW backend feeds input; headless (--overlay), only the display size and frame time are set.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/memory/device_allocator.h"
#include "gpu/resources.h"
#include "passes/common/frame_targets.h"
#include "renderer/render_settings.h"
#include "ui/camera_controller.h"
#include "ui/frame_history.h"
#include "upload/gpu_scene.h"

struct GLFWwindow;
struct ImDrawData;

namespace salamander::ui {

struct OverlayOptions {
  VkFormat outputFormat = VK_FORMAT_B8G8R8A8_SRGB;
  std::uint32_t framesInFlight = 2;  // ImGui keeps one vertex/index buffer pair per frame in flight
  GLFWwindow* window = nullptr;      // null: headless, no input
};

// The animation panel (issue 14): the clock the window advances, and what plays. The overlay edits playing,
// time (the timeline slider) and speed; the list of animations is shown, chosen with --animation.
struct AnimationControls {
  bool playing = true;
  double time = 0.0;       // seconds
  double speed = 1.0;      // animation seconds per frame-clock second
  float duration = 0.0f;   // the timeline's length: the longest playing animation
  struct Entry {
    std::string name;
    float duration = 0.0f;
    bool playing = false;
  };
  std::vector<Entry> animations;  // every animation of the file
  std::size_t animatedNodes = 0;
  // Skins and morph targets (the skinning pass's inputs) and the CPU time of the last pose.
  std::size_t joints = 0;
  std::size_t skinnedInstances = 0;
  std::size_t morphedInstances = 0;
  std::size_t morphTargets = 0;
  double poseMilliseconds = 0.0;
};

// What one frame of the overlay shows and edits. Pointers may be null where a value does not apply
// (headless has no vsync or camera rig). Buttons set the *Requested flags; the caller acts on them.
struct OverlayModel {
  const FrameHistory* history = nullptr;
  gpu::MemoryReport memory;
  const upload::GpuSceneStatistics* scene = nullptr;
  std::string deviceName;
  VkExtent2D extent{};
  std::string presentMode;  // empty: headless
  std::size_t lightCount = 0;
  renderer::RenderSettings* settings = nullptr;
  CameraRig* camera = nullptr;
  bool* vsync = nullptr;
  AnimationControls* animation = nullptr;  // null: the scene has no animations
  std::string status;  // last message (screenshot written, shaders reloaded)
  std::string error;   // shader compile or reload errors, shown in red until the next success
  bool reloadRequested = false;
  bool screenshotRequested = false;
};

class Overlay {
 public:
  static Result<std::unique_ptr<Overlay>> create(gpu::GpuContext& context, const OverlayOptions& options);
  ~Overlay();  // waits for the device: ImGui's backend destroys its objects immediately
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;

  // Starts an ImGui frame. `seconds`: time since the previous frame (headless: any positive value).
  void newFrame(VkExtent2D displayExtent, float seconds);
  // Declares the widgets; may change *model.settings and the camera mode, and sets the request flags.
  void build(OverlayModel& model);
  // Ends the ImGui frame and declares the "overlay" pass drawing it onto `output` (extent `extent`).
  // The draw data stays valid until the next newFrame(), i.e. through the graph's execute().
  void addTo(frame::RenderGraph& graph, const passes::TargetImage& output, VkExtent2D extent);
  // Forgets the framebuffers of output views that are about to be destroyed. No frame may use them.
  void releaseFramebuffers();

  [[nodiscard]] bool capturesKeyboard() const;  // ImGui has keyboard focus (text field, navigation)
  [[nodiscard]] bool capturesMouse() const;     // the cursor is over an overlay window
  [[nodiscard]] VkFormat outputFormat() const { return options_.outputFormat; }

 private:
  explicit Overlay(gpu::GpuContext& context) : context_(context) {}
  Status initialize(const OverlayOptions& options);
  VkFramebuffer framebufferFor(VkImageView view, VkExtent2D extent);

  gpu::GpuContext& context_;
  OverlayOptions options_;
  gpu::UniqueDescriptorPool descriptorPool_;
  gpu::Unique<VkRenderPass> renderPass_;
  struct CachedFramebuffer {
    VkImageView view = VK_NULL_HANDLE;
    VkExtent2D extent{};
    gpu::Unique<VkFramebuffer> framebuffer;
  };
  std::vector<CachedFramebuffer> framebuffers_;
  bool imguiContext_ = false;
  bool platformBackend_ = false;
  bool rendererBackend_ = false;
  bool frameStarted_ = false;
  std::string selectedPass_;  // the pass whose history is plotted ("" = whole frame)
};

}  // namespace salamander::ui
