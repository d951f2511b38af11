// KHR_materials_variants (scene/gltf_variants.cpp): the materials of one named variant replace the
// primitives' default materials after the meshes are loaded (from the geometry cache or not: the cache keeps
// the defaults). Internal to the glTF loader (gltf_loader.cpp).
#pragma once

#include <string>

#include "scene/gltf_internal.h"

namespace salamander::scene::gltf {

// `variant` empty: nothing changes. A name the file does not define (or a file without the extension) is an
// error listing the names it has; a mapping to a material that does not exist is an error naming the mesh and
// primitive. Primitives the loader skipped (points, lines) are skipped here too; when the meshes cannot be
// matched primitive for primitive (a primitive without triangles was dropped), the variant is refused.
Status applyMaterialVariant(const tinygltf::Model& model, const std::string& variant, CpuScene& scene);

}  // namespace salamander::scene::gltf
