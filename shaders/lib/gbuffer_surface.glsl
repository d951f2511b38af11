// What a G-buffer texel holds for one surface point: shared by the rasterized G-buffer (gbuffer.frag,
// inputs from interpolated varyings and screen-space derivatives) and the visibility path's material
// resolve (material_resolve.comp, inputs rebuilt from the triangle with analytic derivatives), so the two
// paths write the same texels for the same inputs.
#ifndef SALAMANDER_GBUFFER_SURFACE_GLSL
#define SALAMANDER_GBUFFER_SURFACE_GLSL

#include "lib/frame.glsl"
#include "lib/material.glsl"
#include "lib/packing.glsl"

struct SurfaceInput {
  vec3 normal;   // interpolated world normal (not yet normalized)
  vec4 tangent;  // interpolated world tangent, w handedness; zero when the primitive has none
  vec3 dpdx;     // screen-space derivatives of the world position
  vec3 dpdy;
  bool frontFacing;
  MaterialCoordinates coordinates;
};

struct GBufferTexel {
  vec4 albedo;  // rgb linear base colour, a occlusion
  vec4 normal;  // encoded (lib/packing.glsl)
  vec2 parameters;
  vec3 emissive;
};

// The tangent frame from screen-space derivatives, for primitives without tangents (the glTF loader
// generates them whenever a normal map is present, so this is a safety net). Solves dp = T du + V dv for
// T = dp/du and V = dp/dv (scaled by the sign of the uv Jacobian's determinant instead of divided by it:
// only directions matter). glTF's bitangent points towards decreasing v (the image's up), so the
// handedness is the sign that turns cross(n, T) into -V; it comes out -1 for mirrored uvs, as MikkTSpace's
// would. Degenerate uvs (no derivative) get an arbitrary frame around the normal.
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

// `baseColor` is materialBaseColor() (the caller has already applied the alpha mask, if any).
GBufferTexel surfaceTexel(MaterialData material, SurfaceInput surface, vec4 baseColor) {
  vec3 normal = normalize(surface.normal);
  if ((material.textureFlags & kHasNormalTexture) != 0u) {
    SlotCoordinate normalCoordinate = slotCoordinate(material, 2u, surface.coordinates);
    vec3 tangentNormal = sampleSlot(normalTexture, normalCoordinate).xyz * 2.0 - 1.0;
    tangentNormal.xy *= material.normalScale;
    mat3 tbn;
    if (dot(surface.tangent.xyz, surface.tangent.xyz) > 1e-8) {
      vec3 tangent = normalize(surface.tangent.xyz - normal * dot(normal, surface.tangent.xyz));
      float handedness = surface.tangent.w < 0.0 ? -1.0 : 1.0;
      tbn = mat3(tangent, cross(normal, tangent) * handedness, normal);
    } else {
      tbn = derivativeFrame(normal, surface.dpdx, surface.dpdy, normalCoordinate.ddx, normalCoordinate.ddy);
    }
    // Double-sided back faces flip the whole frame (as the Khronos Sample Viewer does).
    if (!surface.frontFacing) tbn = -tbn;
    normal = normalize(tbn * tangentNormal);
  } else if (!surface.frontFacing) {
    normal = -normal;  // glTF 3.9.4: the back face of a double-sided surface shows the flipped normal
  }

  vec4 metallicRoughness = sampleMaterialTexture(metallicRoughnessTexture, material, 1u, surface.coordinates);
  float occlusion = 1.0;
  if ((material.textureFlags & kHasOcclusionTexture) != 0u) {
    float sampled = sampleMaterialTexture(occlusionTexture, material, 3u, surface.coordinates).r;
    occlusion = 1.0 + material.occlusionStrength * (sampled - 1.0);
  }
  GBufferTexel texel;
  texel.albedo = vec4(baseColor.rgb, occlusion);
  texel.normal = encodeNormal(normal, (frame.flags & kFlagOctahedralNormals) != 0u);
  texel.parameters = vec2(clamp(material.roughnessFactor * metallicRoughness.g, 0.0, 1.0),
                          clamp(material.metallicFactor * metallicRoughness.b, 0.0, 1.0));
  texel.emissive = material.emissiveFactor * sampleMaterialTexture(emissiveTexture, material, 4u, surface.coordinates).rgb;
  return texel;
}

#endif
