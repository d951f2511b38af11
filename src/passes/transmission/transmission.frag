#version 460
// The KHR_materials_transmission draws (passes/transmission): the layered material of the forward
// materials pass with the refracted view of the scene copy mixed into its diffuse lobe (lib/transmission.glsl).
// Depth-tested and depth-written against the opaque depth; the HDR value is replaced.
#include "lib/transmission.glsl"

layout(push_constant, scalar) uniform DrawBlock { DrawPushConstants draw; };

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec4 inUv;
layout(location = 4) in vec4 inColor;

layout(location = 0) out vec4 outColor;

void main() {
  MaterialData material = materials[draw.materialIndex];
  MaterialExtensionData extensions = materialExtensions[draw.materialIndex];
  SurfaceInput surfaceInput;
  // Gradients in uniform control flow, before any discard (see lib/material.glsl).
  surfaceInput.coordinates = materialCoordinates(inUv);
  surfaceInput.dpdx = dFdx(inWorldPosition);
  surfaceInput.dpdy = dFdy(inWorldPosition);
  surfaceInput.normal = inNormal;
  surfaceInput.tangent = inTangent;
  surfaceInput.frontFacing = gl_FrontFacing;
  vec4 baseColor = materialBaseColor(material, surfaceInput.coordinates, inColor);
  applyAlphaMask(material, baseColor.a);
  LayeredSurface surface = layeredSurface(material, extensions, surfaceInput, inWorldPosition, baseColor);
  vec3 v = normalize(frame.cameraPosition.xyz - inWorldPosition);
  vec3 color;
  if (frame.debugView == kViewFinal) {
    applyTransmission(surface, v, draw.model);
    color = shadeLayeredSurface(surface, v, 0u, frame.lightCount);
  } else if ((frame.debugView >= kViewClearcoat && frame.debugView <= kViewSheenRoughness) ||
             frame.debugView == kViewTransmission || frame.debugView == kViewThickness) {
    color = layeredDebugColor(surface);
  } else {
    color = baseColor.rgb;  // the G-buffer views: these surfaces are not in the G-buffer (as forward_layered.frag)
  }
  outColor = vec4(color, 1.0);
}
