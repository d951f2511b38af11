#version 460
// Visibility path, step 1 of the classification: counts, per material, the tiles it appears in.
// MaterialBins is zeroed (transfer fill) before this pass.
#include "visibility_set.glsl"

void visitMaterial(uint material, uint tile) { atomicAdd(bins[material].tileCount, 1u); }

#include "classify_tiles.glsl"
