// The window's keyboard shortcuts as a pure function of (key, modifiers), so they are tested without a
// window. View and tone-mapper keys change the settings directly; the rest come back as an action for
// the application to carry out.
//   1..9, 0: debug views 0..9 (1 = final)   Tab / Shift+Tab: next / previous debug view
//   T / Shift+T: next / previous tone mapper  F1 or `: overlay   V: vsync   F11: fullscreen
//   F12: screenshot   R: reload shaders   C: fly/orbit camera   H: camera home   Space: play/pause animations
//   Esc: quit
#pragma once

#include "renderer/render_settings.h"

namespace salamander::ui {

enum class KeyAction {
  None,
  ToggleOverlay,
  ToggleVsync,
  ToggleFullscreen,
  Screenshot,
  ReloadShaders,
  ToggleCameraMode,
  CameraHome,
  ToggleAnimation,
  Quit,
};

// renderer::debugViewName(0 .. kViewThickness): kViewThickness is the last view (shared/frame_types.h).
inline constexpr std::uint32_t kDebugViewCount = shared::kViewThickness + 1;
inline constexpr std::uint32_t kTonemapperCount = 5;   // renderer::tonemapperName(0 .. 4)

// `key` and `mods` are GLFW_KEY_* and GLFW_MOD_* values.
KeyAction applyKey(int key, int mods, renderer::RenderSettings& settings);

}  // namespace salamander::ui
