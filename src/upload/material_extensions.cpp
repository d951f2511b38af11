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
  };
  const auto slots = scene::extensionTextureSlots(material);
  for (std::size_t index = 0; index < slots.size(); ++index) {
    data.transforms[index] = textureTransformData(*slots[index].slot, slotAnisotropy(*slots[index].slot));
    if (slots[index].slot->texture >= 0) data.textureFlags |= 1u << index;
  }
  return data;
}

std::vector<gpu::BindingSlot> extensionSetBindings() {
  std::vector<gpu::BindingSlot> bindings = {
      {shared::kExtensionTableBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT}};
  for (std::uint32_t texture = 0; texture < shared::kExtensionTextureCount; ++texture) {
    bindings.push_back({shared::kSpecularTextureBinding + texture, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                        VK_SHADER_STAGE_FRAGMENT_BIT});
  }
  bindings.push_back(
      {shared::kSheenLutBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT});
  return bindings;
}

}  // namespace salamander::upload
