#version 460
// The object motion pass's vertex stage: the draws that moved themselves this frame (a new world matrix,
// posed vertices). gl_Position is computed exactly as scene.vert computes it (same matrix, same expression,
// invariant), so the EQUAL depth test keeps the visible surface of either G-buffer path. Vertices are read
// from the frame set's vertex binding (every device has it); posed vertices' previous positions from set 1.
#extension GL_EXT_scalar_block_layout : require
#include "lib/frame.glsl"
#include "shared/temporal_types.h"

invariant gl_Position;

layout(push_constant, scalar) uniform Push { ObjectMotionPushConstants push; };
layout(set = kFrameSet, binding = kVerticesBinding, scalar) readonly buffer VertexBuffer { Vertex vertices[]; };
layout(set = 1, binding = kObjectMotionPreviousBinding, scalar) readonly buffer Previous { vec4 previousPositions[]; };

layout(location = 0) out vec4 outCurrent;   // unjittered clip position this frame
layout(location = 1) out vec4 outPrevious;  // unjittered clip position the frame before

void main() {
  vec3 position = vertices[gl_VertexIndex].position;
  vec4 world = push.model * vec4(position, 1.0);
  vec4 previousObject = vec4(position, 1.0);
  if (push.deformed != 0u) previousObject = vec4(previousPositions[gl_VertexIndex - push.firstPosedVertex].xyz, 1.0);
  vec4 previousWorld = vec4(dot(push.previousModelRow0, previousObject), dot(push.previousModelRow1, previousObject),
                            dot(push.previousModelRow2, previousObject), 1.0);
  outCurrent = frame.unjitteredViewProjection * world;
  outPrevious = frame.previousUnjitteredViewProjection * previousWorld;
  gl_Position = frame.viewProjection * world;
}
