#version 460
// Skybox, after fragment lighting: drawn where depth is still at the far plane (EQUAL against 0 under
// reverse Z). The compute lighting path writes the same background itself (lib/background.glsl).
#include "lib/background.glsl"

layout(location = 0) in vec2 inUv;
layout(location = 0) out vec4 outColor;

void main() { outColor = vec4(backgroundRadiance(inUv), 1.0); }
