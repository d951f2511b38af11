#version 460
// Motion vectors from the camera alone, for every pixel (shared/temporal_types.h): the pixel's surface point
// is rebuilt from the depth either G-buffer path wrote (homogeneously, so that the background at depth 0,
// a point at infinity with the infinite projection, gets the motion of its direction: camera rotation only)
// and projected with this frame's and the previous frame's unjittered view-projection. A point that was
// behind the previous camera gets an off-screen motion (no history). The object motion pass then overwrites
// the pixels of draws that moved themselves.
#extension GL_EXT_scalar_block_layout : require
#include "lib/frame.glsl"
#include "shared/temporal_types.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 1, binding = kCameraMotionDepthBinding) uniform sampler2D depthTexture;
layout(set = 1, binding = kCameraMotionTargetBinding, rg16f) uniform writeonly image2D motionTarget;

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(pixel, ivec2(frame.viewport.xy)))) return;
  float depth = texelFetch(depthTexture, pixel, 0).r;
  // The jittered matrices put this pixel's centre where it was rasterized.
  vec2 ndc = (vec2(pixel) + 0.5) * frame.viewport.zw * 2.0 - 1.0;
  vec4 world = frame.inverseViewProjection * vec4(ndc, depth, 1.0);
  vec4 current = frame.unjitteredViewProjection * world;
  vec4 previous = frame.previousUnjitteredViewProjection * world;
  vec2 motion = vec2(-16384.0);
  if (previous.w * current.w > 0.0) {
    motion = (previous.xy / previous.w - current.xy / current.w) * 0.5 * frame.viewport.xy;
  }
  imageStore(motionTarget, pixel, vec4(motion, 0.0, 0.0));
}
