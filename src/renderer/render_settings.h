// What the user can change per frame (CLI, overlay, keys): view, tone mapping, exposure, sun, toggles.
#pragma once

#include <cstdint>
#include <string>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "shared/frame_types.h"

namespace salamander::renderer {

enum class LightingPath : std::uint8_t { Fragment, Compute };
// How the G-buffer is filled: rasterized (depth prepass + gbuffer, the seed's design) or through the
// visibility buffer (ids rasterized, materials resolved in compute: passes/visibility).
enum class GBufferPath : std::uint8_t { Raster, Visibility };
// Anti-aliasing of the final HDR image: FXAA (passes/fxaa) or temporal (passes/taa: the renderer jitters
// the projection itself, Halton(2,3) over kTaaPhases frames, and resolves against the reprojected history).
// RenderSettings defaults to None, so code that builds settings (tests, references) renders as before;
// the CLI and the window default to Taa (app/cli.cpp), --sample-viewer to None.
enum class AntiAliasing : std::uint8_t { None, Fxaa, Taa };
// TAA's jitter cycle: frame n since the history was reset uses haltonJitter(n % kTaaPhases).
inline constexpr std::uint32_t kTaaPhases = 16;
// Frames a headless still renders with TAA when --frames is not given: enough to converge (tests:
// AntiAliasingTemporalTest, >= 35 dB against 64 supersamples after 32 frames).
inline constexpr std::uint32_t kTaaStillFrames = 32;

struct SunSettings {
  bool enabled = true;
  float azimuthDegrees = 35.0f;    // from +Z towards +X, around +Y
  float elevationDegrees = 40.0f;  // above the horizon
  float illuminanceLux = 8.0f;
  glm::vec3 color{1.0f};  // linear RGB, multiplied by illuminanceLux
};

struct RenderSettings {
  std::uint32_t debugView = shared::kViewFinal;
  std::uint32_t tonemapper = shared::kTonemapKhronosPbrNeutral;
  float exposureEv = 0.0f;  // output = tonemap(color * 2^EV)
  SunSettings sun;
  bool shadows = true;
  // Keep shadow cascades whose matrix did not change (passes/shadow/shadow_cache.h): cascades snap to
  // 64-texel steps with a 64-texel margin, so a still or slowly moving camera re-renders none. Off: every
  // cascade every frame, snapped to single texels (the full-quality fit).
  bool shadowCache = true;
  bool imageBasedLighting = true;
  float iblIntensity = 1.0f;
  bool multiScatter = true;
  float environmentRotationDegrees = 90.0f;  // the Khronos Sample Viewer's convention and default
  bool gammaOutput = false;  // Sample Viewer output: pow(x, 1/2.2) into a UNORM target instead of sRGB
  // The Sample Viewer draws its background cube with the eye 0.1 cube half-sizes behind the cube's centre
  // (cubemap.vert sets the view-projection's translation column to (0,0,0,0.1)): a ~10% wider-looking
  // background. On: Salamander reproduces that for comparisons; off: the exact view ray (the default).
  bool sampleViewerBackground = false;
  // Off: the background is black (what the Sample Viewer shows with --background 0; transmissive surfaces
  // then see black behind them, as its transmission copy does). Tests only, no command-line option.
  bool background = true;
  // G-buffer normals: octahedral with 16 bits a coordinate (default) or the seed's n * 0.5 + 0.5 in 8 bits
  // a component (lib/packing.glsl).
  bool octahedralNormals = true;
  LightingPath lighting = LightingPath::Compute;
  GBufferPath gbuffer = GBufferPath::Raster;  // Visibility falls back to Raster where it cannot run
  float shadowDistance = 0.0f;  // 0: fit to the scene
  // Bloom (passes/bloom): hdr = mix(hdr, bloom, strength), clamped to [0, 1]. 0 (the default, so headless
  // renders, tests and references stay as they were) adds no pass; the window starts at kWindowBloomStrength.
  float bloomStrength = 0.0f;
  // Sub-pixel projection jitter of this frame, in pixels (ignored with antiAliasing Taa on the final view,
  // which jitters by its own sequence; a supersampled frame, accumulationFrame >= 0, never runs TAA): the whole image moves by this offset (x right,
  // y down). (0, 0), the default, is the unjittered image exactly. Culling and cascade fitting never jitter
  // (FrameUniforms::unjitteredViewProjection). See haltonJitter() for the sequence supersampling uses.
  glm::vec2 jitterPixels{0.0f};
  // Supersampling (passes/accumulate): frame k of a static view writes accumulation = (k == 0 ? hdr :
  // accumulation + hdr) and hdr = accumulation / (k + 1), before bloom and tone mapping. -1 (the default):
  // no accumulation pass.
  std::int32_t accumulationFrame = -1;
  AntiAliasing antiAliasing = AntiAliasing::None;
  // Screen-space ambient occlusion (passes/ambient_occlusion): GTAO multiplied into the material occlusion,
  // darkening only the indirect (image-based) light. Off (the default, so headless renders, tests and
  // references stay as they were) adds no pass; the window starts with it on (app/cli.cpp).
  bool ambientOcclusion = false;
  float ambientOcclusionRadius = 1.0f;    // world-space search radius, metres
  float ambientOcclusionStrength = 1.0f;  // factor = visibility^strength (1: the physical visibility)
  // Automatic exposure (passes/exposure): a luminance histogram of the final HDR image sets the exposure
  // the tone map applies on the GPU; exposureEv is then a compensation on top. Off (the default headless):
  // the fixed exposure 2^exposureEv. The window starts with it on unless --exposure EV was given.
  bool autoExposure = false;
  float exposureTimeConstantSeconds = 1.0f;  // adaptation: exponential, this time constant
  // The time the frame being built advances the adaptation: the window's frame time; headless and bench
  // keep this fixed 1/60 s a frame, so their renders are deterministic.
  float exposureFrameSeconds = 1.0f / 60.0f;
};

// The Halton(2, 3) jitter of phase `index` (0, 1, ...: the sequence's points 1, 2, ...), minus 0.5: offsets
// in [-0.5, 0.5) pixels, so that N phases box-filter the pixel.
glm::vec2 haltonJitter(std::uint32_t index);
const char* antiAliasingName(AntiAliasing mode);  // "none", "fxaa" or "taa"
bool parseAntiAliasing(const std::string& name, AntiAliasing& mode);

// The bloom strength the interactive window starts with unless --bloom is given.
inline constexpr float kWindowBloomStrength = 0.04f;

// Names for the CLI and the overlay; parse* return false for an unknown name.
const char* debugViewName(std::uint32_t view);
bool parseDebugView(const std::string& name, std::uint32_t& view);
const char* tonemapperName(std::uint32_t tonemapper);
bool parseTonemapper(const std::string& name, std::uint32_t& tonemapper);
std::string allDebugViewNames();
std::string allTonemapperNames();
const char* gbufferPathName(GBufferPath path);  // "raster" or "visibility"

}  // namespace salamander::renderer
