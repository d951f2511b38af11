#include "gpu/resources.h"

#include "core/check.h"

namespace salamander::gpu {

bool isDepthFormat(VkFormat format) {
  return format == VK_FORMAT_D32_SFLOAT || format == VK_FORMAT_D16_UNORM || format == VK_FORMAT_D24_UNORM_S8_UINT ||
         format == VK_FORMAT_D32_SFLOAT_S8_UINT;
}

Result<Buffer> Buffer::create(GpuContext& context, const BufferDescription& description) {
  SALAMANDER_CHECK(description.size > 0, "buffers must not be empty");
  VkBufferUsageFlags usage = description.usage;
  if ((usage & VK_BUFFER_USAGE_STORAGE_BUFFER_BIT) && context.profile().bufferDeviceAddress) {
    usage |= VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT;
  }
  VkBufferCreateInfo info{
      .sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
      .size = description.size,
      .usage = usage,
      .sharingMode = VK_SHARING_MODE_EXCLUSIVE,
  };
  Buffer buffer;
  buffer.context_ = &context;
  buffer.size_ = description.size;
  VK_CHECK(vkCreateBuffer(context.device(), &info, nullptr, &buffer.buffer_));
  context.setName(buffer.buffer_, VK_OBJECT_TYPE_BUFFER, description.name);

  VkMemoryDedicatedRequirements dedicated{.sType = VK_STRUCTURE_TYPE_MEMORY_DEDICATED_REQUIREMENTS};
  VkMemoryRequirements2 requirements{.sType = VK_STRUCTURE_TYPE_MEMORY_REQUIREMENTS_2, .pNext = &dedicated};
  VkBufferMemoryRequirementsInfo2 requirementsInfo{
      .sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_REQUIREMENTS_INFO_2, .buffer = buffer.buffer_};
  vkGetBufferMemoryRequirements2(context.device(), &requirementsInfo, &requirements);
  auto allocation = context.allocator().allocate({
      .requirements = requirements.memoryRequirements,
      .prefersDedicated = dedicated.prefersDedicatedAllocation || dedicated.requiresDedicatedAllocation,
      .usage = description.memory,
      .category = description.category,
      .kind = ResourceKind::Buffer,
      .dedicatedBuffer = buffer.buffer_,
  });
  if (!allocation) return makeError("buffer '{}' ({} bytes): {}", description.name, description.size, allocation.error().message);
  buffer.allocation_ = *allocation;
  VK_CHECK(vkBindBufferMemory(context.device(), buffer.buffer_, buffer.allocation_.memory, buffer.allocation_.offset));
  if (usage & VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT) {
    VkBufferDeviceAddressInfo addressInfo{.sType = VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO, .buffer = buffer.buffer_};
    buffer.address_ = vkGetBufferDeviceAddress(context.device(), &addressInfo);
  }
  return buffer;
}

Buffer& Buffer::operator=(Buffer&& other) noexcept {
  if (this != &other) {
    reset();
    context_ = std::exchange(other.context_, nullptr);
    buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
    allocation_ = std::exchange(other.allocation_, Allocation{});
    size_ = std::exchange(other.size_, 0);
    address_ = std::exchange(other.address_, 0);
  }
  return *this;
}

void Buffer::reset() {
  if (buffer_ == VK_NULL_HANDLE) {
    if (allocation_.valid()) context_->allocator().free(std::exchange(allocation_, Allocation{}));
    return;
  }
  GpuContext* context = context_;
  VkBuffer buffer = std::exchange(buffer_, VK_NULL_HANDLE);
  Allocation allocation = std::exchange(allocation_, Allocation{});
  context->deferDestruction([context, buffer, allocation] {
    vkDestroyBuffer(context->device(), buffer, nullptr);
    context->allocator().free(allocation);
  });
}

void Buffer::flush(VkDeviceSize offset, VkDeviceSize size) const {
  if (allocation_.coherent || !allocation_.mapped) return;
  VkMappedMemoryRange range{
      .sType = VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE,
      .memory = allocation_.memory,
      .offset = allocation_.offset + offset,
      .size = size == VK_WHOLE_SIZE ? size_ - offset : size,
  };
  VK_CHECK(vkFlushMappedMemoryRanges(context_->device(), 1, &range));
}

void Buffer::invalidate() const {
  if (allocation_.coherent || !allocation_.mapped) return;
  VkMappedMemoryRange range{
      .sType = VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE,
      .memory = allocation_.memory,
      .offset = allocation_.offset,
      .size = size_,
  };
  VK_CHECK(vkInvalidateMappedMemoryRanges(context_->device(), 1, &range));
}

VkImageAspectFlags Image::aspect() const {
  return isDepthFormat(description_.format) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
}

VkImageSubresourceRange Image::fullRange() const {
  return {.aspectMask = aspect(), .baseMipLevel = 0, .levelCount = description_.mipLevels, .baseArrayLayer = 0,
          .layerCount = description_.layers};
}

Result<Image> Image::create(GpuContext& context, const ImageDescription& description) {
  SALAMANDER_CHECK(description.extent.width > 0 && description.extent.height > 0, "images must not be empty");
  SALAMANDER_CHECK(!description.cube || description.layers == 6, "cube images have 6 layers");
  VkImageCreateInfo info{
      .sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO,
      .flags = description.cube ? VkImageCreateFlags(VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT) : 0u,
      .imageType = VK_IMAGE_TYPE_2D,
      .format = description.format,
      .extent = {description.extent.width, description.extent.height, 1},
      .mipLevels = description.mipLevels,
      .arrayLayers = description.layers,
      .samples = VK_SAMPLE_COUNT_1_BIT,
      .tiling = VK_IMAGE_TILING_OPTIMAL,
      .usage = description.usage,
      .sharingMode = VK_SHARING_MODE_EXCLUSIVE,
      .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED,
  };
  const bool separateStorageView = description.storageViewFormat != VK_FORMAT_UNDEFINED;
  const VkFormat viewFormats[2] = {description.format, description.storageViewFormat};
  const VkImageFormatListCreateInfo formatList{.sType = VK_STRUCTURE_TYPE_IMAGE_FORMAT_LIST_CREATE_INFO,
                                               .viewFormatCount = 2,
                                               .pViewFormats = viewFormats};
  if (separateStorageView) {
    SALAMANDER_CHECK((description.usage & VK_IMAGE_USAGE_STORAGE_BIT) != 0, "a storage view needs storage usage");
    info.flags |= VK_IMAGE_CREATE_MUTABLE_FORMAT_BIT | VK_IMAGE_CREATE_EXTENDED_USAGE_BIT;
    info.pNext = &formatList;  // lets drivers keep compression for exactly these two formats
  }
  Image image;
  image.context_ = &context;
  image.description_ = description;
  VK_CHECK(vkCreateImage(context.device(), &info, nullptr, &image.image_));
  context.setName(image.image_, VK_OBJECT_TYPE_IMAGE, description.name);

  VkMemoryDedicatedRequirements dedicated{.sType = VK_STRUCTURE_TYPE_MEMORY_DEDICATED_REQUIREMENTS};
  VkMemoryRequirements2 requirements{.sType = VK_STRUCTURE_TYPE_MEMORY_REQUIREMENTS_2, .pNext = &dedicated};
  VkImageMemoryRequirementsInfo2 requirementsInfo{
      .sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_REQUIREMENTS_INFO_2, .image = image.image_};
  vkGetImageMemoryRequirements2(context.device(), &requirementsInfo, &requirements);
  auto allocation = context.allocator().allocate({
      .requirements = requirements.memoryRequirements,
      .prefersDedicated = dedicated.prefersDedicatedAllocation || dedicated.requiresDedicatedAllocation,
      .usage = MemoryUsage::DeviceLocal,
      .category = description.category,
      .kind = ResourceKind::Image,
      .dedicatedImage = image.image_,
  });
  if (!allocation) {
    return makeError("image '{}' ({}x{}): {}", description.name, description.extent.width, description.extent.height,
                     allocation.error().message);
  }
  image.allocation_ = *allocation;
  VK_CHECK(vkBindImageMemory(context.device(), image.image_, image.allocation_.memory, image.allocation_.offset));

  const VkImageViewUsageCreateInfo withoutStorage{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_USAGE_CREATE_INFO,
                                                  .usage = description.usage & ~VkImageUsageFlags(VK_IMAGE_USAGE_STORAGE_BIT)};
  VkImageViewCreateInfo viewInfo{
      .sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
      .pNext = separateStorageView ? &withoutStorage : nullptr,
      .image = image.image_,
      .viewType = description.cube ? VK_IMAGE_VIEW_TYPE_CUBE
                  : description.layers > 1 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY
                                           : VK_IMAGE_VIEW_TYPE_2D,
      .format = description.format,
      .subresourceRange = image.fullRange(),
  };
  VK_CHECK(vkCreateImageView(context.device(), &viewInfo, nullptr, &image.view_));
  context.setName(image.view_, VK_OBJECT_TYPE_IMAGE_VIEW, description.name + " view");
  if (separateStorageView) {
    const VkImageViewUsageCreateInfo storageOnly{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_USAGE_CREATE_INFO,
                                                 .usage = VK_IMAGE_USAGE_STORAGE_BIT};
    viewInfo.pNext = &storageOnly;
    viewInfo.format = description.storageViewFormat;
    VkImageView storageView = VK_NULL_HANDLE;
    VK_CHECK(vkCreateImageView(context.device(), &viewInfo, nullptr, &storageView));
    context.setName(storageView, VK_OBJECT_TYPE_IMAGE_VIEW, description.name + " storage view");
    image.storageView_ = UniqueImageView(context, storageView, vkDestroyImageView);
  }
  return image;
}

Image& Image::operator=(Image&& other) noexcept {
  if (this != &other) {
    reset();
    context_ = std::exchange(other.context_, nullptr);
    image_ = std::exchange(other.image_, VK_NULL_HANDLE);
    view_ = std::exchange(other.view_, VK_NULL_HANDLE);
    storageView_ = std::move(other.storageView_);
    allocation_ = std::exchange(other.allocation_, Allocation{});
    description_ = std::move(other.description_);
  }
  return *this;
}

void Image::reset() {
  if (image_ == VK_NULL_HANDLE) {
    if (allocation_.valid()) context_->allocator().free(std::exchange(allocation_, Allocation{}));
    return;
  }
  storageView_.reset();  // deferred before the image, so destroyed before it
  GpuContext* context = context_;
  VkImage image = std::exchange(image_, VK_NULL_HANDLE);
  VkImageView view = std::exchange(view_, VK_NULL_HANDLE);
  Allocation allocation = std::exchange(allocation_, Allocation{});
  context->deferDestruction([context, image, view, allocation] {
    if (view != VK_NULL_HANDLE) vkDestroyImageView(context->device(), view, nullptr);
    vkDestroyImage(context->device(), image, nullptr);
    context->allocator().free(allocation);
  });
}

UniqueImageView Image::createView(VkImageViewType type, std::uint32_t baseMip, std::uint32_t mipCount,
                                  std::uint32_t baseLayer, std::uint32_t layerCount, const std::string& name) const {
  VkImageViewCreateInfo viewInfo{
      .sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
      .image = image_,
      .viewType = type,
      .format = description_.format,
      .subresourceRange = {.aspectMask = aspect(), .baseMipLevel = baseMip, .levelCount = mipCount,
                           .baseArrayLayer = baseLayer, .layerCount = layerCount},
  };
  VkImageView view = VK_NULL_HANDLE;
  VK_CHECK(vkCreateImageView(context_->device(), &viewInfo, nullptr, &view));
  context_->setName(view, VK_OBJECT_TYPE_IMAGE_VIEW, name);
  return UniqueImageView(*context_, view, vkDestroyImageView);
}

}  // namespace salamander::gpu
