#version 460
// The G-buffer pass (gbuffer_main.glsl).
#include "gbuffer_main.glsl"
