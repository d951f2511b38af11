// Bloom (src/passes/bloom): the push constants and bindings its three compute shaders share.
#ifndef SALAMANDER_BLOOM_TYPES_H
#define SALAMANDER_BLOOM_TYPES_H

#include "shared/shared_types.h"

SHARED_BEGIN

// The most levels the downsample chain has (level 0: half resolution, each next level half of the last).
SHARED_CONST(uint, kBloomMaxLevels, 6u);
// Set 0 of every bloom shader: the image read (bilinear, mirrored repeat) and the image written.
SHARED_CONST(uint, kBloomSourceBinding, 0u);
SHARED_CONST(uint, kBloomTargetBinding, 1u);

struct BloomPushConstants {
  vec2 sourceTexelSize;  // 1 / the source image's size
  vec2 targetTexelSize;  // 1 / the target image's size
  float strength;        // composite only: hdr = mix(hdr, bloom, strength)
  float levelWeight;     // composite only: 1 / level count (the accumulated chain sums every level)
  uint padding0;
  uint padding1;
};
SHARED_CHECK(BloomPushConstants, 32);
SHARED_OFFSET(BloomPushConstants, strength, 16);

SHARED_END

#endif
