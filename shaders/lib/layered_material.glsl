// The layered material of the KHR_materials_* shading extensions (unlit, ior, specular, clearcoat, sheen),
// composed as the Khronos Sample Viewer composes it (its pbr.frag, material_info.glsl, ibl.glsl):
//   base      the metallic-roughness BRDF with the dielectric F0 = ((ior - 1) / (ior + 1))^2 * specular
//             colour (clamped at 1) and the dielectric Fresnel weighted by the specular factor (F90 too);
//   sheen     Charlie distribution with the Sample Viewer's visibility, over the base, which is scaled by
//             1 - max(sheen colour) * E(cos, sheen roughness) (the directional albedo of the sheen lobe,
//             a LUT the IBL bake computes: passes/ibl_bake);
//   clearcoat GGX lobe on the coat normal (the geometric normal unless a clearcoat normal texture is given),
//             F0 from the ior, mixed over everything below by clearcoat * Fresnel(coat normal, v); the
//             emission is attenuated by the same factor;
//   unlit     base colour * vertex colour, nothing else;
//   transmission (KHR_materials_transmission, _volume) the diffuse lobe mixed, by the transmission factor,
//             with the light refracted through the surface: for the IBL the scene copy sampled along the
//             refracted ray (lib/transmission.glsl fills transmittedLight; passes/transmission), for each
//             light the Sample Viewer's mirrored-GGX lobe seen from the refracted ray's exit point;
//   iridescence (KHR_materials_iridescence, lib/iridescence.glsl) the thin film's Fresnel in place of the
//             base Fresnel (dielectric and metal), mixed in by the iridescence factor.
// Fragment shaders only. Needs lib/lighting.glsl (set 0, set 2) and lib/material.glsl (set 1); declares
// set 3, the material's extension parameters and textures (shaders/shared/material_extension_types.h).
#ifndef SALAMANDER_LAYERED_MATERIAL_GLSL
#define SALAMANDER_LAYERED_MATERIAL_GLSL

#include "lib/gbuffer_surface.glsl"
#include "lib/lighting.glsl"
#include "lib/material.glsl"
#include "shared/material_extension_types.h"

layout(set = 3, binding = 0, scalar) readonly buffer ExtensionBlock { MaterialExtensionData materialExtensions[]; };
layout(set = 3, binding = 1) uniform sampler2D specularTexture;
layout(set = 3, binding = 2) uniform sampler2D specularColorTexture;
layout(set = 3, binding = 3) uniform sampler2D clearcoatTexture;
layout(set = 3, binding = 4) uniform sampler2D clearcoatRoughnessTexture;
layout(set = 3, binding = 5) uniform sampler2D clearcoatNormalTexture;
layout(set = 3, binding = 6) uniform sampler2D sheenColorTexture;
layout(set = 3, binding = 7) uniform sampler2D sheenRoughnessTexture;
layout(set = 3, binding = 8) uniform sampler2D transmissionTexture;
layout(set = 3, binding = 9) uniform sampler2D thicknessTexture;
layout(set = 3, binding = 10) uniform sampler2D sheenTables;  // upload/sheen_lut.h
layout(set = 2, binding = 5) uniform samplerCube charlieMap;  // passes/ibl_bake: the sheen IBL

struct LayeredSurface {
  Surface base;
  vec3 f0Dielectric;     // before the specular weight
  float specularWeight;  // KHR_materials_specular's factor * texture alpha
  float clearcoat;       // 0: no coat
  float clearcoatRoughness;
  vec3 clearcoatNormal;
  float clearcoatF0;
  vec3 sheenColor;       // 0: no sheen
  float sheenRoughness;
  bool unlit;
  vec3 unlitColor;
  float transmission;      // KHR_materials_transmission factor * texture R (0: opaque)
  float thickness;         // KHR_materials_volume thickness factor * texture G, object space (0: thin-walled)
  vec3 attenuationColor;
  float attenuationDistance;  // 0: infinity
  float ior;
  float dispersion;        // KHR_materials_dispersion (0: none)
  vec3 transmissionRay;    // world-space refracted ray through the thickness (lib/transmission.glsl)
  vec3 transmittedLight;   // the refracted view of the scene behind, already weighted (lib/transmission.glsl)
  float iridescence;       // KHR_materials_iridescence factor * texture R (0: no film; lib/iridescence.glsl)
  float iridescenceIor;
  float iridescenceThickness;         // nanometres
  vec3 iridescenceFresnelDielectric;  // the film's Fresnel towards v over f0Dielectric (evaluateIridescence)
  vec3 iridescenceFresnelMetal;       // the same over the base colour
};

SlotCoordinate transformedCoordinate(TextureTransform transform, MaterialCoordinates coordinates) {
  uint set = transform.row0.w > 0.5 ? 1u : 0u;
  mat2 linear = mat2(transform.row0.x, transform.row1.x, transform.row0.y, transform.row1.y);
  SlotCoordinate result;
  result.uv = linear * coordinates.uv[set] + vec2(transform.row0.z, transform.row1.z);
  result.ddx = linear * coordinates.ddx[set];
  result.ddy = linear * coordinates.ddy[set];
  result.viewerAnisotropy = transform.row1.w;
  return result;
}

SlotCoordinate extensionCoordinate(MaterialExtensionData extensions, uint slot, MaterialCoordinates coordinates) {
  return transformedCoordinate(extensions.transforms[slot], coordinates);
}

vec4 sampleExtension(sampler2D image, MaterialExtensionData extensions, uint slot, MaterialCoordinates coordinates) {
  return sampleSlot(image, extensionCoordinate(extensions, slot, coordinates));
}

#include "lib/iridescence.glsl"

// The surface of one fragment: the same normal, base colour, roughness, metallic, occlusion and emission as
// the G-buffer's surfaceTexel() (lib/gbuffer_surface.glsl), plus the layers. `baseColor` is
// materialBaseColor() (alpha mask already applied).
LayeredSurface layeredSurface(MaterialData material, MaterialExtensionData extensions, SurfaceInput surfaceInput,
                              vec3 position, vec4 baseColor) {
  LayeredSurface surface;
  vec3 geometric = normalize(surfaceInput.normal);
  SlotCoordinate normalCoordinate = slotCoordinate(material, 2u, surfaceInput.coordinates);
  mat3 tbn;
  if (dot(surfaceInput.tangent.xyz, surfaceInput.tangent.xyz) > 1e-8) {
    vec3 tangent = normalize(surfaceInput.tangent.xyz - geometric * dot(geometric, surfaceInput.tangent.xyz));
    tbn = mat3(tangent, cross(geometric, tangent) * (surfaceInput.tangent.w < 0.0 ? -1.0 : 1.0), geometric);
  } else {
    tbn = derivativeFrame(geometric, surfaceInput.dpdx, surfaceInput.dpdy, normalCoordinate.ddx, normalCoordinate.ddy);
  }
  if (!surfaceInput.frontFacing) tbn = -tbn;  // double-sided back faces: the whole frame flips
  vec3 normal = tbn[2];
  if ((material.textureFlags & kHasNormalTexture) != 0u) {
    vec3 tangentNormal = sampleSlot(normalTexture, normalCoordinate).xyz * 2.0 - 1.0;
    tangentNormal.xy *= material.normalScale;
    normal = normalize(tbn * tangentNormal);
  }
  vec4 metallicRoughness = sampleMaterialTexture(metallicRoughnessTexture, material, 1u, surfaceInput.coordinates);
  surface.base.position = position;
  surface.base.normal = normal;
  surface.base.baseColor = baseColor.rgb;
  surface.base.roughness = clamp(material.roughnessFactor * metallicRoughness.g, 0.0, 1.0);
  surface.base.metallic = clamp(material.metallicFactor * metallicRoughness.b, 0.0, 1.0);
  surface.base.occlusion = 1.0;
  if ((material.textureFlags & kHasOcclusionTexture) != 0u) {
    float sampled = sampleMaterialTexture(occlusionTexture, material, 3u, surfaceInput.coordinates).r;
    surface.base.occlusion = 1.0 + material.occlusionStrength * (sampled - 1.0);
  }
  surface.base.emissive =
      material.emissiveFactor * sampleMaterialTexture(emissiveTexture, material, 4u, surfaceInput.coordinates).rgb;
  surface.unlit = (extensions.flags & kExtensionUnlit) != 0u;
  surface.unlitColor = baseColor.rgb;

  float iorF0 = pow((extensions.ior - 1.0) / (extensions.ior + 1.0), 2.0);
  surface.f0Dielectric = vec3(iorF0);
  surface.specularWeight = 1.0;
  if ((extensions.flags & kExtensionSpecular) != 0u) {
    vec4 specular = vec4(1.0);
    if ((extensions.textureFlags & kHasSpecularTexture) != 0u) {
      specular.a = sampleExtension(specularTexture, extensions, 0u, surfaceInput.coordinates).a;
    }
    if ((extensions.textureFlags & kHasSpecularColorTexture) != 0u) {
      specular.rgb = sampleExtension(specularColorTexture, extensions, 1u, surfaceInput.coordinates).rgb;
    }
    surface.f0Dielectric = min(surface.f0Dielectric * extensions.specularColorFactor * specular.rgb, vec3(1.0));
    surface.specularWeight = extensions.specularFactor * specular.a;
  }

  surface.clearcoat = 0.0;
  surface.clearcoatRoughness = 0.0;
  surface.clearcoatNormal = geometric;
  surface.clearcoatF0 = iorF0;
  if ((extensions.flags & kExtensionClearcoat) != 0u) {
    surface.clearcoat = extensions.clearcoatFactor;
    surface.clearcoatRoughness = extensions.clearcoatRoughnessFactor;
    if ((extensions.textureFlags & kHasClearcoatTexture) != 0u) {
      surface.clearcoat *= sampleExtension(clearcoatTexture, extensions, 2u, surfaceInput.coordinates).r;
    }
    if ((extensions.textureFlags & kHasClearcoatRoughnessTexture) != 0u) {
      surface.clearcoatRoughness *=
          sampleExtension(clearcoatRoughnessTexture, extensions, 3u, surfaceInput.coordinates).g;
    }
    surface.clearcoatRoughness = clamp(surface.clearcoatRoughness, 0.0, 1.0);
    surface.clearcoatNormal = tbn[2];
    if ((extensions.textureFlags & kHasClearcoatNormalTexture) != 0u) {
      vec3 coat = sampleExtension(clearcoatNormalTexture, extensions, 4u, surfaceInput.coordinates).xyz * 2.0 - 1.0;
      coat.xy *= extensions.clearcoatNormalScale;
      surface.clearcoatNormal = normalize(tbn * normalize(coat));
    }
  }

  surface.ior = extensions.ior;
  surface.dispersion = extensions.dispersion;
  surface.transmission = 0.0;
  surface.thickness = 0.0;
  surface.attenuationColor = extensions.attenuationColor;
  surface.attenuationDistance = extensions.attenuationDistance;
  surface.transmissionRay = vec3(0.0);
  surface.transmittedLight = vec3(0.0);
  if ((extensions.flags & kExtensionTransmission) != 0u) {
    surface.transmission = extensions.transmissionFactor;
    if ((extensions.textureFlags & kHasTransmissionTexture) != 0u) {
      surface.transmission *= sampleExtension(transmissionTexture, extensions, 7u, surfaceInput.coordinates).r;
    }
    if ((extensions.flags & kExtensionVolume) != 0u) {
      surface.thickness = extensions.thicknessFactor;
      if ((extensions.textureFlags & kHasThicknessTexture) != 0u) {
        surface.thickness *= sampleExtension(thicknessTexture, extensions, 8u, surfaceInput.coordinates).g;
      }
    }
  }

  readIridescence(surface, extensions, surfaceInput.coordinates);

  surface.sheenColor = vec3(0.0);
  surface.sheenRoughness = 0.0;
  if ((extensions.flags & kExtensionSheen) != 0u) {
    surface.sheenColor = extensions.sheenColorFactor;
    surface.sheenRoughness = extensions.sheenRoughnessFactor;
    if ((extensions.textureFlags & kHasSheenColorTexture) != 0u) {
      surface.sheenColor *= sampleExtension(sheenColorTexture, extensions, 5u, surfaceInput.coordinates).rgb;
    }
    if ((extensions.textureFlags & kHasSheenRoughnessTexture) != 0u) {
      surface.sheenRoughness *= sampleExtension(sheenRoughnessTexture, extensions, 6u, surfaceInput.coordinates).a;
    }
  }
  return surface;
}

float maxComponent(vec3 value) { return max(value.r, max(value.g, value.b)); }

// The Sample Viewer's split-sum Fresnel weight (getIBLGGXFresnel) with the specular weight, multi-scatter
// per frame.flags as iblSpecularWeight() in lib/lighting.glsl.
vec3 layeredIblWeight(vec3 f0, float specularWeight, float NdotV, float roughness, vec2 fab) {
  vec3 Fr = max(vec3(1.0 - roughness), f0) - f0;
  vec3 kS = f0 + Fr * pow(1.0 - NdotV, 5.0);
  vec3 FssEss = specularWeight * (kS * fab.x + fab.y);
  if ((frame.flags & kFlagMultiScatter) == 0u) return FssEss;
  float Ems = 1.0 - (fab.x + fab.y);
  vec3 Favg = specularWeight * (f0 + (1.0 - f0) / 21.0);
  return FssEss + Ems * FssEss * Favg / (1.0 - Favg * Ems);
}

// The Sample Viewer's sheen visibility (Estevez and Kulla's lambda fit) and Charlie distribution.
float sheenLambdaHelper(float x, float alphaG) {
  float oneMinusAlphaSquared = (1.0 - alphaG) * (1.0 - alphaG);
  float a = mix(21.5473, 25.3245, oneMinusAlphaSquared);
  float b = mix(3.82987, 3.32435, oneMinusAlphaSquared);
  float c = mix(0.19823, 0.16801, oneMinusAlphaSquared);
  float d = mix(-1.97760, -1.27393, oneMinusAlphaSquared);
  float e = mix(-4.32054, -4.85967, oneMinusAlphaSquared);
  return a / (1.0 + b * pow(x, c)) + d * x + e;
}

float sheenLambda(float cosTheta, float alphaG) {
  if (abs(cosTheta) < 0.5) return exp(sheenLambdaHelper(cosTheta, alphaG));
  return exp(2.0 * sheenLambdaHelper(0.5, alphaG) - sheenLambdaHelper(1.0 - cosTheta, alphaG));
}

float sheenVisibility(float NdotL, float NdotV, float sheenRoughness) {
  float alphaG = max(sheenRoughness, 1e-6) * max(sheenRoughness, 1e-6);
  return clamp(1.0 / ((1.0 + sheenLambda(NdotV, alphaG) + sheenLambda(NdotL, alphaG)) * (4.0 * NdotV * NdotL)),
               0.0, 1.0);
}

float distributionCharlie(float sheenRoughness, float NdotH) {
  float alphaG = max(sheenRoughness, 1e-6) * max(sheenRoughness, 1e-6);
  float inverse = 1.0 / alphaG;
  float sin2h = 1.0 - NdotH * NdotH;
  return (2.0 + inverse) * pow(sin2h, inverse * 0.5) / (2.0 * PI);
}

// The directional albedo of the sheen lobe, E(cos, roughness) (the Sample Viewer's sheen_E LUT).
float sheenAlbedo(float cosTheta, float sheenRoughness) {
  return texture(sheenTables, vec2(cosTheta, sheenRoughness)).r;
}

// KHR_materials_volume's Beer-Lambert attenuation over `distance` (none at attenuationDistance 0: infinity).
vec3 volumeAttenuation(LayeredSurface surface, float distance) {
  if (surface.attenuationDistance <= 0.0) return vec3(1.0);
  return pow(surface.attenuationColor, vec3(distance / surface.attenuationDistance));
}

// The roughness the refraction sees (the Sample Viewer's applyIorToRoughness): none at ior 1, full from 1.5.
float iorRoughness(float roughness, float ior) { return roughness * clamp(ior * 2.0 - 2.0, 0.0, 1.0); }

// The light transmitted towards v from light arriving along `l` (from the refracted ray's exit point), per
// unit irradiance, as the Sample Viewer's getPunctualRadianceTransmission: the GGX lobe around the direction
// l mirrored through the surface, (1 - F) of it, tinted by the base colour; then Beer-Lambert.
vec3 transmittedPunctual(LayeredSurface surface, vec3 v, vec3 l) {
  vec3 n = surface.base.normal;
  float perceptual = max(surface.base.roughness, kMinimumRoughness);
  float alpha = iorRoughness(perceptual * perceptual, surface.ior);
  vec3 mirrored = normalize(l + 2.0 * n * dot(-l, n));
  vec3 h = normalize(mirrored + v);
  float VdotH = clamp(dot(v, h), 0.0, 1.0);
  vec3 fresnel = surface.f0Dielectric + (1.0 - surface.f0Dielectric) * pow(1.0 - VdotH, 5.0);
  float lobe = distributionGgx(clamp(dot(n, h), 0.0, 1.0), max(alpha, 1e-6)) *
               visibilitySmithGgxCorrelated(clamp(abs(dot(n, v)), 1e-4, 1.0), clamp(dot(n, mirrored), 0.0, 1.0),
                                            max(alpha, 1e-6));
  return (1.0 - fresnel) * surface.base.baseColor * lobe * volumeAttenuation(surface, length(surface.transmissionRay));
}

// Radiance towards v from light arriving along l with irradiance `irradiance` (perpendicular to l).
// `transmittedL`: the direction towards the light from the refracted ray's exit point (used only with
// transmission).
vec3 layeredLight(LayeredSurface surface, vec3 v, vec3 l, vec3 irradiance, float clearcoatFresnel, vec3 transmittedL) {
  vec3 n = surface.base.normal;
  vec3 h = normalize(l + v);
  float NdotL = clamp(dot(n, l), 0.0, 1.0);
  float NdotV = clamp(abs(dot(n, v)), 1e-4, 1.0);
  float NdotH = clamp(dot(n, h), 0.0, 1.0);
  float VdotH = clamp(dot(v, h), 0.0, 1.0);
  float perceptual = max(surface.base.roughness, kMinimumRoughness);
  float alpha = perceptual * perceptual;
  // F_Schlick(F0 * weight, F90 = weight, VdotH), as the Sample Viewer's dielectric Fresnel.
  vec3 weightedF0 = surface.f0Dielectric * surface.specularWeight;
  vec3 dielectricFresnel = weightedF0 + (vec3(surface.specularWeight) - weightedF0) * pow(1.0 - VdotH, 5.0);
  vec3 metalFresnel = fresnelSchlick(surface.base.baseColor, VdotH);
  vec3 diffuse = irradiance * NdotL * surface.base.baseColor / PI;
  if (surface.transmission > 0.0) {
    diffuse = mix(diffuse, irradiance * transmittedPunctual(surface, v, transmittedL), surface.transmission);
  }
  vec3 specular =
      irradiance * NdotL * distributionGgx(NdotH, alpha) * visibilitySmithGgxCorrelated(NdotV, NdotL, alpha);
  vec3 dielectric = mix(diffuse, specular, dielectricFresnel);
  vec3 metal = metalFresnel * specular;
  mixIridescence(surface, diffuse, specular, dielectric, metal);
  vec3 color = mix(dielectric, metal, surface.base.metallic);
  if (maxComponent(surface.sheenColor) > 0.0) {
    vec3 sheen = NdotL > 0.0 ? irradiance * NdotL * surface.sheenColor *
                                   distributionCharlie(surface.sheenRoughness, NdotH) *
                                   sheenVisibility(NdotL, NdotV, surface.sheenRoughness)
                             : vec3(0.0);
    float scaling = min(1.0 - maxComponent(surface.sheenColor) * sheenAlbedo(NdotV, surface.sheenRoughness),
                        1.0 - maxComponent(surface.sheenColor) * sheenAlbedo(NdotL, surface.sheenRoughness));
    color = sheen + color * scaling;
  }
  if (surface.clearcoat > 0.0) {
    vec3 c = surface.clearcoatNormal;
    float coatNdotL = clamp(dot(c, l), 0.0, 1.0);
    float coatNdotV = clamp(abs(dot(c, v)), 1e-4, 1.0);
    float coatNdotH = clamp(dot(c, h), 0.0, 1.0);
    float coatPerceptual = max(surface.clearcoatRoughness, kMinimumRoughness);
    float coatAlpha = coatPerceptual * coatPerceptual;
    vec3 coat = irradiance * coatNdotL * distributionGgx(coatNdotH, coatAlpha) *
                visibilitySmithGgxCorrelated(coatNdotV, coatNdotL, coatAlpha);
    color = mix(color, coat, surface.clearcoat * clearcoatFresnel);
  }
  return color;
}

vec3 layeredPunctualLight(LightData light, LayeredSurface surface, vec3 v, float clearcoatFresnel) {
  vec3 toLight = light.position - surface.base.position;
  float distanceSquared = dot(toLight, toLight);
  if (light.range > 0.0 && distanceSquared >= light.range * light.range) return vec3(0.0);
  vec3 l = toLight * inversesqrt(max(distanceSquared, 1e-8));
  float attenuation = distanceAttenuation(distanceSquared, light.range);
  if (light.type == kLightSpot) {
    float spot = clamp(dot(light.direction, -l) * light.spotScale + light.spotOffset, 0.0, 1.0);
    attenuation *= spot * spot;
  }
  vec3 transmittedL = normalize(light.position - (surface.base.position + surface.transmissionRay));
  return layeredLight(surface, v, l, light.color * attenuation, clearcoatFresnel, transmittedL);
}

vec3 layeredImageBasedLight(LayeredSurface surface, vec3 v, float clearcoatFresnel) {
  if ((frame.flags & kFlagImageBasedLighting) == 0u) return vec3(0.0);
  vec3 n = surface.base.normal;
  float NdotV = clamp(dot(n, v), 0.0, 1.0);
  float roughness = surface.base.roughness;
  vec2 fab = texture(brdfLut, vec2(NdotV, roughness)).rg;
  // The environment intensity scales the environment's samples, not the scene copy's (already radiance).
  float intensity = frame.environment.x;
  vec3 diffuse = texture(irradianceMap, environmentDirection(n)).rgb * intensity * surface.base.baseColor;
  if (surface.transmission > 0.0) diffuse = mix(diffuse, surface.transmittedLight, surface.transmission);
  float mips = frame.environment.y - 1.0;
  vec3 specularLight =
      textureLod(prefilteredMap, environmentDirection(reflect(-v, n)), roughness * mips).rgb * intensity;
  vec3 dielectric = mix(diffuse, specularLight, layeredIblWeight(surface.f0Dielectric, surface.specularWeight, NdotV,
                                                                 roughness, fab));
  vec3 metal = specularLight * layeredIblWeight(surface.base.baseColor, 1.0, NdotV, roughness, fab);
  mixIridescence(surface, diffuse, specularLight, dielectric, metal);
  vec3 color = mix(dielectric, metal, surface.base.metallic);
  if (maxComponent(surface.sheenColor) > 0.0) {
    // The Charlie-prefiltered cube, looked up along the reflection as the Sample Viewer does.
    vec3 sheenLight =
        textureLod(charlieMap, environmentDirection(reflect(-v, n)), surface.sheenRoughness * mips).rgb * intensity;
    float charlie = texture(sheenTables, vec2(NdotV, surface.sheenRoughness)).g;
    vec3 sheen = sheenLight * surface.sheenColor * charlie;
    color = sheen + color * (1.0 - maxComponent(surface.sheenColor) * sheenAlbedo(NdotV, surface.sheenRoughness));
  }
  if (surface.clearcoat > 0.0) {
    vec3 coatLight = textureLod(prefilteredMap, environmentDirection(reflect(-v, surface.clearcoatNormal)),
                                surface.clearcoatRoughness * mips).rgb * intensity;
    color = mix(color, coatLight, surface.clearcoat * clearcoatFresnel);
  }
  return color * surface.base.occlusion;
}

// The clear coat's Fresnel towards the viewer (0 without a coat), which weights the coat over the layers below.
float layeredClearcoatFresnel(LayeredSurface surface, vec3 v) {
  if (surface.clearcoat <= 0.0) return 0.0;
  float cosine = clamp(dot(surface.clearcoatNormal, v), 0.0, 1.0);
  return surface.clearcoatF0 + (1.0 - surface.clearcoatF0) * pow(1.0 - cosine, 5.0);
}

// The outgoing radiance of the layered surface: sun (shadowed), punctual lights [firstLight, +lightCount),
// IBL and emission, or the unlit colour.
vec3 shadeLayeredSurface(LayeredSurface surface, vec3 v, uint firstLight, uint lightCount) {
  if (surface.unlit) return surface.unlitColor;
  evaluateIridescence(surface, v);
  float clearcoatFresnel = layeredClearcoatFresnel(surface, v);
  vec3 color = layeredImageBasedLight(surface, v, clearcoatFresnel);
  if ((frame.flags & kFlagSun) != 0u) {
    float visibility = sunVisibility(surface.base.position, surface.base.normal);
    color += layeredLight(surface, v, frame.sunDirection.xyz, frame.sunColor.rgb * frame.sunDirection.w * visibility,
                          clearcoatFresnel, frame.sunDirection.xyz);
  }
  for (uint index = firstLight; index < firstLight + lightCount; ++index) {
    color += layeredPunctualLight(lights[index], surface, v, clearcoatFresnel);
  }
  return surface.base.emissive * (1.0 - surface.clearcoat * clearcoatFresnel) + color;
}

// What the extension debug views show (FrameUniforms::debugView).
vec3 layeredDebugColor(LayeredSurface surface) {
  switch (frame.debugView) {
    case kViewClearcoat: return vec3(surface.clearcoat);
    case kViewClearcoatRoughness: return vec3(surface.clearcoatRoughness);
    case kViewClearcoatNormal: return surface.clearcoatNormal * 0.5 + 0.5;
    case kViewSpecular: return surface.f0Dielectric * surface.specularWeight;
    case kViewSheen: return surface.sheenColor;
    case kViewSheenRoughness: return vec3(surface.sheenRoughness);
    case kViewTransmission: return vec3(surface.transmission);
    case kViewThickness: return vec3(surface.thickness);
  }
  return vec3(1, 0, 1);
}

#endif
