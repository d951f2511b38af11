#version 460
// Exposure and tone mapping of the HDR image into the output. Debug views pass through untouched.
// The output is an sRGB target (the hardware encodes), or with kFlagGammaOutput a UNORM target that gets
// the Sample Viewer's plain gamma 2.2.
#include "lib/frame.glsl"
#include "lib/tonemap.glsl"
#include "shared/exposure_types.h"

layout(set = 1, binding = 0) uniform sampler2D hdrImage;
// Automatic exposure (passes/exposure): read only with kFlagAutoExposure.
layout(set = 1, binding = 1, scalar) readonly buffer ExposureBlock { ExposureState exposureState; };

layout(location = 0) in vec2 inUv;
layout(location = 0) out vec4 outColor;

void main() {
  vec3 color = texelFetch(hdrImage, ivec2(gl_FragCoord.xy), 0).rgb;
  if (frame.debugView == kViewFinal) {
    float exposure = (frame.flags & kFlagAutoExposure) != 0u ? exposureState.multiplier : frame.environment.w;
    color = applyTonemap(frame.tonemapper, color * exposure);
  }
  color = clamp(color, 0.0, 1.0);
  if ((frame.flags & kFlagGammaOutput) != 0u) color = pow(color, vec3(1.0 / 2.2));
  outColor = vec4(color, 1.0);
}
