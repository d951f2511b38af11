#version 460
// --view motion (kViewMotion): the motion vectors in the HDR image, which the tone map shows unmapped.
// red = 0.5 + x / 16, green = 0.5 + y / 16 (pixels), blue 0.5: no motion is mid-grey.
#extension GL_EXT_scalar_block_layout : require
#include "lib/frame.glsl"
#include "shared/temporal_types.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 1, binding = kCameraMotionTargetBinding, rg16f) uniform readonly image2D motionTarget;
layout(set = 1, binding = kMotionViewHdrBinding, rgba16f) uniform writeonly image2D hdrImage;

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(pixel, ivec2(frame.viewport.xy)))) return;
  vec2 motion = imageLoad(motionTarget, pixel).xy;
  imageStore(hdrImage, pixel, vec4(clamp(0.5 + motion / 16.0, 0.0, 1.0), 0.5, 1.0));
}
