#version 460
// One step down the bloom chain: the 13-tap filter of Jimenez 2014 (Next Generation Post Processing in
// Call of Duty: Advanced Warfare), 13 bilinear taps of the source (twice this target's size) around the
// target texel's centre. Weights: the centre 1/8, the four inner diagonal taps (+-1 texel) 1/8 each, the four
// outer axis taps (+-2) 1/16 each, the four outer corners (+-2, +-2) 1/32 each: they sum to one, so the chain
// keeps the image's mean (exactly with even sizes and mirrored-repeat taps: bloom_pass.h). No Karis average: it would not keep the mean.
#extension GL_EXT_scalar_block_layout : require
#include "shared/bloom_types.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = kBloomSourceBinding) uniform sampler2D source;
layout(set = 0, binding = kBloomTargetBinding, rgba16f) uniform writeonly image2D target;
layout(push_constant, scalar) uniform Push { BloomPushConstants push; };

vec3 tap(vec2 uv, vec2 offset) { return textureLod(source, uv + offset * push.sourceTexelSize, 0.0).rgb; }

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(pixel, imageSize(target)))) return;
  vec2 uv = (vec2(pixel) + 0.5) * push.targetTexelSize;
  vec3 center = tap(uv, vec2(0.0));
  vec3 inner = tap(uv, vec2(-1.0, -1.0)) + tap(uv, vec2(1.0, -1.0)) + tap(uv, vec2(-1.0, 1.0)) + tap(uv, vec2(1.0, 1.0));
  vec3 axes = tap(uv, vec2(-2.0, 0.0)) + tap(uv, vec2(2.0, 0.0)) + tap(uv, vec2(0.0, -2.0)) + tap(uv, vec2(0.0, 2.0));
  vec3 corners = tap(uv, vec2(-2.0, -2.0)) + tap(uv, vec2(2.0, -2.0)) + tap(uv, vec2(-2.0, 2.0)) + tap(uv, vec2(2.0, 2.0));
  vec3 color = center * 0.125 + inner * 0.125 + axes * 0.0625 + corners * 0.03125;
  imageStore(target, pixel, vec4(color, 1.0));
}
