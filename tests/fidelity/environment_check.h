// Compares Salamander's baked IBL maps with the Sample Viewer's own filtered maps, face by face. The
// reference renderer reads its maps back after filtering and stores each face's channel means in the .json
// of the first image of a batch ("iblCheck"); the face means are independent of how texels are ordered
// within a face, so only the faces need matching:
//   the viewer looks its cube up with u_EnvRotation * r, rotateY(90 degrees) at the default rotation, i.e.
//   at (r.z, r.y, -r.x); its face +X therefore holds world +Z, -X world -Z, +Z world -X, -Z world +X
//   (+Y and -Y stay). Salamander's cubes are stored in world orientation for that same rotation.
// Header-only (see reference_set.h).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "passes/ibl_bake/readback.h"

namespace salamander::fidelity {

// Salamander's face (Vulkan order +X,-X,+Y,-Y,+Z,-Z) holding what the viewer's face `viewerFace` holds.
inline constexpr std::array<std::uint32_t, 6> kSalamanderFaceOfViewerFace = {4, 5, 2, 3, 1, 0};

struct FaceMeans {
  // means[face] in the *viewer's* face order.
  std::array<glm::dvec3, 6> means{};
};

struct ReferenceFilteredMaps {
  FaceMeans lambertian;
  std::vector<FaceMeans> ggx;  // per mip
};

// Reads "iblCheck" of a reference .json ("lambertian mip0 face3 (256x256)", "ggx mip2 face0 (64x64)", ...).
// nullopt when that image reused the maps of an earlier job (no check stored).
inline std::optional<ReferenceFilteredMaps> readReferenceFilteredMaps(const std::filesystem::path& json) {
  std::ifstream stream(json);
  if (!stream) return std::nullopt;
  const nlohmann::json document = nlohmann::json::parse(stream, nullptr, false);
  if (document.is_discarded() || !document.contains("iblCheck") || document["iblCheck"].is_null()) return std::nullopt;
  ReferenceFilteredMaps maps;
  for (const nlohmann::json& check : document["iblCheck"]["checks"]) {
    if (!check.contains("mean")) continue;
    const std::string name = check["name"].get<std::string>();
    char kind[32] = {};
    unsigned mip = 0;
    unsigned face = 0;
    if (std::sscanf(name.c_str(), "%31s mip%u face%u", kind, &mip, &face) != 3 || face > 5) continue;
    const glm::dvec3 mean{check["mean"][0].get<double>(), check["mean"][1].get<double>(),
                          check["mean"][2].get<double>()};
    if (std::string(kind) == "lambertian" && mip == 0) {
      maps.lambertian.means[face] = mean;
    } else if (std::string(kind) == "ggx") {
      if (maps.ggx.size() <= mip) maps.ggx.resize(mip + 1);
      maps.ggx[mip].means[face] = mean;
    }
  }
  return maps;
}

// Channel means of every face of one mip of one of our cubes, reordered into the viewer's face order.
inline FaceMeans salamanderFaceMeans(const passes::ImageReadback& cube) {
  FaceMeans result;
  for (std::uint32_t viewerFace = 0; viewerFace < 6; ++viewerFace) {
    const std::uint32_t face = kSalamanderFaceOfViewerFace[viewerFace];
    glm::dvec3 sum{0.0};
    for (std::uint32_t y = 0; y < cube.height; ++y) {
      for (std::uint32_t x = 0; x < cube.width; ++x) {
        for (std::uint32_t channel = 0; channel < 3; ++channel) sum[channel] += cube.at(face, x, y, channel);
      }
    }
    result.means[viewerFace] = sum / static_cast<double>(cube.width * cube.height);
  }
  return result;
}

// The largest |ours - reference| / reference over faces and channels.
inline double largestRelativeDifference(const FaceMeans& ours, const FaceMeans& reference) {
  double largest = 0.0;
  for (std::size_t face = 0; face < 6; ++face) {
    for (int channel = 0; channel < 3; ++channel) {
      const double expected = reference.means[face][channel];
      if (expected <= 0.0) continue;
      largest = std::max(largest, std::abs(ours.means[face][channel] - expected) / expected);
    }
  }
  return largest;
}

}  // namespace salamander::fidelity
