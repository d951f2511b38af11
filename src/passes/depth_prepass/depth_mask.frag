#version 460
// Depth prepass for alpha-MASK materials: discards below the cut-off so that the G-buffer's EQUAL test
// only shades surviving fragments.
#include "lib/frame.glsl"
#include "lib/material.glsl"

layout(push_constant, scalar) uniform DrawBlock { DrawPushConstants draw; };

layout(location = 3) in vec4 inUv;
layout(location = 4) in vec4 inColor;

void main() {
  MaterialData material = materials[draw.materialIndex];
  applyAlphaMask(material, materialBaseColor(material, materialCoordinates(inUv), inColor).a);
}
