#version 460
// The motion of a moved draw's visible surface (shared/temporal_types.h), written over the camera motion.
#extension GL_EXT_scalar_block_layout : require
#include "lib/frame.glsl"

layout(location = 0) in vec4 inCurrent;
layout(location = 1) in vec4 inPrevious;
layout(location = 0) out vec2 outMotion;

void main() {
  if (inPrevious.w * inCurrent.w <= 0.0) {
    outMotion = vec2(-16384.0);  // behind the previous camera: no history
    return;
  }
  outMotion = (inPrevious.xy / inPrevious.w - inCurrent.xy / inCurrent.w) * 0.5 * frame.viewport.xy;
}
