#include "renderer/render_settings.h"

#include <array>

namespace salamander::renderer {

namespace {
constexpr std::array<const char*, 23> kViewNames = {"final",  "albedo",   "normal", "roughness",       "metallic",
                                                    "depth",  "position", "ao",     "emissive",        "shadow-cascades",
                                                    "irradiance", "light-count", "clearcoat", "clearcoat-roughness",
                                                    "clearcoat-normal", "specular", "sheen", "sheen-roughness", "ssao",
                                                    "meshlets", "motion",
                                                    // KHR_materials_transmission / _volume (kViewTransmission ..)
                                                    "transmission", "thickness"};
static_assert(kViewNames.size() == shared::kViewThickness + 1, "a name for every debug view; kViewThickness is the last");
constexpr std::array<const char*, 5> kTonemapperNames = {"none", "aces", "khronos-pbr-neutral", "agx", "reinhard"};

template <std::size_t N>
std::string joined(const std::array<const char*, N>& names) {
  std::string text;
  for (const char* name : names) text += (text.empty() ? "" : "|") + std::string(name);
  return text;
}
}  // namespace

const char* debugViewName(std::uint32_t view) { return view < kViewNames.size() ? kViewNames[view] : "?"; }

bool parseDebugView(const std::string& name, std::uint32_t& view) {
  for (std::uint32_t index = 0; index < kViewNames.size(); ++index) {
    if (name == kViewNames[index]) {
      view = index;
      return true;
    }
  }
  return false;
}

const char* tonemapperName(std::uint32_t tonemapper) {
  return tonemapper < kTonemapperNames.size() ? kTonemapperNames[tonemapper] : "?";
}

bool parseTonemapper(const std::string& name, std::uint32_t& tonemapper) {
  for (std::uint32_t index = 0; index < kTonemapperNames.size(); ++index) {
    if (name == kTonemapperNames[index]) {
      tonemapper = index;
      return true;
    }
  }
  if (name == "linear") {
    tonemapper = shared::kTonemapNone;
    return true;
  }
  if (name == "pbr-neutral" || name == "khr_pbr_neutral") {
    tonemapper = shared::kTonemapKhronosPbrNeutral;
    return true;
  }
  return false;
}

std::string allDebugViewNames() { return joined(kViewNames); }
std::string allTonemapperNames() { return joined(kTonemapperNames); }

const char* gbufferPathName(GBufferPath path) { return path == GBufferPath::Visibility ? "visibility" : "raster"; }

namespace {
float radicalInverse(std::uint32_t index, std::uint32_t base) {
  float result = 0.0f;
  float digitWeight = 1.0f / static_cast<float>(base);
  while (index > 0) {
    result += static_cast<float>(index % base) * digitWeight;
    index /= base;
    digitWeight /= static_cast<float>(base);
  }
  return result;
}
}  // namespace

glm::vec2 haltonJitter(std::uint32_t index) {
  return {radicalInverse(index + 1, 2) - 0.5f, radicalInverse(index + 1, 3) - 0.5f};
}

const char* antiAliasingName(AntiAliasing mode) {
  switch (mode) {
    case AntiAliasing::Fxaa: return "fxaa";
    case AntiAliasing::Taa: return "taa";
    case AntiAliasing::None: break;
  }
  return "none";
}

bool parseAntiAliasing(const std::string& name, AntiAliasing& mode) {
  if (name == "none") {
    mode = AntiAliasing::None;
  } else if (name == "fxaa") {
    mode = AntiAliasing::Fxaa;
  } else if (name == "taa") {
    mode = AntiAliasing::Taa;
  } else {
    return false;
  }
  return true;
}

}  // namespace salamander::renderer
