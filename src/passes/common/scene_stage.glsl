// Shared vertex stage of the depth prepass, G-buffer and forward passes (the body of scene.vert and
// scene_no_bda.vert): pulls the vertex (lib/scene_vertex.glsl) and carries normal and tangent to world space
// (lib/transforms.glsl; mirrored draws included). gl_Position is invariant so that the G-buffer's EQUAL depth test
// matches the prepass exactly.
#include "lib/scene_vertex.glsl"
#include "lib/frame.glsl"

invariant gl_Position;

layout(location = 0) out vec3 outWorldPosition;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec4 outTangent;
layout(location = 3) out vec4 outUv;  // xy uv0, zw uv1
layout(location = 4) out vec4 outColor;

void main() {
  Vertex vertex = pullVertex();
  vec4 world = draw.model * vec4(vertex.position, 1.0);
  outWorldPosition = world.xyz;
  outNormal = normalMatrix(draw.model) * vertex.normal;
  outTangent = vec4(mat3(draw.model) * vertex.tangent.xyz, worldHandedness(vertex.tangent.w, draw.model));
  outUv = vec4(vertex.uv0x, vertex.uv0y, vertex.uv1);
  outColor = vertex.color;
  gl_Position = frame.viewProjection * world;
}
