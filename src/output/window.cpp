#include "output/window.h"

#define GLFW_INCLUDE_NONE
#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>
#include <mutex>
#include <utility>

#include "core/check.h"
#include "core/log.h"

namespace salamander::output {

namespace {

// GLFW is process-wide state: initialised by the first user, terminated after the last.
std::mutex glfwMutex;
int glfwUsers = 0;

std::string lastGlfwError() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "unknown GLFW error";
}

Status acquireGlfw() {
  std::lock_guard lock(glfwMutex);
  if (glfwUsers == 0) {
    glfwSetErrorCallback([](int code, const char* description) { log::debug("GLFW error {:#x}: {}", code, description); });
    if (glfwInit() != GLFW_TRUE) return makeError("cannot initialise GLFW (no display?): {}", lastGlfwError());
    if (glfwVulkanSupported() != GLFW_TRUE) {
      glfwTerminate();
      return makeError("GLFW found no Vulkan loader");
    }
  }
  ++glfwUsers;
  return success();
}

void releaseGlfw() {
  std::lock_guard lock(glfwMutex);
  if (--glfwUsers == 0) glfwTerminate();
}

Window* owner(GLFWwindow* window) { return static_cast<Window*>(glfwGetWindowUserPointer(window)); }

}  // namespace

Result<std::vector<std::string>> Window::requiredInstanceExtensions() {
  SALAMANDER_TRY(acquireGlfw());
  std::uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  std::vector<std::string> extensions(names, names + (names ? count : 0));
  releaseGlfw();
  if (extensions.empty()) return makeError("GLFW cannot create Vulkan surfaces here: {}", lastGlfwError());
  return extensions;
}

Result<std::unique_ptr<Window>> Window::create(const WindowOptions& options) {
  SALAMANDER_TRY(acquireGlfw());
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);  // Vulkan draws; GLFW must not create a GL context
  glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
  GLFWwindow* handle = glfwCreateWindow(static_cast<int>(options.size.width), static_cast<int>(options.size.height),
                                        options.title.c_str(), nullptr, nullptr);
  if (handle == nullptr) {
    const std::string reason = lastGlfwError();
    releaseGlfw();
    return makeError("cannot create a window: {}", reason);
  }
  std::unique_ptr<Window> window(new Window());
  window->window_ = handle;
  glfwSetWindowUserPointer(handle, window.get());
  glfwSetKeyCallback(handle, &Window::onKey);
  glfwSetScrollCallback(handle, &Window::onScroll);
  glfwSetFramebufferSizeCallback(handle, &Window::onFramebufferSize);
  return window;
}

Window::~Window() {
  if (window_ == nullptr) return;
  glfwDestroyWindow(window_);
  releaseGlfw();
}

Result<VkSurfaceKHR> Window::createSurface(VkInstance instance) const {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  const VkResult result = glfwCreateWindowSurface(instance, window_, nullptr, &surface);
  if (result != VK_SUCCESS) return makeError("cannot create a Vulkan surface ({})", detail::vulkanResultName(result));
  return surface;
}

VkExtent2D Window::framebufferExtent() const {
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  return {static_cast<std::uint32_t>(std::max(width, 0)), static_cast<std::uint32_t>(std::max(height, 0))};
}

bool Window::minimized() const {
  const VkExtent2D extent = framebufferExtent();
  return glfwGetWindowAttrib(window_, GLFW_ICONIFIED) == GLFW_TRUE || extent.width == 0 || extent.height == 0;
}

bool Window::shouldClose() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }
void Window::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void Window::pollEvents() { glfwPollEvents(); }
void Window::waitEvents() { glfwWaitEvents(); }

WindowEvents Window::takeEvents() { return std::exchange(pending_, WindowEvents{}); }

bool Window::keyDown(int key) const { return glfwGetKey(window_, key) == GLFW_PRESS; }
bool Window::mouseButtonDown(int button) const { return glfwGetMouseButton(window_, button) == GLFW_PRESS; }
void Window::cursorPosition(double& x, double& y) const { glfwGetCursorPos(window_, &x, &y); }

void Window::toggleFullscreen() {
  if (!fullscreen_) {
    GLFWmonitor* monitor = glfwGetPrimaryMonitor();
    const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
    if (mode == nullptr) {
      log::warn("fullscreen: no monitor reported");
      return;
    }
    glfwGetWindowPos(window_, &windowedX_, &windowedY_);
    glfwGetWindowSize(window_, &windowedWidth_, &windowedHeight_);
    glfwSetWindowMonitor(window_, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
    fullscreen_ = true;
  } else {
    glfwSetWindowMonitor(window_, nullptr, windowedX_, windowedY_, windowedWidth_, windowedHeight_, GLFW_DONT_CARE);
    fullscreen_ = false;
  }
  pending_.framebufferResized = true;
}

void Window::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }
void Window::setSize(VkExtent2D size) {
  glfwSetWindowSize(window_, static_cast<int>(size.width), static_cast<int>(size.height));
}
void Window::iconify() { glfwIconifyWindow(window_); }
void Window::restore() { glfwRestoreWindow(window_); }

void Window::onKey(GLFWwindow* window, int key, int, int action, int mods) {
  if (action == GLFW_PRESS || action == GLFW_REPEAT) owner(window)->pending_.keyPresses.push_back({key, mods});
}

void Window::onScroll(GLFWwindow* window, double, double y) { owner(window)->pending_.scroll += y; }

void Window::onFramebufferSize(GLFWwindow* window, int, int) { owner(window)->pending_.framebufferResized = true; }

}  // namespace salamander::output
