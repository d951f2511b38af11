// The glTF extensions the loader implements: the one list. README.md ("What loads") and
// docs/ARCHITECTURE.md (stage 1) describe what each does; whoever implements another adds its line here.
//
// At load (scene/gltf_extensions.cpp):
//   - an extension in `extensionsRequired` that is not listed fails the load, naming the extension and the
//     file (glTF: a client that does not support a required extension must not load the asset);
//   - the extensions in `extensionsUsed` that are not listed are ignored, with one warning naming them all
//     ("ignored: KHR_materials_clearcoat, KHR_xmp (...)"): the scene loads without what they add;
//   - a FallbackOnly extension is not decoded: the file's own fallback is used, with one warning; where it
//     is required and an object has no fallback, the load fails.
#pragma once

#include <array>
#include <string_view>

namespace salamander::scene {

enum class GltfExtensionSupport {
  Implemented,
  FallbackOnly,
};

struct GltfExtension {
  std::string_view name;
  GltfExtensionSupport support;
  std::string_view what;  // one line: what the loader does with it
};

inline constexpr std::array kGltfExtensions = {
    GltfExtension{"KHR_lights_punctual", GltfExtensionSupport::Implemented,
                  "point, spot and directional lights (scene/gltf_nodes.cpp)"},
    GltfExtension{"KHR_materials_emissive_strength", GltfExtensionSupport::Implemented,
                  "emissive strength multiplier (scene/gltf_materials.cpp)"},
    GltfExtension{"KHR_materials_unlit", GltfExtensionSupport::Implemented,
                  "unlit materials: base colour times vertex colour (scene/gltf_materials.cpp, "
                  "passes/forward_materials)"},
    GltfExtension{"KHR_materials_ior", GltfExtensionSupport::Implemented,
                  "the dielectric F0 from the index of refraction (passes/forward_materials)"},
    GltfExtension{"KHR_materials_specular", GltfExtensionSupport::Implemented,
                  "specular strength and colour, factors and textures (passes/forward_materials)"},
    GltfExtension{"KHR_materials_clearcoat", GltfExtensionSupport::Implemented,
                  "a clear coat layer over the base: factor, roughness, textures, coat normal "
                  "(passes/forward_materials)"},
    GltfExtension{"KHR_materials_sheen", GltfExtensionSupport::Implemented,
                  "a sheen layer over the base: colour and roughness, factors and textures "
                  "(passes/forward_materials)"},
    GltfExtension{"KHR_materials_transmission", GltfExtensionSupport::Implemented,
                  "the refracted view of the opaque scene behind the surface, factor and texture "
                  "(passes/scene_copy, passes/transmission)"},
    GltfExtension{"KHR_materials_volume", GltfExtensionSupport::Implemented,
                  "thickness (factor, texture) and Beer-Lambert attenuation along the refracted ray "
                  "(passes/transmission)"},
    GltfExtension{"KHR_materials_dispersion", GltfExtensionSupport::Implemented,
                  "the ior spread over the colour channels of the refracted ray (passes/transmission)"},
    GltfExtension{"KHR_materials_iridescence", GltfExtensionSupport::Implemented,
                  "thin-film interference replacing the base Fresnel: factor, ior, thickness range, textures "
                  "(lib/iridescence.glsl, passes/forward_materials, passes/transmission)"},
    GltfExtension{"KHR_materials_variants", GltfExtensionSupport::Implemented,
                  "material variants: --variant NAME gives the primitives that variant's materials, else the "
                  "defaults (scene/gltf_variants.cpp)"},
    GltfExtension{"KHR_texture_transform", GltfExtensionSupport::Implemented,
                  "UV offset, rotation, scale and texCoord override per texture slot (scene/gltf_materials.cpp)"},
    GltfExtension{"KHR_mesh_quantization", GltfExtensionSupport::Implemented,
                  "integer and normalised-integer vertex attributes (scene/gltf_accessors.cpp)"},
    GltfExtension{"KHR_draco_mesh_compression", GltfExtensionSupport::Implemented,
                  "Draco-compressed primitives, decoded with libdraco (scene/gltf_draco.cpp)"},
    GltfExtension{"EXT_meshopt_compression", GltfExtensionSupport::Implemented,
                  "meshoptimizer-compressed bufferViews and their filters, decoded with libmeshoptimizer "
                  "(scene/gltf_meshopt.cpp)"},
    GltfExtension{"EXT_mesh_gpu_instancing", GltfExtensionSupport::Implemented,
                  "per-instance TRANSLATION/ROTATION/SCALE: one mesh instance each (scene/gltf_nodes.cpp)"},
    GltfExtension{"EXT_texture_webp", GltfExtensionSupport::Implemented,
                  "WebP textures, decoded with libwebp (scene/gltf_images.cpp)"},
    GltfExtension{"KHR_texture_basisu", GltfExtensionSupport::FallbackOnly,
                  "KTX2 / Basis Universal textures: Debian 12 packages no decoder, so the texture's PNG/JPEG "
                  "`source` is used (scene/gltf_extensions.cpp)"},
};

// The entry for `name`, or nullptr when the loader does not implement it.
constexpr const GltfExtension* findGltfExtension(std::string_view name) {
  for (const GltfExtension& extension : kGltfExtensions) {
    if (extension.name == name) return &extension;
  }
  return nullptr;
}

}  // namespace salamander::scene
