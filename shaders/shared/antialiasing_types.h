// Anti-aliasing (src/passes/accumulate, src/passes/fxaa): the push constants and bindings of their compute
// shaders.
#ifndef SALAMANDER_ANTIALIASING_TYPES_H
#define SALAMANDER_ANTIALIASING_TYPES_H

#include "shared/shared_types.h"

SHARED_BEGIN

// accumulate.comp, set 0: the HDR image (read-write) and the R32G32B32A32_SFLOAT running sum (read-write).
SHARED_CONST(uint, kAccumulateHdrBinding, 0u);
SHARED_CONST(uint, kAccumulateSumBinding, 1u);

struct AccumulatePushConstants {
  uint frameIndex;  // k: 0 restarts the sum
  float weight;     // 1 / (k + 1)
  uint padding0;
  uint padding1;
};
SHARED_CHECK(AccumulatePushConstants, 16);

// fxaa.comp, set 1 (set 0 is the frame set: exposure and tone mapper for the perceptual luma): the HDR
// image sampled bilinearly, the anti-aliased HDR image written, and the ExposureState buffer
// (passes/exposure), read for the luma's exposure only with kFlagAutoExposure.
SHARED_CONST(uint, kFxaaSourceBinding, 0u);
SHARED_CONST(uint, kFxaaTargetBinding, 1u);
SHARED_CONST(uint, kFxaaExposureBinding, 2u);

struct FxaaPushConstants {
  vec2 texelSize;           // 1 / extent
  float subpixel;           // FXAA 3.11 fxaaQualitySubpix
  float edgeThreshold;      // fxaaQualityEdgeThreshold
  float edgeThresholdMinimum;  // fxaaQualityEdgeThresholdMin
  uint padding0;
  uint padding1;
  uint padding2;
};
SHARED_CHECK(FxaaPushConstants, 32);

SHARED_END

#endif
