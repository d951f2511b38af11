// Constants of tiled compute lighting (src/passes/lighting/lighting.comp), shared by C++ (dispatch sizes,
// tests) and GLSL.
//
// The screen is cut into kLightTileSize x kLightTileSize pixel tiles, one workgroup each. A workgroup finds
// its tile's depth range, culls every light against the tile's view-space sub-frustum, keeps the survivors
// as a bit mask in shared memory (bit i = light i, so lights are shaded in the same order as the fragment
// path: the sums are identical, not just close) and shades its pixels with them.
#ifndef SALAMANDER_LIGHTING_TYPES_H
#define SALAMANDER_LIGHTING_TYPES_H

#include "shared/frame_types.h"
#include "shared/shared_types.h"

SHARED_BEGIN

SHARED_CONST(uint, kLightTileSize, 16u);
SHARED_CONST(uint, kLightTileThreads, kLightTileSize * kLightTileSize);
// One bit per light of the frame's light table.
SHARED_CONST(uint, kLightMaskWords, kMaxLights / 32u);

// A light with range 0 (glTF: infinite) is culled where its intensity / d^2, times the frame's exposure,
// falls below this illuminance: d = sqrt(maxComponent(color) * exposure / threshold). 1/1024 of an
// exposed lux is under one 8-bit step of an sRGB target even in its darkest codes (1/255 encoded is
// ~3e-4 linear, and a Lambert surface returns at most E/pi), so the cut is invisible in the output.
SHARED_CONST(float, kUnboundedLightThreshold, 1.0f / 1024.0f);

SHARED_END

#endif
