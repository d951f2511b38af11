// Descriptor sets from one binding table. A pass writes its table once (binding number, type, stages);
// the set layout is made from it and every write is checked against it, so the two can never disagree.
// Binding numbers are constants in shaders/shared/*_bindings.h, included by the GLSL too.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/resources.h"

namespace salamander::gpu {

struct BindingSlot {
  std::uint32_t binding = 0;
  VkDescriptorType type = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  VkShaderStageFlags stages = VK_SHADER_STAGE_FRAGMENT_BIT;
  std::uint32_t count = 1;
};

// One resource bound to one slot of a table.
struct DescriptorWrite {
  std::uint32_t binding = 0;
  std::uint32_t arrayElement = 0;
  VkDescriptorImageInfo image{};    // for sampled/storage images
  VkDescriptorBufferInfo buffer{};  // for uniform/storage buffers
};

DescriptorWrite imageWrite(std::uint32_t binding, VkImageView view, VkSampler sampler, VkImageLayout layout,
                           std::uint32_t arrayElement = 0);
DescriptorWrite bufferWrite(std::uint32_t binding, VkBuffer buffer, VkDeviceSize offset = 0,
                            VkDeviceSize range = VK_WHOLE_SIZE);

// A set layout plus a pool sized for `maxSets` sets of it. Sets live as long as the table.
class DescriptorTable {
 public:
  DescriptorTable() = default;
  DescriptorTable(GpuContext& context, std::vector<BindingSlot> slots, std::uint32_t maxSets, const std::string& name);

  [[nodiscard]] VkDescriptorSetLayout layout() const { return layout_.get(); }
  // Allocates a set (aborts if the pool is exhausted: sizing is a programming error) and writes it.
  VkDescriptorSet allocate(const std::vector<DescriptorWrite>& writes, const std::string& name);
  // Rewrites some bindings of a set that no in-flight frame uses.
  void update(VkDescriptorSet set, const std::vector<DescriptorWrite>& writes) const;

 private:
  GpuContext* context_ = nullptr;
  std::vector<BindingSlot> slots_;
  UniqueDescriptorSetLayout layout_;
  UniqueDescriptorPool pool_;
  std::string name_;
};

}  // namespace salamander::gpu
