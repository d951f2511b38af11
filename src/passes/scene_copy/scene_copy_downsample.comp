#version 460
// One level of the scene copy (passes/scene_copy): each texel of the target is the bilinear tap of the
// source at the target texel's centre. For level 0 the source is the HDR image at the same size, so the tap
// lands on a texel centre and copies it exactly; for the levels below, the source is twice the size and the
// tap is the mean of the 2x2 texels it covers (a box filter, what glGenerateMipmap gives the Sample Viewer).
#extension GL_EXT_scalar_block_layout : require
#include "shared/transmission_types.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = kSceneCopySourceBinding) uniform sampler2D source;
layout(set = 0, binding = kSceneCopyTargetBinding, rgba16f) uniform writeonly image2D target;
layout(push_constant, scalar) uniform Push { SceneCopyPushConstants push; };

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(pixel, imageSize(target)))) return;
  vec2 uv = (vec2(pixel) + 0.5) * push.targetTexelSize;
  imageStore(target, pixel, vec4(textureLod(source, uv, 0.0).rgb, 1.0));
}
