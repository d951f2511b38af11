// KHR_materials_iridescence: a thin dielectric film over the base layer whose interference replaces the base
// Fresnel (Belcour and Barla 2017, "A Practical Extension to Microfacet Theory for the Modeling of Varying
// Iridescence"), evaluated as the Khronos Sample Viewer 1.1.0 does: one film Fresnel per fragment, towards the
// viewer (n.v, not v.h), over the dielectric F0 and over the base colour (metal), mixed in by the iridescence
// factor for the punctual lights and the IBL alike; outside the film is air (ior 1).
// Included by lib/layered_material.glsl after its LayeredSurface and sampleSlot helpers; declares the two
// iridescence textures of set 3 (shaders/shared/material_extension_types.h).
#ifndef SALAMANDER_IRIDESCENCE_GLSL
#define SALAMANDER_IRIDESCENCE_GLSL

layout(set = 3, binding = 11) uniform sampler2D iridescenceTexture;           // R: factor
layout(set = 3, binding = 12) uniform sampler2D iridescenceThicknessTexture;  // G: thickness

// Linear Rec. 709 (sRGB primaries) from CIE XYZ, column-major.
const mat3 kXyzToRec709 = mat3(3.2404542, -0.9692660, 0.0556434, -1.5371385, 1.8760108, -0.2040259, -0.4985314,
                               0.0415560, 1.0572252);

// The reflectance at normal incidence between a medium of ior `incident` and one of ior `transmitted`.
vec3 normalReflectance(vec3 transmitted, float incident) {
  vec3 ratio = (transmitted - incident) / (transmitted + incident);
  return ratio * ratio;
}

// The ior of a dielectric with reflectance `f0` against air (f0 below 1).
vec3 iorOfReflectance(vec3 f0) {
  vec3 root = sqrt(f0);
  return (1.0 + root) / (1.0 - root);
}

vec3 schlickReflectance(vec3 f0, float cosine) { return f0 + (1.0 - f0) * pow(clamp(1.0 - cosine, 0.0, 1.0), 5.0); }

// The film's interference term of order m as the CIE XYZ colour matching functions see it, in linear Rec. 709:
// the Fourier transform of the sensitivity curves (their Gaussian fit) at the path difference m * opd
// (nanometres), shifted by the phase m * phase.
vec3 filmSensitivity(float opd, vec3 phase) {
  float frequency = 2.0 * PI * opd * 1.0e-9;
  const vec3 amplitude = vec3(5.4856e-13, 4.4201e-13, 5.2481e-13);
  const vec3 center = vec3(1.6810e+06, 1.7953e+06, 2.2084e+06);
  const vec3 variance = vec3(4.3278e+09, 9.3046e+09, 6.6121e+09);
  vec3 xyz = amplitude * sqrt(2.0 * PI * variance) * cos(center * frequency + phase) *
             exp(-frequency * frequency * variance);
  // X has a second lobe.
  xyz.x += 9.7470e-14 * sqrt(2.0 * PI * 4.5282e+09) * cos(2.2399e+06 * frequency + phase.x) *
           exp(-4.5282e+09 * frequency * frequency);
  return kXyzToRec709 * (xyz / 1.0685e-7);
}

// The reflectance of air / film (ior `filmIor`, `thickness` nanometres) / base (normal reflectance `baseF0`
// against air) seen at cos(angle) `cosine`: the Airy sum of the two interfaces' reflections, its first two
// interference orders spectrally integrated (filmSensitivity). 1 under total internal reflection in the film.
vec3 thinFilmFresnel(float cosine, float filmIor, float thickness, vec3 baseF0) {
  // As the Sample Viewer: the film's ior blends in over the first 0.03 nm (so only a film of thickness 0 is
  // no film at all; the caller drops those).
  float eta = mix(1.0, filmIor, smoothstep(0.0, 0.03, thickness));
  float sinFilmSquared = (1.0 - cosine * cosine) / (eta * eta);
  float cosFilmSquared = 1.0 - sinFilmSquared;
  if (cosFilmSquared < 0.0) return vec3(1.0);
  float cosFilm = sqrt(cosFilmSquared);

  // Air to film: a dielectric interface, the same reflectance both ways; a phase flip of pi when the film
  // is the denser medium seen from inside (eta < 1).
  float airFilm = schlickReflectance(normalReflectance(vec3(eta), 1.0), cosine).x;
  float airFilmTransmitted = 1.0 - airFilm;
  float filmAirPhase = eta < 1.0 ? 0.0 : PI;
  // Film to base, per channel, with a phase flip where the base is the less dense medium.
  vec3 baseIor = iorOfReflectance(clamp(baseF0, 0.0, 0.9999));
  vec3 filmBase = schlickReflectance(normalReflectance(baseIor, eta), cosFilm);
  vec3 filmBasePhase = vec3(lessThan(baseIor, vec3(eta))) * PI;

  float opd = 2.0 * eta * thickness * cosFilm;  // optical path difference of one round trip, nanometres
  vec3 phase = filmAirPhase + filmBasePhase;
  vec3 bothInterfaces = clamp(airFilm * filmBase, 1e-5, 0.9999);
  vec3 amplitude = sqrt(bothInterfaces);
  vec3 multiple = airFilmTransmitted * airFilmTransmitted * filmBase / (1.0 - bothInterfaces);
  vec3 reflectance = airFilm + multiple;  // order 0: no interference
  vec3 coefficient = multiple - airFilmTransmitted;
  for (int order = 1; order <= 2; ++order) {
    coefficient *= amplitude;
    reflectance += coefficient * 2.0 * filmSensitivity(float(order) * opd, float(order) * phase);
  }
  return max(reflectance, vec3(0.0));
}

// Fills the surface's film from the material (factor * texture R; thickness the maximum, or minimum to maximum
// by texture G). No film (factor 0) without the extension or at thickness 0.
void readIridescence(inout LayeredSurface surface, MaterialExtensionData extensions, MaterialCoordinates coordinates) {
  surface.iridescence = 0.0;
  surface.iridescenceIor = extensions.iridescenceIor;
  surface.iridescenceThickness = extensions.iridescenceThicknessMaximum;
  surface.iridescenceFresnelDielectric = vec3(0.0);
  surface.iridescenceFresnelMetal = vec3(0.0);
  if ((extensions.flags & kExtensionIridescence) == 0u) return;
  surface.iridescence = extensions.iridescenceFactor;
  if ((extensions.textureFlags & kHasIridescenceTexture) != 0u) {
    surface.iridescence *=
        sampleSlot(iridescenceTexture, transformedCoordinate(extensions.iridescenceTransforms[0], coordinates)).r;
  }
  if ((extensions.textureFlags & kHasIridescenceThicknessTexture) != 0u) {
    float sampled =
        sampleSlot(iridescenceThicknessTexture, transformedCoordinate(extensions.iridescenceTransforms[1], coordinates))
            .g;
    surface.iridescenceThickness =
        mix(extensions.iridescenceThicknessMinimum, extensions.iridescenceThicknessMaximum, sampled);
  }
  if (surface.iridescenceThickness == 0.0) surface.iridescence = 0.0;
}

// The film's Fresnel towards v over the dielectric F0 and over the base colour (call once per fragment
// before shading; nothing without a film).
void evaluateIridescence(inout LayeredSurface surface, vec3 v) {
  if (surface.iridescence <= 0.0) return;
  float NdotV = clamp(dot(surface.base.normal, v), 0.0, 1.0);
  surface.iridescenceFresnelDielectric =
      thinFilmFresnel(NdotV, surface.iridescenceIor, surface.iridescenceThickness, surface.f0Dielectric);
  surface.iridescenceFresnelMetal =
      thinFilmFresnel(NdotV, surface.iridescenceIor, surface.iridescenceThickness, surface.base.baseColor);
}

// The film's version of the base layer mixed over it by the factor: the dielectric's specular weighted by
// the film Fresnel (per channel) over the diffuse, which keeps 1 - its largest channel; the metal's specular
// tinted by the film Fresnel instead of the base colour's. `diffuse`, `specular`: the lobes before Fresnel.
void mixIridescence(LayeredSurface surface, vec3 diffuse, vec3 specular, inout vec3 dielectric, inout vec3 metal) {
  if (surface.iridescence <= 0.0) return;
  vec3 fresnel = surface.iridescenceFresnelDielectric;
  vec3 filmDielectric = (1.0 - max(fresnel.r, max(fresnel.g, fresnel.b))) * diffuse + fresnel * specular;
  dielectric = mix(dielectric, filmDielectric, surface.iridescence);
  metal = mix(metal, specular * surface.iridescenceFresnelMetal, surface.iridescence);
}

#endif
