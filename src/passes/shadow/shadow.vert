#version 460
// The shadow vertex stage, vertices pulled through their buffer device address.
#include "shadow_stage.glsl"
