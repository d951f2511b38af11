#include "gpu/descriptors.h"

#include <algorithm>
#include <map>

#include "core/check.h"

namespace salamander::gpu {

DescriptorWrite imageWrite(std::uint32_t binding, VkImageView view, VkSampler sampler, VkImageLayout layout,
                           std::uint32_t arrayElement) {
  return {.binding = binding, .arrayElement = arrayElement,
          .image = {.sampler = sampler, .imageView = view, .imageLayout = layout}};
}

DescriptorWrite bufferWrite(std::uint32_t binding, VkBuffer buffer, VkDeviceSize offset, VkDeviceSize range) {
  return {.binding = binding, .buffer = {.buffer = buffer, .offset = offset, .range = range}};
}

DescriptorTable::DescriptorTable(GpuContext& context, std::vector<BindingSlot> slots, std::uint32_t maxSets,
                                 const std::string& name)
    : context_(&context), slots_(std::move(slots)), name_(name) {
  std::vector<VkDescriptorSetLayoutBinding> bindings;
  std::map<VkDescriptorType, std::uint32_t> poolCounts;
  for (const BindingSlot& slot : slots_) {
    bindings.push_back({.binding = slot.binding, .descriptorType = slot.type, .descriptorCount = slot.count,
                        .stageFlags = slot.stages});
    poolCounts[slot.type] += slot.count * maxSets;
  }
  VkDescriptorSetLayoutCreateInfo layoutInfo{
      .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
      .bindingCount = static_cast<std::uint32_t>(bindings.size()),
      .pBindings = bindings.data(),
  };
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorSetLayout(context.device(), &layoutInfo, nullptr, &layout));
  context.setName(layout, VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT, name + " layout");
  layout_ = UniqueDescriptorSetLayout(context, layout, vkDestroyDescriptorSetLayout);

  std::vector<VkDescriptorPoolSize> sizes;
  for (auto [type, count] : poolCounts) sizes.push_back({type, count});
  VkDescriptorPoolCreateInfo poolInfo{
      .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
      .maxSets = maxSets,
      .poolSizeCount = static_cast<std::uint32_t>(sizes.size()),
      .pPoolSizes = sizes.data(),
  };
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorPool(context.device(), &poolInfo, nullptr, &pool));
  context.setName(pool, VK_OBJECT_TYPE_DESCRIPTOR_POOL, name + " pool");
  pool_ = UniqueDescriptorPool(context, pool, vkDestroyDescriptorPool);
}

VkDescriptorSet DescriptorTable::allocate(const std::vector<DescriptorWrite>& writes, const std::string& name) {
  VkDescriptorSetLayout layout = layout_.get();
  VkDescriptorSetAllocateInfo info{
      .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
      .descriptorPool = pool_.get(),
      .descriptorSetCount = 1,
      .pSetLayouts = &layout,
  };
  VkDescriptorSet set = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateDescriptorSets(context_->device(), &info, &set));
  context_->setName(set, VK_OBJECT_TYPE_DESCRIPTOR_SET, name);
  update(set, writes);
  return set;
}

void DescriptorTable::update(VkDescriptorSet set, const std::vector<DescriptorWrite>& writes) const {
  std::vector<VkWriteDescriptorSet> vulkanWrites;
  vulkanWrites.reserve(writes.size());
  for (const DescriptorWrite& write : writes) {
    const auto slot = std::find_if(slots_.begin(), slots_.end(),
                                   [&](const BindingSlot& candidate) { return candidate.binding == write.binding; });
    SALAMANDER_CHECK(slot != slots_.end(), "descriptor write to a binding that is not in the table");
    SALAMANDER_CHECK(write.arrayElement < slot->count, "descriptor write past the end of a binding array");
    const bool isBuffer = slot->type == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER || slot->type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    vulkanWrites.push_back({
        .sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
        .dstSet = set,
        .dstBinding = write.binding,
        .dstArrayElement = write.arrayElement,
        .descriptorCount = 1,
        .descriptorType = slot->type,
        .pImageInfo = isBuffer ? nullptr : &write.image,
        .pBufferInfo = isBuffer ? &write.buffer : nullptr,
    });
  }
  vkUpdateDescriptorSets(context_->device(), static_cast<std::uint32_t>(vulkanWrites.size()), vulkanWrites.data(), 0,
                         nullptr);
}

}  // namespace salamander::gpu
