// Uploader: moves CPU data into device-local buffers and images through a host-visible staging ring.
// Copies are batched into one command buffer; flush() submits the batch on the context's timeline. Ring
// space is reused only after the timeline shows the copies that read it have completed. Data larger than
// the ring gets a one-off staging buffer (destroyed through deferred destruction).
// Image uploads transition the image themselves (load time, outside any frame graph): UNDEFINED ->
// TRANSFER_DST for the copy of every level given, then SHADER_READ_ONLY for every mip. Mips are not
// generated here: material textures bring their chains from the CPU (scene/mip_chain.h), which on lavapipe
// is many times cheaper than the blits that used to run here (docs/PERF.md, "Scene load").
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

#include "core/result.h"
#include "gpu/resources.h"

namespace salamander::gpu {

class Uploader {
 public:
  explicit Uploader(GpuContext& context, VkDeviceSize ringBytes = 32ull << 20);
  ~Uploader();  // flushes and waits
  Uploader(const Uploader&) = delete;
  Uploader& operator=(const Uploader&) = delete;

  Status uploadBuffer(const Buffer& destination, VkDeviceSize destinationOffset, std::span<const std::uint8_t> bytes);
  // Copies mips 0..k-1 in one vkCmdCopyBufferToImage, one region a level: `levelZero` is mip 0 and
  // `laterLevels` mips 1..k-1 packed one after another (each floor(previous / 2), at least 1), every level
  // tightly packed in the image's format with its layers in order. Mips past k-1 are left undefined for the
  // caller to fill (the IBL bake blits its panorama's). `laterLevels` must end at a level's end.
  Status uploadImage(const Image& destination, std::span<const std::uint8_t> levelZero,
                     std::span<const std::uint8_t> laterLevels = {});
  // The same for levels the caller writes straight into staging memory (read from a file, say): `fill` gets
  // the levelZeroBytes + laterLevelsBytes bytes of staging the two spans above would be copied to, and
  // must write all of them. An error from it is returned with nothing recorded.
  using StagingFill = std::function<Status(std::span<std::uint8_t> staging)>;
  Status uploadImage(const Image& destination, std::uint64_t levelZeroBytes, std::uint64_t laterLevelsBytes,
                     const StagingFill& fill);
  // Mip 0 only: the form the IBL panorama's upload calls (src/passes/ibl_bake/environment.cpp). Mip
  // generation has left the uploader, so generateMips must be false.
  Status uploadImage(const Image& destination, std::span<const std::uint8_t> levelZero, bool generateMips);
  // Submits everything batched so far and waits for it.
  void flush();

  [[nodiscard]] std::uint64_t bytesUploaded() const { return bytesUploaded_; }

 private:
  Result<VkDeviceSize> reserve(VkDeviceSize size, VkDeviceSize alignment, const Buffer** stagingBuffer);
  VkCommandBuffer commands();

  GpuContext& context_;
  Buffer ring_;
  VkDeviceSize head_ = 0;
  std::uint64_t ringReleaseValue_ = 0;  // timeline value after which the ring's previous contents are free
  UniqueCommandPool pool_;
  VkCommandBuffer commandBuffer_ = VK_NULL_HANDLE;
  bool recording_ = false;
  std::vector<Buffer> oversizedStaging_;
  std::uint64_t bytesUploaded_ = 0;
};

// Sampler creation from a description; anisotropy is used when the device supports it.
struct SamplerDescription {
  VkFilter magFilter = VK_FILTER_LINEAR;
  VkFilter minFilter = VK_FILTER_LINEAR;
  VkSamplerMipmapMode mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
  VkSamplerAddressMode addressU = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  VkSamplerAddressMode addressV = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  float maxLod = VK_LOD_CLAMP_NONE;
  bool anisotropy = false;
  bool compareLessOrEqual = false;  // depth comparison sampler (shadow maps)
  std::string name;
};
UniqueSampler createSampler(GpuContext& context, const SamplerDescription& description);
// Nearest, clamp-to-edge, level 0 only: reads a render target texel for texel (G-buffer, depth, ids).
UniqueSampler createTexelSampler(GpuContext& context, std::string name);

std::uint32_t mipCountFor(VkExtent2D extent);

}  // namespace salamander::gpu
