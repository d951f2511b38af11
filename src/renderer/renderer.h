// 3 FRAME: assembles one frame. Owns the passes, the render targets, and the per-frame-in-flight uniform
// and light buffers; decides which passes run, in what order, with what inputs:
//   shadow cascades -> depth prepass -> gbuffer -> ambient occlusion (on) -> lighting (fragment or
//   compute) -> skybox -> forward blend -> accumulate (supersampling) -> bloom (strength > 0) ->
//   exposure (auto) -> fxaa (--aa fxaa) or taa (--aa taa) -> tonemap ->
//   (caller: readback or present)
// or, with the visibility path (RenderSettings::gbuffer), visibility + material classification and
// resolve (passes/visibility) in place of the depth prepass and gbuffer. With TAA (or --view motion) the
// motion vectors (passes/motion_vectors) follow the G-buffer.
// It declares passes into a RenderGraph; it records no barrier itself.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/descriptors.h"
#include "passes/common/frame_targets.h"
#include "passes/common/pass_frame.h"
#include "passes/depth_prepass/depth_prepass.h"
#include "passes/forward_blend/forward_pass.h"
#include "passes/forward_materials/forward_materials_pass.h"
#include "passes/scene_copy/scene_copy_pass.h"
#include "passes/transmission/transmission_pass.h"
#include "passes/gbuffer/gbuffer_pass.h"
#include "passes/ibl_bake/environment.h"
#include "passes/lighting/lighting_pass.h"
#include "passes/shadow/shadow_cache.h"
#include "passes/shadow/shadow_pass.h"
#include "passes/skinning/skinning_pass.h"
#include "passes/skybox/skybox_pass.h"
#include "passes/accumulate/accumulate_pass.h"
#include "passes/ambient_occlusion/ambient_occlusion_pass.h"
#include "passes/bloom/bloom_pass.h"
#include "passes/exposure/exposure_pass.h"
#include "passes/fxaa/fxaa_pass.h"
#include "passes/motion_vectors/motion_vectors_pass.h"
#include "passes/taa/taa_pass.h"
#include "passes/tonemap/tonemap_pass.h"
#include "passes/visibility/visibility_pass.h"
#include "renderer/camera.h"
#include "renderer/render_settings.h"
#include "renderer/render_targets.h"

namespace salamander::renderer {

// A camera cut (TAA drops its history, the motion vectors the camera motion): between two frames the view
// turned more than kCutTurnDegrees, the eye jumped more than kCutJumpFraction of the scene's bounding radius,
// or the field of view changed by more than the factor kCutZoom.
inline constexpr float kCutTurnDegrees = 30.0f;
inline constexpr float kCutJumpFraction = 0.25f;
inline constexpr float kCutZoom = 1.25f;
bool isCameraCut(const CameraState& previous, const CameraState& current, float sceneRadius);

struct RendererOptions {
  VkExtent2D extent{1280, 720};
  VkFormat outputFormat = VK_FORMAT_R8G8B8A8_SRGB;
  std::uint32_t framesInFlight = 2;
  std::uint32_t shadowResolution = 2048;
};

class Renderer {
 public:
  // `scene` and `environment` must outlive the renderer.
  static Result<std::unique_ptr<Renderer>> create(gpu::GpuContext& context, const upload::GpuScene& scene,
                                                  const passes::Environment& environment, const RendererOptions& options);

  // Recreates the size-dependent targets. No frame may be in flight.
  Status resize(VkExtent2D extent);

  // Extra point lights (`--lights N`), placed deterministically from `seed` inside the scene bounds.
  void setExtraLights(std::uint32_t count, std::uint32_t seed);

  // Declares this frame's passes into `graph`, ending with the tone-mapped image in `output` (imported by
  // the caller). `slot` is the frame-in-flight index whose previous use has completed.
  void buildFrame(frame::RenderGraph& graph, const passes::TargetImage& output, const CameraState& camera,
                  const RenderSettings& settings, std::uint32_t slot);
  // After the graph ran: carries the targets' final states into the next frame.
  void finishFrame(const frame::RenderGraph& graph);

  [[nodiscard]] VkExtent2D extent() const { return targets_.extent(); }
  [[nodiscard]] const shared::FrameUniforms& uniforms() const { return uniforms_; }
  [[nodiscard]] std::size_t lightCount() const { return lights_.size(); }
  [[nodiscard]] VkDeviceSize renderTargetBytes() const;
  // Whether the visibility path can run here (device capabilities and the scene's id layout); when not,
  // a Visibility setting renders through the rasterized G-buffer. The reason is logged once at creation.
  [[nodiscard]] bool visibilityAvailable() const { return visibilityPass_.has_value(); }
  // The G-buffer path the last buildFrame() used.
  [[nodiscard]] GBufferPath gbufferPath() const { return gbufferPath_; }
  // Whether a skinning pass runs each frame (the scene has skinned or morphed instances).
  [[nodiscard]] bool deforms() const { return skinningPass_.has_value(); }
  // The next frame is a cut: its previous vertex positions and camera are its own (no motion from the
  // frame before) and TAA starts a new history. A large camera jump does the same by itself (isCameraCut).
  void resetMotionHistory() {
    if (skinningPass_) skinningPass_->resetHistory();
    previousCameraValid_ = false;
  }
  // Whether TAA can run here (R16G16_SFLOAT storage images for the motion vectors); when not, --aa taa
  // renders without anti-aliasing (logged once at creation).
  [[nodiscard]] bool taaAvailable() const { return taaPass_.has_value(); }
  // Frames the TAA history holds (0: none, e.g. the last frame was a cut): the jitter phase of the next frame.
  [[nodiscard]] std::uint32_t taaFramesSinceReset() const { return taaPass_ ? taaPass_->framesSinceReset() : 0; }
  // The shadow cascades the last buildFrame() rendered (bit i: cascade i); the others were kept.
  [[nodiscard]] std::uint32_t cascadesRendered() const { return passFrame_.cascadesToRender; }
  // Whether screen-space ambient occlusion can run here (R8_UNORM storage images); when not, the setting
  // is ignored (logged once at creation).
  [[nodiscard]] bool ambientOcclusionAvailable() const { return ambientOcclusionPass_.has_value(); }
  // Automatic exposure starts over from its initial state on the next frame (tests; a scene change).
  void resetExposure() { exposurePass_.reset(); }

 private:
  Renderer(gpu::GpuContext& context, const upload::GpuScene& scene, const passes::Environment& environment)
      : context_(context), scene_(scene), environment_(environment) {}
  Status initialize(const RendererOptions& options);
  void updateUniforms(const CameraState& camera, const RenderSettings& settings, std::uint32_t slot, bool cut);
  // Adds the motion vectors (and --view motion's display of them); returns them, or nullopt on failure.
  std::optional<passes::MotionVectorsPass::Targets> addMotionVectors(frame::RenderGraph& graph);
  void collectDraws(const CameraState& camera);

  gpu::GpuContext& context_;
  const upload::GpuScene& scene_;
  const passes::Environment& environment_;
  RendererOptions options_;

  gpu::DescriptorTable frameTable_;        // set 0
  gpu::DescriptorTable environmentTable_;  // set 2
  VkDescriptorSet environmentSet_ = VK_NULL_HANDLE;
  gpu::UniqueSampler shadowSampler_;
  struct FrameSlot {
    gpu::Buffer uniforms;
    gpu::Buffer lights;
    VkDescriptorSet set = VK_NULL_HANDLE;
  };
  std::vector<FrameSlot> slots_;

  RenderTargets targets_;
  passes::ShadowPass shadowPass_;
  passes::ShadowCache shadowCache_;  // invalidated whenever the targets are recreated or draws moved
  std::uint64_t shadowTransformVersion_ = 0;  // the scene's transformVersion() the cached cascades show
  passes::DepthPrepass depthPrepass_;
  passes::GBufferPass gbufferPass_;
  passes::LightingPass lightingPass_;
  passes::SkyboxPass skyboxPass_;
  passes::ForwardBlendPass forwardPass_;
  passes::ForwardMaterialsPass forwardMaterialsPass_;
  passes::SceneCopyPass sceneCopyPass_;        // KHR_materials_transmission: only with a visible transmissive draw
  passes::TransmissionPass transmissionPass_;
  passes::AccumulatePass accumulatePass_;
  passes::BloomPass bloomPass_;
  passes::FxaaPass fxaaPass_;
  std::optional<passes::MotionVectorsPass> motionVectorsPass_;  // with TaaPass: both or neither
  std::optional<passes::TaaPass> taaPass_;
  bool motionRan_ = false;  // the last buildFrame() added the motion vectors
  bool taaRan_ = false;     // the last buildFrame() added the TAA resolve
  std::uint64_t motionTransformVersion_ = 0;  // the scene's transformVersion() the last motion vectors saw
  // The previous frame's camera (cut detection) and unjittered view-projection (camera motion).
  CameraState previousCamera_;
  glm::mat4 previousUnjitteredViewProjection_{1.0f};
  bool previousCameraValid_ = false;
  std::optional<passes::SkinningPass> skinningPass_;  // only for a scene with skinned or morphed instances
  std::optional<passes::AmbientOcclusionPass> ambientOcclusionPass_;
  passes::ExposurePass exposurePass_;
  bool ambientOcclusionRan_ = false;  // the last buildFrame() added the ambient occlusion passes
  bool ambientOcclusionDefined_ = false;  // the target has been written (cleared or computed) since creation
  bool exposureRan_ = false;          // the last buildFrame() imported the exposure state
  passes::TonemapPass tonemapPass_;
  std::optional<passes::VisibilityPass> visibilityPass_;
  GBufferPath gbufferPath_ = GBufferPath::Raster;

  std::vector<shared::LightData> lights_;  // scene lights + extra lights
  std::vector<shared::LightData> sceneLights_;
  // Valid from buildFrame() until the graph has executed (the passes' record functions refer to them).
  shared::FrameUniforms uniforms_{};
  passes::FrameTargets frameTargets_;
  passes::PassFrame passFrame_;
};

}  // namespace salamander::renderer
