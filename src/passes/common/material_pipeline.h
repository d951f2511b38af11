// The specialization constants of the pipelines that sample material textures (G-buffer, forward blend,
// the alpha-mask depth and shadow pipelines): constant_id 0 = explicit material gradients (see
// shaders/lib/material.glsl for why and where).
#pragma once

#include <cstdint>
#include <vector>

#include "gpu/context.h"

namespace salamander::passes {

inline std::vector<std::uint32_t> materialSpecialization(const gpu::GpuContext& context) {
  return {context.capabilities().helperInvocationsReadStorage ? 0u : 1u};
}

}  // namespace salamander::passes
