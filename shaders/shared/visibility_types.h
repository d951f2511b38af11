// The visibility buffer path (src/passes/visibility): the ids its raster pass writes, the per-material
// bins its classification fills, and the push constants of its compute passes.
#ifndef SALAMANDER_VISIBILITY_TYPES_H
#define SALAMANDER_VISIBILITY_TYPES_H

#include "shared/shared_types.h"

SHARED_BEGIN

// A visibility texel is (drawIndex << primitiveBits) | primitive, or kVisibilityNone where no opaque
// surface is (the clear value). primitiveBits is chosen per scene so that both fit in 32 bits.
SHARED_CONST(uint, kVisibilityNone, 0xFFFFFFFFu);
// Classification and resolve work in square tiles of this many pixels a side (one workgroup each).
SHARED_CONST(uint, kVisibilityTileSize, 8u);
// The prefix sum over materials runs in one workgroup of this many invocations.
SHARED_CONST(uint, kMaterialBinScanSize, 256u);

// Set 2 of the visibility compute passes.
SHARED_CONST(uint, kVisibilitySet, 2u);
SHARED_CONST(uint, kVisibilityImageBinding, 0u);   // R32_UINT ids, sampled (texelFetch)
SHARED_CONST(uint, kDrawTableBinding, 1u);         // DrawData[]
SHARED_CONST(uint, kSceneIndicesBinding, 2u);      // uint[] (the scene's index buffer)
SHARED_CONST(uint, kSceneVerticesBinding, 3u);     // Vertex[]
SHARED_CONST(uint, kMaterialBinsBinding, 4u);      // MaterialBin[]
SHARED_CONST(uint, kMaterialTilesBinding, 5u);     // uint[]: packed tile coordinates, grouped by material
SHARED_CONST(uint, kAlbedoStorageBinding, 6u);     // the G-buffer as storage images (albedo: UNORM view)
SHARED_CONST(uint, kNormalStorageBinding, 7u);
SHARED_CONST(uint, kParametersStorageBinding, 8u);
SHARED_CONST(uint, kEmissiveStorageBinding, 9u);

// One material's share of the frame (bin materialCount: the pixels where no surface is). The first three members are the VkDispatchIndirectCommand of that
// material's resolve (one workgroup per tile), so a bin's offset in the buffer is its indirect offset.
// Invariants after the prefix sum: groupCountX == tileCount, bins' tile ranges [firstTile, firstTile +
// tileCount) are disjoint and in material order, cursor == 0 (the scatter pass counts it up to tileCount).
struct MaterialBin {
  uint groupCountX;
  uint groupCountY;
  uint groupCountZ;
  uint firstTile;
  uint tileCount;
  uint cursor;
  uint padding0;
  uint padding1;
};
SHARED_CHECK(MaterialBin, 32);
SHARED_OFFSET(MaterialBin, firstTile, 12);

struct VisibilityPushConstants {
  uint materialIndex;  // resolve: the bin being resolved
  uint materialCount;  // materials; the buffer holds materialCount + 1 bins (the last: background)
  uint primitiveBits;  // see kVisibilityNone
  uint tileCapacity;   // entries of the tile list (overflowing tiles are dropped, never written out of range)
};
SHARED_CHECK(VisibilityPushConstants, 16);

SHARED_END

#endif
