#version 460
// Automatic exposure, step 2 (one workgroup, one thread a bin): the average log2 luminance of the pixels
// between the low and high percentiles of the histogram (each bin at its pixels' mean position, so a
// uniform image measures its exact luminance), then the adapted luminance moves that way by the share
// push.adaptation = 1 - exp(-dt / tau) (exponential adaptation in log space), and the multiplier maps it
// to middle grey: multiplier = middleGrey / 2^adapted * 2^compensation. Zeroes the histogram for the next
// frame. An empty histogram (all black) keeps the adapted value.
#extension GL_EXT_scalar_block_layout : require
#include "shared/exposure_types.h"

layout(local_size_x = kExposureBins) in;

layout(set = 0, binding = kExposureHistogramBinding, scalar) buffer HistogramBlock { ExposureHistogram histogram; };
layout(set = 0, binding = kExposureStateBinding, scalar) buffer StateBlock { ExposureState state; };
layout(push_constant, scalar) uniform Push { ExposurePushConstants push; };

shared float binCounts[kExposureBins];
shared float binMeans[kExposureBins];  // log2 luminance

void main() {
  uint index = gl_LocalInvocationIndex;
  uint count = histogram.counts[index];
  float inBin = count > 0u ? (float(histogram.fractions[index]) / float(count) + 0.5) / kExposureFractionScale : 0.5;
  binCounts[index] = float(count);
  binMeans[index] = kExposureMinimumLog2 + (float(index) + inBin) * (kExposureLog2Range / float(kExposureBins));
  histogram.counts[index] = 0u;
  histogram.fractions[index] = 0u;
  barrier();
  if (index != 0u) return;

  float total = 0.0;
  for (uint bin = 0u; bin < kExposureBins; ++bin) total += binCounts[bin];
  float low = total * push.lowPercentile;
  float high = total * push.highPercentile;
  float cumulative = 0.0;
  float weightSum = 0.0;
  float weighted = 0.0;
  for (uint bin = 0u; bin < kExposureBins; ++bin) {
    float begin = cumulative;
    cumulative += binCounts[bin];
    float overlap = max(0.0, min(cumulative, high) - max(begin, low));
    weighted += overlap * binMeans[bin];
    weightSum += overlap;
  }
  float adapted = state.adaptedLog2Luminance;
  float target = weightSum > 0.0 ? weighted / weightSum : adapted;
  adapted += (target - adapted) * push.adaptation;
  state.adaptedLog2Luminance = adapted;
  state.targetLog2Luminance = target;
  state.multiplier = push.middleGrey * exp2(push.compensationEv - adapted);
  state.frames += 1u;
}
