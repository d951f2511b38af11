// Reads the G-buffer (set 1) into a Surface, for the fragment and compute lighting paths, and the
// debug-view colours both paths share.
#ifndef SALAMANDER_GBUFFER_READ_GLSL
#define SALAMANDER_GBUFFER_READ_GLSL

#include "lib/lighting.glsl"
#include "lib/packing.glsl"

layout(set = 1, binding = 0) uniform sampler2D gbufferAlbedo;
layout(set = 1, binding = 1) uniform sampler2D gbufferNormal;
layout(set = 1, binding = 2) uniform sampler2D gbufferParameters;
layout(set = 1, binding = 3) uniform sampler2D gbufferEmissive;
layout(set = 1, binding = 4) uniform sampler2D depthTexture;
layout(set = 1, binding = kAmbientOcclusionBinding) uniform sampler2D ambientOcclusionTexture;

// The screen-space ambient occlusion of the pixel readSurface() last read (1 with kFlagAmbientOcclusion off).
float screenSpaceOcclusion = 1.0;

// Returns false for background pixels (depth 0 under reverse Z).
bool readSurface(ivec2 pixel, out Surface surface, out float depth) {
  depth = texelFetch(depthTexture, pixel, 0).r;
  if (depth <= 0.0) return false;
  vec2 uv = (vec2(pixel) + 0.5) * frame.viewport.zw;
  vec4 albedo = texelFetch(gbufferAlbedo, pixel, 0);
  vec2 parameters = texelFetch(gbufferParameters, pixel, 0).rg;
  surface.position = reconstructWorldPosition(uv, depth, frame.inverseViewProjection);
  surface.normal = decodeNormal(texelFetch(gbufferNormal, pixel, 0), (frame.flags & kFlagOctahedralNormals) != 0u);
  surface.baseColor = albedo.rgb;
  // The material's occlusion times the screen-space one (passes/ambient_occlusion): both scale only the
  // indirect light. Off, the factor is exactly 1 and the target is not read.
  if ((frame.flags & kFlagAmbientOcclusion) != 0u) screenSpaceOcclusion = texelFetch(ambientOcclusionTexture, pixel, 0).r;
  surface.occlusion = albedo.a * screenSpaceOcclusion;
  surface.roughness = parameters.r;
  surface.metallic = parameters.g;
  surface.emissive = texelFetch(gbufferEmissive, pixel, 0).rgb;
  return true;
}

vec3 heatMap(float t) {
  t = clamp(t, 0.0, 1.0);
  return clamp(vec3(1.5 - abs(4.0 * t - 3.0), 1.5 - abs(4.0 * t - 2.0), 1.5 - abs(4.0 * t - 1.0)), 0.0, 1.0);
}

// The colour of a debug view for a surface pixel (linear; the tone mapper passes debug views through).
vec3 debugColor(Surface surface, float depth, uint lightCount) {
  switch (frame.debugView) {
    case kViewAlbedo: return surface.baseColor;
    case kViewNormal: return surface.normal * 0.5 + 0.5;
    case kViewRoughness: return vec3(surface.roughness);
    case kViewMetallic: return vec3(surface.metallic);
    case kViewDepth: return vec3(pow(depth, 0.25));
    case kViewPosition: return fract(surface.position);
    case kViewAmbientOcclusion: return vec3(surface.occlusion);
    case kViewScreenSpaceAmbientOcclusion: return vec3(screenSpaceOcclusion);
    case kViewEmissive: return surface.emissive;
    case kViewShadowCascades: {
      const vec3 colors[4] = vec3[4](vec3(1, 0.3, 0.3), vec3(0.3, 1, 0.3), vec3(0.3, 0.3, 1), vec3(1, 1, 0.3));
      float viewDistance = -(frame.view * vec4(surface.position, 1.0)).z;
      return colors[cascadeFor(viewDistance)] * (0.25 + 0.75 * sunVisibility(surface.position, surface.normal));
    }
    case kViewIrradiance: return texture(irradianceMap, environmentDirection(surface.normal)).rgb;
    case kViewMeshlets: return surface.baseColor;  // the G-buffer paths wrote the meshlet's colour there
    case kViewLightCount: return heatMap(float(lightCount) / 64.0);
    // A material without the extension: no coat, no sheen, the core dielectric F0 (KHR_materials_*).
    case kViewClearcoat: return vec3(0.0);
    case kViewClearcoatRoughness: return vec3(0.0);
    case kViewClearcoatNormal: return surface.normal * 0.5 + 0.5;
    case kViewSpecular: return vec3(0.04);
    case kViewSheen: return vec3(0.0);
    case kViewSheenRoughness: return vec3(0.0);
    case kViewTransmission: return vec3(0.0);  // transmissive surfaces are not in the G-buffer (passes/transmission)
    case kViewThickness: return vec3(0.0);
  }
  return vec3(1, 0, 1);
}

#endif
