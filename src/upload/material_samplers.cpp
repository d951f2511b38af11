#include "upload/material_samplers.h"

namespace salamander::upload {
namespace {

VkFilter toVulkan(scene::Filter filter) { return filter == scene::Filter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR; }

VkSamplerAddressMode toVulkan(scene::Wrap wrap) {
  switch (wrap) {
    case scene::Wrap::ClampToEdge: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case scene::Wrap::MirroredRepeat: return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    case scene::Wrap::Repeat: break;
  }
  return VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

// The Vulkan specification's emulation of GL's non-mipmapped minification filters (see the header).
constexpr float kLevelZeroOnlyMaxLod = 0.25f;
// SwiftShader's maxSamplerAnisotropy, which the viewer asks for (its "16xAF").
constexpr float kSampleViewerAnisotropy = 16.0f;

}  // namespace

MaterialSampler materialSampler(const scene::Sampler& sampler, FilteringConvention convention) {
  MaterialSampler mapped{.description = {
      .magFilter = toVulkan(sampler.magFilter),
      .minFilter = toVulkan(sampler.minFilter),
      .mipmapMode = sampler.useMipmaps && sampler.mipmapFilter == scene::Filter::Linear ? VK_SAMPLER_MIPMAP_MODE_LINEAR
                                                                                         : VK_SAMPLER_MIPMAP_MODE_NEAREST,
      .addressU = toVulkan(sampler.wrapS),
      .addressV = toVulkan(sampler.wrapT),
      .maxLod = sampler.useMipmaps ? VK_LOD_CLAMP_NONE : kLevelZeroOnlyMaxLod,
  }};
  if (convention == FilteringConvention::Gltf) {
    mapped.description.anisotropy = sampler.useMipmaps && sampler.minFilter == scene::Filter::Linear;
    return mapped;
  }
  // Where the viewer asks for anisotropy, SwiftShader filters bilinearly in every level; the shader takes
  // its anisotropic taps.
  if (sampler.magFilter != scene::Filter::Nearest && sampler.useMipmaps && sampler.mipmapFilter == scene::Filter::Linear) {
    mapped.description.magFilter = VK_FILTER_LINEAR;
    mapped.description.minFilter = VK_FILTER_LINEAR;
    mapped.shaderAnisotropy = kSampleViewerAnisotropy;
  }
  return mapped;
}

}  // namespace salamander::upload
