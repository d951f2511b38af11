#version 460
// One step up the bloom chain: target += 3x3 tent of the source (the next smaller level, already holding
// the sum of every level below it), taps one source texel apart, weights (1 2 1; 2 4 2; 1 2 1) / 16.
#extension GL_EXT_scalar_block_layout : require
#include "shared/bloom_types.h"
#include "bloom_tent.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = kBloomSourceBinding) uniform sampler2D source;
layout(set = 0, binding = kBloomTargetBinding, rgba16f) uniform image2D target;
layout(push_constant, scalar) uniform Push { BloomPushConstants push; };

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(pixel, imageSize(target)))) return;
  vec2 uv = (vec2(pixel) + 0.5) * push.targetTexelSize;
  vec3 color = imageLoad(target, pixel).rgb + tent(source, uv, push.sourceTexelSize);
  imageStore(target, pixel, vec4(color, 1.0));
}
