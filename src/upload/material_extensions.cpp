#include "upload/material_extensions.h"


namespace salamander::upload {

shared::TextureTransform textureTransformData(const scene::TextureSlot& slot, float shaderAnisotropy) {
  const glm::mat3 matrix = slot.transform.matrix();
  // glm is column-major: matrix[column][row].
  return {.row0 = {matrix[0][0], matrix[1][0], matrix[2][0], static_cast<float>(slot.texCoord)},
          .row1 = {matrix[0][1], matrix[1][1], matrix[2][1], shaderAnisotropy}};
}

shared::MaterialExtensionData toExtensionData(const scene::Material& material,
                                              const std::function<float(const scene::TextureSlot&)>& slotAnisotropy) {
  const scene::MaterialExtensions& extensions = material.extensions;
  shared::MaterialExtensionData data{
      .specularColorFactor = extensions.specularColorFactor,
      .specularFactor = extensions.specularFactor,
      .sheenColorFactor = extensions.sheenColorFactor,
      .sheenRoughnessFactor = extensions.sheenRoughnessFactor,
      .ior = extensions.ior,
      .clearcoatFactor = extensions.clearcoatFactor,
      .clearcoatRoughnessFactor = extensions.clearcoatRoughnessFactor,
      .clearcoatNormalScale = extensions.clearcoatNormalScale,
      .flags = (extensions.unlit ? shared::kExtensionUnlit : 0u) |
               (extensions.specular ? shared::kExtensionSpecular : 0u) |
               (extensions.clearcoat ? shared::kExtensionClearcoat : 0u) |
               (extensions.sheen ? shared::kExtensionSheen : 0u) |
               (extensions.transmission ? shared::kExtensionTransmission : 0u) |
               (extensions.transmission && extensions.volume ? shared::kExtensionVolume : 0u),
      .textureFlags = 0,
      .transmissionFactor = extensions.transmissionFactor,
      .thicknessFactor = extensions.volume ? extensions.thicknessFactor : 0.0f,
      .attenuationColor = extensions.attenuationColor,
      .attenuationDistance = extensions.attenuationDistance,
      .dispersion = extensions.volume ? extensions.dispersion : 0.0f,
      .padding0 = 0,
      .padding1 = 0,
      .padding2 = 0,
      .iridescenceFactor = extensions.iridescenceFactor,
      .iridescenceIor = extensions.iridescenceIor,
      .iridescenceThicknessMinimum = extensions.iridescenceThicknessMinimum,
      .iridescenceThicknessMaximum = extensions.iridescenceThicknessMaximum,
  };
  if (extensions.iridescence) data.flags |= shared::kExtensionIridescence;
  const auto slots = scene::extensionTextureSlots(material);
  constexpr std::size_t kFirstIridescenceSlot = shared::kExtensionTextureCount;  // transforms[9]
  for (std::size_t index = 0; index < slots.size(); ++index) {
    const shared::TextureTransform transform =
        textureTransformData(*slots[index].slot, slotAnisotropy(*slots[index].slot));
    if (index < kFirstIridescenceSlot) {
      data.transforms[index] = transform;
    } else {
      data.iridescenceTransforms[index - kFirstIridescenceSlot] = transform;
    }
    if (slots[index].slot->texture >= 0) data.textureFlags |= 1u << index;
  }
  return data;
}

std::uint32_t extensionTextureBinding(std::uint32_t slot) {
  return slot < shared::kExtensionTextureCount ? shared::kSpecularTextureBinding + slot
                                               : shared::kIridescenceTextureBinding + (slot - shared::kExtensionTextureCount);
}

std::vector<gpu::BindingSlot> extensionSetBindings() {
  std::vector<gpu::BindingSlot> bindings = {
      {shared::kExtensionTableBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT}};
  for (std::uint32_t slot = 0; slot < shared::kExtensionTextureCount + shared::kIridescenceTextureCount; ++slot) {
    bindings.push_back(
        {extensionTextureBinding(slot), VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT});
  }
  bindings.push_back(
      {shared::kSheenLutBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT});
  return bindings;
}

}  // namespace salamander::upload
