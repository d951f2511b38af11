// The benchmark's scenes: whatever loadScene() loads (the built-in default scene, a glTF file such as
// Sponza-bench.gltf), plus a stress scene named "stress:MODEL:N" that places a real model (a .gltf/.glb
// path, e.g. DamagedHelmet.glb) N x N times on a wall facing a camera, so that cost can be plotted against
// triangle count. The stress scene brings its own camera ("StressCamera", framing the whole wall).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "app/options.h"
#include "app/scene_setup.h"
#include "core/result.h"

namespace salamander::app {

struct StressSceneSpec {
  std::string modelPath;
  std::uint32_t gridSize = 1;  // N: N x N copies
};

// Parses "stress:MODEL:N" (N in 1..256); nullopt when `scenePath` does not start with "stress:".
// A malformed spec is an error.
Result<std::optional<StressSceneSpec>> parseStressScene(const std::string& scenePath);

// Copies every mesh instance of `model` gridSize x gridSize times in the XY plane (spacing 1.25 x the
// model's larger extent), replaces its cameras with one that frames the wall, and drops its lights.
scene::CpuScene instanceGrid(scene::CpuScene model, std::uint32_t gridSize);

// loadScene() for files and the built-in scene; for a stress spec, loads the model, instances it and
// uploads and bakes like loadScene() does (times included).
Result<std::unique_ptr<LoadedScene>> loadBenchScene(gpu::GpuContext& context, const Options& options);

}  // namespace salamander::app
