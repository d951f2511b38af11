// The Khronos glTF Sample Viewer reference renders of ../shared/reference/sample-viewer (made by
// ../shared/tools/khronos-reference/render.sh): per model NAME three PNGs, each with a .json beside it that
// names the model file and holds the exact camera (eye, target, up, yfov, near, far).
//   NAME_venice_none.png              tone mapping none (linear clamped at 1), gamma 2.2, background drawn
//   NAME_venice_none_nobg.png         the same without background (black): non-black = the model's pixels
//   NAME_venice_khr_pbr_neutral.png   Khronos PBR Neutral, gamma 2.2, background drawn
// Header-only so that the gpu_tests target picks it up without a build change.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/result.h"
#include "renderer/camera.h"

namespace salamander::fidelity {

// Every model the reference set holds (its README's list). The suite checks that the folder has no other.
inline const std::vector<std::string>& referenceModelNames() {
  static const std::vector<std::string> names = {
      "DamagedHelmet",  "MetalRoughSpheresNoTextures", "NormalTangentMirrorTest",  "NormalTangentTest",
      "AlphaBlendModeTest", "TextureCoordinateTest",   "OrientationTest",          "Box",
      "BoxTextured",    "BoxTexturedNonPowerOfTwo",    "EmissiveStrengthTest",     "TextureLinearInterpolationTest",
      "SimpleMeshes"};
  return names;
}

enum class ReferenceKind { None, NoBackground, PbrNeutral };

inline const char* referenceSuffix(ReferenceKind kind) {
  switch (kind) {
    case ReferenceKind::None: return "_venice_none";
    case ReferenceKind::NoBackground: return "_venice_none_nobg";
    case ReferenceKind::PbrNeutral: return "_venice_khr_pbr_neutral";
  }
  return "";
}

// One reference image and the conditions it was rendered under.
struct ReferenceView {
  std::filesystem::path image;
  std::filesystem::path model;        // absolute
  renderer::CameraState camera;       // the viewer's exact camera, clip planes included
  float environmentRotationDegrees = 90.0f;
  float exposure = 1.0f;
  bool background = true;
};

inline glm::vec3 jsonVector(const nlohmann::json& value) {
  return {value.at(0).get<float>(), value.at(1).get<float>(), value.at(2).get<float>()};
}

// The camera, environment rotation and exposure render.sh recorded in a reference's .json (its "camera" and
// "renderingParameters"), into `view`. Throws nlohmann::json::exception when a field is missing.
inline void readViewerCamera(const nlohmann::json& json, ReferenceView& view) {
  const nlohmann::json& camera = json.at("camera");
  view.camera.eye = jsonVector(camera.at("eye"));
  view.camera.target = jsonVector(camera.at("target"));
  view.camera.up = jsonVector(camera.at("up"));
  view.camera.yfov = glm::radians(camera.at("yfovDeg").get<float>());
  view.camera.znear = camera.at("znear").get<float>();
  view.camera.zfar = camera.at("zfar").get<float>();
  const nlohmann::json& parameters = json.at("renderingParameters");
  view.environmentRotationDegrees = parameters.at("environmentRotation").get<float>();
  view.exposure = parameters.at("exposure").get<float>();
}

// One reference's .json (beside its .png): the camera and conditions; `modelPath` turns the file's model
// argument (as render.sh was given it) into an absolute path.
template <typename ModelPath>
Result<ReferenceView> readReferenceJson(const std::filesystem::path& folder, const std::string& stem,
                                        const ModelPath& modelPath) {
  const std::filesystem::path jsonPath = folder / (stem + ".json");
  std::ifstream stream(jsonPath);
  if (!stream) return makeError("fidelity: cannot open {}", jsonPath.string());
  try {
    const nlohmann::json json = nlohmann::json::parse(stream);
    ReferenceView view;
    view.image = folder / (stem + ".png");
    view.model = modelPath(std::filesystem::path(json.at("args").at("model").get<std::string>()));
    readViewerCamera(json, view);
    const nlohmann::json& parameters = json.at("renderingParameters");
    const nlohmann::json& background = parameters.at("renderEnvironmentMap");  // true/false or 1/0
    view.background = background.is_boolean() ? background.get<bool>() : background.get<double>() != 0.0;
    return view;
  } catch (const nlohmann::json::exception& error) {
    return makeError("fidelity: {}: {}", jsonPath.string(), error.what());
  }
}

// `sharedDirectory` is ../shared; the .json names files relative to its parent ("shared/assets/...").
inline Result<ReferenceView> readReferenceView(const std::filesystem::path& sharedDirectory, const std::string& model,
                                               ReferenceKind kind) {
  return readReferenceJson(sharedDirectory / "reference" / "sample-viewer", model + referenceSuffix(kind),
                           [&](const std::filesystem::path& relative) {
                             // Drop the leading "shared" component: the path is relative to the folder that
                             // holds ../shared.
                             std::filesystem::path inShared;
                             bool first = true;
                             for (const auto& part : relative) {
                               if (first && part == "shared") {
                                 first = false;
                                 continue;
                               }
                               first = false;
                               inShared /= part;
                             }
                             return sharedDirectory / inShared;
                           });
}

// Models made for this project, stored with their references in the source tree
// (tests/fidelity/texture_filters: the model's generator make_models.py says how the references were made):
// per model NAME, NAME_venice_none_nobg.png and NAME_venice_khr_pbr_neutral_nobg.png, tone mapping none and
// Khronos PBR Neutral with the background off (small files; the first is also the mask of the model's
// pixels), each .json naming the model relative to the source tree.
inline const std::vector<std::string>& projectModelNames() {
  static const std::vector<std::string> names = {"TextureFilterSymbols"};
  return names;
}

inline const char* projectReferenceSuffix(ReferenceKind kind) {
  return kind == ReferenceKind::PbrNeutral ? "_venice_khr_pbr_neutral_nobg" : "_venice_none_nobg";
}

inline Result<ReferenceView> readProjectReferenceView(const std::filesystem::path& sourceDirectory,
                                                      const std::string& model, ReferenceKind kind) {
  return readReferenceJson(sourceDirectory / "tests" / "fidelity" / "texture_filters" / "references",
                           model + projectReferenceSuffix(kind),
                           [&](const std::filesystem::path& relative) { return sourceDirectory / relative; });
}

// The --camera text that reproduces `camera` with the salamander command line.
inline std::string cameraArgument(const renderer::CameraState& camera) {
  auto vector = [](glm::vec3 value) { return fmt::format("{:.9g},{:.9g},{:.9g}", value.x, value.y, value.z); };
  return fmt::format("eye={};target={};fov={:.9g};near={:.9g};far={:.9g}", vector(camera.eye), vector(camera.target),
                     glm::degrees(camera.yfov), camera.znear, camera.zfar);
}

}  // namespace salamander::fidelity
