// One mip of the GGX-prefiltered specular cube (the first sum of Karis 2013's split sum): with n = v = r,
//   prefiltered(r) = sum L(l_k) (n.l_k) / sum (n.l_k),  l_k = reflect(-v, h_k),  h_k ~ D(h) (n.h).
// The pdf of l_k is D / 4 (n = v), from which the source mip is chosen (filtered importance sampling).
// Roughness 0 is a mirror: the environment itself, read at the mip whose size matches the target.
#version 460
#include "shared/ibl_types.h"
#include "ibl_common.glsl"

// 8 = kIblGroupSize (a constant here would need LocalSizeId, i.e. maintenance4).
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

layout(set = 0, binding = kIblSourceBinding) uniform samplerCube environment;
layout(set = 0, binding = kIblTargetBinding, rgba16f) uniform writeonly image2DArray target;

layout(push_constant, scalar) uniform ParameterBlock { IblFilterParameters parameters; };

void main() {
  uvec3 id = gl_GlobalInvocationID;
  if (id.x >= parameters.faceSize || id.y >= parameters.faceSize) return;
  vec3 normal = normalize(cubeTexelDirection(id.xy, id.z, parameters.faceSize));
  if (parameters.roughness <= 0.0) {
    float lod = clamp(log2(parameters.sourceFaceSize / float(parameters.faceSize)), 0.0, parameters.sourceMaxLod);
    imageStore(target, ivec3(id), vec4(textureLod(environment, normal, lod).rgb, 1.0));
    return;
  }
  float alpha = parameters.roughness * parameters.roughness;
  mat3 toWorld = basisAround(normal);
  float sampleCount = float(parameters.sampleCount);
  vec3 sum = vec3(0.0);
  float weight = 0.0;
  for (uint i = 0u; i < parameters.sampleCount; ++i) {
    vec3 halfVector = sampleGgxHalfVector(hammersley(i, parameters.sampleCount), alpha);
    // In tangent space n = v = (0,0,1): l = 2 (v.h) h - v.
    float NdotH = halfVector.z;
    vec3 local = 2.0 * NdotH * halfVector - vec3(0.0, 0.0, 1.0);
    float NdotL = local.z;
    if (NdotL <= 0.0) continue;
    float pdf = iblDistributionGgx(NdotH, alpha) * 0.25;
    float lod = sourceLodForPdf(pdf, sampleCount, parameters.sourceFaceSize, parameters.lodBias,
                                parameters.sourceMaxLod);
    sum += textureLod(environment, toWorld * local, lod).rgb * NdotL;
    weight += NdotL;
  }
  imageStore(target, ivec3(id), vec4(weight > 0.0 ? sum / weight : vec3(0.0), 1.0));
}
