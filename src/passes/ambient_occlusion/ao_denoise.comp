#version 460
// The spatial denoise and upsample of GTAO's half-resolution raw visibility, at full resolution: a
// depth-aware average of a 4x4 window of raw texels around the pixel (window start (pixel + 1) / 2 - 2, so
// the window's centre is within a quarter texel of the pixel; the 4x4 window holds every rotation of the
// 4x4 slice pattern once: 16 evaluations, 32 slice directions). A raw texel stands for the point it was
// evaluated at (full-resolution pixel 2q at the view distance it stored); its weight falls from 1 to 0 as
// that point's distance to the centre pixel's tangent plane grows from depthTolerance to 2 * depthTolerance
// of the centre's view distance, so that the average never crosses a depth edge. Eight gathers (four of the
// visibility, four of the view distance) read the 16 texels. Writes the final factor visibility^strength
// (1 on the background), which the lighting multiplies into the indirect light.
#extension GL_EXT_scalar_block_layout : require
#include "lib/frame.glsl"
#include "lib/packing.glsl"
#include "shared/ambient_occlusion_types.h"
#include "ambient_occlusion_view.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 1, binding = kAmbientOcclusionDepthBinding) uniform sampler2D depthTexture;
layout(set = 1, binding = kAmbientOcclusionNormalBinding) uniform sampler2D normalTexture;
layout(set = 1, binding = kAmbientOcclusionSourceBinding) uniform sampler2D rawVisibility;
layout(set = 1, binding = kAmbientOcclusionTargetBinding, r8) uniform writeonly image2D ambientOcclusion;
layout(push_constant, scalar) uniform Push { AmbientOcclusionPushConstants push; };

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = ivec2(frame.viewport.xy);
  if (any(greaterThanEqual(pixel, size))) return;
  float depth = texelFetch(depthTexture, pixel, 0).r;
  if (depth <= 0.0) {
    imageStore(ambientOcclusion, pixel, vec4(1.0));
    return;
  }
  vec3 position = viewPosition(vec2(pixel) + 0.5, depth);
  vec3 worldNormal = decodeNormal(texelFetch(normalTexture, pixel, 0), (frame.flags & kFlagOctahedralNormals) != 0u);
  vec3 normal = normalize(mat3(frame.view) * worldNormal);
  float tolerance = push.depthTolerance * -position.z;
  ivec2 rawSize = textureSize(rawVisibility, 0);
  vec2 rawTexelSize = 1.0 / vec2(rawSize);
  ivec2 start = (pixel + 1) / 2 - 2;
  float sum = 0.0;
  float total = 0.0;
  // Four 2x2 gathers of each channel cover the window (clamp to edge at the borders): a gather at the
  // corner shared by four texels returns them as (x: -+, y: ++, z: +-, w: --) about it.
  const ivec2 texelOffsets[4] = ivec2[4](ivec2(0, 1), ivec2(1, 1), ivec2(1, 0), ivec2(0, 0));
  for (int block = 0; block < 4; ++block) {
    ivec2 corner = start + ivec2(block & 1, block >> 1) * 2 + 1;  // the corner between the block's texels
    vec2 uv = vec2(corner) * rawTexelSize;
    vec4 visibilities = textureGather(rawVisibility, uv, 0);
    vec4 distances = textureGather(rawVisibility, uv, 1);
    for (int texel = 0; texel < 4; ++texel) {
      if (distances[texel] <= 0.0) continue;  // the background
      ivec2 rawTexel = clamp(corner - 1 + texelOffsets[texel], ivec2(0), rawSize - 1);
      vec3 samplePosition = viewPositionAtDistance(vec2(2 * rawTexel) + 0.5, distances[texel]);
      float planeDistance = abs(dot(samplePosition - position, normal));
      float weight = clamp(2.0 - planeDistance / tolerance, 0.0, 1.0);
      sum += weight * visibilities[texel];
      total += weight;
    }
  }
  // No raw texel on this pixel's plane (a sliver under two pixels wide): the nearest evaluation stands.
  float visibility = total > 0.0 ? sum / total : texelFetch(rawVisibility, min(pixel / 2, rawSize - 1), 0).r;
  imageStore(ambientOcclusion, pixel, vec4(pow(clamp(visibility, 0.0, 1.0), push.strength)));
}
