// Everything the command line can say, parsed into one struct (app/cli.cpp); no Vulkan here.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "renderer/camera_path.h"
#include "renderer/render_settings.h"

namespace salamander::app {

enum class Command { Render, Ibl, Bench };

struct Options {
  Command command = Command::Render;
  std::string scenePath;  // empty: the built-in default scene
  std::string environmentPath;  // empty: the procedural sky
  std::uint32_t width = 1280;
  std::uint32_t height = 720;
  bool headless = false;
  std::uint32_t frames = 0;  // 0: headless 4, window unlimited
  std::uint32_t warmupFrames = 10;
  renderer::CameraPath cameraPath = renderer::CameraPath::Sway;  // bench --camera-path
  std::string outputPath;    // headless PNG (default out/salamander.png)
  std::string camera;        // --camera
  std::string statsPath;     // --stats
  std::string capturePath;   // --capture
  std::string gpuName;
  std::string iblOutputDirectory;  // salamander ibl --out
  bool validation = false;
  bool vsync = true;
  bool overlay = false;
  std::uint32_t supersample = 0;  // --supersample N: N jittered frames accumulated (0: off)
  std::uint32_t extraLights = 0;
  std::uint32_t lightSeed = 1;
  std::optional<renderer::SunSettings> sun;  // nullopt: from the scene or the default
  bool sunOff = false;
  bool lightingGiven = false;  // --lighting given; otherwise initialSettings() picks by device
  bool gbufferGiven = false;   // --gbuffer given; otherwise initialSettings() picks by device
  bool shadowCacheGiven = false;  // --shadow-cache given; otherwise initialSettings() picks by device
  bool sampleViewer = false;  // --sample-viewer: gamma 2.2 output, the viewer's background, no sun
  renderer::RenderSettings settings;
  bool exposureGiven = false;  // otherwise the built-in scene uses its own exposure (see scene_setup.cpp)
  std::uint32_t shadowResolution = 2048;
  std::uint32_t environmentSize = 0;  // 0: default bake settings
  std::uint64_t memoryCapMegabytes = 0;  // hidden test option --memory-cap-mb: the allocator refuses beyond it
  // Animation (issue 14): which animations play (scene::selectAnimations), the pose's time in seconds
  // (headless: exactly this time; window: where the clock starts) and the window clock's speed.
  std::string animation = "all";
  std::string variant;  // KHR_materials_variants: a variant's name (--variant), empty for the default materials
  double animationTime = 0.0;
  double animationSpeed = 1.0;
};

// Parses argv. Returns nullopt after printing help/version (exit 0) or an error (exitCode set non-zero).
std::optional<Options> parseOptions(int argc, char** argv, int& exitCode);

}  // namespace salamander::app
