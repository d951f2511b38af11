// Cook-Torrance microfacet BRDF as in the glTF 2.0 specification (Appendix B): GGX distribution,
// height-correlated Smith visibility, Schlick Fresnel, Lambert diffuse. alpha = roughness^2.
#ifndef SALAMANDER_BRDF_GLSL
#define SALAMANDER_BRDF_GLSL

const float PI = 3.14159265358979;
// Roughness is clamped so that a perfect mirror under a punctual light stays finite.
const float kMinimumRoughness = 0.03;

float distributionGgx(float NdotH, float alpha) {
  float alpha2 = alpha * alpha;
  float f = NdotH * NdotH * (alpha2 - 1.0) + 1.0;
  return alpha2 / (PI * f * f);
}

// V = G / (4 NdotL NdotV), height-correlated Smith (Heitz 2014).
float visibilitySmithGgxCorrelated(float NdotV, float NdotL, float alpha) {
  float alpha2 = alpha * alpha;
  float ggxV = NdotL * sqrt(NdotV * NdotV * (1.0 - alpha2) + alpha2);
  float ggxL = NdotV * sqrt(NdotL * NdotL * (1.0 - alpha2) + alpha2);
  float sum = ggxV + ggxL;
  return sum > 0.0 ? 0.5 / sum : 0.0;
}

vec3 fresnelSchlick(vec3 f0, float VdotH) {
  return f0 + (1.0 - f0) * pow(clamp(1.0 - VdotH, 0.0, 1.0), 5.0);
}

// Radiance reflected towards v from light arriving along l with irradiance `irradiance` (E, W/m2 or lux
// at the surface, perpendicular to l); returns f(v,l) * E * NdotL.
vec3 evaluateBrdf(vec3 n, vec3 v, vec3 l, vec3 baseColor, float metallic, float roughness, vec3 irradiance) {
  float NdotL = clamp(dot(n, l), 0.0, 1.0);
  if (NdotL <= 0.0) return vec3(0.0);
  float NdotV = clamp(abs(dot(n, v)), 1e-4, 1.0);
  vec3 h = normalize(l + v);
  float NdotH = clamp(dot(n, h), 0.0, 1.0);
  float VdotH = clamp(dot(v, h), 0.0, 1.0);
  float perceptual = max(roughness, kMinimumRoughness);
  float alpha = perceptual * perceptual;
  vec3 f0 = mix(vec3(0.04), baseColor, metallic);
  vec3 F = fresnelSchlick(f0, VdotH);
  vec3 diffuseColor = mix(baseColor, vec3(0.0), metallic);
  vec3 diffuse = (1.0 - F) * diffuseColor / PI;
  vec3 specular = F * distributionGgx(NdotH, alpha) * visibilitySmithGgxCorrelated(NdotV, NdotL, alpha);
  return (diffuse + specular) * irradiance * NdotL;
}

#endif
