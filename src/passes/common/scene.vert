#version 460
// The scene vertex stage, vertices pulled through their buffer device address (the seed's design).
#include "scene_stage.glsl"
