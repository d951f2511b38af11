#version 460
// Automatic exposure, step 1: the log2-luminance histogram of the HDR image (shared/exposure_types.h).
// Each thread reads a 2x2 pixel block (kExposurePixelsPerThread on a side) and bins the block's mean log2
// luminance once, with the weight of its valid pixels: a quarter of the shared-memory atomics of one bin a
// pixel, which bound the pass (all pixels of a view fall in few bins). Each 16x16 workgroup bins in shared
// memory, then adds its non-empty bins to the global histogram (zeroed by the previous frame's
// exposure_adapt.comp, or the pass's reset). Pixels whose luminance is not a positive finite number (black,
// negative, NaN, infinite) are not counted and do not enter their block's mean, so one bad pixel cannot
// poison the average; a block whose mean is darker than the range is not counted either, a brighter one
// goes into the last bin.
#extension GL_EXT_scalar_block_layout : require
#include "shared/exposure_types.h"

layout(local_size_x = kExposureHistogramGroupSize, local_size_y = kExposureHistogramGroupSize) in;

layout(set = 0, binding = kExposureHdrBinding) uniform sampler2D hdrImage;
layout(set = 0, binding = kExposureHistogramBinding, scalar) buffer HistogramBlock { ExposureHistogram histogram; };
layout(push_constant, scalar) uniform Push { ExposurePushConstants push; };

shared uint binCounts[kExposureBins];
shared uint binFractions[kExposureBins];

void main() {
  uint index = gl_LocalInvocationIndex;  // 256 threads: one bin each
  binCounts[index] = 0u;
  binFractions[index] = 0u;
  barrier();
  uvec2 corner = gl_GlobalInvocationID.xy * kExposurePixelsPerThread;
  uint valid = 0u;
  float log2Sum = 0.0;
  for (uint y = 0u; y < kExposurePixelsPerThread; ++y) {
    for (uint x = 0u; x < kExposurePixelsPerThread; ++x) {
      uvec2 pixel = corner + uvec2(x, y);
      if (any(greaterThanEqual(pixel, uvec2(push.width, push.height)))) continue;
      vec3 color = texelFetch(hdrImage, ivec2(pixel), 0).rgb;
      float luminance = dot(color, vec3(0.2126, 0.7152, 0.0722));
      if (luminance > 0.0 && !isnan(luminance) && !isinf(luminance)) {
        log2Sum += log2(luminance);
        ++valid;
      }
    }
  }
  if (valid > 0u) {
    float position = (log2Sum / float(valid) - kExposureMinimumLog2) * (float(kExposureBins) / kExposureLog2Range);
    if (position >= 0.0) {
      position = min(position, float(kExposureBins) - 1.0 / kExposureFractionScale);
      uint bin = uint(position);
      atomicAdd(binCounts[bin], valid);
      atomicAdd(binFractions[bin], valid * uint((position - float(bin)) * kExposureFractionScale));
    }
  }
  barrier();
  if (binCounts[index] != 0u) {
    atomicAdd(histogram.counts[index], binCounts[index]);
    atomicAdd(histogram.fractions[index], binFractions[index]);
  }
}
