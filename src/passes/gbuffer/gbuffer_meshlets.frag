#version 460
// The G-buffer pass for --view meshlets (gbuffer_main.glsl).
#define SALAMANDER_MESHLET_VIEW
#include "gbuffer_main.glsl"
