#version 460
// The scene vertex stage for devices without buffer device address (gpu/device_features.h): vertices
// from the frame set's vertex binding. Chosen by gpu/pipelines.cpp in place of scene.vert.
#define SALAMANDER_VERTICES_FROM_DESCRIPTOR 1
#include "scene_stage.glsl"
