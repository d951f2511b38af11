// Helpers shared by the IBL bake compute shaders: cube texel directions in Vulkan's face convention,
// low-discrepancy samples, the GGX and cosine-lobe importance samplers and PDF-based source mip selection.
// Every function is written from the underlying math (Karis 2013; Duff et al. 2017 for the basis).
#ifndef SALAMANDER_IBL_COMMON_GLSL
#define SALAMANDER_IBL_COMMON_GLSL

const float kIblPi = 3.14159265358979;

// The world direction through the centre of texel `texel` of face `face` (Vulkan order +X,-X,+Y,-Y,+Z,-Z)
// of a faceSize^2 cube face. Inverse of the spec's face selection: s = (sc/|ma| + 1)/2, t = (tc/|ma| + 1)/2,
// with t growing with the row index. Not normalised.
vec3 cubeTexelDirection(uvec2 texel, uint face, uint faceSize) {
  vec2 st = (vec2(texel) + 0.5) / float(faceSize);
  float a = 2.0 * st.x - 1.0;
  float b = 2.0 * st.y - 1.0;
  switch (face) {
    case 0u: return vec3(1.0, -b, -a);
    case 1u: return vec3(-1.0, -b, a);
    case 2u: return vec3(a, 1.0, b);
    case 3u: return vec3(a, -1.0, -b);
    case 4u: return vec3(a, -b, 1.0);
    default: return vec3(-a, -b, -1.0);
  }
}

// Point i of an n-point Hammersley set in [0,1)^2.
vec2 hammersley(uint i, uint n) {
  return vec2(float(i) / float(n), float(bitfieldReverse(i)) * 2.3283064365386963e-10);
}

// An orthonormal basis whose third axis is the unit vector n, continuous everywhere but on n.z = -1's
// branch switch (Duff et al. 2017, "Building an Orthonormal Basis, Revisited").
mat3 basisAround(vec3 n) {
  float s = n.z >= 0.0 ? 1.0 : -1.0;
  float a = -1.0 / (s + n.z);
  float b = n.x * n.y * a;
  vec3 tangent = vec3(1.0 + s * n.x * n.x * a, s * b, -s * n.x);
  vec3 bitangent = vec3(b, s + n.y * n.y * a, -n.y);
  return mat3(tangent, bitangent, n);
}

// GGX (Trowbridge-Reitz) normal distribution, alpha = roughness^2.
float iblDistributionGgx(float NdotH, float alpha) {
  float alpha2 = alpha * alpha;
  float f = NdotH * NdotH * (alpha2 - 1.0) + 1.0;
  return alpha2 / (kIblPi * f * f);
}

// Height-correlated Smith visibility V = G2 / (4 NdotL NdotV) (Heitz 2014), the glTF BRDF's term.
float iblVisibilitySmithGgxCorrelated(float NdotV, float NdotL, float alpha) {
  float alpha2 = alpha * alpha;
  float ggxV = NdotL * sqrt(NdotV * NdotV * (1.0 - alpha2) + alpha2);
  float ggxL = NdotV * sqrt(NdotL * NdotL * (1.0 - alpha2) + alpha2);
  float sum = ggxV + ggxL;
  return sum > 0.0 ? 0.5 / sum : 0.0;
}

// A half vector in tangent space (z = normal) distributed with pdf D(h) * NdotH for `xi` uniform in [0,1)^2.
vec3 sampleGgxHalfVector(vec2 xi, float alpha) {
  float phi = 2.0 * kIblPi * xi.x;
  float cosTheta = sqrt((1.0 - xi.y) / (1.0 + (alpha * alpha - 1.0) * xi.y));
  float sinTheta = sqrt(max(1.0 - cosTheta * cosTheta, 0.0));
  return vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
}

// A direction in tangent space with pdf cos(theta) / pi.
vec3 sampleCosineLobe(vec2 xi) {
  float phi = 2.0 * kIblPi * xi.x;
  float sinTheta = sqrt(xi.y);
  float cosTheta = sqrt(max(1.0 - xi.y, 0.0));
  return vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
}

// Filtered importance sampling: the source mip whose texel covers the solid angle 1 / (sampleCount * pdf)
// that one sample stands for (pdf per steradian), as the Sample Viewer writes it, plus `bias`.
float sourceLodForPdf(float pdf, float sampleCount, float sourceFaceSize, float bias, float maxLod) {
  float lod = 0.5 * log2(6.0 * sourceFaceSize * sourceFaceSize / (sampleCount * max(pdf, 1e-8))) + bias;
  return clamp(lod, 0.0, maxLod);
}

#endif
