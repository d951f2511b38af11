// Helpers for GPU tests: render a CpuScene headless through the real pipeline and inspect pixels.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "output/headless_session.h"
#include "passes/ibl_bake/environment.h"
#include "renderer/camera.h"
#include "scene/cpu_scene.h"
#include "scene/hdr_image.h"
#include "upload/gpu_scene.h"

namespace salamander::test {

// Small IBL bake settings that keep lavapipe tests fast.
passes::EnvironmentSettings fastEnvironmentSettings();

// Everything a test render needs, kept alive together.
struct TestRender {
  std::unique_ptr<upload::GpuScene> scene;
  std::unique_ptr<passes::Environment> environment;
  std::unique_ptr<output::HeadlessSession> session;
};

// Uploads `scene`, bakes `panorama`, creates a session. Fails the current test (ASSERT) on error.
TestRender prepareRender(gpu::GpuContext& context, const scene::CpuScene& scene, const scene::HdrImage& panorama,
                         VkExtent2D extent, VkFormat format = VK_FORMAT_R32G32B32A32_SFLOAT,
                         const passes::EnvironmentSettings& environment = fastEnvironmentSettings(),
                         const upload::UploadOptions& upload = {});

// The procedural sky most tests light their scenes with (sun towards (0.4, 0.6, 0.5)).
scene::HdrImage testSky();

// Linear RGB of a float readback at pixel (x, y).
glm::vec3 pixelLinear(const output::ReadbackImage& image, std::uint32_t x, std::uint32_t y);
// Linear RGB of an 8-bit sRGB readback at pixel (x, y).
glm::vec3 pixelFromSrgb(const output::ReadbackImage& image, std::uint32_t x, std::uint32_t y);
// Writes a float or 8-bit readback as PNG into the test output folder for a human to look at.
void saveForInspection(const output::ReadbackImage& image, const std::string& name);

// Loads ../shared/assets/<relative> and calls check(scene, camera) with `camera`, or without one a camera
// that frames the model's bounds (45-degree field of view). Skips the current test when the asset is
// absent (a fresh clone) and fails it when the load fails; `check` runs only with a loaded scene.
void withAssetScene(const std::string& relative, const std::optional<renderer::CameraState>& camera,
                    const std::function<void(const scene::CpuScene&, const renderer::CameraState&)>& check);

// Settings for value comparisons: no tone mapping, no exposure change.
renderer::RenderSettings linearSettings();

}  // namespace salamander::test
