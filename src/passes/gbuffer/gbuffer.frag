#version 460
// G-buffer: albedo (+ occlusion in alpha), world normal (normal map through the TBN), roughness/metallic,
// emission. Depth is read-only here (EQUAL against the prepass).
#include "lib/frame.glsl"
#include "lib/material.glsl"
#include "lib/packing.glsl"

layout(push_constant, scalar) uniform DrawBlock { DrawPushConstants draw; };

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec4 inUv;
layout(location = 4) in vec4 inColor;

layout(location = 0) out vec4 outAlbedo;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec2 outParameters;
layout(location = 3) out vec3 outEmissive;

// Screen-space derivative tangent frame for primitives without tangents (the glTF loader generates them
// whenever a normal map is present, so this is only a safety net).
mat3 derivativeFrame(vec3 normal, vec2 uv) {
  vec3 dpdx = dFdx(inWorldPosition);
  vec3 dpdy = dFdy(inWorldPosition);
  vec2 dudx = dFdx(uv);
  vec2 dudy = dFdy(uv);
  vec3 tangent = dpdx * dudy.y - dpdy * dudx.y;
  tangent = normalize(tangent - normal * dot(normal, tangent) + 1e-6);
  vec3 bitangent = cross(normal, tangent);
  return mat3(tangent, bitangent, normal);
}

void main() {
  MaterialData material = materials[draw.materialIndex];
  vec2 uv0 = inUv.xy;
  vec2 uv1 = inUv.zw;
  vec4 baseColor = materialBaseColor(material, uv0, uv1, inColor);
  applyAlphaMask(material, baseColor.a);

  vec3 normal = normalize(inNormal);
  if ((material.textureFlags & kHasNormalTexture) != 0u) {
    vec2 normalUv = slotUv(material, 2u, uv0, uv1);
    vec3 tangentNormal = texture(normalTexture, normalUv).xyz * 2.0 - 1.0;
    tangentNormal.xy *= material.normalScale;
    mat3 tbn;
    if (dot(inTangent.xyz, inTangent.xyz) > 1e-8) {
      vec3 tangent = normalize(inTangent.xyz - normal * dot(normal, inTangent.xyz));
      float handedness = inTangent.w < 0.0 ? -1.0 : 1.0;
      tbn = mat3(tangent, cross(normal, tangent) * handedness, normal);
    } else {
      tbn = derivativeFrame(normal, normalUv);
    }
    // Double-sided back faces flip the whole frame (as the Khronos Sample Viewer does).
    if (!gl_FrontFacing) tbn = -tbn;
    normal = normalize(tbn * tangentNormal);
  } else if (!gl_FrontFacing) {
    normal = -normal;  // glTF 3.9.4: the back face of a double-sided surface shows the flipped normal
  }

  vec4 metallicRoughness = texture(metallicRoughnessTexture, slotUv(material, 1u, uv0, uv1));
  float roughness = clamp(material.roughnessFactor * metallicRoughness.g, 0.0, 1.0);
  float metallic = clamp(material.metallicFactor * metallicRoughness.b, 0.0, 1.0);
  float occlusion = 1.0;
  if ((material.textureFlags & kHasOcclusionTexture) != 0u) {
    float sampled = texture(occlusionTexture, slotUv(material, 3u, uv0, uv1)).r;
    occlusion = 1.0 + material.occlusionStrength * (sampled - 1.0);
  }
  vec3 emissive = material.emissiveFactor * texture(emissiveTexture, slotUv(material, 4u, uv0, uv1)).rgb;

  outAlbedo = vec4(baseColor.rgb, occlusion);
  outNormal = vec4(encodeNormal(normal), 1.0);
  outParameters = vec2(roughness, metallic);
  outEmissive = emissive;
}
