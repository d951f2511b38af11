#version 460
// Visibility path, step 3 of the classification: writes each tile into the tile list of every material it
// holds (the ranges come from material_offsets.comp). The same traversal as material_count.comp, so each
// material receives exactly tileCount tiles.
#include "visibility_set.glsl"

void visitMaterial(uint material, uint tile) {
  uint slot = bins[material].firstTile + atomicAdd(bins[material].cursor, 1u);
  if (slot < push.tileCapacity) tiles[slot] = tile;
}

#include "classify_tiles.glsl"
