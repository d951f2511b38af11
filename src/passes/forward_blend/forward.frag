#version 460
// Alpha-BLEND materials, forward shaded after deferred lighting with the same lights and IBL, blended
// "over" the HDR image. Draws arrive sorted back to front.
#include "lib/lighting.glsl"
#include "lib/material.glsl"

layout(push_constant, scalar) uniform DrawBlock { DrawPushConstants draw; };

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec4 inUv;
layout(location = 4) in vec4 inColor;

layout(location = 0) out vec4 outColor;

void main() {
  MaterialData material = materials[draw.materialIndex];
  MaterialCoordinates coordinates = materialCoordinates(inUv);
  vec4 baseColor = materialBaseColor(material, coordinates, inColor);
  vec3 normal = normalize(inNormal);
  if ((material.textureFlags & kHasNormalTexture) != 0u && dot(inTangent.xyz, inTangent.xyz) > 1e-8) {
    vec3 tangent = normalize(inTangent.xyz - normal * dot(normal, inTangent.xyz));
    mat3 tbn = mat3(tangent, cross(normal, tangent) * (inTangent.w < 0.0 ? -1.0 : 1.0), normal);
    if (!gl_FrontFacing) tbn = -tbn;
    vec3 tangentNormal = sampleMaterialTexture(normalTexture, material, 2u, coordinates).xyz * 2.0 - 1.0;
    tangentNormal.xy *= material.normalScale;
    normal = normalize(tbn * tangentNormal);
  } else if (!gl_FrontFacing) {
    normal = -normal;
  }
  vec4 metallicRoughness = sampleMaterialTexture(metallicRoughnessTexture, material, 1u, coordinates);
  Surface surface;
  surface.position = inWorldPosition;
  surface.normal = normal;
  surface.baseColor = baseColor.rgb;
  surface.roughness = clamp(material.roughnessFactor * metallicRoughness.g, 0.0, 1.0);
  surface.metallic = clamp(material.metallicFactor * metallicRoughness.b, 0.0, 1.0);
  surface.occlusion = 1.0;
  if ((material.textureFlags & kHasOcclusionTexture) != 0u) {
    float sampled = sampleMaterialTexture(occlusionTexture, material, 3u, coordinates).r;
    surface.occlusion = 1.0 + material.occlusionStrength * (sampled - 1.0);
  }
  surface.emissive = material.emissiveFactor * sampleMaterialTexture(emissiveTexture, material, 4u, coordinates).rgb;
  vec3 v = normalize(frame.cameraPosition.xyz - surface.position);
  vec3 color = frame.debugView == kViewFinal ? shadeSurface(surface, v, 0u, frame.lightCount) : baseColor.rgb;
  outColor = vec4(color, baseColor.a);
}
