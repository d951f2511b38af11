// Ambient occlusion (src/passes/ambient_occlusion): the push constants, bindings and sample counts its two
// compute shaders share.
#ifndef SALAMANDER_AMBIENT_OCCLUSION_TYPES_H
#define SALAMANDER_AMBIENT_OCCLUSION_TYPES_H

#include "shared/shared_types.h"

SHARED_BEGIN

// GTAO: slices (screen-space directions) per pixel, and depth samples on each side of a slice. The slice
// rotation and the step offsets vary over a 4x4 pixel pattern, so the denoise's 4x4 window (aligned with
// the pattern: every offset once) sees 16x the slices.
SHARED_CONST(uint, kAmbientOcclusionSlices, 2u);
SHARED_CONST(uint, kAmbientOcclusionSteps, 4u);
// The raw (per-pixel) visibility is stored times this: a pixel's slices alone reach up to pi/2 on an open
// surface (only their average over directions is the hemisphere's 1), and the r8 target must not clip them.
SHARED_CONST(float, kAmbientOcclusionRawScale, 0.5f);

// Set 1 of both shaders (set 0 is the frame: camera matrices and viewport).
SHARED_CONST(uint, kAmbientOcclusionDepthBinding, 0u);   // depth, reverse Z (sampled)
SHARED_CONST(uint, kAmbientOcclusionNormalBinding, 1u);  // the G-buffer normal (sampled)
SHARED_CONST(uint, kAmbientOcclusionSourceBinding, 2u);  // denoise: the raw visibility (sampled)
SHARED_CONST(uint, kAmbientOcclusionTargetBinding, 3u);  // r8 storage: raw (GTAO) or final (denoise)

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
