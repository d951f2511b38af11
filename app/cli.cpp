#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "app/options.h"

namespace salamander::app {

namespace {

bool parseSize(const std::string& text, std::uint32_t& width, std::uint32_t& height) {
  unsigned w = 0, h = 0;
  char x = 0;
  std::istringstream stream(text);
  if (!(stream >> w >> x >> h) || (x != 'x' && x != 'X') || !stream.eof()) return false;
  if (w == 0 || h == 0 || w > 16384 || h > 16384) return false;
  width = w;
  height = h;
  return true;
}

// "azimuth,elevation,lux" or "azimuth,elevation,lux,r,g,b" (linear colour, each 0..1).
bool parseSun(const std::string& text, renderer::SunSettings& sun) {
  std::vector<float> values;
  std::istringstream stream(text);
  for (std::string field; std::getline(stream, field, ',');) {
    std::istringstream number(field);
    float value = 0.0f;
    if (!(number >> value) || !(number >> std::ws).eof() || !std::isfinite(value)) return false;
    values.push_back(value);
  }
  if (values.size() != 3 && values.size() != 6) return false;
  if (values[1] < -90.0f || values[1] > 90.0f || values[2] < 0.0f) return false;
  glm::vec3 color(1.0f);
  if (values.size() == 6) {
    color = glm::vec3(values[3], values[4], values[5]);
    if (glm::any(glm::lessThan(color, glm::vec3(0.0f))) || glm::any(glm::greaterThan(color, glm::vec3(1.0f)))) return false;
  }
  sun = {.enabled = true, .azimuthDegrees = values[0], .elevationDegrees = values[1], .illuminanceLux = values[2],
         .color = color};
  return true;
}

const char* kExamples = R"(
Examples:
  salamander                                   the built-in default scene (window, or headless without a display)
  salamander DamagedHelmet.glb --env venice_sunset_1k.hdr
  salamander Sponza.gltf --headless --size 1920x1080 --frames 8 --out sponza.png --stats sponza.json
  salamander Sponza.gltf --headless --ao on --ao-radius 0.5 --exposure auto --frames 120 --out sponza-ao.png
  salamander Sponza.gltf --headless --ao on --view ssao --out sponza-ssao.png
  salamander model.glb --headless --camera "eye=0,1,3;target=0,0,0;fov=45" --tonemap none --sun off
  salamander InterpolationTest.glb --headless --animation all --time 0.9 --out pose.png
  salamander --view normal --headless --out normals.png
  salamander ibl --env studio.hdr --out ibl/
  salamander bench Sponza-bench.gltf --camera BenchCamera --size 3840x2160 --lights 1024 --lighting compute
)";

// A two-way option: sets `target` to the value of the spelling `value` is and returns true; false (target
// untouched) when it is neither.
template <typename T>
bool parseEither(const std::string& value, std::string_view first, T firstValue, std::string_view second,
                 T secondValue, T& target) {
  if (value != first && value != second) return false;
  target = value == first ? firstValue : secondValue;
  return true;
}

}  // namespace

std::optional<Options> parseOptions(int argc, char** argv, int& exitCode) {
  Options options;
  CLI::App app{"Salamander: a deferred PBR renderer on Vulkan 1.3", "salamander"};
  app.footer(kExamples);
  std::string size = "1280x720";
  std::string view = "final";
  std::string tonemap = "khronos-pbr-neutral";
  std::string sun;
  std::string vsync = "on";
  std::string lighting = "compute";
  std::string gbuffer = "visibility";
  std::string shadowCache = "on";
  std::string antiAliasing = "taa";
  std::string ambientOcclusion = "off";
  std::string exposure = "0";

  auto addCommon = [&](CLI::App& command) {
    command.add_option("scene", options.scenePath, "glTF 2.0 scene (.gltf or .glb); none: the built-in default scene");
    command.add_option("--env", options.environmentPath, "equirectangular Radiance .hdr environment; none: a procedural sky");
    command.add_option("--size", size, "output size WxH (default 1280x720)");
    command.add_option("--frames", options.frames,
                       "frames to render (headless default 4, 32 with --aa taa so that it converges; bench default 200)");
    command.add_option("--camera", options.camera,
                       "camera: a scene camera's NAME or INDEX, or \"eye=x,y,z;target=x,y,z;fov=deg[;near=n;far=f]\"");
    command.add_option("--lights", options.extraLights, "add N point lights placed deterministically (seeded)");
    command.add_option("--light-seed", options.lightSeed, "seed for --lights placement (default 1)");
    command.add_option("--lighting", lighting, "lighting path: fragment (the seed's full-screen pass) or compute (tiled); default compute, fragment on lavapipe");
    command.add_option("--gbuffer", gbuffer, "G-buffer path: raster (depth prepass + gbuffer pass, the seed's) or visibility (ids rasterized, materials resolved in compute); default visibility where the device supports it, raster on lavapipe");
    command.add_option("--stats", options.statsPath, "write per-pass GPU timings, memory and load times as JSON");
    command.add_flag("--validation", options.validation, "enable VK_LAYER_KHRONOS_validation");
    command.add_option("--gpu", options.gpuName, "prefer the Vulkan device whose name contains this text");
    command.add_option("--view", view, "debug view: " + renderer::allDebugViewNames());
    command.add_option("--tonemap", tonemap, "tone mapper: " + renderer::allTonemapperNames());
    command.add_option("--exposure", exposure,
                       "auto (a luminance histogram adapts the exposure to middle grey on the GPU) or a fixed EV "
                       "(output *= 2^EV); default auto in the window, 0 headless and bench")
        ->each([&](const std::string&) { options.exposureGiven = true; });
    command.add_option("--exposure-compensation", options.settings.exposureEv,
                       "with --exposure auto: EV added to the automatic exposure (default 0)");
    command.add_option("--bloom", options.settings.bloomStrength,
                       "bloom strength 0..1: hdr = mix(hdr, bloom, STRENGTH); 0 turns it off (default 0 headless and "
                       "bench, 0.04 in the window)");
    command.add_option("--aa", antiAliasing,
                       "anti-aliasing: taa (temporal: Halton(2,3) jitter over 16 frames, history reprojected by "
                       "motion vectors and clipped in YCoCg), fxaa (FXAA 3.11 on the HDR image) or none; default taa, "
                       "none with --sample-viewer or --supersample");
    command.add_option("--ao", ambientOcclusion,
                       "screen-space ambient occlusion (GTAO) of the indirect light: on or off (default on in the "
                       "window, off headless, bench and with --sample-viewer)");
    command.add_option("--ao-radius", options.settings.ambientOcclusionRadius,
                       "ambient occlusion search radius in metres (default 1)");
    command.add_option("--ao-strength", options.settings.ambientOcclusionStrength,
                       "ambient occlusion strength: factor = visibility^F (default 1, the physical visibility)");
    command.add_option("--sun", sun, "\"azimuth,elevation,lux[,r,g,b]\" in degrees, lux and linear colour, or off");
    command.add_option("--env-rotation", options.settings.environmentRotationDegrees,
                       "environment rotation in degrees about +Y, the Khronos Sample Viewer's convention (default 90)");
    command.add_option("--ibl-intensity", options.settings.iblIntensity, "scale of image-based lighting (default 1)");
    command.add_flag("!--no-ibl", options.settings.imageBasedLighting, "disable image-based lighting");
    command.add_flag("!--no-shadows", options.settings.shadows, "disable sun shadows");
    command.add_option("--shadow-cache", shadowCache,
                       "on: keep shadow cascades whose matrix did not change; off: render every cascade every frame "
                       "(default on, off on lavapipe)");
    command.add_flag("!--no-multiscatter", options.settings.multiScatter, "disable multi-scatter energy compensation");
    command.add_flag("--gamma-output", options.settings.gammaOutput,
                     "encode the output with plain gamma 2.2 like the Khronos Sample Viewer (instead of sRGB)");
    command.add_option_function<std::string>(
        "--normal-encoding",
        [&options](const std::string& value) { options.settings.octahedralNormals = value == "octahedral"; },
        "G-buffer normal encoding: octahedral (16 bits a coordinate, default) or seed (n*0.5+0.5, 8 bits)")
        ->check(CLI::IsMember({"octahedral", "seed"}));
    command.add_flag("--sample-viewer-background", options.settings.sampleViewerBackground,
                     "draw the background with the Khronos Sample Viewer's projection (its eye sits 0.1 behind the "
                     "cube centre: a ~10% wider background), for side-by-side comparisons");
    command.add_flag("--sample-viewer", options.sampleViewer,
                     "the Khronos Sample Viewer's conventions: --gamma-output --sample-viewer-background --sun off, and "
                     "its texture filtering (linear minification on mipmapped samplers; see docs/FIDELITY.md) and "
                     "its sheen (no albedo scaling: docs/ARCHITECTURE.md)");
    command.add_option("--shadow-resolution", options.shadowResolution, "shadow cascade size in texels (default 2048)");
    command.add_option("--env-size", options.environmentSize, "environment cube face size for the IBL bake");
    command.add_option("--variant", options.variant,
                       "KHR_materials_variants: render the materials of the variant NAME (default: the file's "
                       "default materials)");
    command.add_option("--animation", options.animation,
                       "glTF animations to play: all (default), none, an animation's NAME, or INDEX[,INDEX...]; each "
                       "loops at its own duration, like the Khronos Sample Viewer");
    command.add_option("--time", options.animationTime,
                       "animation time in seconds: headless and bench render the pose at exactly this time (default "
                       "0; bench then advances 1/60 s a frame), the window starts its clock there");
    command.add_option("--animation-speed", options.animationSpeed,
                       "window and bench: animation seconds per second of the frame clock (default 1; 0 holds the pose)");
    // Hidden (empty group): forces GPU memory exhaustion for the reliability tests.
    command.add_option("--memory-cap-mb", options.memoryCapMegabytes, "cap the GPU allocator at N MiB")->group("");
  };
  addCommon(app);
  app.add_flag("--headless", options.headless, "render offscreen without a window and write --out");
  app.add_option("--out", options.outputPath, "headless output PNG (default out/salamander.png)");
  app.add_option("--capture", options.capturePath, "take a RenderDoc capture of one frame (run under renderdoccmd)");
  app.add_option("--vsync", vsync, "on or off (window mode)");
  app.add_flag("--overlay", options.overlay, "draw the statistics overlay in headless output too");
  app.add_option("--supersample", options.supersample,
                 "headless: render N frames of the still view, each jittered by the next Halton(2,3) offset in "
                 "[-0.5, 0.5] px, averaged in linear HDR before bloom and tone mapping (a box filter; 1..4096; "
                 "replaces --frames)");

  CLI::App* ibl = app.add_subcommand("ibl", "bake the IBL maps of an environment and write them for inspection");
  ibl->add_option("--env", options.environmentPath, "equirectangular .hdr (none: the procedural sky)");
  ibl->add_option("--out", options.iblOutputDirectory, "output folder")->required();
  ibl->add_flag("--validation", options.validation, "enable VK_LAYER_KHRONOS_validation");
  ibl->add_option("--env-size", options.environmentSize, "environment cube face size");

  CLI::App* bench = app.add_subcommand("bench", "headless benchmark along a deterministic camera path");
  addCommon(*bench);
  bench->add_option("--warmup", options.warmupFrames, "frames excluded from the statistics (default 10)");
  std::string cameraPath = "sway";
  bench->add_option("--camera-path", cameraPath,
                    "sway (default: a slow sway of the camera, or an orbit without one) or flythrough (along the "
                    "nave and back with --camera or a BenchCamera, else an orbit; every shadow cascade changes "
                    "every frame)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    exitCode = app.exit(error);
    return std::nullopt;
  }
  auto fail = [&](const std::string& message) -> std::optional<Options> {
    std::fprintf(stderr, "salamander: %s\n", message.c_str());
    exitCode = 2;
    return std::nullopt;
  };
  if (ibl->parsed()) options.command = Command::Ibl;
  if (bench->parsed()) {
    options.command = Command::Bench;
    options.headless = true;
  }
  if (!renderer::parseCameraPath(cameraPath, options.cameraPath)) {
    return fail("--camera-path " + cameraPath + ": expected sway or flythrough");
  }
  if (!parseSize(size, options.width, options.height)) return fail("--size " + size + ": expected WxH, e.g. 1920x1080");
  if (!renderer::parseDebugView(view, options.settings.debugView)) {
    return fail("--view " + view + ": unknown view (" + renderer::allDebugViewNames() + ")");
  }
  if (!renderer::parseTonemapper(tonemap, options.settings.tonemapper)) {
    return fail("--tonemap " + tonemap + ": unknown tone mapper (" + renderer::allTonemapperNames() + ")");
  }
  if (sun == "off") {
    options.sunOff = true;
  } else if (!sun.empty()) {
    renderer::SunSettings parsed;
    if (!parseSun(sun, parsed)) return fail("--sun " + sun + ": expected \"azimuth,elevation,lux\" or \"azimuth,elevation,lux,r,g,b\" (elevation -90..90, lux >= 0, colour 0..1) or off");
    options.sun = parsed;
  }
  if (!std::isfinite(options.settings.bloomStrength) || options.settings.bloomStrength < 0.0f ||
      options.settings.bloomStrength > 1.0f) {
    return fail("--bloom: expected a strength from 0 to 1");
  }
  if (!renderer::parseAntiAliasing(antiAliasing, options.settings.antiAliasing)) {
    return fail("--aa " + antiAliasing + ": expected taa, fxaa or none");
  }
  const bool antiAliasingGiven = app.count("--aa") > 0 || (bench->parsed() && bench->count("--aa") > 0);
  if (app.count("--supersample") > 0) {
    if (options.supersample < 1 || options.supersample > 4096) return fail("--supersample: expected 1..4096 frames");
    if (!options.headless) return fail("--supersample renders headless stills: add --headless");
    if (app.count("--frames") > 0) return fail("--supersample N renders N frames: drop --frames");
    if (options.overlay || !options.capturePath.empty()) return fail("--supersample does not combine with --overlay or --capture");
    // Supersampling jitters every frame itself; TAA would replace that jitter.
    if (antiAliasingGiven && options.settings.antiAliasing == renderer::AntiAliasing::Taa) {
      return fail("--supersample accumulates its own jittered frames: drop --aa taa");
    }
    if (!antiAliasingGiven) options.settings.antiAliasing = renderer::AntiAliasing::None;
  }
  if (options.sampleViewer) {
    if (options.sun) return fail("--sample-viewer turns the sun off: drop --sun " + sun);
    if (options.settings.bloomStrength > 0.0f) return fail("--sample-viewer has no bloom: drop --bloom");
    if (ambientOcclusion == "on") return fail("--sample-viewer has no ambient occlusion: drop --ao on");
    // The viewer has no anti-aliasing beyond its canvas: none unless --aa is given.
    if (!antiAliasingGiven) options.settings.antiAliasing = renderer::AntiAliasing::None;
    options.sunOff = true;
    options.settings.gammaOutput = true;
    options.settings.sampleViewerBackground = true;
  }
  // Whether the user named an option (on the main command or on bench): defaults differ on lavapipe.
  auto given = [&](const char* name) { return app.count(name) > 0 || (bench->parsed() && bench->count(name) > 0); };
  // Bloom: off unless asked for in headless and bench output (so renders and references stay as they were);
  // the interactive window starts with a little.
  if (!given("--bloom") && !options.headless && !options.sampleViewer && options.command == Command::Render) {
    options.settings.bloomStrength = renderer::kWindowBloomStrength;
  }
  // Ambient occlusion and automatic exposure likewise: off in headless and bench output unless asked for
  // (fidelity tests and references stay as they were), on in the window; never under --sample-viewer.
  if (!parseEither(ambientOcclusion, "on", true, "off", false, options.settings.ambientOcclusion)) {
    return fail("--ao " + ambientOcclusion + ": expected on or off");
  }
  const bool window = !options.headless && options.command == Command::Render;
  if (!given("--ao") && window && !options.sampleViewer) options.settings.ambientOcclusion = true;
  if (!std::isfinite(options.settings.ambientOcclusionRadius) || options.settings.ambientOcclusionRadius <= 0.0f ||
      options.settings.ambientOcclusionRadius > 1000.0f) {
    return fail("--ao-radius: expected a radius in metres above 0 and at most 1000");
  }
  if (!std::isfinite(options.settings.ambientOcclusionStrength) || options.settings.ambientOcclusionStrength < 0.0f ||
      options.settings.ambientOcclusionStrength > 16.0f) {
    return fail("--ao-strength: expected a strength from 0 to 16");
  }
  if (exposure == "auto") {
    options.settings.autoExposure = true;
  } else if (given("--exposure")) {
    std::istringstream number(exposure);
    float ev = 0.0f;
    if (!(number >> ev) || !(number >> std::ws).eof()) return fail("--exposure " + exposure + ": expected auto or an EV");
    options.settings.exposureEv = ev;
  } else if (window && !options.sampleViewer) {
    options.settings.autoExposure = true;
  }
  if (given("--exposure-compensation") && !options.settings.autoExposure) {
    return fail("--exposure-compensation needs --exposure auto (a fixed exposure is --exposure EV)");
  }
  if (!parseEither(vsync, "on", true, "off", false, options.vsync)) return fail("--vsync " + vsync + ": expected on or off");
  options.lightingGiven = given("--lighting");
  if (!parseEither(lighting, "fragment", renderer::LightingPath::Fragment, "compute", renderer::LightingPath::Compute,
                   options.settings.lighting)) {
    return fail("--lighting " + lighting + ": expected fragment or compute");
  }
  options.gbufferGiven = given("--gbuffer");
  if (!parseEither(gbuffer, "raster", renderer::GBufferPath::Raster, "visibility", renderer::GBufferPath::Visibility,
                   options.settings.gbuffer)) {
    return fail("--gbuffer " + gbuffer + ": expected raster or visibility");
  }
  options.shadowCacheGiven = given("--shadow-cache");
  if (!parseEither(shadowCache, "on", true, "off", false, options.settings.shadowCache)) {
    return fail("--shadow-cache " + shadowCache + ": expected on or off");
  }
  if (!std::isfinite(options.settings.exposureEv) || std::abs(options.settings.exposureEv) > 30.0f) {
    return fail("--exposure: expected a finite EV within +-30");
  }
  if (!std::isfinite(options.animationTime) || std::abs(options.animationTime) > 1e6) {
    return fail("--time: expected a finite number of seconds within +-1e6");
  }
  if (!std::isfinite(options.animationSpeed) || std::abs(options.animationSpeed) > 1000.0) {
    return fail("--animation-speed: expected a finite factor within +-1000");
  }
  if (options.animation.empty()) return fail("--animation: expected all, none, a name or indices");
  if (options.shadowResolution < 64 || options.shadowResolution > 8192) return fail("--shadow-resolution: 64..8192");
  if (options.extraLights > 8000) return fail("--lights: at most 8000");
  if (options.memoryCapMegabytes > (1u << 24)) return fail("--memory-cap-mb: at most 16777216");
  return options;
}

}  // namespace salamander::app
