#version 460
// The seed's deferred lighting: a full-screen triangle shading every G-buffer pixel with the sun, every
// punctual light (no culling: this is the reference path; see lighting.comp for the tiled one) and IBL.
#include "lib/gbuffer_read.glsl"

layout(location = 0) out vec4 outColor;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  Surface surface;
  float depth;
  if (!readSurface(pixel, surface, depth)) {
    outColor = vec4(0.0);  // background: the skybox pass fills it
    return;
  }
  vec3 v = normalize(frame.cameraPosition.xyz - surface.position);
  if (frame.debugView != kViewFinal) {
    outColor = vec4(debugColor(surface, depth, frame.lightCount), 1.0);
    return;
  }
  outColor = vec4(shadeSurface(surface, v, 0u, frame.lightCount), 1.0);
}
