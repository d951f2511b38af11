// Set 2 of the visibility compute passes (bindings in shared/visibility_types.h) and their push constants.
#ifndef SALAMANDER_VISIBILITY_SET_GLSL
#define SALAMANDER_VISIBILITY_SET_GLSL

#include "shared/scene_types.h"
#include "shared/visibility_types.h"

layout(push_constant, scalar) uniform VisibilityBlock { VisibilityPushConstants push; };

layout(set = kVisibilitySet, binding = kVisibilityImageBinding, r32ui) uniform readonly uimage2D visibilityImage;
layout(set = kVisibilitySet, binding = kDrawTableBinding, scalar) readonly buffer DrawTable { DrawData draws[]; };
layout(set = kVisibilitySet, binding = kMaterialBinsBinding, scalar) buffer MaterialBins { MaterialBin bins[]; };
layout(set = kVisibilitySet, binding = kMaterialTilesBinding) buffer MaterialTiles { uint tiles[]; };

// The material of a pixel's surface, or kVisibilityNone where there is none (or outside the image).
uint materialAt(ivec2 pixel) {
  if (any(greaterThanEqual(pixel, imageSize(visibilityImage)))) return kVisibilityNone;
  uint id = imageLoad(visibilityImage, pixel).r;
  if (id == kVisibilityNone) return kVisibilityNone;
  return draws[id >> push.primitiveBits].materialIndex;
}

#endif
