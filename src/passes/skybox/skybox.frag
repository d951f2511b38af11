#version 460
// Skybox: drawn where depth is still at the far plane (EQUAL against 0 under reverse Z); the environment
// cube's mip 0 along the view ray, sharp.
#include "lib/lighting.glsl"

layout(location = 0) in vec2 inUv;
layout(location = 0) out vec4 outColor;

void main() {
  vec4 clip = vec4(inUv * 2.0 - 1.0, 1e-6, 1.0);
  vec4 world = frame.inverseViewProjection * clip;
  vec3 direction = normalize(world.xyz / world.w - frame.cameraPosition.xyz);
  vec3 radiance = textureLod(environmentMap, environmentDirection(direction), 0.0).rgb;
  // Debug views show the background black, except the final image.
  outColor = vec4(frame.debugView == kViewFinal ? radiance * frame.environment.x : vec3(0.0), 1.0);
}
