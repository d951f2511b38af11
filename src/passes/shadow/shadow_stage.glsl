// Shadow cascades (the body of shadow.vert and shadow_no_bda.vert): positions into the cascade's light
// view-projection (the push constants pick the cascade).
#include "lib/scene_vertex.glsl"
#include "lib/frame.glsl"

layout(location = 3) out vec4 outUv;
layout(location = 4) out vec4 outColor;

void main() {
  Vertex vertex = pullVertex();
  outUv = vec4(vertex.uv0x, vertex.uv0y, vertex.uv1);
  outColor = vertex.color;
  gl_Position = frame.cascadeViewProjection[draw.cascadeIndex] * (draw.model * vec4(vertex.position, 1.0));
}
