// Shading of one surface point: the shadowed sun, punctual lights and image-based lighting (diffuse
// irradiance + split-sum specular with multi-scatter energy compensation), occlusion and emission.
// Used by the fragment and compute lighting paths and by the forward (blend) pass, so all three agree.
// Needs frame.glsl (set 0) and declares set 2, the lighting environment.
#ifndef SALAMANDER_LIGHTING_GLSL
#define SALAMANDER_LIGHTING_GLSL

#include "lib/brdf.glsl"
#include "lib/frame.glsl"

layout(set = 2, binding = 0) uniform sampler2DArrayShadow shadowMap;
layout(set = 2, binding = 1) uniform samplerCube irradianceMap;
layout(set = 2, binding = 2) uniform samplerCube prefilteredMap;
layout(set = 2, binding = 3) uniform sampler2D brdfLut;
layout(set = 2, binding = 4) uniform samplerCube environmentMap;

struct Surface {
  vec3 position;
  vec3 normal;   // unit, facing the viewer's side for double-sided geometry
  vec3 baseColor;
  float metallic;
  float roughness;
  float occlusion;
  vec3 emissive;
};

// Environment maps are stored for the Sample Viewer's default rotation; frame.environment.z rotates the
// lookup about +Y (radians, positive = counter-clockwise seen from above).
vec3 environmentDirection(vec3 direction) {
  float s = sin(frame.environment.z);
  float c = cos(frame.environment.z);
  return vec3(c * direction.x + s * direction.z, direction.y, -s * direction.x + c * direction.z);
}

uint cascadeFor(float viewDistance) {
  for (uint cascade = 0u; cascade < kCascadeCount - 1u; ++cascade) {
    if (viewDistance < frame.cascadeSplits[cascade]) return cascade;
  }
  return kCascadeCount - 1u;
}

// World units per shadow texel of `cascade`. Its view-projection is orthographic (a rotation, then a scale
// of 1 / radius in x), so the length of its first row is NDC units per world unit, and a texel is
// 2 / resolution NDC units. Exact per cascade: cascades do not grow by a fixed factor (the last one is
// often ~2x larger than 2^cascade times the first).
float cascadeTexelWorldSize(uint cascade) {
  mat4 m = frame.cascadeViewProjection[cascade];
  return 2.0 * frame.shadowParameters.x / length(vec3(m[0][0], m[1][0], m[2][0]));
}

// Fraction of sunlight reaching `position` (1 = lit), PCF over a 4x4 grid of bilinear comparisons.
float sunVisibility(vec3 position, vec3 normal) {
  if ((frame.flags & kFlagShadows) == 0u) return 1.0;
  float viewDistance = -(frame.view * vec4(position, 1.0)).z;
  uint cascade = cascadeFor(viewDistance);
  // Normal offset against acne, in texels of this cascade. PCF compares this point's depth with the
  // receiver's own depth up to 2.5 texels away, where a surface at angle t to the light is nearer to it by
  // 2.5 * cot(t) texels; the rasterizer's slope-scaled bias covers about 1.5 * cot(t) (less when the slope
  // runs diagonally in the map), and lifting the point by d texels along the normal brings it d / sin(t)
  // nearer. So d >= (2.5 - 1.5) * cos(t) is needed, more on diagonals: 1 + 1.5 * sin(angle between n and
  // l) keeps a margin at every angle and stays one texel (no peter-panning) under a light straight above.
  float NdotL = clamp(dot(normal, frame.sunDirection.xyz), 0.0, 1.0);
  float offsetTexels = 1.0 + 1.5 * sqrt(1.0 - NdotL * NdotL);
  vec3 offsetPosition = position + normal * cascadeTexelWorldSize(cascade) * offsetTexels;
  vec4 shadowClip = frame.cascadeViewProjection[cascade] * vec4(offsetPosition, 1.0);
  vec3 shadowCoord = shadowClip.xyz / shadowClip.w;
  vec2 uv = shadowCoord.xy * 0.5 + 0.5;
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))) || shadowCoord.z > 1.0) return 1.0;
  float texel = frame.shadowParameters.x;
  float lit = 0.0;
  for (int y = -1; y <= 2; ++y) {
    for (int x = -1; x <= 2; ++x) {
      vec2 offset = (vec2(x, y) - 0.5) * texel;
      lit += texture(shadowMap, vec4(uv + offset, float(cascade), shadowCoord.z));
    }
  }
  return lit / 16.0;
}

// KHR_lights_punctual range window and inverse-square falloff.
float distanceAttenuation(float distanceSquared, float range) {
  float attenuation = 1.0 / max(distanceSquared, 1e-4);
  if (range > 0.0) {
    float ratio = distanceSquared / (range * range);
    float window = clamp(1.0 - ratio * ratio, 0.0, 1.0);
    attenuation *= window * window;
  }
  return attenuation;
}

vec3 punctualLight(LightData light, Surface surface, vec3 v) {
  vec3 toLight = light.position - surface.position;
  float distanceSquared = dot(toLight, toLight);
  if (light.range > 0.0 && distanceSquared >= light.range * light.range) return vec3(0.0);
  vec3 l = toLight * inversesqrt(max(distanceSquared, 1e-8));
  float attenuation = distanceAttenuation(distanceSquared, light.range);
  if (light.type == kLightSpot) {
    float cd = dot(light.direction, -l);
    float spot = clamp(cd * light.spotScale + light.spotOffset, 0.0, 1.0);
    attenuation *= spot * spot;
  }
  return evaluateBrdf(surface.normal, v, l, surface.baseColor, surface.metallic, surface.roughness,
                      light.color * attenuation);
}

vec3 sunLight(Surface surface, vec3 v) {
  if ((frame.flags & kFlagSun) == 0u) return vec3(0.0);
  vec3 l = frame.sunDirection.xyz;
  float visibility = sunVisibility(surface.position, surface.normal);
  return evaluateBrdf(surface.normal, v, l, surface.baseColor, surface.metallic, surface.roughness,
                      frame.sunColor.rgb * frame.sunDirection.w * visibility);
}

// The split-sum specular weight F0 * A + B (Karis 2013) with the roughness-dependent Fresnel of Fdez-Aguera
// (2019), plus with multi-scatter on his multiple-scattering term FmsEms, which restores the energy that
// single-scattering GGX loses on rough surfaces. The Khronos Sample Viewer's getIBLGGXFresnel.
vec3 iblSpecularWeight(vec3 f0, float NdotV, float roughness, vec2 fab) {
  vec3 Fr = max(vec3(1.0 - roughness), f0) - f0;
  vec3 kS = f0 + Fr * pow(1.0 - NdotV, 5.0);
  vec3 FssEss = kS * fab.x + fab.y;
  if ((frame.flags & kFlagMultiScatter) == 0u) return FssEss;
  float Ems = 1.0 - (fab.x + fab.y);
  vec3 Favg = f0 + (1.0 - f0) / 21.0;
  return FssEss + Ems * FssEss * Favg / (1.0 - Favg * Ems);
}

// Image-based light as the Khronos Sample Viewer composes it (pbr.frag): a dielectric (F0 0.04) whose
// diffuse irradiance * baseColor is covered by its specular in proportion to the specular weight, and a
// metal (F0 = baseColor) that is specular only, mixed linearly by metallic; occlusion scales both.
// Mip m of the prefiltered cube holds roughness m / (mips - 1) (environment.h), so lod = roughness * (mips - 1).
vec3 imageBasedLight(Surface surface, vec3 v) {
  if ((frame.flags & kFlagImageBasedLighting) == 0u) return vec3(0.0);
  vec3 n = surface.normal;
  float NdotV = clamp(dot(n, v), 0.0, 1.0);
  float roughness = clamp(surface.roughness, 0.0, 1.0);
  vec2 fab = texture(brdfLut, vec2(NdotV, roughness)).rg;
  vec3 irradiance = texture(irradianceMap, environmentDirection(n)).rgb;
  float lod = roughness * (frame.environment.y - 1.0);
  vec3 specularLight = textureLod(prefilteredMap, environmentDirection(reflect(-v, n)), lod).rgb;
  vec3 dielectric = mix(irradiance * surface.baseColor, specularLight,
                        iblSpecularWeight(vec3(0.04), NdotV, roughness, fab));
  vec3 metal = specularLight * iblSpecularWeight(surface.baseColor, NdotV, roughness, fab);
  return mix(dielectric, metal, surface.metallic) * frame.environment.x * surface.occlusion;
}

vec3 shadeSurface(Surface surface, vec3 v, uint firstLight, uint lightCount) {
  vec3 color = surface.emissive + sunLight(surface, v) + imageBasedLight(surface, v);
  for (uint index = firstLight; index < firstLight + lightCount; ++index) {
    color += punctualLight(lights[index], surface, v);
  }
  return color;
}

#endif
