// KHR_materials_transmission (src/passes/scene_copy, src/passes/transmission): the bindings and push
// constants of the scene copy's downsample chain and the set the transmission pass samples the copy from.
#ifndef SALAMANDER_TRANSMISSION_TYPES_H
#define SALAMANDER_TRANSMISSION_TYPES_H

#include "shared/shared_types.h"

SHARED_BEGIN

// The most mips the scene copy has: a full chain of a 16384-pixel side (mip 0 is the frame's size).
SHARED_CONST(uint, kSceneCopyMaxMips, 15u);
// Set 0 of scene_copy_downsample.comp: the level read (bilinear, clamp to edge) and the level written.
SHARED_CONST(uint, kSceneCopySourceBinding, 0u);
SHARED_CONST(uint, kSceneCopyTargetBinding, 1u);
// Set 4 of transmission.frag: the whole copy, trilinear, clamp to edge.
SHARED_CONST(uint, kSceneCopySet, 4u);
SHARED_CONST(uint, kSceneCopyBinding, 0u);
// The Sample Viewer's copy is 1024 pixels wide (log2 = 10 levels) whatever the canvas, and it samples
// it at lod = 10 * roughness: the blur spans 2^(10 * (roughness - 1)) of the view's width. The
// transmission pass keeps that span on a copy of any width W: lod = log2(W) - 10 * (1 - roughness).
SHARED_CONST(float, kSampleViewerCopyLevels, 10.0f);

struct SceneCopyPushConstants {
  vec2 targetTexelSize;  // 1 / the written level's size
  uint padding0;
  uint padding1;
};
SHARED_CHECK(SceneCopyPushConstants, 16);

SHARED_END

#endif
