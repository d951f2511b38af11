#include "renderer/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "core/check.h"
#include "core/log.h"
#include "gpu/upload.h"
#include "passes/shadow/cascades.h"
#include "renderer/culling.h"
#include "shared/bindings.h"

namespace salamander::renderer {

namespace {

shared::LightData toLightData(const scene::Light& light) {
  shared::LightData data{
      .position = light.position,
      .range = light.range,
      .color = light.color * light.intensity,
      .type = light.type == scene::LightType::Spot ? shared::kLightSpot : shared::kLightPoint,
      .direction = glm::normalize(light.direction),
  };
  const float cosOuter = std::cos(light.outerConeAngle);
  const float cosInner = std::cos(light.innerConeAngle);
  data.spotScale = 1.0f / std::max(cosInner - cosOuter, 1e-4f);
  data.spotOffset = -cosOuter * data.spotScale;
  return data;
}

glm::vec3 sunDirection(const SunSettings& sun) {
  const float azimuth = glm::radians(sun.azimuthDegrees);
  const float elevation = glm::radians(sun.elevationDegrees);
  return glm::normalize(glm::vec3(std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
                                  std::cos(elevation) * std::cos(azimuth)));
}

}  // namespace

bool isCameraCut(const CameraState& previous, const CameraState& current, float sceneRadius) {
  const glm::vec3 previousForward = glm::normalize(previous.target - previous.eye);
  const glm::vec3 currentForward = glm::normalize(current.target - current.eye);
  const float turnDegrees = glm::degrees(std::acos(std::clamp(glm::dot(previousForward, currentForward), -1.0f, 1.0f)));
  const float jump = glm::length(current.eye - previous.eye);
  const float zoom = current.yfov > previous.yfov ? current.yfov / previous.yfov : previous.yfov / current.yfov;
  return turnDegrees > kCutTurnDegrees || jump > kCutJumpFraction * std::max(sceneRadius, 1e-3f) || zoom > kCutZoom;
}

Result<std::unique_ptr<Renderer>> Renderer::create(gpu::GpuContext& context, const upload::GpuScene& scene,
                                                   const passes::Environment& environment,
                                                   const RendererOptions& options) {
  std::unique_ptr<Renderer> renderer(new Renderer(context, scene, environment));
  SALAMANDER_TRY(renderer->initialize(options));
  return renderer;
}

Status Renderer::initialize(const RendererOptions& options) {
  options_ = options;
  const VkShaderStageFlags all = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;
  frameTable_ = gpu::DescriptorTable(context_,
                                     {{shared::kFrameUniformsBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, all},
                                      {shared::kLightsBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, all},
                                      {shared::kMaterialsBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, all},
                                      {shared::kVerticesBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},
                                      {shared::kMeshletIdsBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                       VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT}},
                                     options.framesInFlight, "frame");
  const VkShaderStageFlags shading = VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;
  environmentTable_ = gpu::DescriptorTable(context_,
                                           {{shared::kShadowMapBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, shading},
                                            {shared::kIrradianceBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, shading},
                                            {shared::kPrefilteredBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, shading},
                                            {shared::kBrdfLutBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, shading},
                                            {shared::kEnvironmentCubeBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, shading},
                                            {shared::kCharlieCubeBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, shading}},
                                           1, "lighting environment");
  shadowSampler_ = gpu::createSampler(context_, {.addressU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                                 .addressV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                                 .maxLod = 0.0f,
                                                 .compareLessOrEqual = true,
                                                 .name = "shadow comparison sampler"});
  const passes::SharedLayouts layouts{.frame = frameTable_.layout(),
                                      .material = scene_.materialTable.layout(),
                                      .environment = environmentTable_.layout(),
                                      .extensions = scene_.extensionTable.layout()};

  // Lights: the scene's punctual lights (directional ones become the sun, chosen by the caller).
  for (const scene::Light& light : scene_.lights) {
    if (light.type != scene::LightType::Directional) sceneLights_.push_back(toLightData(light));
  }
  lights_ = sceneLights_;

  for (std::uint32_t slot = 0; slot < options.framesInFlight; ++slot) {
    FrameSlot frameSlot;
    auto uniforms = gpu::Buffer::create(context_, {.size = sizeof(shared::FrameUniforms),
                                                   .usage = VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                                   .memory = gpu::MemoryUsage::Upload,
                                                   .category = gpu::MemoryCategory::Uniforms,
                                                   .name = "frame uniforms " + std::to_string(slot)});
    if (!uniforms) return uniforms.error();
    frameSlot.uniforms = std::move(uniforms).value();
    auto lights = gpu::Buffer::create(context_, {.size = sizeof(shared::LightData) * shared::kMaxLights,
                                                 .usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                                 .memory = gpu::MemoryUsage::Upload,
                                                 .category = gpu::MemoryCategory::Uniforms,
                                                 .name = "lights " + std::to_string(slot)});
    if (!lights) return lights.error();
    frameSlot.lights = std::move(lights).value();
    frameSlot.set = frameTable_.allocate({gpu::bufferWrite(shared::kFrameUniformsBinding, frameSlot.uniforms.handle()),
                                          gpu::bufferWrite(shared::kLightsBinding, frameSlot.lights.handle()),
                                          gpu::bufferWrite(shared::kMaterialsBinding, scene_.materials.handle()),
                                          gpu::bufferWrite(shared::kVerticesBinding, scene_.vertices.handle()),
                                          gpu::bufferWrite(shared::kMeshletIdsBinding, scene_.meshletIds.handle())},
                                         "frame set " + std::to_string(slot));
    slots_.push_back(std::move(frameSlot));
  }

  auto shadow = passes::ShadowPass::create(context_, layouts);
  if (!shadow) return shadow.error();
  shadowPass_ = std::move(shadow).value();
  auto depth = passes::DepthPrepass::create(context_, layouts);
  if (!depth) return depth.error();
  depthPrepass_ = std::move(depth).value();
  auto gbuffer = passes::GBufferPass::create(context_, layouts);
  if (!gbuffer) return gbuffer.error();
  gbufferPass_ = std::move(gbuffer).value();
  auto lighting = passes::LightingPass::create(context_, layouts);
  if (!lighting) return lighting.error();
  lightingPass_ = std::move(lighting).value();
  auto skybox = passes::SkyboxPass::create(context_, layouts);
  if (!skybox) return skybox.error();
  skyboxPass_ = std::move(skybox).value();
  auto forward = passes::ForwardBlendPass::create(context_, layouts);
  if (!forward) return forward.error();
  forwardPass_ = std::move(forward).value();
  auto forwardMaterials = passes::ForwardMaterialsPass::create(context_, layouts);
  if (!forwardMaterials) return forwardMaterials.error();
  forwardMaterialsPass_ = std::move(forwardMaterials).value();
  auto sceneCopy = passes::SceneCopyPass::create(context_);
  if (!sceneCopy) return sceneCopy.error();
  sceneCopyPass_ = std::move(sceneCopy).value();
  auto transmission = passes::TransmissionPass::create(context_, layouts);
  if (!transmission) return transmission.error();
  transmissionPass_ = std::move(transmission).value();
  auto exposure = passes::ExposurePass::create(context_);
  if (!exposure) return exposure.error();
  exposurePass_ = std::move(exposure).value();
  if (auto occlusion = passes::AmbientOcclusionPass::create(context_, layouts); !occlusion) {
    log::info("ambient occlusion unavailable ({}); --ao is ignored", occlusion.error().message);
  } else {
    ambientOcclusionPass_ = std::move(occlusion).value();
  }
  auto tonemap = passes::TonemapPass::create(context_, layouts, options.outputFormat, options.framesInFlight,
                                             exposurePass_.stateBuffer());
  if (!tonemap) return tonemap.error();
  tonemapPass_ = std::move(tonemap).value();
  auto skinning = passes::SkinningPass::create(context_, scene_, options.framesInFlight);
  if (!skinning) return skinning.error();
  skinningPass_ = std::move(skinning).value();
  auto bloom = passes::BloomPass::create(context_);
  if (!bloom) return bloom.error();
  bloomPass_ = std::move(bloom).value();
  auto accumulate = passes::AccumulatePass::create(context_);
  if (!accumulate) return accumulate.error();
  accumulatePass_ = std::move(accumulate).value();
  auto fxaa = passes::FxaaPass::create(context_, layouts, exposurePass_.stateBuffer());
  if (!fxaa) return fxaa.error();
  fxaaPass_ = std::move(fxaa).value();
  if (auto motion = passes::MotionVectorsPass::create(context_, layouts, scene_); !motion) {
    log::info("temporal anti-aliasing unavailable ({}); --aa taa renders without anti-aliasing", motion.error().message);
  } else {
    auto taa = passes::TaaPass::create(context_, layouts);
    if (!taa) return taa.error();
    motionVectorsPass_ = std::move(motion).value();
    taaPass_ = std::move(taa).value();
  }
  if (!context_.capabilities().visibilityBuffer) {
    log::info("visibility path unavailable: the device lacks geometryShader, storage image extended formats or "
              "storage support for a G-buffer format; the G-buffer is rasterized");
  } else if (auto visibility = passes::VisibilityPass::create(context_, layouts, scene_, options.framesInFlight);
             !visibility) {
    log::warn("visibility path unavailable ({}); the G-buffer is rasterized", visibility.error().message);
  } else {
    visibilityPass_ = std::move(visibility).value();
  }
  return resize(options.extent);
}

Status Renderer::resize(VkExtent2D extent) {
  auto targets = RenderTargets::create(context_, extent, options_.shadowResolution, visibilityPass_.has_value(),
                                       ambientOcclusionPass_.has_value());
  if (!targets) return targets.error();
  targets_ = std::move(targets).value();
  shadowCache_.invalidate();
  bloomPass_.releaseLevels();  // reallocated for the new extent by the next frame with bloom on
  sceneCopyPass_.releaseImage();  // likewise by the next frame with a transmissive draw
  accumulatePass_.release();   // likewise by the next accumulating frame (which must restart at frame 0)
  fxaaPass_.release();
  // History and motion targets are reallocated for the new extent by the next frame that uses them, which
  // starts without history.
  if (motionVectorsPass_) motionVectorsPass_->release();
  if (taaPass_) taaPass_->release();
  previousCameraValid_ = false;
  exposurePass_.forgetTargets();  // its set names the hdr target
  ambientOcclusionDefined_ = false;
  // Descriptor sets that name the targets are rewritten; the caller guarantees no frame is in flight.
  frame::RenderGraph scratch;
  targets_.importInto(scratch, frameTargets_);
  lightingPass_.bindTargets(frameTargets_);
  tonemapPass_.bindTargets(frameTargets_);
  if (visibilityPass_) SALAMANDER_TRY(visibilityPass_->bindTargets(frameTargets_));
  if (ambientOcclusionPass_) SALAMANDER_TRY(ambientOcclusionPass_->bindTargets(frameTargets_));
  const std::vector<gpu::DescriptorWrite> environmentWrites = {
      gpu::imageWrite(shared::kShadowMapBinding, targets_.shadowMap().view(), shadowSampler_.get(),
                      VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL),
      gpu::imageWrite(shared::kIrradianceBinding, environment_.irradianceCube.view(), environment_.cubeSampler.get(),
                      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL),
      gpu::imageWrite(shared::kPrefilteredBinding, environment_.prefilteredCube.view(), environment_.cubeSampler.get(),
                      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL),
      gpu::imageWrite(shared::kBrdfLutBinding, environment_.brdfLut.view(), environment_.lutSampler.get(),
                      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL),
      gpu::imageWrite(shared::kEnvironmentCubeBinding, environment_.environmentCube.view(), environment_.cubeSampler.get(),
                      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL),
      gpu::imageWrite(shared::kCharlieCubeBinding, environment_.charlieCube.view(), environment_.cubeSampler.get(),
                      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL),
  };
  if (environmentSet_ == VK_NULL_HANDLE) {
    environmentSet_ = environmentTable_.allocate(environmentWrites, "lighting environment set");
  } else {
    environmentTable_.update(environmentSet_, environmentWrites);
  }
  return success();
}

void Renderer::setExtraLights(std::uint32_t count, std::uint32_t seed) {
  lights_ = sceneLights_;
  if (count == 0) return;
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const scene::Bounds bounds = scene_.bounds.valid() ? scene_.bounds : scene::Bounds{glm::vec3(-5.0f), glm::vec3(5.0f)};
  const glm::vec3 size = bounds.maximum - bounds.minimum;
  const float extent = std::max({size.x, size.z, 1.0f});
  // Each light reaches ~1/4 of the scene; intensity keeps the lit floor at a similar brightness as N grows.
  const float range = extent * 0.25f * std::sqrt(64.0f / static_cast<float>(std::max(count, 64u)));
  const float intensity = range * range * 0.5f;
  for (std::uint32_t index = 0; index < count && lights_.size() < shared::kMaxLights; ++index) {
    const glm::vec3 position = bounds.minimum + glm::vec3(unit(random), 0.05f + 0.5f * unit(random), unit(random)) * size;
    const float hue = unit(random) * 6.0f;
    const glm::vec3 color = glm::clamp(glm::vec3(std::abs(hue - 3.0f) - 1.0f, 2.0f - std::abs(hue - 2.0f),
                                                 2.0f - std::abs(hue - 4.0f)),
                                       0.0f, 1.0f);
    lights_.push_back({.position = position, .range = range, .color = color * intensity, .type = shared::kLightPoint,
                       .direction = {0, -1, 0}, .spotScale = 1.0f, .spotOffset = 0.0f});
  }
}

void Renderer::updateUniforms(const CameraState& camera, const RenderSettings& settings, std::uint32_t slot,
                              bool cut) {
  const VkExtent2D extent = targets_.extent();
  const float aspect = static_cast<float>(extent.width) / static_cast<float>(extent.height);
  shared::FrameUniforms& u = uniforms_;
  u.view = camera.view();
  const glm::mat4 unjittered = camera.projection(aspect);
  u.unjitteredViewProjection = unjittered * u.view;
  u.previousUnjitteredViewProjection = cut ? u.unjitteredViewProjection : previousUnjitteredViewProjection_;
  previousUnjitteredViewProjection_ = u.unjitteredViewProjection;
  const glm::vec2 jitterNdc = 2.0f * settings.jitterPixels / glm::vec2(static_cast<float>(extent.width), static_cast<float>(extent.height));
  u.jitter = glm::vec4(settings.jitterPixels, jitterNdc);
  u.projection = settings.jitterPixels == glm::vec2(0.0f) ? unjittered : jitteredProjection(unjittered, jitterNdc);
  u.viewProjection = u.projection * u.view;
  u.inverseViewProjection = glm::inverse(u.viewProjection);

  const glm::vec3 towardsSun = sunDirection(settings.sun);
  const float sceneRadius = scene_.bounds.valid() ? scene_.bounds.radius() : 10.0f;
  const float shadowDistance =
      settings.shadowDistance > 0.0f ? settings.shadowDistance
                                     : std::min(camera.zfar > 0.0f ? camera.zfar : 1e30f,
                                                glm::length(camera.eye - scene_.bounds.center()) + sceneRadius);
  const passes::Cascades cascades = passes::fitCascades({.view = u.view,
                                                         .yfov = camera.yfov,
                                                         .aspect = aspect,
                                                         .znear = camera.znear,
                                                         .shadowDistance = std::max(shadowDistance, camera.znear * 4.0f),
                                                         .towardsSun = towardsSun,
                                                         .sceneBounds = scene_.bounds,
                                                         .resolution = options_.shadowResolution,
                                                         .cacheSnapTexels = settings.shadowCache ? 64u : 0u});
  for (std::uint32_t cascade = 0; cascade < shared::kCascadeCount; ++cascade) {
    u.cascadeViewProjection[cascade] = cascades.viewProjection[cascade];
    u.cascadeSplits[static_cast<int>(cascade)] = cascades.splitDistance[cascade];
  }
  u.cameraPosition = glm::vec4(camera.eye, 1.0f);
  u.sunDirection = glm::vec4(towardsSun, settings.sun.illuminanceLux);
  // w: cascade 0's texel size, informational only; the shader derives each cascade's exact texel size from
  // its matrix (lighting.glsl cascadeTexelWorldSize): cascades do not grow by a fixed 2x.
  u.sunColor = glm::vec4(settings.sun.color, cascades.texelWorldSize[0]);
  u.viewport = glm::vec4(static_cast<float>(extent.width), static_cast<float>(extent.height),
                         1.0f / static_cast<float>(extent.width), 1.0f / static_cast<float>(extent.height));
  u.environment = glm::vec4(settings.iblIntensity, static_cast<float>(environment_.prefilteredMips),
                            glm::radians(settings.environmentRotationDegrees - 90.0f), std::exp2(settings.exposureEv));
  u.shadowParameters = glm::vec4(1.0f / static_cast<float>(options_.shadowResolution), 1.5f, camera.znear, camera.zfar);
  u.lightCount = static_cast<std::uint32_t>(lights_.size());
  u.debugView = settings.debugView;
  u.tonemapper = settings.tonemapper;
  u.flags = (settings.shadows && settings.sun.enabled ? shared::kFlagShadows : 0u) |
            (settings.imageBasedLighting ? shared::kFlagImageBasedLighting : 0u) |
            (settings.multiScatter ? shared::kFlagMultiScatter : 0u) | (settings.sun.enabled ? shared::kFlagSun : 0u) |
            (settings.gammaOutput ? shared::kFlagGammaOutput : 0u) |
            (settings.sampleViewerBackground ? shared::kFlagSampleViewerBackground : 0u) |
            (settings.octahedralNormals ? shared::kFlagOctahedralNormals : 0u) |
            (settings.ambientOcclusion && ambientOcclusionPass_ ? shared::kFlagAmbientOcclusion : 0u) |
            (settings.autoExposure ? shared::kFlagAutoExposure : 0u) |
            (settings.background ? 0u : shared::kFlagBlackBackground);

  FrameSlot& frameSlot = slots_[slot];
  std::memcpy(frameSlot.uniforms.mapped(), &u, sizeof(u));
  frameSlot.uniforms.flush();
  if (!lights_.empty()) {
    std::memcpy(frameSlot.lights.mapped(), lights_.data(), lights_.size() * sizeof(shared::LightData));
    frameSlot.lights.flush();
  }
}

void Renderer::collectDraws(const CameraState& camera) {
  passFrame_.opaqueDraws.clear();
  passFrame_.blendDraws.clear();
  passFrame_.extensionDraws.clear();
  passFrame_.transmissionDraws.clear();
  const Frustum frustum = frustumFrom(uniforms_.unjitteredViewProjection, camera.zfar <= 0.0f);
  auto distanceSquared = [&](const upload::GpuDraw* draw) {
    const glm::vec3 offset = draw->worldBounds.center() - camera.eye;
    return glm::dot(offset, offset);
  };
  for (const upload::GpuDraw& draw : scene_.opaqueDraws) {
    if (intersects(frustum, draw.worldBounds)) passFrame_.opaqueDraws.push_back(&draw);
  }
  for (const upload::GpuDraw& draw : scene_.blendDraws) {
    if (intersects(frustum, draw.worldBounds)) passFrame_.blendDraws.push_back(&draw);
  }
  for (const upload::GpuDraw& draw : scene_.transmissionDraws) {
    if (intersects(frustum, draw.worldBounds)) passFrame_.transmissionDraws.push_back(&draw);
  }
  std::sort(passFrame_.transmissionDraws.begin(), passFrame_.transmissionDraws.end(),
            [&](auto a, auto b) { return distanceSquared(a) < distanceSquared(b); });
  // Opaque front to back (early depth rejection); blended back to front (correct "over" compositing).
  std::sort(passFrame_.opaqueDraws.begin(), passFrame_.opaqueDraws.end(),
            [&](auto a, auto b) { return distanceSquared(a) < distanceSquared(b); });
  std::sort(passFrame_.blendDraws.begin(), passFrame_.blendDraws.end(),
            [&](auto a, auto b) { return distanceSquared(a) > distanceSquared(b); });
  for (const upload::GpuDraw* draw : passFrame_.opaqueDraws) {
    if (draw->shadingExtensions) passFrame_.extensionDraws.push_back(draw);
  }
  passFrame_.cascadeDraws.assign(shared::kCascadeCount, {});
  for (std::uint32_t cascade = 0; cascade < shared::kCascadeCount; ++cascade) {
    // The cascade box spans the whole scene along the light, so casters outside the view still cast.
    const Frustum box = frustumFrom(uniforms_.cascadeViewProjection[cascade], false);
    for (const upload::GpuDraw& draw : scene_.opaqueDraws) {
      if (intersects(box, draw.worldBounds)) passFrame_.cascadeDraws[cascade].push_back(&draw);
    }
  }
}

void Renderer::buildFrame(frame::RenderGraph& graph, const passes::TargetImage& output, const CameraState& camera,
                          const RenderSettings& settings, std::uint32_t slot) {
  SALAMANDER_CHECK(slot < slots_.size(), "frame slot out of range");
  // Temporal anti-aliasing on the final view: the renderer jitters the projection by its own Halton(2,3)
  // sequence, restarted with every new history. A cut (the first frame, a resize, a large camera jump,
  // resetMotionHistory(), or TAA not running the frame before) drops the history and the camera motion.
  // Supersampling (accumulationFrame >= 0) jitters by its own schedule: no TAA on its frames.
  const bool taa = settings.antiAliasing == AntiAliasing::Taa && settings.debugView == shared::kViewFinal &&
                   settings.accumulationFrame < 0 && taaPass_;
  const bool motion = (taa || settings.debugView == shared::kViewMotion) && motionVectorsPass_;
  const float sceneRadius = scene_.bounds.valid() ? scene_.bounds.radius() : 10.0f;
  const bool cut = !previousCameraValid_ || isCameraCut(previousCamera_, camera, sceneRadius);
  if (taa && (cut || !taaRan_)) taaPass_->resetHistory();
  if (motion && (cut || !motionRan_)) motionVectorsPass_->forgetHistory();
  previousCamera_ = camera;
  previousCameraValid_ = true;
  RenderSettings frameSettings = settings;
  if (taa) frameSettings.jitterPixels = haltonJitter(taaPass_->framesSinceReset() % kTaaPhases);
  updateUniforms(camera, frameSettings, slot, cut);
  collectDraws(camera);
  passFrame_.scene = &scene_;
  passFrame_.slot = slot;
  passFrame_.frameSet = slots_[slot].set;
  passFrame_.environmentSet = environmentSet_;
  passFrame_.uniforms = &uniforms_;
  // Shadows off: the layers are only cleared (the lighting still binds the map). The all-zero matrix, which
  // no cascade fit produces, stands for a cleared layer in the cache, so with the cache on the layers are
  // cleared once and kept while shadows stay off (clearing the four 2048-px layers every frame cost
  // 1.2 ms at 4K on the H100, docs/PERF.md run 7), and turning shadows on again renders every cascade.
  const bool shadows = (uniforms_.flags & shared::kFlagShadows) != 0;
  std::array<glm::mat4, shared::kCascadeCount> cascadeMatrices;
  for (std::uint32_t cascade = 0; cascade < shared::kCascadeCount; ++cascade) {
    cascadeMatrices[cascade] = shadows ? uniforms_.cascadeViewProjection[cascade] : glm::mat4(0.0f);
  }
  // An animation moved draws since the last frame: every cached cascade may show them at their old place.
  if (scene_.transformVersion() != shadowTransformVersion_) {
    shadowTransformVersion_ = scene_.transformVersion();
    shadowCache_.invalidate();
  }
  const bool keepShadowMap = settings.shadowCache && shadowCache_.holdsContents();
  passFrame_.cascadesToRender = shadowCache_.cascadesToRender(cascadeMatrices, settings.shadowCache);
  targets_.importInto(graph, frameTargets_, keepShadowMap);
  frameTargets_.output = output;

  // Skinning and morph targets first: every pass below that reads vertices declares reading its output.
  passFrame_.vertices = {};
  passFrame_.previousPositions = {};
  if (skinningPass_) {
    const passes::SkinningPass::Handles posed = skinningPass_->addTo(graph, slot);
    passFrame_.vertices = posed.vertices;
    passFrame_.previousPositions = posed.previousPositions;
  }
  shadowPass_.addTo(graph, frameTargets_, passFrame_, shadows);
  gbufferPath_ = settings.gbuffer == GBufferPath::Visibility && visibilityPass_ ? GBufferPath::Visibility : GBufferPath::Raster;
  if (gbufferPath_ == GBufferPath::Visibility) {
    visibilityPass_->addTo(graph, frameTargets_, passFrame_);
  } else {
    depthPrepass_.addTo(graph, frameTargets_, passFrame_);
    gbufferPass_.addTo(graph, frameTargets_, passFrame_);
  }
  // Motion vectors from the depth either G-buffer path wrote (and the moved draws).
  std::optional<passes::MotionVectorsPass::Targets> motionTargets;
  motionRan_ = false;
  if (motion) motionTargets = addMotionVectors(graph);
  // Ambient occlusion from the depth and normals either G-buffer path wrote; read by the lighting.
  ambientOcclusionRan_ = (uniforms_.flags & shared::kFlagAmbientOcclusion) != 0;
  if (ambientOcclusionRan_) {
    ambientOcclusionPass_->addTo(graph, frameTargets_, passFrame_,
                                 {.radius = settings.ambientOcclusionRadius, .strength = settings.ambientOcclusionStrength});
  } else if (!ambientOcclusionDefined_) {
    // The lighting samples the target (unread with AO off): give it a layout and contents once.
    const passes::TargetImage& target = frameTargets_.ambientOcclusion;
    graph.addPass("ambient occlusion clear", {{target.handle, frame::Use::TransferDestination}}, {},
                  [image = target.image](VkCommandBuffer commandBuffer) {
                    const VkClearColorValue one{.float32 = {1.0f, 1.0f, 1.0f, 1.0f}};
                    const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
                    vkCmdClearColorImage(commandBuffer, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &one, 1, &range);
                  });
  }
  ambientOcclusionDefined_ = true;
  lightingPass_.addTo(graph, frameTargets_, passFrame_,
                      settings.lighting == LightingPath::Compute ? passes::LightingPass::Path::Compute
                                                                 : passes::LightingPass::Path::Fragment);
  // Compute lighting writes the background itself (lib/background.glsl): 0.62 ms less at 4K where the sky
  // fills the view (the default scene, docs/PERF.md run 7).
  if (settings.lighting != LightingPath::Compute) skyboxPass_.addTo(graph, frameTargets_, passFrame_);
  forwardMaterialsPass_.addTo(graph, frameTargets_, passFrame_);
  // KHR_materials_transmission: the lit opaque frame is copied with its mips, then the transmissive draws
  // (absent until now) sample it; a frame without a visible transmissive draw records neither.
  if (!passFrame_.transmissionDraws.empty()) {
    auto copy = sceneCopyPass_.addTo(graph, frameTargets_.hdr, frameTargets_.extent);
    if (copy) {
      transmissionPass_.addTo(graph, frameTargets_, passFrame_, *copy);
    } else {
      log::warn("transmissive draws skipped: {}", copy.error().message);
    }
  }
  forwardPass_.addTo(graph, frameTargets_, passFrame_);
  // Supersampling: the mean of the jittered frames so far replaces the HDR image, before bloom.
  if (settings.accumulationFrame >= 0) {
    if (Status accumulated = accumulatePass_.addTo(graph, frameTargets_.hdr, frameTargets_.extent,
                                                   static_cast<std::uint32_t>(settings.accumulationFrame));
        !accumulated) {
      log::warn("accumulation skipped: {}", accumulated.error().message);
    }
  }
  if (motionTargets && settings.debugView == shared::kViewMotion) {
    motionVectorsPass_->addView(graph, frameTargets_, passFrame_);
  }
  // Bloom on the final HDR image only (debug views show their buffers untouched); nothing at strength 0.
  const float bloomStrength = settings.debugView == shared::kViewFinal ? settings.bloomStrength : 0.0f;
  if (Status bloom = bloomPass_.addTo(graph, frameTargets_.hdr, frameTargets_.extent, bloomStrength); !bloom) {
    log::warn("bloom skipped: {}", bloom.error().message);
  }
  // Automatic exposure measures the image the tone map reads (debug views have no exposure).
  frame::BufferHandle exposureState;
  exposureRan_ = settings.autoExposure && settings.debugView == shared::kViewFinal;
  if (exposureRan_) {
    exposureState = exposurePass_.importState(graph);
    exposurePass_.addTo(graph, frameTargets_.hdr, frameTargets_.extent,
                        {.frameSeconds = settings.exposureFrameSeconds,
                         .timeConstantSeconds = settings.exposureTimeConstantSeconds,
                         .compensationEv = settings.exposureEv});
  }
  // Tone mapping follows the lighting path: compute with compute lighting (where the output allows it).
  // FXAA on the final image only, after bloom; the tone map reads its output instead of the HDR image.
  passes::TargetImage tonemapInput = frameTargets_.hdr;
  if (settings.antiAliasing == AntiAliasing::Fxaa && settings.debugView == shared::kViewFinal) {
    auto antialiased = fxaaPass_.addTo(graph, frameTargets_.hdr, frameTargets_.extent, passFrame_, exposureState);
    if (antialiased) {
      tonemapInput = *antialiased;
    } else {
      log::warn("fxaa skipped: {}", antialiased.error().message);
    }
  }
  // TAA (the final view only, so never with FXAA): after bloom and exposure, like FXAA, so that the
  // history is exactly the tone map's input and needs no copy; bloom is smooth, so resolving after it
  // changes nothing the resolve could fix.
  taaRan_ = false;
  if (taa && motionTargets) {
    auto resolved = taaPass_->addTo(graph, frameTargets_, *motionTargets, passFrame_);
    if (resolved) {
      tonemapInput = *resolved;
      taaRan_ = true;
    } else {
      log::warn("taa skipped: {}", resolved.error().message);
    }
  }
  tonemapPass_.addTo(graph, frameTargets_, passFrame_, settings.lighting == LightingPath::Compute, tonemapInput,
                     exposureState);
}

void Renderer::finishFrame(const frame::RenderGraph& graph) {
  targets_.rememberStates(graph, frameTargets_);
  bloomPass_.finishFrame(graph);
  sceneCopyPass_.finishFrame(graph);
  accumulatePass_.finishFrame(graph);
  fxaaPass_.finishFrame(graph);
  if (motionVectorsPass_) motionVectorsPass_->finishFrame(graph);
  if (taaPass_) taaPass_->finishFrame(graph);
  if (skinningPass_) skinningPass_->finishFrame(graph);
  if (ambientOcclusionRan_) ambientOcclusionPass_->finishFrame(graph);
  if (exposureRan_) exposurePass_.finishFrame(graph);
  if (gbufferPath_ == GBufferPath::Visibility) visibilityPass_->finishFrame(graph);
}

std::optional<passes::MotionVectorsPass::Targets> Renderer::addMotionVectors(frame::RenderGraph& graph) {
  // The draws that moved themselves: a new world matrix since the last motion vectors (previousWorld is
  // the world updateTransforms() replaced, so it only counts when the transforms changed), or posed vertices.
  const bool transformsChanged = scene_.transformVersion() != motionTransformVersion_;
  motionTransformVersion_ = scene_.transformVersion();
  const upload::GpuDeformation& deformation = scene_.deformation;
  std::vector<const upload::GpuDraw*> moved;
  for (const upload::GpuDraw* draw : passFrame_.opaqueDraws) {
    const bool deformed = !deformation.empty() && draw->vertexOffset >= 0 &&
                          static_cast<std::uint32_t>(draw->vertexOffset) >= deformation.firstPosedVertex;
    if (deformed || (transformsChanged && draw->previousWorld != draw->world)) moved.push_back(draw);
  }
  auto targets = motionVectorsPass_->addTo(graph, frameTargets_, passFrame_, moved);
  if (!targets) {
    log::warn("motion vectors skipped: {}", targets.error().message);
    return std::nullopt;
  }
  motionRan_ = true;
  return *targets;
}

VkDeviceSize Renderer::renderTargetBytes() const {
  return targets_.bytes() + bloomPass_.bytes() + sceneCopyPass_.bytes() + accumulatePass_.bytes() + fxaaPass_.bytes() +
         (motionVectorsPass_ ? motionVectorsPass_->bytes() : 0) + (taaPass_ ? taaPass_->bytes() : 0) +
         (visibilityPass_ ? visibilityPass_->bufferBytes() : 0) +
         (ambientOcclusionPass_ ? ambientOcclusionPass_->bytes() : 0);
}

}  // namespace salamander::renderer
