#version 460
// Visibility pass, alpha-MASK draws: discards below the cut-off (as the depth prepass does), then writes
// the id of the surface (shared/visibility_types.h).
#include "lib/frame.glsl"
#include "lib/material.glsl"
#include "shared/visibility_types.h"

layout(push_constant, scalar) uniform DrawBlock { DrawPushConstants draw; };
layout(constant_id = 1) const uint kPrimitiveBits = 20u;

layout(location = 3) in vec4 inUv;
layout(location = 4) in vec4 inColor;
layout(location = 0) out uint outVisibility;

void main() {
  MaterialData material = materials[draw.materialIndex];
  applyAlphaMask(material, materialBaseColor(material, materialCoordinates(inUv), inColor).a);
  outVisibility = (draw.drawIndex << kPrimitiveBits) | uint(gl_PrimitiveID);
}
