// Split-sum BRDF LUT (second sum of Karis 2013) for the glTF BRDF (GGX, height-correlated Smith):
//   integral f(v,l) (n.l) dl = F0 * scale + bias, with Schlick Fresnel split as F = F0 (1 - Fc) + Fc,
//   Fc = (1 - v.h)^5. With h ~ D(h)(n.h) and pdf(l) = D (n.h) / (4 v.h), each sample contributes
//   f (n.l) / pdf = 4 V (n.l) (v.h) / (n.h) (the D cancels; V = G2 / (4 NdotL NdotV)).
// Texel (i, j) holds NdotV = (i + 0.5) / size, roughness = (j + 0.5) / size; alpha = roughness^2.
#version 460
#include "shared/ibl_types.h"
#include "ibl_common.glsl"

// 8 = kIblGroupSize (a constant here would need LocalSizeId, i.e. maintenance4).
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

layout(set = 0, binding = kIblTargetBinding, rg16f) uniform writeonly image2D target;

layout(push_constant, scalar) uniform ParameterBlock { IblBrdfLutParameters parameters; };

void main() {
  uvec2 id = gl_GlobalInvocationID.xy;
  if (id.x >= parameters.size || id.y >= parameters.size) return;
  float NdotV = (float(id.x) + 0.5) / float(parameters.size);
  float roughness = (float(id.y) + 0.5) / float(parameters.size);
  float alpha = roughness * roughness;
  vec3 v = vec3(sqrt(max(1.0 - NdotV * NdotV, 0.0)), 0.0, NdotV);
  float scale = 0.0;
  float bias = 0.0;
  for (uint i = 0u; i < parameters.sampleCount; ++i) {
    vec3 h = sampleGgxHalfVector(hammersley(i, parameters.sampleCount), alpha);
    float VdotH = dot(v, h);
    vec3 l = 2.0 * VdotH * h - v;
    float NdotL = l.z;
    float NdotH = h.z;
    if (NdotL <= 0.0 || VdotH <= 0.0 || NdotH <= 0.0) continue;
    float weight = 4.0 * iblVisibilitySmithGgxCorrelated(NdotV, NdotL, alpha) * NdotL * VdotH / NdotH;
    float fresnel = pow(1.0 - VdotH, 5.0);
    scale += (1.0 - fresnel) * weight;
    bias += fresnel * weight;
  }
  float sampleCount = float(parameters.sampleCount);
  imageStore(target, ivec2(id), vec4(scale / sampleCount, bias / sampleCount, 0.0, 0.0));
}
