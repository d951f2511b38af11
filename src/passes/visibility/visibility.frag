#version 460
// Visibility pass, opaque draws: the id of the nearest surface (shared/visibility_types.h).
#include "shared/scene_types.h"
#include "shared/visibility_types.h"

layout(push_constant, scalar) uniform DrawBlock { DrawPushConstants draw; };
layout(constant_id = 1) const uint kPrimitiveBits = 20u;

layout(location = 0) out uint outVisibility;

void main() { outVisibility = (draw.drawIndex << kPrimitiveBits) | uint(gl_PrimitiveID); }
