// The 3x3 tent filter of the bloom upsample: 9 bilinear taps one source texel apart around uv, weights
// (1 2 1; 2 4 2; 1 2 1) / 16 (they sum to one: the upsample keeps the mean).
#ifndef SALAMANDER_BLOOM_TENT_GLSL
#define SALAMANDER_BLOOM_TENT_GLSL

vec3 tent(sampler2D image, vec2 uv, vec2 texelSize) {
  vec3 sum = textureLod(image, uv, 0.0).rgb * 4.0;
  sum += (textureLod(image, uv + vec2(-1.0, 0.0) * texelSize, 0.0).rgb +
          textureLod(image, uv + vec2(1.0, 0.0) * texelSize, 0.0).rgb +
          textureLod(image, uv + vec2(0.0, -1.0) * texelSize, 0.0).rgb +
          textureLod(image, uv + vec2(0.0, 1.0) * texelSize, 0.0).rgb) * 2.0;
  sum += textureLod(image, uv + vec2(-1.0, -1.0) * texelSize, 0.0).rgb +
         textureLod(image, uv + vec2(1.0, -1.0) * texelSize, 0.0).rgb +
         textureLod(image, uv + vec2(-1.0, 1.0) * texelSize, 0.0).rgb +
         textureLod(image, uv + vec2(1.0, 1.0) * texelSize, 0.0).rgb;
  return sum * (1.0 / 16.0);
}

#endif
