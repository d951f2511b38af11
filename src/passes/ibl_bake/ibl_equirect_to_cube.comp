// Resamples the equirectangular panorama into one mip of the environment cube. The mapping is the one of
// src/scene/equirect.h (the Sample Viewer's default rotation): w = (r.z, r.y, -r.x),
// u = 0.5 + atan(w.z, w.x) / (2 pi), v = acos(w.y) / pi. Change both together.
#version 460
#include "shared/ibl_types.h"
#include "ibl_common.glsl"

// 8 = kIblGroupSize (a constant here would need LocalSizeId, i.e. maintenance4).
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

// Sampler: linear, mipmapped, repeat in u (the seam at u = 0 / 1 wraps), clamp in v (the poles).
layout(set = 0, binding = kIblSourceBinding) uniform sampler2D panorama;
layout(set = 0, binding = kIblTargetBinding, rgba16f) uniform writeonly image2DArray target;

layout(push_constant, scalar) uniform ParameterBlock { IblEquirectParameters parameters; };

vec2 directionToEquirect(vec3 direction) {
  vec3 unit = normalize(direction);
  vec3 rotated = vec3(unit.z, unit.y, -unit.x);
  float u = 0.5 + atan(rotated.z, rotated.x) / (2.0 * kIblPi);
  float v = acos(clamp(rotated.y, -1.0, 1.0)) / kIblPi;
  return vec2(u, v);
}

void main() {
  uvec3 id = gl_GlobalInvocationID;
  if (id.x >= parameters.faceSize || id.y >= parameters.faceSize) return;
  vec3 direction = cubeTexelDirection(id.xy, id.z, parameters.faceSize);
  vec3 radiance = textureLod(panorama, directionToEquirect(direction), parameters.sourceLod).rgb;
  imageStore(target, ivec3(id), vec4(radiance, 1.0));
}
