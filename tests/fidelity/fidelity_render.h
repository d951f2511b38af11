// Renders a reference view with Salamander under the Sample Viewer's conditions (see
// ../shared/tools/khronos-reference/README.md): IBL only (no sun, no extra lights; punctual lights only
// from the file), the given tone mapper, exposure 1, environment rotation 90 degrees, plain gamma 2.2 into an
// 8-bit UNORM target, one sample per pixel, the background drawn sharp. Header-only (see reference_set.h).
#pragma once

#include <cmath>
#include <memory>
#include <optional>

#include "output/headless_session.h"
#include "passes/ibl_bake/environment.h"
#include "renderer/render_settings.h"
#include "scene/gltf_loader.h"
#include "scene/scene_animation.h"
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
  // `animationTime`: every animation of the file plays and the model is posed at that time (--animation all
  // --time T); without it the model stays in its rest pose.
  static Result<std::unique_ptr<ModelRenderer>> create(gpu::GpuContext& context, const std::filesystem::path& model,
                                                       const passes::Environment& environment, VkExtent2D extent,
                                                       const upload::UploadOptions& upload = {.sampleViewerFiltering = true},
                                                       std::optional<double> animationTime = std::nullopt,
                                                       const std::string& variant = {}) {
    std::unique_ptr<ModelRenderer> renderer(new ModelRenderer);
    scene::GltfLoadOptions load;
    load.variant = variant;  // KHR_materials_variants (empty: the default materials)
    auto cpu = scene::loadGltf(model, load);
    if (!cpu) return cpu.error();
    upload::UploadOptions options = upload;
    scene::SceneAnimator animator;
    if (animationTime) {
      auto all = scene::selectAnimations(cpu->animations, "all");
      if (!all) return all.error();
      animator = scene::SceneAnimator::create(*cpu, std::move(all).value());
      animator.apply(*cpu, *animationTime);
      options.movingInstances = animator.movingInstances();
      options.deformation = &animator.deformationFrame();
    }
    auto gpuScene = upload::GpuScene::upload(context, *cpu, options);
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
