// The project's own Sample Viewer references of the KHR_materials_* models (issue 15), in
// tests/reference/materials: per model NAME, NAME_venice_none_nobg.png and NAME_venice_khr_pbr_neutral_nobg.png
// (tone mapping none and Khronos PBR Neutral, gamma 2.2, background off: black where no model is, so the
// first is also the mask of the model's pixels), each with a trimmed copy of the .json render.sh wrote beside
// it (camera, clip planes, rendering parameters, the model relative to the folder that holds ../shared).
// Made with
//   ../shared/tools/khronos-reference/render.sh --batch JOBS --hdr ../shared/assets/hdri/venice_sunset_1k.hdr
//       --size 256x256
// where each job is {model, out, tonemap: "none" | "khr_pbr_neutral", background: 0}. Header-only (see
// reference_set.h).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "fidelity/reference_set.h"

namespace salamander::fidelity {

struct MaterialReference {
  std::string model;  // the stem of its references: the model's name, with its variant when it has one
  std::string asset;  // relative to ../shared/assets, or to the repository when it starts with tests/
  std::string variant;  // KHR_materials_variants: rendered with --variant NAME (empty: default materials)
  // Rendered with the background off (RenderSettings::background): the models whose transmissive surfaces
  // show what is behind them, which in these references (background 0) is black, also in the viewer's
  // transmission copy. The other models see no background, so it does not matter for them.
  bool blackBackground = false;
};

// The models whose extensions Salamander implements (README.md, "Material extensions").
inline const std::vector<MaterialReference>& materialReferences() {
  static const std::vector<MaterialReference> references = {
      {"UnlitTest", "materials/UnlitTest/glTF-Binary/UnlitTest.glb"},
      {"SpecularTest", "materials/SpecularTest/glTF-Binary/SpecularTest.glb"},
      {"ClearCoatTest", "materials/ClearCoatTest/glTF-Binary/ClearCoatTest.glb"},
      {"ClearCoatCarPaint", "materials/ClearCoatCarPaint/glTF-Binary/ClearCoatCarPaint.glb"},
      {"TextureTransformMultiTest", "materials/TextureTransformMultiTest/glTF-Binary/TextureTransformMultiTest.glb"},
      {"SheenCloth", "materials/SheenCloth/glTF/SheenCloth.gltf"},
      // With the sheen's albedo scaling (which the viewer 1.1.0 never applies, upload/sheen_lut.h) this
      // model reached only 23.0 dB (tone mapping none): its cushion 15% darker in every channel.
      {"SheenChair", "materials/SheenChair/glTF/SheenChair.gltf"},
      {"SheenChair_peacock_velvet", "materials/SheenChair/glTF/SheenChair.gltf", "Peacock Velvet"},
      {"MaterialsVariantsShoe_beach", "materials/MaterialsVariantsShoe/glTF/MaterialsVariantsShoe.gltf", "beach"},
      // KHR_materials_transmission (+ _volume, _ior): passes/scene_copy, passes/transmission.
      {"TransmissionTest", "materials/TransmissionTest/glTF-Binary/TransmissionTest.glb", "", true},
      {"TransmissionRoughnessTest", "materials/TransmissionRoughnessTest/glTF-Binary/TransmissionRoughnessTest.glb", "",
       true},
      {"AttenuationTest", "materials/AttenuationTest/glTF-Binary/AttenuationTest.glb", "", true},
      // KHR_materials_iridescence: an opaque film and one over transmission + volume (lib/iridescence.glsl).
      {"IridescenceLamp", "materials/IridescenceLamp/glTF/IridescenceLamp.gltf", "", true},
      // At 256x256 the lamp's films are small; tests/data has six iridescent spheres, made by
      // tests/data/make_iridescence_test.py (dielectric and metal bases, films of 250, 450 and 700 nm).
      {"IridescenceTest", "tests/data/IridescenceTest.glb"},
      // KHR_materials_dispersion: ../shared has no model with it (its README), so tests/data has one, made by
      // tests/data/make_dispersion_test.py (three glass spheres, dispersion 0, 8, 20, before an unlit
      // colour-ramp backdrop).
      {"DispersionTest", "tests/data/DispersionTest.glb", "", true},
  };
  return references;
}

// One reference of `reference` (`kind` None or PbrNeutral): `folder` is tests/reference/materials,
// `sharedDirectory` ../shared. Checks that the .json was made from this model.
inline Result<ReferenceView> readMaterialReference(const std::filesystem::path& folder,
                                                   const std::filesystem::path& sharedDirectory,
                                                   const MaterialReference& reference, ReferenceKind kind) {
  const std::string stem = reference.model + projectReferenceSuffix(kind);
  const bool inRepository = reference.asset.starts_with("tests/");
  auto view = readReferenceJson(folder, stem, [&](const std::filesystem::path& relative) {
    if (inRepository) {  // the .json names it relative to the repository (folder is tests/reference/materials)
      return relative == std::filesystem::path(reference.asset) ? folder.parent_path().parent_path().parent_path() /
                                                                      reference.asset
                                                                : std::filesystem::path{};
    }
    return relative == std::filesystem::path("shared/assets") / reference.asset
               ? sharedDirectory / "assets" / reference.asset
               : std::filesystem::path{};
  });
  if (!view) return view.error();
  if (view->model.empty()) {
    return makeError("material fidelity: {}.json was not rendered from {}", (folder / stem).string(), reference.asset);
  }
  std::ifstream stream(folder / (stem + ".json"));
  const nlohmann::json json = nlohmann::json::parse(stream, nullptr, false);
  const nlohmann::json* variant = json.is_object() && json.contains("variant") ? &json["variant"] : nullptr;
  const std::string recorded = variant != nullptr && variant->is_object() && variant->contains("name") &&
                                       (*variant)["name"].is_string()
                                   ? (*variant)["name"].get<std::string>()
                                   : std::string{};
  if (recorded != reference.variant) {
    return makeError("material fidelity: {}.json was rendered with variant '{}', not '{}'", (folder / stem).string(),
                     recorded, reference.variant);
  }
  return view;
}

}  // namespace salamander::fidelity
