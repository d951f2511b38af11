#version 460
// The compute twin of tonemap.frag (same arithmetic, lib/tonemap.glsl), for 8-bit outputs that can be
// storage images: on the H100 a full-screen fragment pass costs ~0.6 ms at 4K just to write its pixels,
// compute ~0.1 ms (../shared/device/README.md). An sRGB output is written through its RGBA8_UNORM view, so
// this shader encodes sRGB itself (constant 0), as the hardware does for tonemap.frag's sRGB attachment.
#include "lib/frame.glsl"
#include "lib/packing.glsl"
#include "lib/tonemap.glsl"
#include "shared/exposure_types.h"

layout(local_size_x = 8, local_size_y = 8) in;
layout(constant_id = 0) const bool kEncodeSrgb = true;

layout(set = 1, binding = 0) uniform sampler2D hdrImage;
// Automatic exposure (passes/exposure): read only with kFlagAutoExposure.
layout(set = 1, binding = 2, scalar) readonly buffer ExposureBlock { ExposureState exposureState; };
layout(set = 1, binding = 1, rgba8) uniform writeonly image2D outputImage;

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(pixel, imageSize(outputImage)))) return;
  vec3 color = texelFetch(hdrImage, pixel, 0).rgb;
  if (frame.debugView == kViewFinal) {
    float exposure = (frame.flags & kFlagAutoExposure) != 0u ? exposureState.multiplier : frame.environment.w;
    color = applyTonemap(frame.tonemapper, color * exposure);
  }
  color = clamp(color, 0.0, 1.0);
  if ((frame.flags & kFlagGammaOutput) != 0u) color = pow(color, vec3(1.0 / 2.2));
  if (kEncodeSrgb) color = srgbEncode(color);
  imageStore(outputImage, pixel, vec4(color, 1.0));
}
