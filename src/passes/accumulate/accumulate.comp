#version 460
// Supersampling accumulation (passes/accumulate): frame k of a static, jittered view adds its HDR image to
// the running sum (frame 0 restarts it) and replaces the HDR image by the mean of the k + 1 frames so far.
#extension GL_EXT_scalar_block_layout : require
#include "shared/antialiasing_types.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = kAccumulateHdrBinding, rgba16f) uniform image2D hdr;
layout(set = 0, binding = kAccumulateSumBinding, rgba32f) uniform image2D sum;
layout(push_constant, scalar) uniform Push { AccumulatePushConstants push; };

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(pixel, imageSize(hdr)))) return;
  vec4 color = imageLoad(hdr, pixel);
  vec4 total = push.frameIndex == 0u ? color : imageLoad(sum, pixel) + color;
  imageStore(sum, pixel, total);
  imageStore(hdr, pixel, total * push.weight);
}
