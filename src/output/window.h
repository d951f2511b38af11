// 4 OUTPUT (window): a GLFW window without a client API, its Vulkan surface and its input events. Key
// presses and wheel motion are queued by GLFW callbacks and drained once per frame (takeEvents()), so
// the application reacts to each press exactly once whatever the frame rate; held keys and the mouse are
// polled (keyDown(), cursorPosition()). The overlay (ImGui's GLFW backend) installs its callbacks after
// these and chains to them.
//
// GLFW is initialised on first use and terminated when the last Window and the last instance-extension
// query are gone. Every call must come from the main thread (GLFW's rule).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "core/result.h"

struct GLFWwindow;

namespace salamander::output {

struct WindowOptions {
  std::string title = "Salamander";
  VkExtent2D size{1280, 720};
  bool visible = true;
};

struct KeyPress {
  int key = 0;   // GLFW_KEY_*
  int mods = 0;  // GLFW_MOD_*
};

struct WindowEvents {
  std::vector<KeyPress> keyPresses;  // presses and auto-repeats, in order
  double scroll = 0.0;               // vertical wheel steps since the last take
  bool framebufferResized = false;
};

class Window {
 public:
  // Fails (as a value) when GLFW cannot initialise (no display) or has no Vulkan loader.
  static Result<std::unique_ptr<Window>> create(const WindowOptions& options);
  // The instance extensions a surface on this platform needs (initialises GLFW). Fails like create().
  static Result<std::vector<std::string>> requiredInstanceExtensions();
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  // A surface for `instance`; the caller owns it (output::Swapchain takes it over).
  Result<VkSurfaceKHR> createSurface(VkInstance instance) const;

  [[nodiscard]] GLFWwindow* handle() const { return window_; }
  // In pixels; 0x0 while minimised.
  [[nodiscard]] VkExtent2D framebufferExtent() const;
  [[nodiscard]] bool minimized() const;
  [[nodiscard]] bool shouldClose() const;
  void requestClose();

  // Processes pending events without blocking.
  void pollEvents();
  // Blocks until an event arrives (used while minimised: no busy loop).
  void waitEvents();
  WindowEvents takeEvents();

  [[nodiscard]] bool keyDown(int key) const;
  [[nodiscard]] bool mouseButtonDown(int button) const;
  // Cursor position in window coordinates.
  void cursorPosition(double& x, double& y) const;

  // F11: borderless fullscreen on the primary monitor, and back to the previous windowed rectangle.
  void toggleFullscreen();
  [[nodiscard]] bool fullscreen() const { return fullscreen_; }
  void setTitle(const std::string& title);
  void setSize(VkExtent2D size);
  void iconify();
  void restore();

 private:
  Window() = default;
  static void onKey(GLFWwindow* window, int key, int scancode, int action, int mods);
  static void onScroll(GLFWwindow* window, double x, double y);
  static void onFramebufferSize(GLFWwindow* window, int width, int height);

  GLFWwindow* window_ = nullptr;
  WindowEvents pending_;
  bool fullscreen_ = false;
  int windowedX_ = 0, windowedY_ = 0, windowedWidth_ = 0, windowedHeight_ = 0;
};

}  // namespace salamander::output
