// One mip of the Charlie-prefiltered sheen cube (KHR_materials_sheen's IBL, as the Khronos Sample Viewer
// filters it in its ibl_filtering.frag): with n = v = r, half vectors sampled from the Charlie
// distribution (alpha = roughness^2: sin(theta) = xi^(alpha / (2 alpha + 1))), l = reflect(-v, h),
//   sheen(r) = sum L(l_k) (n.l_k) / sum (n.l_k),
// the source mip chosen from the viewer's pdf, D_Charlie(alpha, n.h) / 4 (its D with 1 / alpha as the
// exponent's inverse roughness). Roughness 0 reads the environment at the mip bias, as the viewer does.
#version 460
#include "shared/ibl_types.h"
#include "ibl_common.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

layout(set = 0, binding = kIblSourceBinding) uniform samplerCube environment;
layout(set = 0, binding = kIblTargetBinding, rgba16f) uniform writeonly image2DArray target;

layout(push_constant, scalar) uniform ParameterBlock { IblFilterParameters parameters; };

float viewerCharlie(float inverseRoughness, float NdotH) {
  float sin2h = max(1.0 - NdotH * NdotH, 0.0);
  return (2.0 + inverseRoughness) * pow(sin2h, inverseRoughness * 0.5) / (2.0 * kIblPi);
}

void main() {
  uvec3 id = gl_GlobalInvocationID;
  if (id.x >= parameters.faceSize || id.y >= parameters.faceSize) return;
  vec3 normal = normalize(cubeTexelDirection(id.xy, id.z, parameters.faceSize));
  float alpha = parameters.roughness * parameters.roughness;
  mat3 toWorld = basisAround(normal);
  float sampleCount = float(parameters.sampleCount);
  vec3 sum = vec3(0.0);
  float weight = 0.0;
  for (uint i = 0u; i < parameters.sampleCount; ++i) {
    vec2 xi = hammersley(i, parameters.sampleCount);
    float sinTheta = pow(xi.y, alpha / (2.0 * alpha + 1.0));
    float cosTheta = sqrt(max(1.0 - sinTheta * sinTheta, 0.0));
    float phi = 2.0 * kIblPi * xi.x;
    vec3 halfVector = vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
    vec3 local = 2.0 * cosTheta * halfVector - vec3(0.0, 0.0, 1.0);
    float NdotL = local.z;
    if (NdotL <= 0.0) continue;
    float lod = parameters.lodBias;
    if (parameters.roughness > 0.0) {
      float pdf = viewerCharlie(1.0 / max(alpha, 1e-6), cosTheta) * 0.25;
      lod = sourceLodForPdf(pdf, sampleCount, parameters.sourceFaceSize, parameters.lodBias, parameters.sourceMaxLod);
    }
    sum += textureLod(environment, toWorld * normalize(local), lod).rgb * NdotL;
    weight += NdotL;
  }
  imageStore(target, ivec3(id), vec4(weight > 0.0 ? sum / weight : vec3(0.0), 1.0));
}
