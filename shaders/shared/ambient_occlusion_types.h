// Ambient occlusion (src/passes/ambient_occlusion): the push constants, bindings and sample counts its two
// compute shaders share.
#ifndef SALAMANDER_AMBIENT_OCCLUSION_TYPES_H
#define SALAMANDER_AMBIENT_OCCLUSION_TYPES_H

#include "shared/shared_types.h"

SHARED_BEGIN

// GTAO runs at half resolution: one evaluation a 2x2 block of pixels, at the block's top-left pixel
// (pixel 2q for raw texel q). Slices (screen-space directions) per evaluation, and depth samples on each
// side of a slice. The slice rotation and the step offsets vary over a 4x4 pattern of raw texels, so the
// denoise's 4x4 window of raw texels (every offset once) sees 16x the slices.
SHARED_CONST(uint, kAmbientOcclusionSlices, 2u);
SHARED_CONST(uint, kAmbientOcclusionSteps, 4u);
// The raw target (R16G16_SFLOAT, half resolution): r = one evaluation's visibility (its slices alone reach up
// to pi/2 on an open surface; only their average over directions is the hemisphere's 1), g = the view
// distance of the pixel it was evaluated at (0 on the background), which the denoise weighs neighbours by.

// Set 1 of both shaders (set 0 is the frame: camera matrices and viewport).
SHARED_CONST(uint, kAmbientOcclusionDepthBinding, 0u);   // depth, reverse Z (sampled)
SHARED_CONST(uint, kAmbientOcclusionNormalBinding, 1u);  // the G-buffer normal (sampled)
SHARED_CONST(uint, kAmbientOcclusionSourceBinding, 2u);  // denoise: the raw visibility (sampled)
SHARED_CONST(uint, kAmbientOcclusionTargetBinding, 3u);  // storage: raw rg16f (GTAO) or final r8 (denoise)

struct AmbientOcclusionPushConstants {
  float radius;          // world-space search radius (metres)
  float strength;        // denoise: final = visibility ^ strength (1: the physical cosine-weighted visibility)
  float depthTolerance;  // denoise: a neighbour counts fully while its distance to the centre's tangent
                         // plane is under this fraction of the centre's view distance, and not at all at 2x
  uint padding0;
};
SHARED_CHECK(AmbientOcclusionPushConstants, 16);

SHARED_END

#endif
