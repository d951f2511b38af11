// Per-frame data shared by every pass: the camera, the sun and its shadow cascades, settings, and the
// punctual-light table. One FrameUniforms buffer and one light buffer per frame in flight.
#ifndef SALAMANDER_FRAME_TYPES_H
#define SALAMANDER_FRAME_TYPES_H

#include "shared/shared_types.h"

SHARED_BEGIN

SHARED_CONST(uint, kCascadeCount, 4u);
SHARED_CONST(uint, kMaxLights, 8192u);

// Debug views (FrameUniforms::debugView): what the lighting pass writes instead of the lit colour.
SHARED_CONST(uint, kViewFinal, 0u);
SHARED_CONST(uint, kViewAlbedo, 1u);
SHARED_CONST(uint, kViewNormal, 2u);
SHARED_CONST(uint, kViewRoughness, 3u);
SHARED_CONST(uint, kViewMetallic, 4u);
SHARED_CONST(uint, kViewDepth, 5u);
SHARED_CONST(uint, kViewPosition, 6u);
SHARED_CONST(uint, kViewAmbientOcclusion, 7u);
SHARED_CONST(uint, kViewEmissive, 8u);
SHARED_CONST(uint, kViewShadowCascades, 9u);
SHARED_CONST(uint, kViewIrradiance, 10u);
SHARED_CONST(uint, kViewLightCount, 11u);
// The KHR_materials_* views: drawn by the forward materials pass on the materials with an extension; the
// deferred pixels show the value a material without the extension has (lib/gbuffer_read.glsl).
SHARED_CONST(uint, kViewClearcoat, 12u);           // clearcoat factor (texture included)
SHARED_CONST(uint, kViewClearcoatRoughness, 13u);
SHARED_CONST(uint, kViewClearcoatNormal, 14u);     // n * 0.5 + 0.5
SHARED_CONST(uint, kViewSpecular, 15u);            // dielectric F0 * specular weight
SHARED_CONST(uint, kViewSheen, 16u);               // sheen colour
SHARED_CONST(uint, kViewSheenRoughness, 17u);
// The screen-space ambient occlusion alone (passes/ambient_occlusion); kViewAmbientOcclusion shows the
// occlusion the lighting applies: the material's times the screen-space one.
SHARED_CONST(uint, kViewScreenSpaceAmbientOcclusion, 18u);
// A colour per meshlet (scene/meshlets.h), written into the G-buffer's albedo by both G-buffer paths.
SHARED_CONST(uint, kViewMeshlets, 19u);
// The motion vectors (passes/motion_vectors, shared/temporal_types.h): red = 0.5 + x / 16 px, green =
// 0.5 + y / 16 px, blue 0.5; no motion is mid-grey.
SHARED_CONST(uint, kViewMotion, 20u);
// KHR_materials_transmission / _volume (passes/transmission): the transmission factor (texture included) and
// the volume thickness (factor * texture G, in the mesh's object units; 0 for thin-walled surfaces), on
// every transmissive surface; other surfaces show 0.
SHARED_CONST(uint, kViewTransmission, 21u);
SHARED_CONST(uint, kViewThickness, 22u);

// Tone mappers (FrameUniforms::tonemapper).
SHARED_CONST(uint, kTonemapNone, 0u);
SHARED_CONST(uint, kTonemapAces, 1u);
SHARED_CONST(uint, kTonemapKhronosPbrNeutral, 2u);
SHARED_CONST(uint, kTonemapAgx, 3u);
SHARED_CONST(uint, kTonemapReinhard, 4u);

// Bits of FrameUniforms::flags.
SHARED_CONST(uint, kFlagShadows, 1u);
SHARED_CONST(uint, kFlagImageBasedLighting, 2u);
SHARED_CONST(uint, kFlagMultiScatter, 4u);
SHARED_CONST(uint, kFlagSun, 8u);
SHARED_CONST(uint, kFlagGammaOutput, 16u);  // encode with pow(1/2.2) into a UNORM target (Sample Viewer)
SHARED_CONST(uint, kFlagSampleViewerBackground, 32u);  // the Sample Viewer's background projection (skybox)
SHARED_CONST(uint, kFlagOctahedralNormals, 64u);  // G-buffer normal encoding (lib/packing.glsl)
// The lighting multiplies the screen-space ambient occlusion target into the indirect light.
SHARED_CONST(uint, kFlagAmbientOcclusion, 128u);
// The tone map takes its exposure from ExposureState (passes/exposure) instead of environment.w.
SHARED_CONST(uint, kFlagAutoExposure, 256u);
// The background is black instead of the environment (RenderSettings::background off: the Sample Viewer's
// references made with --background 0, which its transmission copy sees as well).
SHARED_CONST(uint, kFlagBlackBackground, 512u);

struct FrameUniforms {
  mat4 view;
  mat4 projection;
  mat4 viewProjection;
  mat4 inverseViewProjection;
  mat4 cascadeViewProjection[4];
  vec4 cascadeSplits;    // view-space distance where each cascade ends
  vec4 cameraPosition;   // xyz world, w unused
  vec4 sunDirection;     // xyz: unit vector from the surface towards the sun; w: illuminance (lux)
  vec4 sunColor;         // rgb linear colour; w: shadow normal offset (world units per texel)
  vec4 viewport;         // width, height, 1/width, 1/height
  vec4 environment;      // x: IBL intensity, y: prefiltered mip count, z: rotation (radians), w: exposure multiplier
  vec4 shadowParameters; // x: cascade texel size (uv), y: PCF radius (texels), z: near, w: far (0 = infinite)
  uint lightCount;
  uint debugView;
  uint tonemapper;
  uint flags;
  // This frame's sub-pixel jitter (RenderSettings::jitterPixels): xy pixels, zw the NDC offset added to
  // projection and viewProjection (2 * pixels / extent). The jittered matrices above are what every pass
  // rasterizes and reconstructs with; the unjittered one is for what must not jitter (motion vectors, TAA).
  vec4 jitter;
  mat4 unjitteredViewProjection;
  // The previous frame's unjittered view-projection (the motion vectors' camera motion); this frame's on
  // the first frame and after a camera cut or a resize (no motion).
  mat4 previousUnjitteredViewProjection;
};
SHARED_CHECK(FrameUniforms, 64 * 8 + 16 * 7 + 16 + 16 + 64 + 64);
SHARED_OFFSET(FrameUniforms, cascadeSplits, 512);
SHARED_OFFSET(FrameUniforms, lightCount, 624);

SHARED_CONST(uint, kLightPoint, 0u);
SHARED_CONST(uint, kLightSpot, 1u);

// A punctual light (KHR_lights_punctual): radiant intensity = color * intensity (candela).
struct LightData {
  vec3 position;
  float range;     // 0 = infinite; otherwise the KHR window (1 - (d/range)^4)^2 applies
  vec3 color;      // linear colour * intensity
  uint type;
  vec3 direction;  // the way the light shines (spot)
  float spotScale; // 1 / max(cos(inner) - cos(outer), 1e-4)
  float spotOffset;// -cos(outer) * spotScale
  float padding0;
  float padding1;
  float padding2;
};
SHARED_CHECK(LightData, 64);

SHARED_END

#endif
