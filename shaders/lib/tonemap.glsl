// Tone mapping operators. Inputs are linear scene-referred colour (already multiplied by exposure).
#ifndef SALAMANDER_TONEMAP_GLSL
#define SALAMANDER_TONEMAP_GLSL

#include "shared/frame_types.h"

// ACES filmic, Stephen Hill's fit (RRT + ODT, sRGB primaries).
vec3 tonemapAces(vec3 color) {
  const mat3 inputMatrix = mat3(0.59719, 0.07600, 0.02840, 0.35458, 0.90834, 0.13383, 0.04823, 0.01566, 0.83777);
  const mat3 outputMatrix = mat3(1.60475, -0.10208, -0.00327, -0.53108, 1.10813, -0.07276, -0.07367, -0.00605, 1.07602);
  color = inputMatrix * color;
  vec3 a = color * (color + 0.0245786) - 0.000090537;
  vec3 b = color * (0.983729 * color + 0.4329510) + 0.238081;
  return clamp(outputMatrix * (a / b), 0.0, 1.0);
}

// Khronos PBR Neutral (2024 specification).
vec3 tonemapKhronosPbrNeutral(vec3 color) {
  const float startCompression = 0.8 - 0.04;
  const float desaturation = 0.15;
  float x = min(color.r, min(color.g, color.b));
  float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
  color -= offset;
  float peak = max(color.r, max(color.g, color.b));
  if (peak < startCompression) return color;
  const float d = 1.0 - startCompression;
  float newPeak = 1.0 - d * d / (peak + d - startCompression);
  color *= newPeak / peak;
  float g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
  return mix(color, vec3(newPeak), g);
}

// AgX (Troy Sobotka), with the common polynomial fit of its base contrast curve.
vec3 agxContrast(vec3 x) {
  vec3 x2 = x * x;
  vec3 x4 = x2 * x2;
  return 15.5 * x4 * x2 - 40.14 * x4 * x + 31.96 * x4 - 6.868 * x2 * x + 0.4298 * x2 + 0.1191 * x - 0.00232;
}
vec3 tonemapAgx(vec3 color) {
  const mat3 inset = mat3(0.842479062253094, 0.0423282422610123, 0.0423756549057051, 0.0784335999999992,
                          0.878468636469772, 0.0784336, 0.0792237451477643, 0.0791661274605434, 0.879142973793104);
  const mat3 outset = mat3(1.19687900512017, -0.0528968517574562, -0.0529716355144438, -0.0980208811401368,
                           1.15190312990417, -0.0980434501171241, -0.0990297440797205, -0.0989611768448433,
                           1.15107367264116);
  const float minEv = -12.47393;
  const float maxEv = 4.026069;
  color = inset * max(color, vec3(1e-10));
  color = clamp((log2(color) - minEv) / (maxEv - minEv), 0.0, 1.0);
  color = agxContrast(color);
  color = outset * color;
  // The curve's output is display-encoded (gamma 2.2); return linear so the sRGB target encodes it.
  return pow(max(color, vec3(0.0)), vec3(2.2));
}

vec3 tonemapReinhard(vec3 color) { return color / (1.0 + color); }

vec3 applyTonemap(uint tonemapper, vec3 color) {
  switch (tonemapper) {
    case kTonemapAces: return tonemapAces(color);
    case kTonemapKhronosPbrNeutral: return tonemapKhronosPbrNeutral(color);
    case kTonemapAgx: return tonemapAgx(color);
    case kTonemapReinhard: return tonemapReinhard(color);
  }
  return color;
}

#endif
