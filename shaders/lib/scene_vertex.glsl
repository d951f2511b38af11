// Vertex pulling: the vertex buffer is read through the buffer device address in the push constants.
#ifndef SALAMANDER_SCENE_VERTEX_GLSL
#define SALAMANDER_SCENE_VERTEX_GLSL

#extension GL_EXT_buffer_reference : require

#include "shared/scene_types.h"

layout(buffer_reference, scalar, buffer_reference_align = 4) readonly buffer VertexBuffer { Vertex vertices[]; };
layout(push_constant, scalar) uniform DrawBlock { DrawPushConstants draw; };

Vertex pullVertex() { return VertexBuffer(draw.vertexAddress).vertices[gl_VertexIndex]; }

// Transforms normals correctly under non-uniform scale and mirroring: the cofactor matrix equals
// transpose(inverse(m)) * det(m), and the normalization afterwards removes the scale.
mat3 cofactor(mat4 m) {
  return mat3(cross(m[1].xyz, m[2].xyz), cross(m[2].xyz, m[0].xyz), cross(m[0].xyz, m[1].xyz));
}

#endif
