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

// The tangent frame from screen-space derivatives, for primitives without tangents (the glTF loader
// generates them whenever a normal map is present, so this is a safety net). Solves dp = T du + V dv for
// T = dp/du and V = dp/dv (scaled by the sign of the uv Jacobian's determinant instead of divided by it:
// only directions matter). glTF's bitangent points towards decreasing v (the image's up), so the
// handedness is the sign that turns cross(n, T) into -V; it comes out -1 for mirrored uvs, as MikkTSpace's
// would. Degenerate uvs (no derivative) get an arbitrary frame around the normal. The derivatives are
// taken by the caller in uniform control flow (uv gradients already through the texture transform).
mat3 derivativeFrame(vec3 normal, vec3 dpdx, vec3 dpdy, vec2 duvdx, vec2 duvdy) {
  float orientation = sign(duvdx.x * duvdy.y - duvdx.y * duvdy.x);
  vec3 alongU = (dpdx * duvdy.y - dpdy * duvdx.y) * orientation;
  vec3 alongV = (dpdy * duvdx.x - dpdx * duvdy.x) * orientation;
  vec3 tangent = alongU - normal * dot(normal, alongU);
  if (dot(tangent, tangent) < 1e-24) {
    tangent = cross(abs(normal.y) < 0.999 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0), normal);
  }
  tangent = normalize(tangent);
  float handedness = dot(cross(normal, tangent), alongV) > 0.0 ? -1.0 : 1.0;
  return mat3(tangent, cross(normal, tangent) * handedness, normal);
}

void main() {
  MaterialData material = materials[draw.materialIndex];
  // Gradients in uniform control flow, before any discard (see lib/material.glsl).
  MaterialCoordinates coordinates = materialCoordinates(inUv);
  vec3 dpdx = dFdx(inWorldPosition);
  vec3 dpdy = dFdy(inWorldPosition);
  vec4 baseColor = materialBaseColor(material, coordinates, inColor);
  applyAlphaMask(material, baseColor.a);

  vec3 normal = normalize(inNormal);
  if ((material.textureFlags & kHasNormalTexture) != 0u) {
    SlotCoordinate normalCoordinate = slotCoordinate(material, 2u, coordinates);
    vec3 tangentNormal = sampleSlot(normalTexture, normalCoordinate).xyz * 2.0 - 1.0;
    tangentNormal.xy *= material.normalScale;
    mat3 tbn;
    if (dot(inTangent.xyz, inTangent.xyz) > 1e-8) {
      vec3 tangent = normalize(inTangent.xyz - normal * dot(normal, inTangent.xyz));
      float handedness = inTangent.w < 0.0 ? -1.0 : 1.0;
      tbn = mat3(tangent, cross(normal, tangent) * handedness, normal);
    } else {
      tbn = derivativeFrame(normal, dpdx, dpdy, normalCoordinate.ddx, normalCoordinate.ddy);
    }
    // Double-sided back faces flip the whole frame (as the Khronos Sample Viewer does).
    if (!gl_FrontFacing) tbn = -tbn;
    normal = normalize(tbn * tangentNormal);
  } else if (!gl_FrontFacing) {
    normal = -normal;  // glTF 3.9.4: the back face of a double-sided surface shows the flipped normal
  }

  vec4 metallicRoughness = sampleMaterialTexture(metallicRoughnessTexture, material, 1u, coordinates);
  float roughness = clamp(material.roughnessFactor * metallicRoughness.g, 0.0, 1.0);
  float metallic = clamp(material.metallicFactor * metallicRoughness.b, 0.0, 1.0);
  float occlusion = 1.0;
  if ((material.textureFlags & kHasOcclusionTexture) != 0u) {
    float sampled = sampleMaterialTexture(occlusionTexture, material, 3u, coordinates).r;
    occlusion = 1.0 + material.occlusionStrength * (sampled - 1.0);
  }
  vec3 emissive = material.emissiveFactor * sampleMaterialTexture(emissiveTexture, material, 4u, coordinates).rgb;

  outAlbedo = vec4(baseColor.rgb, occlusion);
  outNormal = encodeNormal(normal, (frame.flags & kFlagOctahedralNormals) != 0u);
  outParameters = vec2(roughness, metallic);
  outEmissive = emissive;
}
