#version 460
// The shadow vertex stage for devices without buffer device address (see scene_no_bda.vert).
#define SALAMANDER_VERTICES_FROM_DESCRIPTOR 1
#include "shadow_stage.glsl"
