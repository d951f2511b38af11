#version 460
// The spatial denoise of GTAO's raw visibility: a depth-aware 4x4 average (window offsets -2..+1, aligned
// with the 4x4 slice pattern so that every pixel averages all 16 rotations, 32 slice directions). A
// neighbour's weight falls from 1 to 0 as its distance to the centre's tangent plane grows from
// depthTolerance to 2 * depthTolerance of the centre's view distance, so that the average never crosses a
// depth edge. Writes the final factor visibility^strength (1 on the background), which the lighting
// multiplies into the indirect light.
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
  float sum = 0.0;
  float total = 0.0;
  const int half_ = int(kAmbientOcclusionDenoiseSize) / 2;
  for (int y = -half_; y < half_; ++y) {
    for (int x = -half_; x < half_; ++x) {
      ivec2 samplePixel = clamp(pixel + ivec2(x, y), ivec2(0), size - 1);
      float sampleDepth = texelFetch(depthTexture, samplePixel, 0).r;
      if (sampleDepth <= 0.0) continue;
      float planeDistance = abs(dot(viewPosition(vec2(samplePixel) + 0.5, sampleDepth) - position, normal));
      float weight = clamp(2.0 - planeDistance / tolerance, 0.0, 1.0);
      sum += weight * texelFetch(rawVisibility, samplePixel, 0).r;
      total += weight;
    }
  }
  float visibility = total > 0.0 ? sum / total : texelFetch(rawVisibility, pixel, 0).r;
  imageStore(ambientOcclusion, pixel, vec4(pow(clamp(visibility, 0.0, 1.0), push.strength)));
}
