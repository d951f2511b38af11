#version 460
// Automatic exposure, step 1: the log2-luminance histogram of the HDR image (shared/exposure_types.h).
// Each 16x16 workgroup bins its pixels in shared memory, then adds its non-empty bins to the global
// histogram (zeroed by the previous frame's exposure_adapt.comp, or the pass's reset). Pixels whose
// luminance is not a positive finite number (black, negative, NaN, infinite) are not counted, so one bad
// pixel cannot poison the average; pixels darker than the range are not counted either, brighter ones go
// into the last bin.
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
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (all(lessThan(gl_GlobalInvocationID.xy, uvec2(push.width, push.height)))) {
    vec3 color = texelFetch(hdrImage, pixel, 0).rgb;
    float luminance = dot(color, vec3(0.2126, 0.7152, 0.0722));
    if (luminance > 0.0 && !isnan(luminance) && !isinf(luminance)) {
      float position = (log2(luminance) - kExposureMinimumLog2) * (float(kExposureBins) / kExposureLog2Range);
      if (position >= 0.0) {
        position = min(position, float(kExposureBins) - 1.0 / kExposureFractionScale);
        uint bin = uint(position);
        atomicAdd(binCounts[bin], 1u);
        atomicAdd(binFractions[bin], uint((position - float(bin)) * kExposureFractionScale));
      }
    }
  }
  barrier();
  if (binCounts[index] != 0u) {
    atomicAdd(histogram.counts[index], binCounts[index]);
    atomicAdd(histogram.fractions[index], binFractions[index]);
  }
}
