// KHR_materials_transmission and _volume as the Khronos Sample Viewer renders them (its ibl.glsl,
// getIBLVolumeRefraction): the view ray refracted into the surface (ior) travels the volume's thickness
// (object space, scaled per axis by the node's matrix, as getVolumeTransmissionRay does) to its exit point;
// that point is projected into the scene copy (passes/scene_copy: the lit frame without the transmissive
// draws) and sampled at a level that grows with the roughness the refraction sees (iorRoughness); the
// sample is attenuated by Beer-Lambert over the path, weighted by 1 - the split-sum specular reflectance
// and tinted by the base colour. Thin-walled surfaces (thickness 0) sample the copy at their own pixel.
// KHR_materials_dispersion splits the ray in three, one ior per colour channel.
// Fragment shaders only; needs lib/layered_material.glsl; declares set 4 (shared/transmission_types.h).
#ifndef SALAMANDER_TRANSMISSION_GLSL
#define SALAMANDER_TRANSMISSION_GLSL

#include "lib/layered_material.glsl"
#include "shared/transmission_types.h"

layout(set = kSceneCopySet, binding = kSceneCopyBinding) uniform sampler2D sceneCopy;

// The world-space refracted ray through the volume, from the entry point to the exit point.
vec3 volumeTransmissionRay(vec3 n, vec3 v, float thickness, float ior, mat4 model) {
  vec3 refracted = refract(-v, normalize(n), 1.0 / ior);
  vec3 modelScale = vec3(length(model[0].xyz), length(model[1].xyz), length(model[2].xyz));
  return normalize(refracted) * thickness * modelScale;
}

// The scene copy at `uv` blurred for `roughness` (perceptual) and `ior`: the blur spans the same fraction
// of the view as in the Sample Viewer's 1024-pixel copy (shared/transmission_types.h).
vec3 sceneCopySample(vec2 uv, float roughness, float ior) {
  float level = log2(frame.viewport.x) - kSampleViewerCopyLevels * (1.0 - iorRoughness(roughness, ior));
  return textureLod(sceneCopy, uv, max(level, 0.0)).rgb;
}

// Fills surface.transmissionRay and surface.transmittedLight (the refracted radiance, weighted as the
// Sample Viewer weights f_specular_transmission) for a surface with transmission; `model`: the draw's
// world matrix.
void applyTransmission(inout LayeredSurface surface, vec3 v, mat4 model) {
  if (surface.transmission <= 0.0) return;
  vec3 n = surface.base.normal;
  vec3 transmitted;
  if (surface.dispersion > 0.0) {
    // KHR_materials_dispersion, as the viewer: red, green and blue refract with the iors ior -+ half the
    // spread (ior - 1) * 0.025 * dispersion around it, each its own ray into the copy, its own channel; the
    // attenuation takes the blue ray's length (the viewer's last).
    float halfSpread = (surface.ior - 1.0) * 0.025 * surface.dispersion;
    vec3 iors = vec3(surface.ior - halfSpread, surface.ior, surface.ior + halfSpread);
    for (int channel = 0; channel < 3; ++channel) {
      surface.transmissionRay = volumeTransmissionRay(n, v, surface.thickness, iors[channel], model);
      vec4 clip = frame.viewProjection * vec4(surface.base.position + surface.transmissionRay, 1.0);
      transmitted[channel] =
          sceneCopySample(clip.xy / clip.w * 0.5 + 0.5, surface.base.roughness, iors[channel])[channel];
    }
  } else {
    surface.transmissionRay = volumeTransmissionRay(n, v, surface.thickness, surface.ior, model);
    vec4 clip = frame.viewProjection * vec4(surface.base.position + surface.transmissionRay, 1.0);
    transmitted = sceneCopySample(clip.xy / clip.w * 0.5 + 0.5, surface.base.roughness, surface.ior);
  }
  transmitted *= volumeAttenuation(surface, length(surface.transmissionRay));
  float NdotV = clamp(dot(n, v), 0.0, 1.0);
  vec2 fab = texture(brdfLut, clamp(vec2(NdotV, surface.base.roughness), 0.0, 1.0)).rg;
  vec3 reflectance = surface.f0Dielectric * fab.x + fab.y;  // F90 = 1, as the viewer's getIBLVolumeRefraction
  surface.transmittedLight = (1.0 - reflectance) * transmitted * surface.base.baseColor;
}

#endif
