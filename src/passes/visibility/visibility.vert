#version 460
// The visibility pass's vertex stage, vertices pulled through their buffer device address.
#include "visibility_stage.glsl"
