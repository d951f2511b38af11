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
  float viewerAnisotropy;  // > 0: sampled with sampleViewerAnisotropic() (TextureTransform::row1.w)
};

SlotCoordinate slotCoordinate(MaterialData material, uint slot, MaterialCoordinates coordinates) {
  TextureTransform transform = material.transforms[slot];
  uint set = transform.row0.w > 0.5 ? 1u : 0u;
  mat2 linear = mat2(transform.row0.x, transform.row1.x, transform.row0.y, transform.row1.y);
  SlotCoordinate result;
  result.uv = linear * coordinates.uv[set] + vec2(transform.row0.z, transform.row1.z);
  result.ddx = linear * coordinates.ddx[set];
  result.ddy = linear * coordinates.ddy[set];
  result.viewerAnisotropy = transform.row1.w;
  return result;
}

// The anisotropic filter of the Khronos Sample Viewer's renderer (SwiftShader under ANGLE), for comparisons
// with it on devices whose own anisotropic filtering differs or is off (lavapipe): the footprint's major
// axis m (the longer of the two texel-space gradients) and area-preserving minor extent det / |m| give
// anisotropy a = min(|m|^2 / det, maxAnisotropy); round(a) trilinear taps, equally weighted, spread evenly
// over the major axis (centred at offsets (i + 1/2) / n - 1/2 of it), each at lambda = log2(|m| / a): the
// isotropic gradients of that length give the sampler exactly that lambda. The sampler is LINEAR /
// LINEAR_MIPMAP_LINEAR without anisotropy of its own (upload/material_samplers.h).
vec4 sampleViewerAnisotropic(sampler2D image, SlotCoordinate coordinate) {
  vec2 size = vec2(textureSize(image, 0));
  vec2 dx = coordinate.ddx * size;
  vec2 dy = coordinate.ddy * size;
  float majorSquared = max(dot(dx, dx), dot(dy, dy));
  float determinant = abs(dx.x * dy.y - dx.y * dy.x);
  if (!(majorSquared > 0.0)) return textureGrad(image, coordinate.uv, coordinate.ddx, coordinate.ddy);
  float anisotropy = determinant > 0.0 ? min(majorSquared / determinant, coordinate.viewerAnisotropy)
                                       : coordinate.viewerAnisotropy;
  vec2 majorAxis = dot(dx, dx) >= dot(dy, dy) ? coordinate.ddx : coordinate.ddy;
  float footprint = sqrt(majorSquared) / anisotropy;  // texels
  vec2 gradientX = vec2(footprint / size.x, 0.0);
  vec2 gradientY = vec2(0.0, footprint / size.y);
  int taps = max(int(roundEven(anisotropy)), 1);
  vec4 sum = vec4(0.0);
  for (int tap = 0; tap < taps; ++tap) {
    vec2 uv = coordinate.uv + majorAxis * ((float(tap) + 0.5) / float(taps) - 0.5);
    sum += textureGrad(image, uv, gradientX, gradientY);
  }
  return sum / float(taps);
}

vec4 sampleSlot(sampler2D image, SlotCoordinate coordinate) {
  if (coordinate.viewerAnisotropy > 0.0) return sampleViewerAnisotropic(image, coordinate);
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
