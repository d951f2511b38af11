#version 460
// The materials with a KHR_materials_* shading extension, redrawn after the deferred lighting (and the
// skybox) with the depth test EQUAL against the depth their own geometry wrote: each covered pixel's HDR
// value is replaced by the layered material's (lib/layered_material.glsl), or by its debug view.
#include "lib/layered_material.glsl"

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
  vec3 color = frame.debugView == kViewFinal ? shadeLayeredSurface(surface, v, 0u, frame.lightCount)
                                             : layeredDebugColor(surface);
  outColor = vec4(color, 1.0);
}
