#version 460
// Visibility path, step 2 of the classification: an exclusive prefix sum of the materials' tile counts
// gives each material its range of the tile list, and its resolve's indirect dispatch size. One
// workgroup: each invocation sums a contiguous run of bins, a Hillis-Steele scan combines the runs.
#include "visibility_set.glsl"

layout(local_size_x = kMaterialBinScanSize) in;

shared uint runTotals[kMaterialBinScanSize];

void main() {
  uint invocation = gl_LocalInvocationIndex;
  uint binCount = push.materialCount + 1u;  // the materials and the background bin
  uint perInvocation = (binCount + kMaterialBinScanSize - 1u) / kMaterialBinScanSize;
  uint begin = min(invocation * perInvocation, binCount);
  uint end = min(begin + perInvocation, binCount);
  uint runTotal = 0u;
  for (uint material = begin; material < end; ++material) runTotal += bins[material].tileCount;
  runTotals[invocation] = runTotal;
  barrier();
  for (uint distance = 1u; distance < kMaterialBinScanSize; distance <<= 1u) {
    uint addend = invocation >= distance ? runTotals[invocation - distance] : 0u;
    barrier();
    runTotals[invocation] += addend;
    barrier();
  }
  uint first = runTotals[invocation] - runTotal;  // exclusive: the tiles of every earlier run
  for (uint material = begin; material < end; ++material) {
    uint count = bins[material].tileCount;
    bins[material].firstTile = first;
    bins[material].groupCountX = count;
    bins[material].groupCountY = 1u;
    bins[material].groupCountZ = 1u;
    bins[material].cursor = 0u;
    first += count;
  }
}
