#version 460
// Tiled deferred lighting: one 16x16 workgroup per screen tile (shared/lighting_types.h).
//   1. every thread reads its pixel's depth; shared-memory atomics reduce the tile's depth range over
//      surface pixels (background pixels, depth 0 under reverse Z, are not shaded and do not count);
//   2. the threads split the light table and test each light's sphere (its range, or for range 0 the
//      distance where it fades under kUnboundedLightThreshold) against the tile's view-space sub-frustum:
//      four side planes through the eye, the near/far depth bounds, and the sub-frustum's bounding box
//      (which removes the false positives the plane tests leave near the frustum's edges);
//   3. survivors are bits of a shared mask, so each pixel shades its tile's lights in light-index order,
//      exactly as lighting.frag sums all of them: shadeSurface() with no punctual lights gives
//      emissive + sun + IBL, then punctualLight() is added per surviving light. A culled light only
//      ever contributes exactly zero in the fragment path (it is beyond its range), so both paths agree.
// Writes the same HDR image as lighting.frag followed by skybox.frag: lit surfaces, and the background
// (lib/background.glsl) where no surface is, so that this path needs no full-screen fragment pass.
#include "lib/background.glsl"
#include "lib/gbuffer_read.glsl"
#include "shared/lighting_types.h"

layout(local_size_x = kLightTileSize, local_size_y = kLightTileSize, local_size_z = 1) in;

layout(set = 1, binding = 5, rgba16f) uniform writeonly image2D hdrOutput;

// Depth as float bits: depth >= 0, so unsigned order is float order and integer atomics reduce it.
shared uint tileDepthMinimumBits;
shared uint tileDepthMaximumBits;
shared uint tileLightMask[kLightMaskWords];

float maximumComponent(vec3 value) { return max(value.r, max(value.g, value.b)); }

// The radius outside which a light contributes nothing the output can show (see lighting_types.h).
float cullingRadius(LightData light) {
  if (light.range > 0.0) return light.range;
  return sqrt(maximumComponent(light.color) * frame.environment.w / kUnboundedLightThreshold);
}

// The tile's view-space sub-frustum. The projection is reverse-Z perspective without skew
// (renderer/camera.h), so view distance d = -z_view = P[3][2] / (depth + P[2][2]) and a pixel at NDC
// (x, y) sees the points with x_view = d * x / P[0][0], y_view = d * y / P[1][1]; a jittered projection
// adds frame.jitter.zw to the NDC, which is taken off first.
struct TileFrustum {
  vec2 slopeMinimum;  // x_view / d and y_view / d at the tile's edges
  vec2 slopeMaximum;
  float nearDistance;
  float farDistance;
  vec3 boxMinimum;  // the sub-frustum's bounding box
  vec3 boxMaximum;
};

TileFrustum tileFrustum(uvec2 tile, float depthMinimum, float depthMaximum) {
  vec2 pixelMinimum = vec2(tile * kLightTileSize);
  vec2 pixelMaximum = min(pixelMinimum + float(kLightTileSize), frame.viewport.xy);
  vec2 ndcMinimum = pixelMinimum * frame.viewport.zw * 2.0 - 1.0 - frame.jitter.zw;
  vec2 ndcMaximum = pixelMaximum * frame.viewport.zw * 2.0 - 1.0 - frame.jitter.zw;
  vec2 focal = vec2(frame.projection[0][0], frame.projection[1][1]);
  // Vulkan's y points down (P[1][1] < 0): order the slopes rather than assume a sign.
  vec2 slopeA = ndcMinimum / focal;
  vec2 slopeB = ndcMaximum / focal;
  TileFrustum frustum;
  frustum.slopeMinimum = min(slopeA, slopeB);
  frustum.slopeMaximum = max(slopeA, slopeB);
  float p22 = frame.projection[2][2];
  float p32 = frame.projection[3][2];
  frustum.nearDistance = p32 / (depthMaximum + p22);  // reverse Z: the largest depth is the nearest
  frustum.farDistance = p32 / (depthMinimum + p22);
  vec2 atNearMinimum = frustum.slopeMinimum * frustum.nearDistance;
  vec2 atFarMinimum = frustum.slopeMinimum * frustum.farDistance;
  vec2 atNearMaximum = frustum.slopeMaximum * frustum.nearDistance;
  vec2 atFarMaximum = frustum.slopeMaximum * frustum.farDistance;
  frustum.boxMinimum = vec3(min(atNearMinimum, atFarMinimum), -frustum.farDistance);
  frustum.boxMaximum = vec3(max(atNearMaximum, atFarMaximum), -frustum.nearDistance);
  return frustum;
}

// Conservative: true whenever the sphere (view-space centre, radius) reaches into the sub-frustum.
bool sphereTouchesTile(TileFrustum frustum, vec3 center, float radius) {
  float distance = -center.z;
  if (distance + radius < frustum.nearDistance || distance - radius > frustum.farDistance) return false;
  // Side planes through the eye; inward normals (1, 0, s_min), (-1, 0, -s_max) and likewise in y.
  vec2 toMinimum = center.xy + frustum.slopeMinimum * center.z;  // >= 0 inside
  vec2 toMaximum = -center.xy - frustum.slopeMaximum * center.z;
  vec2 lengthMinimum = sqrt(1.0 + frustum.slopeMinimum * frustum.slopeMinimum);
  vec2 lengthMaximum = sqrt(1.0 + frustum.slopeMaximum * frustum.slopeMaximum);
  if (any(lessThan(toMinimum, -radius * lengthMinimum)) || any(lessThan(toMaximum, -radius * lengthMaximum))) {
    return false;
  }
  vec3 closest = clamp(center, frustum.boxMinimum, frustum.boxMaximum);
  vec3 offset = center - closest;
  return dot(offset, offset) <= radius * radius;
}

void main() {
  uint threadIndex = gl_LocalInvocationIndex;
  if (threadIndex == 0u) {
    tileDepthMinimumBits = floatBitsToUint(1.0);
    tileDepthMaximumBits = 0u;
  }
  uint lightCount = min(frame.lightCount, kMaxLights);
  uint maskWords = (lightCount + 31u) / 32u;
  for (uint word = threadIndex; word < maskWords; word += kLightTileThreads) tileLightMask[word] = 0u;
  barrier();

  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  bool inside = all(lessThan(gl_GlobalInvocationID.xy, uvec2(frame.viewport.xy)));
  float depth = inside ? texelFetch(depthTexture, pixel, 0).r : 0.0;
  if (depth > 0.0) {
    atomicMin(tileDepthMinimumBits, floatBitsToUint(depth));
    atomicMax(tileDepthMaximumBits, floatBitsToUint(depth));
  }
  barrier();

  // Every thread derives the same frustum from shared values (uniform arithmetic, no extra barrier).
  bool tileHasSurface = tileDepthMaximumBits != 0u;
  if (tileHasSurface) {
    TileFrustum frustum = tileFrustum(gl_WorkGroupID.xy, uintBitsToFloat(tileDepthMinimumBits),
                                      uintBitsToFloat(tileDepthMaximumBits));
    for (uint index = threadIndex; index < lightCount; index += kLightTileThreads) {
      LightData light = lights[index];
      vec3 center = (frame.view * vec4(light.position, 1.0)).xyz;
      if (sphereTouchesTile(frustum, center, cullingRadius(light))) {
        atomicOr(tileLightMask[index >> 5u], 1u << (index & 31u));
      }
    }
  }
  barrier();
  if (!inside) return;

  Surface surface;
  if (!readSurface(pixel, surface, depth)) {
    imageStore(hdrOutput, pixel, vec4(backgroundRadiance((vec2(pixel) + 0.5) * frame.viewport.zw), 1.0));
    return;
  }
  vec3 v = normalize(frame.cameraPosition.xyz - surface.position);
  if (frame.debugView != kViewFinal) {
    uint tileLights = 0u;
    for (uint word = 0u; word < maskWords; ++word) tileLights += uint(bitCount(tileLightMask[word]));
    imageStore(hdrOutput, pixel, vec4(debugColor(surface, depth, tileLights), 1.0));
    return;
  }
  vec3 color = shadeSurface(surface, v, 0u, 0u);
  for (uint word = 0u; word < maskWords; ++word) {
    uint bits = tileLightMask[word];
    while (bits != 0u) {
      uint bit = uint(findLSB(bits));
      bits &= bits - 1u;
      color += punctualLight(lights[word * 32u + bit], surface, v);
    }
  }
  imageStore(hdrOutput, pixel, vec4(color, 1.0));
}
