#version 460
// FXAA 3.11 (Timothy Lottes, NVIDIA 2011), the quality path (FxaaPixelShader with FXAA_PC = 1) at preset 39
// (12 search steps: 1, 1, 1, 1, 1, 1.5, 2, 2, 2, 2, 4, 8 texels), rewritten from its published algorithm.
// It runs on the linear HDR image, before tone mapping, but detects and measures edges in perceptual
// space: luma(c) = sqrt of the Rec. 601 luma of the tone-mapped colour (this frame's exposure, fixed or
// automatic, and operator, lib/tonemap.glsl), the gamma-like space FXAA's thresholds are tuned for. The blend itself (one
// bilinear tap moved across the edge) is in linear HDR, so the tone map afterwards sees an anti-aliased
// image. One invocation per pixel; the output is a separate image (the taps read neighbours).
#extension GL_EXT_scalar_block_layout : require
#include "lib/frame.glsl"
#include "lib/tonemap.glsl"
#include "shared/antialiasing_types.h"
#include "shared/exposure_types.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 1, binding = kFxaaSourceBinding) uniform sampler2D source;  // bilinear, clamp to edge
layout(set = 1, binding = kFxaaTargetBinding, rgba16f) uniform writeonly image2D target;
layout(set = 1, binding = kFxaaExposureBinding, scalar) readonly buffer ExposureBlock { ExposureState exposureState; };
layout(push_constant, scalar) uniform Push { FxaaPushConstants push; };

const int kSteps = 12;
const float kStepSizes[kSteps] = float[](1.0, 1.0, 1.0, 1.0, 1.0, 1.5, 2.0, 2.0, 2.0, 2.0, 4.0, 8.0);

// The exposure the tone map will apply: automatic (passes/exposure) or the frame's fixed one.
float exposure = 1.0;

float perceptualLuma(vec3 color) {
  vec3 mapped = clamp(applyTonemap(frame.tonemapper, max(color, vec3(0.0)) * exposure), 0.0, 1.0);
  return sqrt(dot(mapped, vec3(0.299, 0.587, 0.114)));
}

float lumaAt(vec2 uv) { return perceptualLuma(textureLod(source, uv, 0.0).rgb); }
// textureLodOffset needs a constant offset: a macro, not a function.
#define lumaOffset(uv, offset) perceptualLuma(textureLodOffset(source, uv, 0.0, offset).rgb)

vec4 fxaa(vec2 posM) {
  vec2 rcpFrame = push.texelSize;
  vec4 rgbyM = textureLod(source, posM, 0.0);
  float lumaM = perceptualLuma(rgbyM.rgb);
  float lumaS = lumaOffset(posM, ivec2(0, 1));
  float lumaE = lumaOffset(posM, ivec2(1, 0));
  float lumaN = lumaOffset(posM, ivec2(0, -1));
  float lumaW = lumaOffset(posM, ivec2(-1, 0));

  float rangeMax = max(max(lumaN, lumaW), max(lumaE, max(lumaS, lumaM)));
  float rangeMin = min(min(lumaN, lumaW), min(lumaE, min(lumaS, lumaM)));
  float range = rangeMax - rangeMin;
  if (range < max(push.edgeThresholdMinimum, rangeMax * push.edgeThreshold)) return rgbyM;

  float lumaNW = lumaOffset(posM, ivec2(-1, -1));
  float lumaSE = lumaOffset(posM, ivec2(1, 1));
  float lumaNE = lumaOffset(posM, ivec2(1, -1));
  float lumaSW = lumaOffset(posM, ivec2(-1, 1));

  float lumaNS = lumaN + lumaS;
  float lumaWE = lumaW + lumaE;
  float subpixRcpRange = 1.0 / range;
  float subpixNSWE = lumaNS + lumaWE;
  float edgeHorz1 = -2.0 * lumaM + lumaNS;
  float edgeVert1 = -2.0 * lumaM + lumaWE;
  float lumaNESE = lumaNE + lumaSE;
  float lumaNWNE = lumaNW + lumaNE;
  float edgeHorz2 = -2.0 * lumaE + lumaNESE;
  float edgeVert2 = -2.0 * lumaN + lumaNWNE;
  float lumaNWSW = lumaNW + lumaSW;
  float lumaSWSE = lumaSW + lumaSE;
  float edgeHorz4 = abs(edgeHorz1) * 2.0 + abs(edgeHorz2);
  float edgeVert4 = abs(edgeVert1) * 2.0 + abs(edgeVert2);
  float edgeHorz3 = -2.0 * lumaW + lumaNWSW;
  float edgeVert3 = -2.0 * lumaS + lumaSWSE;
  float edgeHorz = abs(edgeHorz3) + edgeHorz4;
  float edgeVert = abs(edgeVert3) + edgeVert4;
  float subpixNWSWNESE = lumaNWSW + lumaNESE;
  float lengthSign = rcpFrame.x;
  bool horzSpan = edgeHorz >= edgeVert;
  float subpixA = subpixNSWE * 2.0 + subpixNWSWNESE;

  if (!horzSpan) {
    lumaN = lumaW;
    lumaS = lumaE;
  } else {
    lengthSign = rcpFrame.y;
  }
  float subpixB = subpixA * (1.0 / 12.0) - lumaM;
  float gradientN = lumaN - lumaM;
  float gradientS = lumaS - lumaM;
  float lumaNN = lumaN + lumaM;
  float lumaSS = lumaS + lumaM;
  bool pairN = abs(gradientN) >= abs(gradientS);
  float gradient = max(abs(gradientN), abs(gradientS));
  if (pairN) lengthSign = -lengthSign;
  float subpixC = clamp(abs(subpixB) * subpixRcpRange, 0.0, 1.0);

  vec2 posB = posM;
  vec2 offNP = horzSpan ? vec2(rcpFrame.x, 0.0) : vec2(0.0, rcpFrame.y);
  if (!horzSpan) posB.x += lengthSign * 0.5;
  if (horzSpan) posB.y += lengthSign * 0.5;
  vec2 posN = posB - offNP * kStepSizes[0];
  vec2 posP = posB + offNP * kStepSizes[0];
  float subpixD = -2.0 * subpixC + 3.0;
  float lumaEndN = lumaAt(posN);
  float subpixE = subpixC * subpixC;
  float lumaEndP = lumaAt(posP);

  if (!pairN) lumaNN = lumaSS;
  float gradientScaled = gradient * 0.25;
  float lumaMM = lumaM - lumaNN * 0.5;
  float subpixF = subpixD * subpixE;
  bool lumaMLTZero = lumaMM < 0.0;

  lumaEndN -= lumaNN * 0.5;
  lumaEndP -= lumaNN * 0.5;
  bool doneN = abs(lumaEndN) >= gradientScaled;
  bool doneP = abs(lumaEndP) >= gradientScaled;
  if (!doneN) posN -= offNP * kStepSizes[1];
  if (!doneP) posP += offNP * kStepSizes[1];
  for (int step = 2; step < kSteps && !(doneN && doneP); ++step) {
    if (!doneN) lumaEndN = lumaAt(posN) - lumaNN * 0.5;
    if (!doneP) lumaEndP = lumaAt(posP) - lumaNN * 0.5;
    doneN = doneN || abs(lumaEndN) >= gradientScaled;
    doneP = doneP || abs(lumaEndP) >= gradientScaled;
    if (!doneN) posN -= offNP * kStepSizes[step];
    if (!doneP) posP += offNP * kStepSizes[step];
  }

  float dstN = horzSpan ? posM.x - posN.x : posM.y - posN.y;
  float dstP = horzSpan ? posP.x - posM.x : posP.y - posM.y;
  bool goodSpanN = (lumaEndN < 0.0) != lumaMLTZero;
  float spanLength = dstP + dstN;
  bool goodSpanP = (lumaEndP < 0.0) != lumaMLTZero;
  float spanLengthRcp = 1.0 / spanLength;
  bool directionN = dstN < dstP;
  float dst = min(dstN, dstP);
  bool goodSpan = directionN ? goodSpanN : goodSpanP;
  float subpixG = subpixF * subpixF;
  float pixelOffset = dst * (-spanLengthRcp) + 0.5;
  float subpixH = subpixG * push.subpixel;
  float pixelOffsetGood = goodSpan ? pixelOffset : 0.0;
  float pixelOffsetSubpix = max(pixelOffsetGood, subpixH);
  if (!horzSpan) posM.x += pixelOffsetSubpix * lengthSign;
  if (horzSpan) posM.y += pixelOffsetSubpix * lengthSign;
  return vec4(textureLod(source, posM, 0.0).rgb, rgbyM.a);
}

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(pixel, imageSize(target)))) return;
  exposure = (frame.flags & kFlagAutoExposure) != 0u ? exposureState.multiplier : frame.environment.w;
  imageStore(target, pixel, fxaa((vec2(pixel) + 0.5) * push.texelSize));
}
