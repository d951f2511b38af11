#version 460
// Alpha-BLEND materials with a KHR_materials_* shading extension: forward.frag's blending "over" the HDR
// image, with the layered material of the forward materials pass (lib/layered_material.glsl).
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
  surfaceInput.coordinates = materialCoordinates(inUv);
  surfaceInput.dpdx = dFdx(inWorldPosition);
  surfaceInput.dpdy = dFdy(inWorldPosition);
  surfaceInput.normal = inNormal;
  surfaceInput.tangent = inTangent;
  surfaceInput.frontFacing = gl_FrontFacing;
  vec4 baseColor = materialBaseColor(material, surfaceInput.coordinates, inColor);
  LayeredSurface surface = layeredSurface(material, extensions, surfaceInput, inWorldPosition, baseColor);
  vec3 v = normalize(frame.cameraPosition.xyz - inWorldPosition);
  vec3 color;
  if (frame.debugView == kViewFinal) {
    color = shadeLayeredSurface(surface, v, 0u, frame.lightCount);
  } else if ((frame.debugView >= kViewClearcoat && frame.debugView <= kViewSheenRoughness) ||
             frame.debugView == kViewTransmission || frame.debugView == kViewThickness) {
    color = layeredDebugColor(surface);
  } else {
    color = baseColor.rgb;  // as forward.frag shows the other views
  }
  outColor = vec4(color, baseColor.a);
}
