#version 460
// Skybox: drawn where depth is still at the far plane (EQUAL against 0 under reverse Z); the environment
// cube's mip 0 along the view ray, sharp.
#include "lib/lighting.glsl"

layout(location = 0) in vec2 inUv;
layout(location = 0) out vec4 outColor;

// The direction the Khronos Sample Viewer shows for view ray `ray` (RenderSettings::sampleViewerBackground):
// it rasterises a world-aligned cube of half-size 1 around the camera but projects it from an eye 0.1
// behind the cube's centre, so the texel seen along `ray` is the point where the ray from that eye
// leaves the cube.
vec3 sampleViewerBackgroundDirection(vec3 ray) {
  // The view matrix maps world to view space (camera looking down -z): its third row is the camera's
  // backward axis in world space.
  vec3 backward = normalize(vec3(frame.view[0].z, frame.view[1].z, frame.view[2].z));
  vec3 eye = 0.1 * backward;
  vec3 exitDistances = (sign(ray) - eye) / ray;  // per axis; inf where ray is 0 along it
  float distance = min(exitDistances.x, min(exitDistances.y, exitDistances.z));
  return eye + distance * ray;
}

void main() {
  vec4 clip = vec4(inUv * 2.0 - 1.0, 1e-6, 1.0);
  vec4 world = frame.inverseViewProjection * clip;
  vec3 direction = normalize(world.xyz / world.w - frame.cameraPosition.xyz);
  if ((frame.flags & kFlagSampleViewerBackground) != 0u) direction = sampleViewerBackgroundDirection(direction);
  vec3 radiance = textureLod(environmentMap, environmentDirection(direction), 0.0).rgb;
  // Debug views show the background black, except the final image.
  outColor = vec4(frame.debugView == kViewFinal ? radiance * frame.environment.x : vec3(0.0), 1.0);
}
