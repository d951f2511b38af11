// Vertex pulling: the vertex buffer is read through the buffer device address in the push constants (the
// seed's design), or, where the device has no buffer device address (SALAMANDER_VERTICES_FROM_DESCRIPTOR,
// scene_no_bda.vert), from the frame set's vertex binding. gl_VertexIndex includes the draw's vertexOffset.
#ifndef SALAMANDER_SCENE_VERTEX_GLSL
#define SALAMANDER_SCENE_VERTEX_GLSL

#ifndef SALAMANDER_VERTICES_FROM_DESCRIPTOR
#extension GL_EXT_buffer_reference : require
#endif

#include "shared/bindings.h"
#include "shared/scene_types.h"
#include "lib/transforms.glsl"

layout(push_constant, scalar) uniform DrawBlock { DrawPushConstants draw; };

#ifdef SALAMANDER_VERTICES_FROM_DESCRIPTOR
layout(set = kFrameSet, binding = kVerticesBinding, scalar) readonly buffer VertexBuffer { Vertex vertices[]; };
Vertex pullVertex() { return vertices[gl_VertexIndex]; }
#else
layout(buffer_reference, scalar, buffer_reference_align = 4) readonly buffer VertexBuffer { Vertex vertices[]; };
Vertex pullVertex() { return VertexBuffer(draw.vertexAddress).vertices[gl_VertexIndex]; }
#endif


#endif
