// Set 0 as every pass sees it: frame uniforms, punctual lights, the material table.
#ifndef SALAMANDER_FRAME_GLSL
#define SALAMANDER_FRAME_GLSL

#include "shared/bindings.h"
#include "shared/frame_types.h"
#include "shared/scene_types.h"

layout(set = 0, binding = 0, scalar) uniform FrameBlock { FrameUniforms frame; };
layout(set = 0, binding = 1, scalar) readonly buffer LightBlock { LightData lights[]; };
layout(set = 0, binding = 2, scalar) readonly buffer MaterialBlock { MaterialData materials[]; };

#endif
