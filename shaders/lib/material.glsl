// Material evaluation shared by the G-buffer, prepass (alpha mask) and forward passes: set 1 holds one
// material's five textures (lavapipe has no descriptor indexing).
#ifndef SALAMANDER_MATERIAL_GLSL
#define SALAMANDER_MATERIAL_GLSL

#include "shared/bindings.h"
#include "shared/scene_types.h"

layout(set = 1, binding = 0) uniform sampler2D baseColorTexture;
layout(set = 1, binding = 1) uniform sampler2D metallicRoughnessTexture;
layout(set = 1, binding = 2) uniform sampler2D normalTexture;
layout(set = 1, binding = 3) uniform sampler2D occlusionTexture;
layout(set = 1, binding = 4) uniform sampler2D emissiveTexture;

// KHR_texture_transform + texCoord selection for slot `slot` (0 base colour .. 4 emissive).
vec2 slotUv(MaterialData material, uint slot, vec2 uv0, vec2 uv1) {
  TextureTransform transform = material.transforms[slot];
  vec2 uv = transform.row0.w > 0.5 ? uv1 : uv0;
  return vec2(dot(transform.row0.xyz, vec3(uv, 1.0)), dot(transform.row1.xyz, vec3(uv, 1.0)));
}

vec4 materialBaseColor(MaterialData material, vec2 uv0, vec2 uv1, vec4 vertexColor) {
  return material.baseColorFactor * vertexColor * texture(baseColorTexture, slotUv(material, 0u, uv0, uv1));
}

// Discards per glTF alphaMode MASK.
void applyAlphaMask(MaterialData material, float alpha) {
  if (material.alphaMode == kAlphaMask && alpha < material.alphaCutoff) discard;
}

#endif
