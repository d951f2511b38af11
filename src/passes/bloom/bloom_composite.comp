#version 460
// The end of the bloom chain: hdr = mix(hdr, bloom, strength), bloom = the 3x3 tent of level 0 (the sum of
// every level) times 1 / level count, so that bloom has the image's mean and the mix keeps its total
// radiance. Alpha is kept.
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
  vec4 hdr = imageLoad(target, pixel);
  vec3 bloom = tent(source, uv, push.sourceTexelSize) * push.levelWeight;
  imageStore(target, pixel, vec4(mix(hdr.rgb, bloom, push.strength), hdr.a));
}
