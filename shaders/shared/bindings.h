// Descriptor set and binding numbers, one place for C++ and GLSL.
#ifndef SALAMANDER_BINDINGS_H
#define SALAMANDER_BINDINGS_H

#include "shared/shared_types.h"

SHARED_BEGIN

// Set 0, every pass: the frame.
SHARED_CONST(uint, kFrameSet, 0u);
SHARED_CONST(uint, kFrameUniformsBinding, 0u);
SHARED_CONST(uint, kLightsBinding, 1u);
SHARED_CONST(uint, kMaterialsBinding, 2u);
SHARED_CONST(uint, kVerticesBinding, 3u);  // read only where the device has no buffer device address
// One uint per triangle of the index buffer: the meshlet it is in (scene/meshlets.h); read by --view meshlets.
SHARED_CONST(uint, kMeshletIdsBinding, 4u);

// Set 1 of geometry passes: one material's textures (no descriptor indexing on lavapipe).
SHARED_CONST(uint, kMaterialSet, 1u);
SHARED_CONST(uint, kBaseColorTextureBinding, 0u);
SHARED_CONST(uint, kMetallicRoughnessTextureBinding, 1u);
SHARED_CONST(uint, kNormalTextureBinding, 2u);
SHARED_CONST(uint, kOcclusionTextureBinding, 3u);
SHARED_CONST(uint, kEmissiveTextureBinding, 4u);

// Set 1 of the lighting pass: the G-buffer (and, for compute lighting, the output and the tile lists).
SHARED_CONST(uint, kGBufferSet, 1u);
SHARED_CONST(uint, kGBufferAlbedoBinding, 0u);
SHARED_CONST(uint, kGBufferNormalBinding, 1u);
SHARED_CONST(uint, kGBufferParametersBinding, 2u);
SHARED_CONST(uint, kGBufferEmissiveBinding, 3u);
SHARED_CONST(uint, kDepthBinding, 4u);
SHARED_CONST(uint, kHdrOutputBinding, 5u);
SHARED_CONST(uint, kLightTilesBinding, 6u);
SHARED_CONST(uint, kAmbientOcclusionBinding, 7u);  // FrameTargets::ambientOcclusion (both paths)

// Set 2 of the lighting, forward and skybox passes: what lights a surface besides punctual lights.
SHARED_CONST(uint, kEnvironmentSet, 2u);
SHARED_CONST(uint, kShadowMapBinding, 0u);
SHARED_CONST(uint, kIrradianceBinding, 1u);
SHARED_CONST(uint, kPrefilteredBinding, 2u);
SHARED_CONST(uint, kBrdfLutBinding, 3u);
SHARED_CONST(uint, kEnvironmentCubeBinding, 4u);
SHARED_CONST(uint, kCharlieCubeBinding, 5u);  // the sheen IBL (read by lib/layered_material.glsl only)

SHARED_END

#endif
