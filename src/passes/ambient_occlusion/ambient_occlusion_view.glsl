// View-space reconstruction shared by the GTAO and denoise shaders (set 0 frame uniforms; reverse Z).
#ifndef SALAMANDER_AMBIENT_OCCLUSION_VIEW_GLSL
#define SALAMANDER_AMBIENT_OCCLUSION_VIEW_GLSL

// The projection is reverse-Z perspective without skew (renderer/camera.cpp): view distance
// d = -z_view = P[3][2] / (depth + P[2][2]) and NDC (x, y) sees x_view = d * x / P[0][0], y_view = d * y / P[1][1]
// (P[1][1] < 0: NDC y points down, view y up). Depth 0 (background) is at infinite distance. A jittered
// projection (RenderSettings::jitterPixels) adds frame.jitter.zw to the NDC: taken off first.
float viewDistance(float depth) { return frame.projection[3][2] / (depth + frame.projection[2][2]); }

// The view-space point seen through full-resolution pixel coordinates `pixelCentre` at view distance `distance`.
vec3 viewPositionAtDistance(vec2 pixelCentre, float distance) {
  vec2 ndc = pixelCentre * frame.viewport.zw * 2.0 - 1.0 - frame.jitter.zw;
  return vec3(distance * ndc.x / frame.projection[0][0], distance * ndc.y / frame.projection[1][1], -distance);
}

vec3 viewPosition(vec2 pixelCentre, float depth) { return viewPositionAtDistance(pixelCentre, viewDistance(depth)); }

// The 4x4 pattern (a Bayer matrix: neighbours differ most) over raw texels that rotates the slices and
// offsets the steps.
uint patternIndex(ivec2 texel) {
  const uint bayer[16] = uint[16](0u, 8u, 2u, 10u, 12u, 4u, 14u, 6u, 3u, 11u, 1u, 9u, 15u, 7u, 13u, 5u);
  return bayer[(texel.x & 3) + 4 * (texel.y & 3)];
}

#endif
