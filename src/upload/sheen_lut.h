// The two tables of KHR_materials_sheen the layered material reads (lib/layered_material.glsl), computed on
// the CPU when a scene has a sheen material (no file is read): r scales the base below the sheen by
// 1 - max(colour) * r, g is the split-sum term of the sheen's IBL (sheen = Charlie-prefiltered light *
// colour * g). Two conventions:
//   Physical (the default): r = g = E(cos, roughness), the directional albedo of the sheen lobe (Charlie
//      distribution, lambda-fit visibility), clamped at 1: the IBL sheen then reflects exactly what the
//      scaling takes from the base, and a white furnace stays white (tests/gpu/furnace_test.cpp);
//   SampleViewer (--sample-viewer): as the Khronos Sample Viewer 1.1.0 renders: r = 0 (it marks its
//      lut_sheen_E texture initialized without ever uploading the file, so its shader samples zeros:
//      measured, SheenChair 23.0 dB against its render with the scaling, 42.9 dB without), g = its own
//      Charlie LUT term (its ibl_filtering LUT's third channel: Charlie-sampled half vectors, Ashikhmin
//      visibility, reproduced with 512 Hammersley samples per texel).
// Texel (x, y) of a size x size table holds cos = (x + 0.5) / size and roughness = (y + 0.5) / size.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace salamander::upload {

inline constexpr std::uint32_t kSheenLutSize = 32;

enum class SheenConvention : std::uint8_t { Physical, SampleViewer };

// size * size entries, row by row (roughness rows, cos columns). The uploader picks SampleViewer under the
// viewer's convention (UploadOptions::sampleViewerFiltering).
std::vector<glm::vec2> sheenLookupTable(std::uint32_t size = kSheenLutSize,
                                        SheenConvention convention = SheenConvention::Physical);

// The directional albedo of the sheen lobe at one point, by quadrature (not clamped: the lambda fit's
// visibility lets it exceed 1 at grazing angles for roughness under about 0.2).
float sheenDirectionalAlbedo(float cosine, float roughness);

// What the Sample Viewer's lut_sheen_E.png holds (which it never samples, see above): E(cos, max(roughness,
// 0.25)), clamped at 1 (measured against the file, tests/unit/sheen_lut_test.cpp).
float viewerSheenAlbedoScaling(float cosine, float roughness);

}  // namespace salamander::upload
