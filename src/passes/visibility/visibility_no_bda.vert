#version 460
// The visibility pass's vertex stage for devices without buffer device address (gpu/device_features.h).
// Chosen by gpu/pipelines.cpp in place of visibility.vert.
#define SALAMANDER_VERTICES_FROM_DESCRIPTOR 1
#include "visibility_stage.glsl"
