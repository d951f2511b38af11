// --view meshlets: the meshlet of each triangle (scene/meshlets.h, one uint per triangle of the index
// buffer in set 0) and a colour per meshlet, hashed from its index (never dark, so shading stays readable).
#ifndef SALAMANDER_MESHLET_VIEW_GLSL
#define SALAMANDER_MESHLET_VIEW_GLSL

#include "shared/bindings.h"

layout(set = 0, binding = kMeshletIdsBinding, std430) readonly buffer MeshletIdBlock { uint meshletIds[]; };

// Linear RGB in [0.15, 1] per channel.
vec3 meshletColor(uint triangle) {
  uint hash = meshletIds[triangle] * 0x9E3779B1u;
  hash ^= hash >> 15;
  hash *= 0x85EBCA77u;
  hash ^= hash >> 13;
  const vec3 channels = vec3(float(hash & 255u), float((hash >> 8) & 255u), float((hash >> 16) & 255u)) / 255.0;
  return vec3(0.15) + 0.85 * channels;
}

#endif
