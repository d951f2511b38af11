// Move-only RAII owners of Vulkan objects. Each owner destroys its object through the context's deferred
// destruction, so dropping an owner while the GPU may still use the object is always safe. Every object
// gets a debug name at creation.
#pragma once

#include <cstdint>
#include <string>
#include <utility>

#include <vulkan/vulkan.h>

#include "core/result.h"
#include "gpu/context.h"

namespace salamander::gpu {

// Owner of one plain Vulkan handle destroyed by vkDestroy*(device, handle, allocator).
template <typename Handle>
class Unique {
 public:
  using Destroy = void (*)(VkDevice, Handle, const VkAllocationCallbacks*);
  Unique() = default;
  Unique(GpuContext& context, Handle handle, Destroy destroy) : context_(&context), handle_(handle), destroy_(destroy) {}
  Unique(Unique&& other) noexcept { *this = std::move(other); }
  Unique& operator=(Unique&& other) noexcept {
    if (this != &other) {
      reset();
      context_ = std::exchange(other.context_, nullptr);
      handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
      destroy_ = other.destroy_;
    }
    return *this;
  }
  Unique(const Unique&) = delete;
  Unique& operator=(const Unique&) = delete;
  ~Unique() { reset(); }

  void reset() {
    if (handle_ == VK_NULL_HANDLE) return;
    VkDevice device = context_->device();
    Handle handle = std::exchange(handle_, VK_NULL_HANDLE);
    Destroy destroy = destroy_;
    context_->deferDestruction([device, handle, destroy] { destroy(device, handle, nullptr); });
  }
  [[nodiscard]] Handle get() const { return handle_; }
  explicit operator bool() const { return handle_ != VK_NULL_HANDLE; }

 private:
  GpuContext* context_ = nullptr;
  Handle handle_ = VK_NULL_HANDLE;
  Destroy destroy_ = nullptr;
};

using UniquePipeline = Unique<VkPipeline>;
using UniquePipelineLayout = Unique<VkPipelineLayout>;
using UniqueDescriptorSetLayout = Unique<VkDescriptorSetLayout>;
using UniqueDescriptorPool = Unique<VkDescriptorPool>;
using UniqueSampler = Unique<VkSampler>;
using UniqueImageView = Unique<VkImageView>;
using UniqueSemaphore = Unique<VkSemaphore>;
using UniqueFence = Unique<VkFence>;
using UniqueCommandPool = Unique<VkCommandPool>;
using UniqueQueryPool = Unique<VkQueryPool>;

struct BufferDescription {
  VkDeviceSize size = 0;
  VkBufferUsageFlags usage = 0;
  MemoryUsage memory = MemoryUsage::DeviceLocal;
  MemoryCategory category = MemoryCategory::Other;
  std::string name;
};

class Buffer {
 public:
  // Device-address usage is added to every storage buffer so that shaders can pull through it.
  static Result<Buffer> create(GpuContext& context, const BufferDescription& description);
  Buffer() = default;
  Buffer(Buffer&& other) noexcept { *this = std::move(other); }
  Buffer& operator=(Buffer&& other) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;
  ~Buffer() { reset(); }
  void reset();

  [[nodiscard]] VkBuffer handle() const { return buffer_; }
  [[nodiscard]] VkDeviceSize size() const { return size_; }
  [[nodiscard]] VkDeviceAddress address() const { return address_; }
  [[nodiscard]] std::uint8_t* mapped() const { return allocation_.mapped; }  // null unless host-visible
  // Makes host writes visible for non-coherent memory (no-op for coherent).
  void flush(VkDeviceSize offset = 0, VkDeviceSize size = VK_WHOLE_SIZE) const;
  void invalidate() const;
  explicit operator bool() const { return buffer_ != VK_NULL_HANDLE; }

 private:
  GpuContext* context_ = nullptr;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  Allocation allocation_;
  VkDeviceSize size_ = 0;
  VkDeviceAddress address_ = 0;
};

struct ImageDescription {
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent{};
  std::uint32_t mipLevels = 1;
  std::uint32_t layers = 1;
  bool cube = false;  // layers must be 6
  VkImageUsageFlags usage = 0;
  MemoryCategory category = MemoryCategory::RenderTargets;
  std::string name;
  // For a format that cannot be a storage image (sRGB): with STORAGE in `usage`, the image is created
  // mutable with extended usage, view() leaves out STORAGE, and storageView() reinterprets the texels in
  // this format (e.g. R8G8B8A8_UNORM for R8G8B8A8_SRGB: the shader writes sRGB-encoded values).
  VkFormat storageViewFormat = VK_FORMAT_UNDEFINED;
};

// An image with one view over all its mips and layers (a cube view for cubes), and a storage view when the
// description asks for one.
class Image {
 public:
  static Result<Image> create(GpuContext& context, const ImageDescription& description);
  Image() = default;
  Image(Image&& other) noexcept { *this = std::move(other); }
  Image& operator=(Image&& other) noexcept;
  Image(const Image&) = delete;
  Image& operator=(const Image&) = delete;
  ~Image() { reset(); }
  void reset();

  [[nodiscard]] VkImage handle() const { return image_; }
  [[nodiscard]] VkImageView view() const { return view_; }
  // The view for storage access: view() unless ImageDescription::storageViewFormat was set.
  [[nodiscard]] VkImageView storageView() const { return storageView_ ? storageView_.get() : view_; }
  [[nodiscard]] VkFormat format() const { return description_.format; }
  [[nodiscard]] VkExtent2D extent() const { return description_.extent; }
  [[nodiscard]] std::uint32_t mipLevels() const { return description_.mipLevels; }
  [[nodiscard]] std::uint32_t layers() const { return description_.layers; }
  [[nodiscard]] VkImageAspectFlags aspect() const;
  [[nodiscard]] VkImageSubresourceRange fullRange() const;
  [[nodiscard]] const std::string& name() const { return description_.name; }
  [[nodiscard]] VkDeviceSize sizeInMemory() const { return allocation_.size; }
  explicit operator bool() const { return image_ != VK_NULL_HANDLE; }

  // A view of some mips/layers (e.g. one mip of a cube as a 2D array for compute writes). The caller owns it.
  [[nodiscard]] UniqueImageView createView(VkImageViewType type, std::uint32_t baseMip, std::uint32_t mipCount,
                                           std::uint32_t baseLayer, std::uint32_t layerCount,
                                           const std::string& name) const;

 private:
  GpuContext* context_ = nullptr;
  VkImage image_ = VK_NULL_HANDLE;
  VkImageView view_ = VK_NULL_HANDLE;
  UniqueImageView storageView_;
  Allocation allocation_;
  ImageDescription description_;
};

bool isDepthFormat(VkFormat format);

}  // namespace salamander::gpu
