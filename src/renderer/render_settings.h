// What the user can change per frame (CLI, overlay, keys): view, tone mapping, exposure, sun, toggles.
#pragma once

#include <cstdint>
#include <string>

#include "shared/frame_types.h"

namespace salamander::renderer {

enum class LightingPath : std::uint8_t { Fragment, Compute };

struct SunSettings {
  bool enabled = true;
  float azimuthDegrees = 35.0f;    // from +Z towards +X, around +Y
  float elevationDegrees = 40.0f;  // above the horizon
  float illuminanceLux = 8.0f;
};

struct RenderSettings {
  std::uint32_t debugView = shared::kViewFinal;
  std::uint32_t tonemapper = shared::kTonemapKhronosPbrNeutral;
  float exposureEv = 0.0f;  // output = tonemap(color * 2^EV)
  SunSettings sun;
  bool shadows = true;
  bool imageBasedLighting = true;
  float iblIntensity = 1.0f;
  bool multiScatter = true;
  float environmentRotationDegrees = 90.0f;  // the Khronos Sample Viewer's convention and default
  bool gammaOutput = false;  // Sample Viewer output: pow(x, 1/2.2) into a UNORM target instead of sRGB
  LightingPath lighting = LightingPath::Compute;
  float shadowDistance = 0.0f;  // 0: fit to the scene
};

// Names for the CLI and the overlay; parse* return false for an unknown name.
const char* debugViewName(std::uint32_t view);
bool parseDebugView(const std::string& name, std::uint32_t& view);
const char* tonemapperName(std::uint32_t tonemapper);
bool parseTonemapper(const std::string& name, std::uint32_t& tonemapper);
std::string allDebugViewNames();
std::string allTonemapperNames();

}  // namespace salamander::renderer
