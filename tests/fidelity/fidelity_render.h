// Renders a reference view with Salamander under the Sample Viewer's conditions (see
// ../shared/tools/khronos-reference/README.md): IBL only (no sun, no extra lights; punctual lights only
// from the file), the given tone mapper, exposure 1, environment rotation 90 degrees, plain gamma 2.2 into an
// 8-bit UNORM target, one sample per pixel, the background drawn sharp. Header-only (see reference_set.h).
#pragma once

#include <cmath>
#include <memory>

#include "output/headless_session.h"
#include "passes/ibl_bake/environment.h"
#include "renderer/render_settings.h"
#include "scene/gltf_loader.h"
#include "fidelity/reference_set.h"
#include "upload/gpu_scene.h"

namespace salamander::fidelity {

// The settings a reference view calls for (what `salamander --sample-viewer` sets, plus the view's tone
// mapper, exposure and environment rotation).
inline renderer::RenderSettings referenceSettings(const ReferenceView& view, std::uint32_t tonemapper) {
  renderer::RenderSettings settings;
  settings.tonemapper = tonemapper;
  settings.exposureEv = std::log2(view.exposure);
  settings.sun.enabled = false;
  settings.shadows = false;
  settings.imageBasedLighting = true;
  settings.iblIntensity = 1.0f;
  settings.environmentRotationDegrees = view.environmentRotationDegrees;
  settings.gammaOutput = true;
  settings.sampleViewerBackground = true;
  return settings;
}

struct RenderedModel {
  output::ReadbackImage image;  // RGBA8, gamma 2.2 encoded
  double loadSeconds = 0.0;
  double renderSeconds = 0.0;
};

// One model on the GPU plus a 512x512 (or the reference's size) session; render() may be called for
// several settings. The environment must outlive it.
class ModelRenderer {
 public:
  // `upload` defaults to the viewer's texture filtering (upload::UploadOptions::sampleViewerFiltering).
  static Result<std::unique_ptr<ModelRenderer>> create(gpu::GpuContext& context, const std::filesystem::path& model,
                                                       const passes::Environment& environment, VkExtent2D extent,
                                                       const upload::UploadOptions& upload = {.sampleViewerFiltering = true}) {
    std::unique_ptr<ModelRenderer> renderer(new ModelRenderer);
    auto cpu = scene::loadGltf(model);
    if (!cpu) return cpu.error();
    auto gpuScene = upload::GpuScene::upload(context, *cpu, upload);
    if (!gpuScene) return gpuScene.error();
    renderer->scene_ = std::make_unique<upload::GpuScene>(std::move(gpuScene).value());
    // The sun is off: the shadow map is never rendered, so keep it minimal.
    auto session = output::HeadlessSession::create(
        context, *renderer->scene_, environment,
        {.extent = extent, .format = VK_FORMAT_R8G8B8A8_UNORM, .shadowResolution = 256});
    if (!session) return session.error();
    renderer->session_ = std::move(session).value();
    return renderer;
  }

  // One frame suffices: nothing in the frame accumulates over time.
  output::ReadbackImage render(const renderer::CameraState& camera, const renderer::RenderSettings& settings) {
    return session_->render(1, camera, settings);
  }

 private:
  ModelRenderer() = default;
  std::unique_ptr<upload::GpuScene> scene_;
  std::unique_ptr<output::HeadlessSession> session_;
};

}  // namespace salamander::fidelity
