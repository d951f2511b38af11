#include "ui/key_bindings.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace salamander::ui {

KeyAction applyKey(int key, int mods, renderer::RenderSettings& settings) {
  const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
  if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9) {
    settings.debugView = static_cast<std::uint32_t>(key - GLFW_KEY_1);  // 1 = final, 2 = albedo, ...
    return KeyAction::None;
  }
  switch (key) {
    case GLFW_KEY_0: settings.debugView = 9; return KeyAction::None;
    case GLFW_KEY_TAB:
      settings.debugView = (settings.debugView + (shift ? kDebugViewCount - 1 : 1)) % kDebugViewCount;
      return KeyAction::None;
    case GLFW_KEY_T:
      settings.tonemapper = (settings.tonemapper + (shift ? kTonemapperCount - 1 : 1)) % kTonemapperCount;
      return KeyAction::None;
    case GLFW_KEY_F1:
    case GLFW_KEY_GRAVE_ACCENT: return KeyAction::ToggleOverlay;
    case GLFW_KEY_V: return KeyAction::ToggleVsync;
    case GLFW_KEY_F11: return KeyAction::ToggleFullscreen;
    case GLFW_KEY_F12: return KeyAction::Screenshot;
    case GLFW_KEY_R: return KeyAction::ReloadShaders;
    case GLFW_KEY_C: return KeyAction::ToggleCameraMode;
    case GLFW_KEY_H: return KeyAction::CameraHome;
    case GLFW_KEY_SPACE: return KeyAction::ToggleAnimation;
    case GLFW_KEY_ESCAPE: return KeyAction::Quit;
    default: return KeyAction::None;
  }
}

}  // namespace salamander::ui
