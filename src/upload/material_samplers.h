// glTF samplers -> Vulkan samplers for material textures: the filtering contract.
//
// glTF 2.0 takes its filters from OpenGL / WebGL. Their definitions (OpenGL ES 3.0 section 3.8.10, which
// WebGL 2 follows), per pixel, with (s, t) = (u * width, v * height) in texels of level 0:
//   rho = max(|(ds/dx, dt/dx)|, |(ds/dy, dt/dy)|) (texels per pixel), lambda = log2(rho);
//   lambda <= 0: magnified, magFilter at level 0 (NEAREST: the texel containing (s, t); LINEAR: bilinear);
//   lambda > 0: minified, minFilter:
//     NEAREST, LINEAR                  level 0 only, nearest texel / bilinear;
//     NEAREST_MIPMAP_NEAREST etc.      the level nearest lambda (ceil(lambda + 1/2) - 1, within the chain),
//                                      nearest texel (NEAREST_...) or bilinear (LINEAR_...) within it;
//     NEAREST_MIPMAP_LINEAR etc.       levels floor(lambda) and floor(lambda) + 1, each filtered likewise,
//                                      mixed by frac(lambda).
// glTF leaves a missing filter to the viewer: magFilter LINEAR and minFilter LINEAR_MIPMAP_LINEAR here, as
// the Khronos Sample Viewer does; a texture without a sampler gets both, wrapping REPEAT.
//
// The Vulkan equivalents. Vulkan picks magFilter or minFilter by the same test (lambda <= 0 or > 0), but on
// lambda after clamping it to [minLod, maxLod], so a non-mipmapped minFilter cannot be maxLod 0 (every pixel
// would be magnified); it is the Vulkan specification's emulation instead:
//   magFilter X                   -> magFilter X
//   minFilter X (NEAREST, LINEAR) -> minFilter X, mipmapMode NEAREST, minLod 0, maxLod 0.25 (lambda stays
//                                    positive when minified, and level 0.25 rounds to level 0)
//   minFilter X_MIPMAP_Y          -> minFilter X, mipmapMode Y, minLod 0, maxLod none (the whole chain)
// Salamander's own convention (the default) honours exactly that, plus anisotropic filtering (8x, on
// devices that have it, never on lavapipe: gpu::createSampler) on mipmapped samplers that minify linearly.
//
// The Sample Viewer's convention (UploadOptions::sampleViewerFiltering, on with --sample-viewer), what
// @khronosgroup/gltf-viewer 1.1.0 does in WebGL 2 on ANGLE and SwiftShader (the reference renders):
//   - its setSampler() sets GL's filters from the file as above, and TEXTURE_MAX_ANISOTROPY to the
//     device's maximum (16 on SwiftShader) exactly when magFilter is not NEAREST and minFilter is
//     NEAREST_MIPMAP_LINEAR or LINEAR_MIPMAP_LINEAR (missing filters counting as LINEAR / LINEAR_MIPMAP_LINEAR);
//   - SwiftShader's anisotropic filter reads every level bilinearly, magnified or minified, whatever the
//     filters say (NEAREST_MIPMAP_LINEAR renders as LINEAR_MIPMAP_LINEAR), and takes round(a) equally
//     weighted trilinear taps along the footprint's major axis at lambda = log2(major / a), where
//     a = min(major^2 / area, 16): sharper than isotropic filtering wherever the footprint is elongated
//     (surfaces at an angle, textures stretched by their uvs);
//   - it calls generateMipmap only for the *_MIPMAP_* filters (the chain is made on the device: a 2x2 box
//     in linear light for sRGB textures, as scene/mip_chain.h makes ours), and samples level 0 otherwise.
// So in this convention those samplers are LINEAR / LINEAR_MIPMAP_LINEAR without hardware anisotropy, and
// the material shader takes the viewer's taps itself (lib/material.glsl, sampleViewerAnisotropic()): the
// same on every device, lavapipe included, whose own anisotropic filtering is off (gpu::createSampler)
// and differs from SwiftShader's anyway. The other samplers are as in Salamander's convention, without
// anisotropy, as the viewer leaves them.
#pragma once

#include "gpu/upload.h"
#include "scene/cpu_scene.h"

namespace salamander::upload {

enum class FilteringConvention { Gltf, SampleViewer };

struct MaterialSampler {
  gpu::SamplerDescription description;  // everything but the name
  // > 0: the material shader emulates the viewer's anisotropic filter with at most this many taps
  // (shared::TextureTransform::row1.w of every slot sampled through this sampler); 0: the sampler as it is.
  float shaderAnisotropy = 0.0f;
};

MaterialSampler materialSampler(const scene::Sampler& sampler, FilteringConvention convention);

}  // namespace salamander::upload
