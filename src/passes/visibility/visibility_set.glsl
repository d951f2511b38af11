// Set 2 of the visibility compute passes (bindings in shared/visibility_types.h) and their push constants.
#ifndef SALAMANDER_VISIBILITY_SET_GLSL
#define SALAMANDER_VISIBILITY_SET_GLSL

#include "shared/scene_types.h"
#include "shared/visibility_types.h"

layout(push_constant, scalar) uniform VisibilityBlock { VisibilityPushConstants push; };

// Sampled, not a storage image: NVIDIA keeps colour compression for images that are never storage images
// (measured: the visibility pass took 3.5 ms at 4K with storage usage, the bound is 2.25 ms).
layout(set = kVisibilitySet, binding = kVisibilityImageBinding) uniform usampler2D visibilityImage;
layout(set = kVisibilitySet, binding = kDrawTableBinding, scalar) readonly buffer DrawTable { DrawData draws[]; };
layout(set = kVisibilitySet, binding = kMaterialBinsBinding, scalar) buffer MaterialBins { MaterialBin bins[]; };
layout(set = kVisibilitySet, binding = kMaterialTilesBinding) buffer MaterialTiles { uint tiles[]; };

ivec2 visibilitySize() { return textureSize(visibilityImage, 0); }
uint visibilityAt(ivec2 pixel) { return texelFetch(visibilityImage, pixel, 0).r; }

// The bin of a pixel: its surface's material, the background bin (push.materialCount) where no surface
// is, kVisibilityNone outside the image.
uint binAt(ivec2 pixel) {
  if (any(greaterThanEqual(pixel, visibilitySize()))) return kVisibilityNone;
  uint id = visibilityAt(pixel);
  if (id == kVisibilityNone) return push.materialCount;
  return draws[id >> push.primitiveBits].materialIndex;
}

#endif
