#version 460
// Temporal anti-aliasing resolve (issue 16), in linear HDR before the tone map, no sharpening. Per pixel:
//  1. the 3x3 neighbourhood of this frame's (jittered) image in YCoCg: its box (min, max) and the centre;
//  2. the motion vector of the nearest surface in the 3x3 neighbourhood (reverse Z: the largest depth), so
//     that edges reproject with the surface in front;
//  3. the history at pixel + motion, Catmull-Rom (bicubic) from 5 bilinear taps (the 4 corner taps of the
//     16 dropped, weights renormalized); rejected when off screen, after a reset (first frame, resize,
//     camera cut) or when the previous frame's motion there differs from this one by more than
//     velocityRejection pixels (disocclusion: the surface there then was another one);
//  4. the history clipped towards the box's centre onto the box (Playdead's clip, in YCoCg);
//  5. output = mix(history, current, w), w = max(1 / (n + 1), least weight): n counts the frames the history
//     holds (alpha channel), so a fresh history is the plain mean of its frames (the jittered frames of a
//     still view converge to the box-filtered pixel, as --supersample does); the least weight goes from
//     stillWeight to movingWeight as the motion grows to 2 pixels.
#extension GL_EXT_scalar_block_layout : require
#include "lib/frame.glsl"
#include "shared/temporal_types.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 1, binding = kTaaCurrentBinding) uniform sampler2D currentImage;         // nearest
layout(set = 1, binding = kTaaHistoryBinding) uniform sampler2D historyImage;         // bilinear, clamp
layout(set = 1, binding = kTaaMotionBinding) uniform sampler2D motionImage;           // nearest
layout(set = 1, binding = kTaaPreviousMotionBinding) uniform sampler2D previousMotionImage;  // nearest
layout(set = 1, binding = kTaaDepthBinding) uniform sampler2D depthImage;             // nearest
layout(set = 1, binding = kTaaOutputBinding, rgba16f) uniform writeonly image2D outputImage;
layout(push_constant, scalar) uniform Push { TaaPushConstants push; };

vec3 toYCoCg(vec3 c) {
  return vec3(0.25 * c.r + 0.5 * c.g + 0.25 * c.b, 0.5 * c.r - 0.5 * c.b, -0.25 * c.r + 0.5 * c.g - 0.25 * c.b);
}
vec3 fromYCoCg(vec3 c) { return vec3(c.x + c.y - c.z, c.x + c.z, c.x - c.y - c.z); }

// Catmull-Rom at `uv` from 5 bilinear taps. At a texel centre it is that texel exactly.
vec4 historyCatmullRom(vec2 uv) {
  vec2 size = frame.viewport.xy;
  vec2 position = uv * size;
  vec2 texel1 = floor(position - 0.5) + 0.5;
  vec2 f = position - texel1;
  vec2 w0 = f * (-0.5 + f * (1.0 - 0.5 * f));
  vec2 w1 = 1.0 + f * f * (-2.5 + 1.5 * f);
  vec2 w2 = f * (0.5 + f * (2.0 - 1.5 * f));
  vec2 w3 = f * f * (-0.5 + 0.5 * f);
  vec2 w12 = w1 + w2;
  vec2 uv0 = (texel1 - 1.0) * frame.viewport.zw;
  vec2 uv3 = (texel1 + 2.0) * frame.viewport.zw;
  vec2 uv12 = (texel1 + w2 / w12) * frame.viewport.zw;
  vec4 sum = textureLod(historyImage, vec2(uv12.x, uv0.y), 0.0) * (w12.x * w0.y) +
             textureLod(historyImage, vec2(uv0.x, uv12.y), 0.0) * (w0.x * w12.y) +
             textureLod(historyImage, uv12, 0.0) * (w12.x * w12.y) +
             textureLod(historyImage, vec2(uv3.x, uv12.y), 0.0) * (w3.x * w12.y) +
             textureLod(historyImage, vec2(uv12.x, uv3.y), 0.0) * (w12.x * w3.y);
  float weight = w12.x * w0.y + w0.x * w12.y + w12.x * w12.y + w3.x * w12.y + w12.x * w3.y;
  return sum / weight;
}

vec3 clipToBox(vec3 boxMinimum, vec3 boxMaximum, vec3 history) {
  vec3 centre = 0.5 * (boxMaximum + boxMinimum);
  vec3 extents = 0.5 * (boxMaximum - boxMinimum) + 1e-7;
  vec3 offset = history - centre;
  vec3 units = abs(offset / extents);
  float largest = max(units.x, max(units.y, units.z));
  return largest > 1.0 ? centre + offset / largest : history;
}

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = ivec2(frame.viewport.xy);
  if (any(greaterThanEqual(pixel, size))) return;

  vec3 current = max(texelFetch(currentImage, pixel, 0).rgb, vec3(0.0));
  vec3 centreYCoCg = toYCoCg(current);
  vec3 boxMinimum = centreYCoCg;
  vec3 boxMaximum = centreYCoCg;
  float nearestDepth = -1.0;
  ivec2 nearestPixel = pixel;
  for (int y = -1; y <= 1; ++y) {
    for (int x = -1; x <= 1; ++x) {
      ivec2 neighbour = clamp(pixel + ivec2(x, y), ivec2(0), size - 1);
      vec3 colour = toYCoCg(max(texelFetch(currentImage, neighbour, 0).rgb, vec3(0.0)));
      boxMinimum = min(boxMinimum, colour);
      boxMaximum = max(boxMaximum, colour);
      float depth = texelFetch(depthImage, neighbour, 0).r;
      if (depth > nearestDepth) {
        nearestDepth = depth;
        nearestPixel = neighbour;
      }
    }
  }

  vec2 motion = texelFetch(motionImage, nearestPixel, 0).xy;
  vec2 previousUv = (vec2(pixel) + 0.5 + motion) * frame.viewport.zw;
  bool valid = push.resetHistory == 0u && all(greaterThanEqual(previousUv, vec2(0.0))) &&
               all(lessThanEqual(previousUv, vec2(1.0)));
  if (valid) {
    vec2 previousMotion = textureLod(previousMotionImage, previousUv, 0.0).xy;
    valid = length(previousMotion - motion) <= push.velocityRejection;
  }
  vec3 result = current;
  float frames = 1.0;
  if (valid) {
    vec4 history = historyCatmullRom(previousUv);
    vec3 clipped = fromYCoCg(clipToBox(boxMinimum, boxMaximum, toYCoCg(max(history.rgb, vec3(0.0)))));
    float held = max(history.a, 0.0);
    float leastWeight = mix(push.stillWeight, push.movingWeight, clamp(length(motion), 0.0, 1.0));
    float weight = max(1.0 / (held + 1.0), leastWeight);
    result = mix(clipped, current, weight);
    frames = min(held + 1.0, 255.0);
  }
  imageStore(outputImage, pixel, vec4(result, frames));
}
