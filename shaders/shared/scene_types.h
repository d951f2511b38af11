// Scene data as the GPU sees it: vertices pulled through buffer device address, the material table,
// and the per-draw push constants of the depth prepass, G-buffer, shadow and forward passes.
#ifndef SALAMANDER_SCENE_TYPES_H
#define SALAMANDER_SCENE_TYPES_H

#include "shared/shared_types.h"

SHARED_BEGIN

// One vertex of the global vertex buffer. uv0 is split around normal so that the struct has no padding.
struct Vertex {
  vec3 position;
  float uv0x;
  vec3 normal;
  float uv0y;
  vec4 tangent;  // xyz tangent, w = handedness (+1 or -1); zero when the primitive has no tangents
  vec4 color;    // COLOR_0, linear, (1,1,1,1) when absent
  vec2 uv1;
};
SHARED_CHECK(Vertex, 72);
SHARED_OFFSET(Vertex, normal, 16);
SHARED_OFFSET(Vertex, tangent, 32);
SHARED_OFFSET(Vertex, color, 48);
SHARED_OFFSET(Vertex, uv1, 64);

SHARED_CONST(uint, kAlphaOpaque, 0u);
SHARED_CONST(uint, kAlphaMask, 1u);
SHARED_CONST(uint, kAlphaBlend, 2u);

// Bits of MaterialData::textureFlags: which texture slots hold a real texture (otherwise the factor alone).
SHARED_CONST(uint, kHasBaseColorTexture, 1u);
SHARED_CONST(uint, kHasMetallicRoughnessTexture, 2u);
SHARED_CONST(uint, kHasNormalTexture, 4u);
SHARED_CONST(uint, kHasOcclusionTexture, 8u);
SHARED_CONST(uint, kHasEmissiveTexture, 16u);

// KHR_texture_transform for one texture slot: uv' = mat3(rows) * vec3(uv, 1); texCoord picks UV set 0 or 1.
// row1.w > 0: the slot is sampled with the Khronos Sample Viewer's anisotropic filter, emulated in the shader
// with at most that many taps (lib/material.glsl; upload/material_samplers.h says when).
struct TextureTransform {
  vec4 row0;  // xyz = first row of the 3x3 affine matrix, w = texCoord set (0 or 1)
  vec4 row1;  // xyz = second row, w = the viewer's maximum anisotropy, or 0: the sampler as it is
};
SHARED_CHECK(TextureTransform, 32);

// The material table entry; slot order: base colour, metallic-roughness, normal, occlusion, emissive.
struct MaterialData {
  vec4 baseColorFactor;
  vec3 emissiveFactor;  // already multiplied by KHR_materials_emissive_strength
  float metallicFactor;
  float roughnessFactor;
  float normalScale;
  float occlusionStrength;
  float alphaCutoff;
  uint alphaMode;
  uint doubleSided;
  uint textureFlags;
  uint padding;
  TextureTransform transforms[5];
};
SHARED_CHECK(MaterialData, 64 + 5 * 32);
SHARED_OFFSET(MaterialData, transforms, 64);

// Push constants of every pass that draws scene geometry.
struct DrawPushConstants {
  mat4 model;
  uint64_t vertexAddress;  // VkDeviceAddress of the global vertex buffer
  uint materialIndex;
  uint cascadeIndex;  // shadow pass: which cascade's view-projection to use
  uint drawIndex;     // GpuDraw::drawIndex: the visibility buffer's draw id (passes/visibility)
  uint firstTriangle;  // firstIndex / 3: + gl_PrimitiveID is the triangle's index (the meshlet view)
};
SHARED_CHECK(DrawPushConstants, 88);
SHARED_OFFSET(DrawPushConstants, vertexAddress, 64);
SHARED_OFFSET(DrawPushConstants, drawIndex, 80);

// Bits of DrawData::flags.
SHARED_CONST(uint, kDrawMirrored, 1u);  // the world matrix mirrors: front faces wind clockwise

// The draw table of the visibility path: what its material resolve needs to rebuild a pixel's triangle
// from the draw id in the visibility buffer. One entry per opaque draw, in GpuScene::opaqueDraws order.
struct DrawData {
  mat4 model;
  uint firstIndex;
  int vertexOffset;
  uint materialIndex;
  uint flags;  // kDrawMirrored
};
SHARED_CHECK(DrawData, 80);
SHARED_OFFSET(DrawData, firstIndex, 64);
SHARED_OFFSET(DrawData, flags, 76);

SHARED_END

#endif
