// Diffuse irradiance cube: for each normal n, the cosine-weighted average of incoming radiance,
//   E(n) / pi = (1/pi) * integral L(l) max(n.l, 0) dl,
// so that the lighting pass's diffuse term is simply irradiance * albedo (the Sample Viewer's Lambertian
// filter). Cosine-lobe importance sampling makes each sample's weight 1; the source mip follows the PDF.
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
  mat3 toWorld = basisAround(normal);
  float sampleCount = float(parameters.sampleCount);
  vec3 sum = vec3(0.0);
  for (uint i = 0u; i < parameters.sampleCount; ++i) {
    vec3 local = sampleCosineLobe(hammersley(i, parameters.sampleCount));
    float pdf = local.z / kIblPi;
    float lod = sourceLodForPdf(pdf, sampleCount, parameters.sourceFaceSize, parameters.lodBias,
                                parameters.sourceMaxLod);
    sum += textureLod(environment, toWorld * local, lod).rgb;
  }
  imageStore(target, ivec3(id), vec4(sum / sampleCount, 1.0));
}
