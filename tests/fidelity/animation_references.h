// The project's own Sample Viewer references of animated models (issue 14: node animation, skins, morph
// targets), in
// tests/reference/animation: per model and time one PNG without background (tone mapping none, gamma 2.2,
// black where no model is: the mask and the model's pixels in one image) and a trimmed copy of the .json
// render.sh wrote beside it (camera, clip planes, animation request, rendering parameters). Made with
//   ../shared/tools/khronos-reference/render.sh --batch JOBS --hdr ../shared/assets/hdri/venice_sunset_1k.hdr
//       --size 512x512   (AnimatedCube at 256x256: its texture compresses badly, and it fills the frame)
// where each job is {model, out, animation: "all", time: T, background: 0, tonemap: "none"} (BoxAnimated
// with margin 3, see ../shared/assets/animation/README.md; MorphStressTest at 1024x320 with eye 0,0.2,5.4, target
// 0,0.2,0 and yfov 15, because the automatic square framing leaves its textured row of bars so small that the
// texture's minification alone differs by 27 dB, against 46 dB framed this way). The automatic camera frames the rest pose, so the
// three times of a model share one camera. Header-only (see reference_set.h).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "fidelity/reference_set.h"

namespace salamander::fidelity {

struct AnimationReference {
  std::string model;  // the model's name
  std::string asset;  // relative to ../shared/assets
  double time = 0.0;  // seconds, --animation all
  std::string stem;   // tests/reference/animation/<stem>.png and .json
};

// Three times per model: the rest time 0, a time between keys, and one just before the end of the longest
// animation (its last keyframe itself wraps to 0, as the viewer's t % duration does).
inline const std::vector<AnimationReference>& animationReferences() {
  static const std::vector<AnimationReference> references = {
      {"AnimatedCube", "animation/AnimatedCube/glTF/AnimatedCube.gltf", 0.0, "AnimatedCube_t0_nobg"},
      {"AnimatedCube", "animation/AnimatedCube/glTF/AnimatedCube.gltf", 0.7, "AnimatedCube_t0p7_nobg"},
      {"AnimatedCube", "animation/AnimatedCube/glTF/AnimatedCube.gltf", 1.95, "AnimatedCube_t1p95_nobg"},
      {"BoxAnimated", "animation/BoxAnimated/glTF-Binary/BoxAnimated.glb", 0.0, "BoxAnimated_t0_nobg"},
      {"BoxAnimated", "animation/BoxAnimated/glTF-Binary/BoxAnimated.glb", 1.25, "BoxAnimated_t1p25_nobg"},
      {"BoxAnimated", "animation/BoxAnimated/glTF-Binary/BoxAnimated.glb", 3.6, "BoxAnimated_t3p6_nobg"},
      {"InterpolationTest", "animation/InterpolationTest/glTF-Binary/InterpolationTest.glb", 0.0,
       "InterpolationTest_t0_nobg"},
      {"InterpolationTest", "animation/InterpolationTest/glTF-Binary/InterpolationTest.glb", 0.9,
       "InterpolationTest_t0p9_nobg"},
      {"InterpolationTest", "animation/InterpolationTest/glTF-Binary/InterpolationTest.glb", 1.69,
       "InterpolationTest_t1p69_nobg"},
      {"AnimatedTriangle", "animation/AnimatedTriangle/glTF/AnimatedTriangle.gltf", 0.0, "AnimatedTriangle_t0_nobg"},
      {"AnimatedTriangle", "animation/AnimatedTriangle/glTF/AnimatedTriangle.gltf", 0.4, "AnimatedTriangle_t0p4_nobg"},
      {"AnimatedTriangle", "animation/AnimatedTriangle/glTF/AnimatedTriangle.gltf", 0.9, "AnimatedTriangle_t0p9_nobg"},
      // Skins and morph targets (the skinning pass); MorphPrimitivesTest has static weights only.
      {"CesiumMan", "animation/CesiumMan/glTF-Binary/CesiumMan.glb", 0.0,
       "CesiumMan_t0_nobg"},
      {"CesiumMan", "animation/CesiumMan/glTF-Binary/CesiumMan.glb", 0.9,
       "CesiumMan_t0p9_nobg"},
      {"CesiumMan", "animation/CesiumMan/glTF-Binary/CesiumMan.glb", 1.9,
       "CesiumMan_t1p9_nobg"},
      {"RiggedSimple", "animation/RiggedSimple/glTF-Binary/RiggedSimple.glb", 0.0,
       "RiggedSimple_t0_nobg"},
      {"RiggedSimple", "animation/RiggedSimple/glTF-Binary/RiggedSimple.glb", 1.0,
       "RiggedSimple_t1_nobg"},
      {"RiggedSimple", "animation/RiggedSimple/glTF-Binary/RiggedSimple.glb", 2.0,
       "RiggedSimple_t2_nobg"},
      {"SimpleSkin", "animation/SimpleSkin/glTF/SimpleSkin.gltf", 0.0,
       "SimpleSkin_t0_nobg"},
      {"SimpleSkin", "animation/SimpleSkin/glTF/SimpleSkin.gltf", 2.5,
       "SimpleSkin_t2p5_nobg"},
      {"SimpleSkin", "animation/SimpleSkin/glTF/SimpleSkin.gltf", 5.4,
       "SimpleSkin_t5p4_nobg"},
      {"RecursiveSkeletons", "animation/RecursiveSkeletons/glTF-Binary/RecursiveSkeletons.glb", 0.0,
       "RecursiveSkeletons_t0_nobg"},
      {"RecursiveSkeletons", "animation/RecursiveSkeletons/glTF-Binary/RecursiveSkeletons.glb", 1.0,
       "RecursiveSkeletons_t1_nobg"},
      {"RecursiveSkeletons", "animation/RecursiveSkeletons/glTF-Binary/RecursiveSkeletons.glb", 1.9,
       "RecursiveSkeletons_t1p9_nobg"},
      {"SimpleMorph", "animation/SimpleMorph/glTF/SimpleMorph.gltf", 0.0,
       "SimpleMorph_t0_nobg"},
      {"SimpleMorph", "animation/SimpleMorph/glTF/SimpleMorph.gltf", 1.5,
       "SimpleMorph_t1p5_nobg"},
      {"SimpleMorph", "animation/SimpleMorph/glTF/SimpleMorph.gltf", 3.9,
       "SimpleMorph_t3p9_nobg"},
      {"AnimatedMorphCube", "animation/AnimatedMorphCube/glTF-Binary/AnimatedMorphCube.glb", 0.0,
       "AnimatedMorphCube_t0_nobg"},
      {"AnimatedMorphCube", "animation/AnimatedMorphCube/glTF-Binary/AnimatedMorphCube.glb", 1.3,
       "AnimatedMorphCube_t1p3_nobg"},
      {"AnimatedMorphCube", "animation/AnimatedMorphCube/glTF-Binary/AnimatedMorphCube.glb", 4.1,
       "AnimatedMorphCube_t4p1_nobg"},
      {"MorphStressTest", "animation/MorphStressTest/glTF-Binary/MorphStressTest.glb", 0.0,
       "MorphStressTest_t0_nobg"},
      {"MorphStressTest", "animation/MorphStressTest/glTF-Binary/MorphStressTest.glb", 0.9,
       "MorphStressTest_t0p9_nobg"},
      {"MorphStressTest", "animation/MorphStressTest/glTF-Binary/MorphStressTest.glb", 9.3,
       "MorphStressTest_t9p3_nobg"},
      {"MorphPrimitivesTest", "animation/MorphPrimitivesTest/glTF-Binary/MorphPrimitivesTest.glb", 0.0,
       "MorphPrimitivesTest_t0_nobg"},
  };
  return references;
}

// The view of one reference: `folder` is tests/reference/animation, `sharedDirectory` ../shared. Checks that
// the .json was made for this model and time.
inline Result<ReferenceView> readAnimationReference(const std::filesystem::path& folder,
                                                    const std::filesystem::path& sharedDirectory,
                                                    const AnimationReference& reference) {
  const std::filesystem::path jsonPath = folder / (reference.stem + ".json");
  std::ifstream stream(jsonPath);
  if (!stream) return makeError("animation fidelity: cannot open {}", jsonPath.string());
  try {
    const nlohmann::json json = nlohmann::json::parse(stream);
    const std::string model = json.at("args").at("model").get<std::string>();
    if (model != "shared/assets/" + reference.asset) {
      return makeError("animation fidelity: {} was rendered from {}, not {}", jsonPath.string(), model, reference.asset);
    }
    const double time = json.at("animation").at("time").get<double>();
    if (std::abs(time - reference.time) > 1e-9 || json.at("animation").at("requested").get<std::string>() != "all") {
      return makeError("animation fidelity: {} is not --animation all at {} s", jsonPath.string(), reference.time);
    }
    ReferenceView view;
    view.image = folder / (reference.stem + ".png");
    view.model = sharedDirectory / "assets" / reference.asset;
    readViewerCamera(json, view);
    view.background = false;
    return view;
  } catch (const nlohmann::json::exception& error) {
    return makeError("animation fidelity: {}: {}", jsonPath.string(), error.what());
  }
}

}  // namespace salamander::fidelity
