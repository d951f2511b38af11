// The KHR_materials_* parameters of the materials that use a shading extension, as the forward materials
// pass (src/passes/forward_materials) and the forward blend pass read them: one MaterialExtensionData per
// material table entry (same index as MaterialData), in set 3 with that material's eleven extension
// textures (lavapipe has no descriptor indexing). Materials without any extension have flags 0 and are
// never drawn by the forward materials pass.
#ifndef SALAMANDER_MATERIAL_EXTENSION_TYPES_H
#define SALAMANDER_MATERIAL_EXTENSION_TYPES_H

#include "shared/scene_types.h"
#include "shared/shared_types.h"

SHARED_BEGIN

// Set 3 of the passes that evaluate the layered material.
SHARED_CONST(uint, kExtensionSet, 3u);
SHARED_CONST(uint, kExtensionTableBinding, 0u);  // MaterialExtensionData[]
// Bindings 1..9: the textures, in scene::extensionTextureSlots' order (transform slot = binding - 1).
SHARED_CONST(uint, kSpecularTextureBinding, 1u);           // A: specular factor
SHARED_CONST(uint, kSpecularColorTextureBinding, 2u);      // sRGB RGB: specular colour
SHARED_CONST(uint, kClearcoatTextureBinding, 3u);          // R: clearcoat factor
SHARED_CONST(uint, kClearcoatRoughnessTextureBinding, 4u); // G: clearcoat roughness
SHARED_CONST(uint, kClearcoatNormalTextureBinding, 5u);    // tangent-space normal of the coat
SHARED_CONST(uint, kSheenColorTextureBinding, 6u);         // sRGB RGB: sheen colour
SHARED_CONST(uint, kSheenRoughnessTextureBinding, 7u);     // A: sheen roughness
SHARED_CONST(uint, kTransmissionTextureBinding, 8u);       // R: transmission factor
SHARED_CONST(uint, kThicknessTextureBinding, 9u);          // G: volume thickness
SHARED_CONST(uint, kExtensionTextureCount, 9u);
// The sheen tables (upload/sheen_lut.h), the same image in every material's set: r the sheen lobe's
// directional albedo E, g the Sample Viewer's Charlie split-sum term; x cos, y sheen roughness.
SHARED_CONST(uint, kSheenLutBinding, 10u);
// KHR_materials_iridescence's textures, after the sheen tables (extension texture slots 9 and 10: the
// binding is slot + 2 from here on, upload::extensionTextureBinding).
SHARED_CONST(uint, kIridescenceTextureBinding, 11u);           // R: iridescence factor
SHARED_CONST(uint, kIridescenceThicknessTextureBinding, 12u);  // G: film thickness, minimum..maximum
SHARED_CONST(uint, kIridescenceTextureCount, 2u);

// Bits of MaterialExtensionData::flags: which extensions the material uses.
SHARED_CONST(uint, kExtensionUnlit, 1u);
SHARED_CONST(uint, kExtensionSpecular, 2u);  // KHR_materials_ior and/or KHR_materials_specular
SHARED_CONST(uint, kExtensionClearcoat, 4u);
SHARED_CONST(uint, kExtensionSheen, 8u);
// KHR_materials_transmission: drawn by the transmission pass (passes/transmission) after the scene copy.
SHARED_CONST(uint, kExtensionTransmission, 16u);
SHARED_CONST(uint, kExtensionVolume, 32u);  // KHR_materials_volume (with transmission)
SHARED_CONST(uint, kExtensionIridescence, 64u);  // KHR_materials_iridescence (lib/iridescence.glsl)

// Bits of MaterialExtensionData::textureFlags: bit (binding - 1) set = that texture is real, not the default.
SHARED_CONST(uint, kHasSpecularTexture, 1u);
SHARED_CONST(uint, kHasSpecularColorTexture, 2u);
SHARED_CONST(uint, kHasClearcoatTexture, 4u);
SHARED_CONST(uint, kHasClearcoatRoughnessTexture, 8u);
SHARED_CONST(uint, kHasClearcoatNormalTexture, 16u);
SHARED_CONST(uint, kHasSheenColorTexture, 32u);
SHARED_CONST(uint, kHasSheenRoughnessTexture, 64u);
SHARED_CONST(uint, kHasTransmissionTexture, 128u);
SHARED_CONST(uint, kHasThicknessTexture, 256u);
SHARED_CONST(uint, kHasIridescenceTexture, 512u);           // slot 9, binding 11
SHARED_CONST(uint, kHasIridescenceThicknessTexture, 1024u); // slot 10, binding 12

struct MaterialExtensionData {
  vec3 specularColorFactor;  // KHR_materials_specular (1,1,1 without)
  float specularFactor;      // 1 without
  vec3 sheenColorFactor;
  float sheenRoughnessFactor;
  float ior;                 // 1.5 without KHR_materials_ior
  float clearcoatFactor;
  float clearcoatRoughnessFactor;
  float clearcoatNormalScale;
  uint flags;                // kExtension*
  uint textureFlags;         // kHas*Texture above
  float transmissionFactor;  // KHR_materials_transmission, [0, 1]
  float thicknessFactor;     // KHR_materials_volume, object-space units (0: thin-walled)
  vec3 attenuationColor;     // KHR_materials_volume: the colour white light takes after attenuationDistance
  float attenuationDistance; // 0: infinity (no attenuation)
  float dispersion;          // KHR_materials_dispersion: 20 / Abbe number (0: none; only with volume)
  uint padding0;
  uint padding1;
  uint padding2;
  TextureTransform transforms[9];  // per texture, binding - 1
  // KHR_materials_iridescence (flags kExtensionIridescence): the thin film over the base layer.
  float iridescenceFactor;            // [0, 1]
  float iridescenceIor;               // >= 1 (1.3 without)
  float iridescenceThicknessMinimum;  // nanometres, >= 0, <= maximum
  float iridescenceThicknessMaximum;  // nanometres (the thickness without a thickness texture)
  TextureTransform iridescenceTransforms[2];  // slots 9 (factor) and 10 (thickness)
};
SHARED_CHECK(MaterialExtensionData, 96 + 9 * 32 + 16 + 2 * 32);
SHARED_OFFSET(MaterialExtensionData, ior, 32);
SHARED_OFFSET(MaterialExtensionData, flags, 48);
SHARED_OFFSET(MaterialExtensionData, transmissionFactor, 56);
SHARED_OFFSET(MaterialExtensionData, attenuationColor, 64);
SHARED_OFFSET(MaterialExtensionData, dispersion, 80);
SHARED_OFFSET(MaterialExtensionData, transforms, 96);
SHARED_OFFSET(MaterialExtensionData, iridescenceFactor, 96 + 9 * 32);
SHARED_OFFSET(MaterialExtensionData, iridescenceTransforms, 96 + 9 * 32 + 16);

SHARED_END

#endif
