// The KHR_materials_* half of a material's GPU form: its MaterialExtensionData (shaders/shared/
// material_extension_types.h) and the set-3 layout that holds it with the material's eleven extension
// textures. GpuScene::upload fills one entry and one set per material table entry.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "gpu/descriptors.h"
#include "scene/cpu_scene.h"
#include "shared/material_extension_types.h"

namespace salamander::upload {

// KHR_texture_transform of one slot as the shaders read it; `shaderAnisotropy`: MaterialSampler::shaderAnisotropy
// of the slot's sampler.
shared::TextureTransform textureTransformData(const scene::TextureSlot& slot, float shaderAnisotropy);

// `slotAnisotropy(slot)`: the shader anisotropy of that slot's sampler (0 for a slot without texture).
shared::MaterialExtensionData toExtensionData(const scene::Material& material,
                                              const std::function<float(const scene::TextureSlot&)>& slotAnisotropy);

// The set-3 binding of extension texture slot `slot` (scene::extensionTextureSlots' index): 1..9 for the
// first nine, then kIridescenceTextureBinding.. after the sheen tables.
std::uint32_t extensionTextureBinding(std::uint32_t slot);

// The bindings of set 3 (kExtensionSet): the table, then the textures, fragment stage only.
std::vector<gpu::BindingSlot> extensionSetBindings();

}  // namespace salamander::upload
