// G-buffer: albedo (+ occlusion in alpha), world normal (normal map through the TBN), roughness/metallic,
// emission (lib/gbuffer_surface.glsl). Depth is read-only here (EQUAL against the prepass).
// Two entry files include it: gbuffer.frag, and gbuffer_meshlets.frag (SALAMANDER_MESHLET_VIEW: the albedo is
// the triangle's meshlet colour; it reads gl_PrimitiveID, which needs geometryShader, so only --view meshlets
// on such devices uses it).
#include "lib/gbuffer_surface.glsl"
#ifdef SALAMANDER_MESHLET_VIEW
#include "lib/meshlet_view.glsl"
#endif

layout(push_constant, scalar) uniform DrawBlock { DrawPushConstants draw; };

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec4 inUv;
layout(location = 4) in vec4 inColor;

layout(location = 0) out vec4 outAlbedo;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec2 outParameters;
layout(location = 3) out vec3 outEmissive;

void main() {
  MaterialData material = materials[draw.materialIndex];
  SurfaceInput surface;
  // Gradients in uniform control flow, before any discard (see lib/material.glsl).
  surface.coordinates = materialCoordinates(inUv);
  surface.dpdx = dFdx(inWorldPosition);
  surface.dpdy = dFdy(inWorldPosition);
  surface.normal = inNormal;
  surface.tangent = inTangent;
  surface.frontFacing = gl_FrontFacing;
  vec4 baseColor = materialBaseColor(material, surface.coordinates, inColor);
  applyAlphaMask(material, baseColor.a);

  GBufferTexel texel = surfaceTexel(material, surface, baseColor);
#ifdef SALAMANDER_MESHLET_VIEW
  texel.albedo.rgb = meshletColor(draw.firstTriangle + uint(gl_PrimitiveID));
#endif
  outAlbedo = texel.albedo;
  outNormal = texel.normal;
  outParameters = texel.parameters;
  outEmissive = texel.emissive;
}
