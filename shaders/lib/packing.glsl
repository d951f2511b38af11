// G-buffer encodings. Normal: world-space n * 0.5 + 0.5 in RGBA8_UNORM (the seed's encoding).
#ifndef SALAMANDER_PACKING_GLSL
#define SALAMANDER_PACKING_GLSL

vec3 encodeNormal(vec3 n) { return n * 0.5 + 0.5; }
vec3 decodeNormal(vec3 encoded) { return normalize(encoded * 2.0 - 1.0); }

// World position from the reverse-Z depth buffer value and the pixel's uv (0..1, y down).
vec3 reconstructWorldPosition(vec2 uv, float depth, mat4 inverseViewProjection) {
  vec4 clip = vec4(uv * 2.0 - 1.0, depth, 1.0);
  vec4 world = inverseViewProjection * clip;
  return world.xyz / world.w;
}

#endif
