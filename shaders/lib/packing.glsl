// G-buffer encodings.
// Normal (RGBA8_UNORM), two encodings chosen per frame by kFlagOctahedralNormals:
//   seed:       world-space n * 0.5 + 0.5 in RGB (8 bits a component: ~0.4 degree steps, visible as
//               banded reflections on smooth metals), A = 1.
//   octahedral: the octahedral map of n (Cigolle et al. 2014, "A Survey of Efficient Representations for
//               Independent Unit Vectors") with 16 bits per coordinate, high byte in R/B, low byte in G/A:
//               ~0.005 degree steps. The target is never blended or filtered, so splitting bytes is safe.
#ifndef SALAMANDER_PACKING_GLSL
#define SALAMANDER_PACKING_GLSL

vec2 signNotZero(vec2 v) { return vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0); }

// Unit vector -> [-1,1]^2.
vec2 octahedralEncode(vec3 n) {
  vec2 p = n.xy / (abs(n.x) + abs(n.y) + abs(n.z));
  return n.z < 0.0 ? (1.0 - abs(p.yx)) * signNotZero(p) : p;
}

vec3 octahedralDecode(vec2 p) {
  vec3 n = vec3(p, 1.0 - abs(p.x) - abs(p.y));
  if (n.z < 0.0) n.xy = (1.0 - abs(n.yx)) * signNotZero(n.xy);
  return normalize(n);
}

vec4 encodeNormal(vec3 n, bool octahedral) {
  if (!octahedral) return vec4(n * 0.5 + 0.5, 1.0);
  uvec2 quantized = uvec2(round(clamp(octahedralEncode(n) * 0.5 + 0.5, 0.0, 1.0) * 65535.0));
  return vec4(quantized.x >> 8u, quantized.x & 255u, quantized.y >> 8u, quantized.y & 255u) / 255.0;
}

vec3 decodeNormal(vec4 encoded, bool octahedral) {
  if (!octahedral) return normalize(encoded.xyz * 2.0 - 1.0);
  uvec4 bytes = uvec4(round(encoded * 255.0));
  vec2 p = vec2((bytes.x << 8u) | bytes.y, (bytes.z << 8u) | bytes.w) / 65535.0;
  return octahedralDecode(p * 2.0 - 1.0);
}

// World position from the reverse-Z depth buffer value and the pixel's uv (0..1, y down).
vec3 reconstructWorldPosition(vec2 uv, float depth, mat4 inverseViewProjection) {
  vec4 clip = vec4(uv * 2.0 - 1.0, depth, 1.0);
  vec4 world = inverseViewProjection * clip;
  return world.xyz / world.w;
}

// Linear [0, 1] to sRGB-encoded, as the hardware encodes for an sRGB attachment: for the compute passes
// that write an sRGB image through its UNORM view (the material resolve's albedo, the compute tone map).
vec3 srgbEncode(vec3 linear) {
  linear = clamp(linear, 0.0, 1.0);
  return mix(linear * 12.92, 1.055 * pow(linear, vec3(1.0 / 2.4)) - 0.055, greaterThan(linear, vec3(0.0031308)));
}

#endif
