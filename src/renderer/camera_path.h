// The bench's deterministic camera paths (`salamander bench --camera-path`), a pure function of the frame
// index (no clock), so every run of a configuration renders the same frames:
//   sway        (default) with a camera (--camera or the scene's): a slow +-0.05 rad sway of the view
//               direction about +Y, one period over the measured frames; without one: an orbit around the
//               scene's centre at the framing camera's distance.
//   flythrough  moves the camera so that every shadow cascade changes every frame (what a cached shadow map
//               cannot save: the cost of all four cascades plus the rest of the frame while moving). With a
//               path camera (a scene camera named BenchCamera, or --camera, as the Sponza benches use) the
//               camera flies along the scene bounds' longest horizontal axis, at the camera's height, through
//               the centre line of the other axis, from 10% in from one end to 10% in from the other and back,
//               looking along the way it moves, one round trip in kFlythroughPeriodFrames frames; otherwise
//               an orbit around the bounds' centre at the camera's distance and height, looking at the point of
//               the circle a quarter turn ahead (at the centre's height), twice round in that period. The
//               pace does not depend on --frames, so neither do the cascades' changes.
#pragma once

#include <cstdint>
#include <string>

#include "renderer/camera.h"
#include "scene/cpu_scene.h"

namespace salamander::renderer {

enum class CameraPath { Sway, Flythrough };

inline constexpr std::uint32_t kFlythroughPeriodFrames = 64;

const char* cameraPathName(CameraPath path);
bool parseCameraPath(const std::string& name, CameraPath& path);

// The sway (orbit false) or the orbit about base.target (orbit true) of frame `frame` of `frames`.
CameraState swayCamera(const CameraState& base, bool orbit, std::uint32_t frame, std::uint32_t frames);

// The flythrough's camera at `frame`. `alongNave`: the path-camera flight through `bounds` at base.eye.y;
// otherwise the orbit around bounds.center() at the horizontal distance and height of base.eye from it.
// Lens (fov, near, far) from `base`.
CameraState flythroughCamera(const CameraState& base, const scene::Bounds& bounds, bool alongNave, std::uint32_t frame);

}  // namespace salamander::renderer
