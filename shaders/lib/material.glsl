// Material evaluation shared by the G-buffer, prepass (alpha mask) and forward passes: set 1 holds one
// material's five textures (lavapipe has no descriptor indexing).
//
// Material textures are sampled through sampleSlot() (sampleMaterialTexture() for a slot). Where the
// driver's helper invocations read storage buffers correctly, with implicit derivatives (texture()): the
// fastest (explicit gradients cost the H100's G-buffer pass 22%, docs/PERF.md). Where they do not (lavapipe: its helper invocations
// read zeros from storage buffers, so the uv of a 2x2 quad straddling a triangle edge, which went through
// the material table's texture transform, is wrong there and picks a tiny mip: speckles and diagonal
// seams), with explicit gradients (textureGrad): taken once, of the interpolated texture coordinates
// only, in uniform control flow before any discard (materialCoordinates()), and carried through the
// KHR_texture_transform. The choice is the specialization constant below (passes/common/material_pipeline.h).
#ifndef SALAMANDER_MATERIAL_GLSL
#define SALAMANDER_MATERIAL_GLSL

#include "shared/bindings.h"
#include "shared/scene_types.h"

layout(set = 1, binding = 0) uniform sampler2D baseColorTexture;
layout(set = 1, binding = 1) uniform sampler2D metallicRoughnessTexture;
layout(set = 1, binding = 2) uniform sampler2D normalTexture;
layout(set = 1, binding = 3) uniform sampler2D occlusionTexture;
layout(set = 1, binding = 4) uniform sampler2D emissiveTexture;

// constant_id 0 of the geometry passes' pipelines: true where helper invocations cannot be trusted.
layout(constant_id = 0) const bool kExplicitMaterialGradients = true;

// Both texture coordinate sets with their screen-space gradients.
struct MaterialCoordinates {
  vec2 uv[2];
  vec2 ddx[2];
  vec2 ddy[2];
};

// Fragment shaders only (compute shaders, which have no derivatives, define SALAMANDER_NO_DERIVATIVES and
// build MaterialCoordinates themselves). Must be called in uniform control flow (before any discard).
#ifndef SALAMANDER_NO_DERIVATIVES
MaterialCoordinates materialCoordinates(vec4 interpolatedUv) {
  MaterialCoordinates coordinates;
  coordinates.uv[0] = interpolatedUv.xy;
  coordinates.uv[1] = interpolatedUv.zw;
  coordinates.ddx[0] = dFdx(interpolatedUv.xy);
  coordinates.ddx[1] = dFdx(interpolatedUv.zw);
  coordinates.ddy[0] = dFdy(interpolatedUv.xy);
  coordinates.ddy[1] = dFdy(interpolatedUv.zw);
  return coordinates;
}
#endif

// The texture coordinate of slot `slot` (0 base colour .. 4 emissive) after KHR_texture_transform, and its
// gradients (the transform's linear part applied to the set's gradients).
struct SlotCoordinate {
  vec2 uv;
  vec2 ddx;
  vec2 ddy;
};

SlotCoordinate slotCoordinate(MaterialData material, uint slot, MaterialCoordinates coordinates) {
  TextureTransform transform = material.transforms[slot];
  uint set = transform.row0.w > 0.5 ? 1u : 0u;
  mat2 linear = mat2(transform.row0.x, transform.row1.x, transform.row0.y, transform.row1.y);
  SlotCoordinate result;
  result.uv = linear * coordinates.uv[set] + vec2(transform.row0.z, transform.row1.z);
  result.ddx = linear * coordinates.ddx[set];
  result.ddy = linear * coordinates.ddy[set];
  return result;
}

vec4 sampleSlot(sampler2D image, SlotCoordinate coordinate) {
#ifndef SALAMANDER_NO_DERIVATIVES
  if (!kExplicitMaterialGradients) return texture(image, coordinate.uv);
#endif
  return textureGrad(image, coordinate.uv, coordinate.ddx, coordinate.ddy);
}

vec4 sampleMaterialTexture(sampler2D image, MaterialData material, uint slot, MaterialCoordinates coordinates) {
  return sampleSlot(image, slotCoordinate(material, slot, coordinates));
}

vec4 materialBaseColor(MaterialData material, MaterialCoordinates coordinates, vec4 vertexColor) {
  return material.baseColorFactor * vertexColor * sampleMaterialTexture(baseColorTexture, material, 0u, coordinates);
}

#ifndef SALAMANDER_NO_DERIVATIVES
// Discards per glTF alphaMode MASK.
void applyAlphaMask(MaterialData material, float alpha) {
  if (material.alphaMode == kAlphaMask && alpha < material.alphaCutoff) discard;
}
#endif

#endif
