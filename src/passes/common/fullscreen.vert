#version 460
// One triangle covering the screen; no vertex buffer. outUv is (0,0) top-left .. (1,1) bottom-right.
// Depth is 0: the far plane under reverse Z (the skybox tests EQUAL against the cleared depth).
layout(location = 0) out vec2 outUv;

void main() {
  vec2 uv = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
  outUv = uv;
  gl_Position = vec4(uv * 2.0 - 1.0, 0.0, 1.0);
}
