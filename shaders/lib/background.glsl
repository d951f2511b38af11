// What the background shows where no surface is (depth at the far plane): the environment cube's mip 0
// along the view ray, sharp, scaled by the environment intensity; black in the debug views. One function
// for both places that write it: skybox.frag (after fragment lighting) and lighting.comp (compute lighting
// writes it itself, so that path needs no full-screen fragment pass; docs/PERF.md run 7).
#ifndef SALAMANDER_BACKGROUND_GLSL
#define SALAMANDER_BACKGROUND_GLSL

#include "lib/lighting.glsl"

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

// `uv`: the pixel's centre in [0, 1]^2, (0, 0) top-left (fullscreen.vert's outUv).
vec3 backgroundRadiance(vec2 uv) {
  if (frame.debugView != kViewFinal || (frame.flags & kFlagBlackBackground) != 0u) return vec3(0.0);
  vec4 clip = vec4(uv * 2.0 - 1.0, 1e-6, 1.0);
  vec4 world = frame.inverseViewProjection * clip;
  vec3 direction = normalize(world.xyz / world.w - frame.cameraPosition.xyz);
  if ((frame.flags & kFlagSampleViewerBackground) != 0u) direction = sampleViewerBackgroundDirection(direction);
  return textureLod(environmentMap, environmentDirection(direction), 0.0).rgb * frame.environment.x;
}

#endif
