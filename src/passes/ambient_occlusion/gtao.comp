#version 460
// Ground-truth ambient occlusion (Jimenez et al. 2016, "Practical Real-Time Strategies for Accurate
// Indirect Occlusion"; the structure follows Intel's XeGTAO), at half resolution: one invocation a raw
// texel q evaluates full-resolution pixel 2q (its 2x2 block's top-left) with kAmbientOcclusionSlices
// slices (planes through the view vector along a screen direction) rotated by the 4x4 pattern; in each,
// the highest horizon on both sides is searched within the world radius (kAmbientOcclusionSteps depth
// samples a side on the slice's screen line, bilinear depth from one gather each, squared spacing, a linear falloff over the outer 61.5% of the radius that lowers a far
// sample towards the tangent plane), then the cosine-weighted visibility between the two horizons is
// integrated in closed form against the normal projected into the slice, weighted by the projected
// normal's length (the paper's equation 10). Unoccluded, the result is 1; an average over slice
// directions converges to the cosine-weighted visibility of the hemisphere. Writes (raw visibility, view
// distance) to the half-resolution target ((1, 0) on the background); ao_denoise.comp filters and
// upsamples it.
#extension GL_EXT_scalar_block_layout : require
#include "lib/frame.glsl"
#include "lib/packing.glsl"
#include "shared/ambient_occlusion_types.h"
#include "ambient_occlusion_view.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 1, binding = kAmbientOcclusionDepthBinding) uniform sampler2D depthTexture;
layout(set = 1, binding = kAmbientOcclusionNormalBinding) uniform sampler2D normalTexture;
layout(set = 1, binding = kAmbientOcclusionTargetBinding, rg16f) uniform writeonly image2D rawVisibility;
layout(push_constant, scalar) uniform Push { AmbientOcclusionPushConstants push; };

const float kPi = 3.14159265358979;
const float kHalfPi = 1.57079632679490;

void main() {
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(texel, imageSize(rawVisibility)))) return;
  ivec2 pixel = 2 * texel;
  ivec2 size = ivec2(frame.viewport.xy);
  float depth = texelFetch(depthTexture, pixel, 0).r;
  if (depth <= 0.0) {
    imageStore(rawVisibility, texel, vec4(1.0, 0.0, 0.0, 0.0));
    return;
  }
  vec3 position = viewPosition(vec2(pixel) + 0.5, depth);
  vec3 viewVector = normalize(-position);
  vec3 worldNormal = decodeNormal(texelFetch(normalTexture, pixel, 0), (frame.flags & kFlagOctahedralNormals) != 0u);
  vec3 normal = normalize(mat3(frame.view) * worldNormal);
  // The radius in pixels at this depth; under a pixel there is nothing to search.
  float radiusPixels = push.radius * frame.projection[0][0] * 0.5 * frame.viewport.x / -position.z;
  if (radiusPixels < 1.0) {
    imageStore(rawVisibility, texel, vec4(1.0, -position.z, 0.0, 0.0));
    return;
  }
  float falloffRange = 0.615 * push.radius;
  float falloffMultiplier = -1.0 / falloffRange;
  float falloffAdd = (push.radius - falloffRange) / falloffRange + 1.0;

  uint pattern = patternIndex(texel);
  float sliceOffset = (float(pattern) + 0.5) / 16.0;
  float stepOffset = fract(float(pattern) * 0.6180339887 + 0.3);

  float visibility = 0.0;
  for (uint slice = 0u; slice < kAmbientOcclusionSlices; ++slice) {
    float angle = (float(slice) + sliceOffset) * kPi / float(kAmbientOcclusionSlices);
    vec2 screenDirection = vec2(cos(angle), -sin(angle));  // pixels, y down
    vec3 direction = vec3(cos(angle), sin(angle), 0.0);    // view space, y up
    vec3 orthogonalDirection = direction - dot(direction, viewVector) * viewVector;
    vec3 axis = normalize(cross(direction, viewVector));
    vec3 projectedNormal = normal - axis * dot(normal, axis);
    float projectedLength = length(projectedNormal);
    if (projectedLength < 1e-5) continue;  // the normal along the slice axis: the slice sees nothing of it
    float signNormal = dot(orthogonalDirection, projectedNormal) >= 0.0 ? 1.0 : -1.0;
    float cosNormal = clamp(dot(projectedNormal, viewVector) / projectedLength, 0.0, 1.0);
    float n = signNormal * acos(cosNormal);
    // Horizons start at the tangent plane (the lowest a visible direction can be).
    float lowCosine0 = cos(n + kHalfPi);  // the +direction side
    float lowCosine1 = cos(n - kHalfPi);
    float horizonCosine0 = lowCosine0;
    float horizonCosine1 = lowCosine1;
    for (uint stepIndex = 0u; stepIndex < kAmbientOcclusionSteps; ++stepIndex) {
      float s = (float(stepIndex) + stepOffset) / float(kAmbientOcclusionSteps);
      s *= s;
      vec2 offset = screenDirection * (1.0 + s * (radiusPixels - 1.0));
      for (int side = 0; side < 2; ++side) {
        // The exact point on the slice's screen line (rounding it to a pixel centre would leave the slice
        // plane and make an open plane occlude itself); reverse-Z depth is affine in screen space on a plane,
        // so bilinear depth is exact there. Across a depth edge (the four texels not affine: the diagonals'
        // sums more than 1% apart, or one more than twice as far as another) the nearest texel stands
        // instead of a blend of the two surfaces. Off screen nothing is known: no occluder.
        vec2 samplePoint = vec2(pixel) + 0.5 + (side == 0 ? offset : -offset);
        if (any(lessThan(samplePoint, vec2(0.5))) || any(greaterThan(samplePoint, vec2(size) - 0.5))) continue;
        vec4 depths = textureGather(depthTexture, samplePoint * frame.viewport.zw, 0);  // (-+, ++, +-, --)
        vec2 f = fract(samplePoint - 0.5);
        float sampleDepth = mix(mix(depths.w, depths.z, f.x), mix(depths.x, depths.y, f.x), f.y);
        float nearest = max(max(depths.x, depths.y), max(depths.z, depths.w));
        float farthest = min(min(depths.x, depths.y), min(depths.z, depths.w));
        if (abs(depths.w + depths.y - depths.x - depths.z) > 0.01 * nearest || farthest < 0.5 * nearest) {
          sampleDepth = f.y < 0.5 ? (f.x < 0.5 ? depths.w : depths.z) : (f.x < 0.5 ? depths.x : depths.y);
        }
        if (sampleDepth <= 0.0) continue;  // the background occludes nothing
        vec3 delta = viewPosition(samplePoint, sampleDepth) - position;
        float distance = length(delta);
        if (distance <= 0.0) continue;
        float weight = clamp(distance * falloffMultiplier + falloffAdd, 0.0, 1.0);
        float sampleCosine = dot(delta / distance, viewVector);
        if (side == 0) {
          horizonCosine0 = max(horizonCosine0, mix(lowCosine0, sampleCosine, weight));
        } else {
          horizonCosine1 = max(horizonCosine1, mix(lowCosine1, sampleCosine, weight));
        }
      }
    }
    float h0 = -acos(clamp(horizonCosine1, -1.0, 1.0));
    float h1 = acos(clamp(horizonCosine0, -1.0, 1.0));
    float arc0 = (cosNormal + 2.0 * h0 * sin(n) - cos(2.0 * h0 - n)) * 0.25;
    float arc1 = (cosNormal + 2.0 * h1 * sin(n) - cos(2.0 * h1 - n)) * 0.25;
    visibility += projectedLength * (arc0 + arc1);
  }
  visibility /= float(kAmbientOcclusionSlices);
  // One evaluation's few slices are not the hemisphere: an unoccluded plane's slices give up to pi/2 each,
  // averaging to 1 only over directions (the denoise's window).
  imageStore(rawVisibility, texel, vec4(max(visibility, 0.0), -position.z, 0.0, 0.0));
}
