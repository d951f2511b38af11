// Automatic exposure (src/passes/exposure): the luminance histogram, the adapted state the tone map
// reads, and the push constants of its two compute shaders.
#ifndef SALAMANDER_EXPOSURE_TYPES_H
#define SALAMANDER_EXPOSURE_TYPES_H

#include "shared/shared_types.h"

SHARED_BEGIN

// 256 bins of log2 luminance over a fixed range: [kExposureMinimumLog2, kExposureMinimumLog2 + range).
// Pixels below the range (and black, NaN or infinite ones) are not counted; above it they go into the last bin.
SHARED_CONST(uint, kExposureBins, 256u);
SHARED_CONST(float, kExposureMinimumLog2, -16.0f);
SHARED_CONST(float, kExposureLog2Range, 32.0f);
// Each pixel also adds its position inside its bin (0..1) in this fixed point to the bin's sum, so that the
// average is exact within a bin, not only to the bin's width (1/8 EV). 64 * 8.3M pixels (4K) fits 32 bits.
SHARED_CONST(float, kExposureFractionScale, 64.0f);
SHARED_CONST(uint, kExposureHistogramGroupSize, 16u);  // 16x16 threads a workgroup
SHARED_CONST(uint, kExposurePixelsPerThread, 2u);      // each thread bins a 2x2 pixel block

// Set 0 of both shaders.
SHARED_CONST(uint, kExposureHdrBinding, 0u);        // histogram: the HDR image (sampled)
SHARED_CONST(uint, kExposureHistogramBinding, 1u);  // ExposureHistogram (storage)
SHARED_CONST(uint, kExposureStateBinding, 2u);      // ExposureState (storage)

struct ExposureHistogram {
  uint counts[256];     // pixels a bin
  uint fractions[256];  // sum over the bin's pixels of their position in the bin * kExposureFractionScale
};
SHARED_CHECK(ExposureHistogram, 2048);

// Written by the adapt shader, read by the tone map (kFlagAutoExposure): output = tonemap(hdr * multiplier).
struct ExposureState {
  float multiplier;           // middleGrey / 2^adaptedLog2Luminance * 2^compensation
  float adaptedLog2Luminance; // the adapted scene luminance (log2)
  float targetLog2Luminance;  // this frame's measured average (log2), what adaptation moves towards
  uint frames;                // frames adapted so far
};
SHARED_CHECK(ExposureState, 16);

struct ExposurePushConstants {
  uint width;                // histogram: the HDR extent
  uint height;
  float adaptation;          // adapt: 1 - exp(-dt / tau), the share of the way to the target this frame
  float compensationEv;      // adapt: multiplier *= 2^compensationEv
  float lowPercentile;       // adapt: the average covers the pixels between these fractions (0.1 .. 0.9)
  float highPercentile;
  float middleGrey;          // adapt: the exposed value of the average luminance (0.18)
  uint padding0;
};
SHARED_CHECK(ExposurePushConstants, 32);

SHARED_END

#endif
