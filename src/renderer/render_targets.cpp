#include "renderer/render_targets.h"

#include "shared/frame_types.h"

namespace salamander::renderer {

Result<RenderTargets> RenderTargets::create(gpu::GpuContext& context, VkExtent2D extent, std::uint32_t shadowResolution,
                                            bool visibilityBuffer, bool ambientOcclusionStorage) {
  RenderTargets targets;
  targets.extent_ = extent;
  const VkImageUsageFlags color = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
  const VkImageUsageFlags gbuffer = color | (visibilityBuffer ? VkImageUsageFlags(VK_IMAGE_USAGE_STORAGE_BIT) : 0u);
  struct Description {
    gpu::Image* image;
    VkFormat format;
    VkImageUsageFlags usage;
    const char* name;
    VkFormat storageViewFormat = VK_FORMAT_UNDEFINED;
  };
  std::vector<Description> descriptions = {
      {&targets.depth_, VK_FORMAT_D32_SFLOAT, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
       "depth"},
      {&targets.albedo_, VK_FORMAT_R8G8B8A8_SRGB, gbuffer, "gbuffer albedo",
       visibilityBuffer ? VK_FORMAT_R8G8B8A8_UNORM : VK_FORMAT_UNDEFINED},
      {&targets.normal_, VK_FORMAT_R8G8B8A8_UNORM, gbuffer, "gbuffer normal"},
      {&targets.parameters_, VK_FORMAT_R8G8_UNORM, gbuffer, "gbuffer roughness-metallic"},
      {&targets.emissive_, VK_FORMAT_B10G11R11_UFLOAT_PACK32, gbuffer, "gbuffer emissive"},
      {&targets.hdr_, VK_FORMAT_R16G16B16A16_SFLOAT, color | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
       "hdr"},
  };
  descriptions.push_back({&targets.ambientOcclusion_, VK_FORMAT_R8_UNORM,
                          VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                              (ambientOcclusionStorage ? VkImageUsageFlags(VK_IMAGE_USAGE_STORAGE_BIT) : 0u),
                          "ambient occlusion"});
  if (visibilityBuffer) {
    descriptions.push_back({&targets.visibility_, VK_FORMAT_R32_UINT, color, "visibility"});
  }
  for (const Description& description : descriptions) {
    auto image = gpu::Image::create(context, {.format = description.format,
                                              .extent = extent,
                                              .usage = description.usage,
                                              .category = gpu::MemoryCategory::RenderTargets,
                                              .name = description.name,
                                              .storageViewFormat = description.storageViewFormat});
    if (!image) return image.error();
    *description.image = std::move(image).value();
  }
  auto shadow = gpu::Image::create(context, {.format = VK_FORMAT_D32_SFLOAT,
                                             .extent = {shadowResolution, shadowResolution},
                                             .layers = shared::kCascadeCount,
                                             .usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                                             .category = gpu::MemoryCategory::RenderTargets,
                                             .name = "shadow cascades"});
  if (!shadow) return shadow.error();
  targets.shadowMap_ = std::move(shadow).value();
  for (std::uint32_t cascade = 0; cascade < shared::kCascadeCount; ++cascade) {
    targets.cascadeViews_.push_back(targets.shadowMap_.createView(VK_IMAGE_VIEW_TYPE_2D, 0, 1, cascade, 1,
                                                                  "shadow cascade " + std::to_string(cascade)));
  }
  targets.lastStates_.assign(targets.targetList().size(), frame::AccessState{});
  return targets;
}

std::vector<RenderTargets::Target> RenderTargets::targetList() const {
  using passes::FrameTargets;
  return {{&depth_, &FrameTargets::depth},           {&albedo_, &FrameTargets::albedo},
          {&normal_, &FrameTargets::normal},         {&parameters_, &FrameTargets::parameters},
          {&emissive_, &FrameTargets::emissive},     {&hdr_, &FrameTargets::hdr},
          {&shadowMap_, &FrameTargets::shadowMap},   {&visibility_, &FrameTargets::visibility},
          {&ambientOcclusion_, &FrameTargets::ambientOcclusion}};
}

void RenderTargets::importInto(frame::RenderGraph& graph, passes::FrameTargets& targets, bool keepShadowMap) const {
  targets.extent = extent_;
  const auto list = targetList();
  for (std::size_t index = 0; index < list.size(); ++index) {
    const gpu::Image& image = *list[index].image;
    passes::TargetImage& target = targets.*(list[index].member);
    if (!image) {  // the visibility target without the visibility path
      target = {};
      continue;
    }
    frame::AccessState initial = lastStates_[index];
    // Fully rewritten every frame, except the shadow map's cached cascades and the ambient occlusion target,
    // which the lighting samples also on frames no pass writes it (it then holds 1s: Renderer::buildFrame).
    const bool kept = (keepShadowMap && list[index].image == &shadowMap_) || list[index].image == &ambientOcclusion_;
    if (!kept) initial.layout = VK_IMAGE_LAYOUT_UNDEFINED;
    target.handle = graph.importImage({.name = image.name(), .image = image.handle(), .range = image.fullRange(),
                                       .initial = initial});
    target.image = image.handle();
    target.view = image.view();
    target.storageView = image.storageView();
    target.format = image.format();
  }
  targets.shadowCascadeViews.clear();
  for (const gpu::UniqueImageView& view : cascadeViews_) targets.shadowCascadeViews.push_back(view.get());
  targets.shadowExtent = shadowMap_.extent();
}

void RenderTargets::rememberStates(const frame::RenderGraph& graph, const passes::FrameTargets& targets) {
  const auto list = targetList();
  for (std::size_t index = 0; index < list.size(); ++index) {
    if (!*list[index].image) continue;
    lastStates_[index] = graph.finalState((targets.*(list[index].member)).handle);
  }
}

VkDeviceSize RenderTargets::bytes() const {
  VkDeviceSize total = 0;
  for (const Target& target : targetList()) {
    if (*target.image) total += target.image->sizeInMemory();
  }
  return total;
}

}  // namespace salamander::renderer
