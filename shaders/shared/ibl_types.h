// Push constants and bindings of the IBL bake compute shaders (src/passes/ibl_bake). Every bake shader
// uses one descriptor set: the source at kIblSourceBinding (a combined image sampler; absent for the BRDF
// LUT) and the storage image it writes at kIblTargetBinding.
#ifndef SALAMANDER_IBL_TYPES_H
#define SALAMANDER_IBL_TYPES_H

#include "shared/shared_types.h"

SHARED_BEGIN

SHARED_CONST(uint, kIblSourceBinding, 0u);
SHARED_CONST(uint, kIblTargetBinding, 1u);
// Workgroups are kIblGroupSize x kIblGroupSize texels of one face (z = face); dispatches round up.
SHARED_CONST(uint, kIblGroupSize, 8u);

// ibl_equirect_to_cube.comp: panorama -> one mip of the environment cube.
struct IblEquirectParameters {
  uint faceSize;    // texels per side of the face being written
  float sourceLod;  // panorama mip to read: log2(panorama texels per cube texel), >= 0
};
SHARED_CHECK(IblEquirectParameters, 8);

// ibl_irradiance.comp and ibl_prefilter.comp: importance-sampled convolutions of the environment cube.
// Source mips are chosen from the sample's PDF (filtered importance sampling):
//   lod = 0.5 * log2(6 * sourceFaceSize^2 / (sampleCount * pdf)) + lodBias, clamped to [0, sourceMaxLod].
struct IblFilterParameters {
  uint faceSize;         // texels per side of the target mip
  uint sampleCount;      // importance samples per texel (> 0)
  float sourceFaceSize;  // environment cube mip 0 size
  float sourceMaxLod;    // environment cube mip count - 1
  float roughness;       // perceptual roughness of the target mip (prefilter only; alpha = roughness^2)
  float lodBias;
};
SHARED_CHECK(IblFilterParameters, 24);
SHARED_OFFSET(IblFilterParameters, roughness, 16);

// ibl_brdf_lut.comp: split-sum scale and bias; texel (i, j) is (NdotV, roughness) = ((i+0.5)/size, (j+0.5)/size).
struct IblBrdfLutParameters {
  uint size;
  uint sampleCount;
};
SHARED_CHECK(IblBrdfLutParameters, 8);

SHARED_END

#endif
