// The two tables of KHR_materials_sheen the layered material reads (lib/layered_material.glsl), computed on
// the CPU when a scene has a sheen material (no file is read):
//   r: the Sample Viewer's albedo-scaling table (its lut_sheen_E.png): E(cos, max(roughness, 0.25)),
//      clamped at 1, where E is the directional albedo of the sheen lobe (Charlie distribution, lambda-fit
//      visibility). Measured against that file (tests/unit/sheen_lut_test.cpp): its rows below roughness
//      0.25 repeat that row; the viewer scales the base below the sheen by 1 - max(colour) * r, so this does too;
//   g: the Sample Viewer's split-sum term of its Charlie IBL (its ibl_filtering LUT's third channel, with its
//      own sampling and Ashikhmin visibility, reproduced exactly with 512 Hammersley samples per texel).
// Texel (x, y) of a size x size table holds cos = (x + 0.5) / size and roughness = (y + 0.5) / size.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace salamander::upload {

inline constexpr std::uint32_t kSheenLutSize = 32;

// size * size entries, row by row (roughness rows, cos columns). `albedoScaling` false: the r channel is 0,
// which leaves the base below the sheen unscaled, as the Sample Viewer 1.1.0 renders it: it marks its
// lut_sheen_E texture "initialized" without ever uploading the file, so its shader samples zeros (measured:
// SheenChair against the viewer's render, 23.0 dB with the scaling, see tests/fidelity/material_references.h).
// The uploader passes false under the viewer's convention (UploadOptions::sampleViewerFiltering).
std::vector<glm::vec2> sheenLookupTable(std::uint32_t size = kSheenLutSize, bool albedoScaling = true);

// The directional albedo of the sheen lobe at one point, by quadrature (not clamped: the lambda fit's
// visibility lets it exceed 1 at grazing angles for roughness under about 0.2).
float sheenDirectionalAlbedo(float cosine, float roughness);

// The table's r channel at one point: the Sample Viewer's albedo-scaling value (see above).
float viewerSheenAlbedoScaling(float cosine, float roughness);

}  // namespace salamander::upload
