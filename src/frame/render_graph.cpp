// The render graph's barrier derivation (compile) and recording (execute). See render_graph.h for the
// rules; this file is the only place in the project that decides synchronization between passes.
#include "frame/render_graph.h"
#include "gpu/device_commands.h"

#include <fmt/format.h>

#include <array>
#include <mutex>
#include <optional>
#include <set>
#include <utility>

#include "core/check.h"

namespace salamander::frame {

namespace {

// Every access bit that writes memory. Source access masks keep only these: a read needs no
// availability operation, so naming it in a source scope does nothing.
constexpr VkAccessFlags2 kWriteAccessMask =
    VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
    VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_HOST_WRITE_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;

constexpr const char* kFinalUsesName = "<final uses>";

const char* useName(Use use) {
  switch (use) {
    case Use::ColorAttachmentWrite: return "ColorAttachmentWrite";
    case Use::ColorAttachmentReadWrite: return "ColorAttachmentReadWrite";
    case Use::DepthAttachmentWrite: return "DepthAttachmentWrite";
    case Use::DepthAttachmentRead: return "DepthAttachmentRead";
    case Use::SampledFragment: return "SampledFragment";
    case Use::SampledCompute: return "SampledCompute";
    case Use::SampledDepthFragment: return "SampledDepthFragment";
    case Use::SampledDepthCompute: return "SampledDepthCompute";
    case Use::StorageWriteCompute: return "StorageWriteCompute";
    case Use::StorageReadWriteCompute: return "StorageReadWriteCompute";
    case Use::TransferSource: return "TransferSource";
    case Use::TransferDestination: return "TransferDestination";
    case Use::Present: return "Present";
    case Use::UniformRead: return "UniformRead";
    case Use::StorageBufferReadGraphics: return "StorageBufferReadGraphics";
    case Use::StorageBufferReadCompute: return "StorageBufferReadCompute";
    case Use::StorageBufferWriteCompute: return "StorageBufferWriteCompute";
    case Use::StorageBufferReadWriteCompute: return "StorageBufferReadWriteCompute";
    case Use::IndirectCommandRead: return "IndirectCommandRead";
    case Use::HostRead: return "HostRead";
  }
  return "Use(unknown)";
}

const char* layoutName(VkImageLayout layout) {
  switch (layout) {
    case VK_IMAGE_LAYOUT_UNDEFINED: return "UNDEFINED";
    case VK_IMAGE_LAYOUT_GENERAL: return "GENERAL";
    case VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL: return "COLOR_ATTACHMENT_OPTIMAL";
    case VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL: return "DEPTH_ATTACHMENT_OPTIMAL";
    case VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL: return "DEPTH_READ_ONLY_OPTIMAL";
    case VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL: return "SHADER_READ_ONLY_OPTIMAL";
    case VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL: return "TRANSFER_SRC_OPTIMAL";
    case VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL: return "TRANSFER_DST_OPTIMAL";
    case VK_IMAGE_LAYOUT_PRESENT_SRC_KHR: return "PRESENT_SRC_KHR";
    default: return "other layout";
  }
}

// All uses of one resource within one pass, united: one barrier serves them all.
struct MergedUse {
  std::uint32_t resource = 0;
  AccessState state;
  bool write = false;
  Use firstUse = Use::SampledFragment;
};

// What the graph knows about one resource between passes. Invariants: transitionStages is a subset of
// readStages; visibleTo is empty right after a write; hasWrite is false only while no write or layout
// transition happened since the import (or the import's initial state was a read).
struct ResourceState {
  VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;              // always UNDEFINED for buffers
  VkPipelineStageFlags2 writeStages = VK_PIPELINE_STAGE_2_NONE;  // the last write
  VkAccessFlags2 writeAccess = VK_ACCESS_2_NONE;                 // its write bits
  VkPipelineStageFlags2 readStages = VK_PIPELINE_STAGE_2_NONE;   // every read since the last write
  VkAccessFlags2 readAccess = VK_ACCESS_2_NONE;
  // Destination stages of the last layout transition done for a read: the transition happened before them,
  // so a later barrier chains to it by naming them as source stages.
  VkPipelineStageFlags2 transitionStages = VK_PIPELINE_STAGE_2_NONE;
  bool hasWrite = false;
  // (stages, access) pairs that the last write and transition have been made visible to by barriers.
  std::vector<AccessState> visibleTo;
};

// One barrier's worth of synchronization for one resource.
struct Dependency {
  VkPipelineStageFlags2 sourceStages = VK_PIPELINE_STAGE_2_NONE;
  VkAccessFlags2 sourceAccess = VK_ACCESS_2_NONE;
  VkPipelineStageFlags2 destinationStages = VK_PIPELINE_STAGE_2_NONE;
  VkAccessFlags2 destinationAccess = VK_ACCESS_2_NONE;
  VkImageLayout oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImageLayout newLayout = VK_IMAGE_LAYOUT_UNDEFINED;
};

ResourceState initialState(const AccessState& initial) {
  ResourceState state;
  state.layout = initial.layout;
  const VkAccessFlags2 writes = initial.access & kWriteAccessMask;
  if (writes != VK_ACCESS_2_NONE) {
    state.writeStages = initial.stages;
    state.writeAccess = writes;
    state.hasWrite = true;
  }
  // Whatever ran before must also finish before a later write (WAR), hence the stages count as readers.
  state.readStages = initial.stages;
  state.readAccess = initial.access & ~kWriteAccessMask;
  return state;
}

// What a later user must wait for (render_graph.h, finalState). Round-trips through initialState().
AccessState summarize(const ResourceState& state) {
  return AccessState{state.layout, state.writeStages | state.readStages,
                     state.writeAccess | state.readAccess};
}

// True when every (stage, access) combination of the use is covered by one earlier barrier's destination.
bool isVisible(const std::vector<AccessState>& visibleTo, VkPipelineStageFlags2 stages,
               VkAccessFlags2 access) {
  for (unsigned bit = 0; bit < 64; ++bit) {
    const VkPipelineStageFlags2 stage = VkPipelineStageFlags2{1} << bit;
    if ((stages & stage) == 0) continue;
    VkAccessFlags2 covered = VK_ACCESS_2_NONE;
    for (const AccessState& destination : visibleTo) {
      if ((destination.stages & stage) != 0) covered |= destination.access;
    }
    if ((access & ~covered) != 0) return false;
  }
  return true;
}

// Moves `state` past one merged use; returns the barrier needed before it, if any (rules: render_graph.h).
std::optional<Dependency> advance(ResourceState& state, const MergedUse& use) {
  const AccessState& next = use.state;
  const bool layoutChange = next.layout != state.layout;
  Dependency dependency;
  dependency.destinationStages = next.stages;
  dependency.destinationAccess = next.access;
  dependency.oldLayout = state.layout;
  dependency.newLayout = next.layout;
  dependency.sourceAccess = state.writeAccess;

  bool needed = false;
  if (layoutChange || use.write) {
    // Transition or write: wait for the last write (RAW/WAW) and every reader since it (WAR).
    needed = layoutChange || state.hasWrite || state.readStages != VK_PIPELINE_STAGE_2_NONE ||
             state.readAccess != VK_ACCESS_2_NONE;
    dependency.sourceStages = state.writeStages | state.readStages;
  } else {
    // Read in the same layout: only a write (or transition) not yet visible to these stages needs a barrier.
    needed = state.hasWrite && !isVisible(state.visibleTo, next.stages, next.access);
    dependency.sourceStages = state.writeStages | state.transitionStages;
  }

  state.layout = next.layout;
  if (use.write) {
    state.writeStages = next.stages;
    state.writeAccess = next.access & kWriteAccessMask;
    state.readStages = VK_PIPELINE_STAGE_2_NONE;
    state.readAccess = VK_ACCESS_2_NONE;
    state.transitionStages = VK_PIPELINE_STAGE_2_NONE;
    state.hasWrite = true;
    state.visibleTo.clear();
  } else {
    if (layoutChange) {
      // The transition rewrote the image: earlier visibility no longer holds.
      state.transitionStages = next.stages;
      state.hasWrite = true;
      state.visibleTo.clear();
    }
    if (needed) state.visibleTo.push_back(AccessState{next.layout, next.stages, next.access});
    state.readStages |= next.stages;
    state.readAccess |= next.access;
  }
  if (!needed) return std::nullopt;
  return dependency;
}

// Unites the uses of each resource within one pass, in order of first appearance. `resourceOf` maps a use
// to its handle's index; `imported` are the resources (for bounds and messages). Buffers have no layout:
// for them (tracksLayout false) every merged layout is UNDEFINED, also for the transfer uses.
template <typename UseT, typename Imported, typename ResourceOf>
std::vector<MergedUse> mergeUses(const std::string& passName, const std::vector<UseT>& uses,
                                 const std::vector<Imported>& imported, const char* kind,
                                 bool (*isValid)(Use), bool tracksLayout, ResourceOf resourceOf) {
  std::vector<MergedUse> merged;
  for (const UseT& use : uses) {
    const std::uint32_t resource = resourceOf(use);
    SALAMANDER_CHECK(resource < imported.size(),
                     fmt::format("render graph: pass '{}' names an unknown {} handle {} ({} imported)",
                                 passName, kind, resource, imported.size())
                         .c_str());
    const std::string& name = imported[resource].name;
    SALAMANDER_CHECK(isValid(use.use),
                     fmt::format("render graph: pass '{}' uses {} '{}' as {}, which is not a "
                                 "use for a {}",
                                 passName, kind, name, useName(use.use), kind)
                         .c_str());
    AccessState state = accessState(use.use);
    if (!tracksLayout) state.layout = VK_IMAGE_LAYOUT_UNDEFINED;
    MergedUse* existing = nullptr;
    for (MergedUse& candidate : merged) {
      if (candidate.resource == resource) existing = &candidate;
    }
    if (existing == nullptr) {
      merged.push_back(MergedUse{resource, state, isWrite(use.use), use.use});
      continue;
    }
    SALAMANDER_CHECK(
        existing->state.layout == state.layout,
        fmt::format("render graph: pass '{}' uses {} '{}' as {} ({}) and as {} ({}): one pass can use "
                    "an image in one layout only",
                    passName, kind, name, useName(existing->firstUse), layoutName(existing->state.layout),
                    useName(use.use), layoutName(state.layout))
            .c_str());
    existing->state.stages |= state.stages;
    existing->state.access |= state.access;
    existing->write = existing->write || isWrite(use.use);
  }
  return merged;
}

// Derives the barriers of one pass (or of the final uses) and advances the resources' states.
void derivePass(const std::string& passName, const std::vector<ImageUse>& imageUses,
                const std::vector<BufferUse>& bufferUses, const std::vector<ImportedImage>& images,
                const std::vector<ImportedBuffer>& buffers, std::vector<ResourceState>& imageStates,
                std::vector<ResourceState>& bufferStates, PassBarriers& out) {
  out = PassBarriers{};
  const auto imageIndex = [](const ImageUse& use) { return use.image.index; };
  for (const MergedUse& use :
       mergeUses(passName, imageUses, images, "image", isValidForImage, true, imageIndex)) {
    const std::optional<Dependency> dependency = advance(imageStates[use.resource], use);
    if (!dependency) continue;
    VkImageMemoryBarrier2 barrier{};
    barrier.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2;
    barrier.pNext = nullptr;
    barrier.srcStageMask = dependency->sourceStages;
    barrier.srcAccessMask = dependency->sourceAccess;
    barrier.dstStageMask = dependency->destinationStages;
    barrier.dstAccessMask = dependency->destinationAccess;
    barrier.oldLayout = dependency->oldLayout;
    barrier.newLayout = dependency->newLayout;
    barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.image = images[use.resource].image;
    barrier.subresourceRange = images[use.resource].range;
    out.imageBarriers.push_back(barrier);
  }
  const auto bufferIndex = [](const BufferUse& use) { return use.buffer.index; };
  for (const MergedUse& use :
       mergeUses(passName, bufferUses, buffers, "buffer", isValidForBuffer, false, bufferIndex)) {
    const std::optional<Dependency> dependency = advance(bufferStates[use.resource], use);
    if (!dependency) continue;
    VkBufferMemoryBarrier2 barrier{};
    barrier.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2;
    barrier.pNext = nullptr;
    barrier.srcStageMask = dependency->sourceStages;
    barrier.srcAccessMask = dependency->sourceAccess;
    barrier.dstStageMask = dependency->destinationStages;
    barrier.dstAccessMask = dependency->destinationAccess;
    barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.buffer = buffers[use.resource].buffer;
    barrier.offset = 0;
    barrier.size = buffers[use.resource].size;
    out.bufferBarriers.push_back(barrier);
  }
}

void recordBarriers(VkCommandBuffer commandBuffer, const PassBarriers& barriers) {
  if (barriers.imageBarriers.empty() && barriers.bufferBarriers.empty()) return;
  VkDependencyInfo dependency{};
  dependency.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO;
  dependency.pNext = nullptr;
  dependency.dependencyFlags = 0;
  dependency.bufferMemoryBarrierCount = static_cast<std::uint32_t>(barriers.bufferBarriers.size());
  dependency.pBufferMemoryBarriers = barriers.bufferBarriers.data();
  dependency.imageMemoryBarrierCount = static_cast<std::uint32_t>(barriers.imageBarriers.size());
  dependency.pImageMemoryBarriers = barriers.imageBarriers.data();
  gpu::deviceCommands().pipelineBarrier2(commandBuffer, &dependency);
}

// Label colours cycle through a small palette so that neighbouring passes differ in a capture tool.
constexpr std::array<std::array<float, 4>, 6> kLabelColors{{
    {0.90f, 0.45f, 0.25f, 1.0f},
    {0.30f, 0.65f, 0.90f, 1.0f},
    {0.45f, 0.80f, 0.35f, 1.0f},
    {0.85f, 0.75f, 0.25f, 1.0f},
    {0.70f, 0.45f, 0.85f, 1.0f},
    {0.40f, 0.80f, 0.75f, 1.0f},
}};

// A copy of a pass name that lives as long as the program, for check.h's fatal-error report: a device loss
// surfaces at the submission or a later wait, when the graph that named the pass may be gone. Pass names
// are a small fixed vocabulary (one per kind of pass and mip), so the set stays small.
const char* permanentPassName(const std::string& name) {
  static std::mutex mutex;
  static std::set<std::string> names;  // node-based: an element's c_str() never moves
  std::lock_guard lock(mutex);
  return names.insert(name).first->c_str();
}

}  // namespace

AccessState accessState(Use use) {
  switch (use) {
    case Use::ColorAttachmentWrite:
      return {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
              VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT};
    case Use::ColorAttachmentReadWrite:
      return {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
              VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT};
    case Use::DepthAttachmentWrite:
      return {VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
              VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
              VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT};
    case Use::DepthAttachmentRead:
      return {VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL,
              VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
              VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT};
    case Use::SampledFragment:
      return {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
              VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
    case Use::SampledCompute:
      return {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
              VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
    case Use::SampledDepthFragment:
      return {VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
              VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
    case Use::SampledDepthCompute:
      return {VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
              VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
    case Use::StorageWriteCompute:
      return {VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
              VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
    case Use::StorageReadWriteCompute:
      return {VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
              VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
    case Use::TransferSource:
      return {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
              VK_ACCESS_2_TRANSFER_READ_BIT};
    case Use::TransferDestination:
      return {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
              VK_ACCESS_2_TRANSFER_WRITE_BIT};
    case Use::Present: return {VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE};
    case Use::UniformRead:
      return {VK_IMAGE_LAYOUT_UNDEFINED,
              VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
              VK_ACCESS_2_UNIFORM_READ_BIT};
    case Use::StorageBufferReadGraphics:
      return {VK_IMAGE_LAYOUT_UNDEFINED,
              VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
              VK_ACCESS_2_SHADER_STORAGE_READ_BIT};
    case Use::StorageBufferReadCompute:
      return {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
              VK_ACCESS_2_SHADER_STORAGE_READ_BIT};
    case Use::StorageBufferWriteCompute:
      return {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
              VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
    case Use::StorageBufferReadWriteCompute:
      return {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
              VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
    case Use::IndirectCommandRead:
      return {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT, VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT};
    case Use::HostRead:
      return {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT};
  }
  SALAMANDER_CHECK(
      false, fmt::format("render graph: accessState of an unknown Use {}", static_cast<int>(use)).c_str());
  return {};
}

bool isWrite(Use use) {
  switch (use) {
    case Use::ColorAttachmentWrite:
    case Use::ColorAttachmentReadWrite:
    case Use::DepthAttachmentWrite:
    case Use::StorageWriteCompute:
    case Use::StorageReadWriteCompute:
    case Use::TransferDestination:
    case Use::StorageBufferWriteCompute:
    case Use::StorageBufferReadWriteCompute: return true;
    default: return false;
  }
}

bool isValidForBuffer(Use use) {
  switch (use) {
    case Use::TransferSource:
    case Use::TransferDestination:
    case Use::UniformRead:
    case Use::StorageBufferReadGraphics:
    case Use::StorageBufferReadCompute:
    case Use::StorageBufferWriteCompute:
    case Use::StorageBufferReadWriteCompute:
    case Use::IndirectCommandRead:
    case Use::HostRead: return true;
    default: return false;
  }
}

bool isValidForImage(Use use) {
  switch (use) {
    case Use::UniformRead:
    case Use::StorageBufferReadGraphics:
    case Use::StorageBufferReadCompute:
    case Use::StorageBufferWriteCompute:
    case Use::StorageBufferReadWriteCompute:
    case Use::IndirectCommandRead:
    case Use::HostRead: return false;
    default: return true;
  }
}

ImageHandle RenderGraph::importImage(ImportedImage image) {
  SALAMANDER_CHECK(image.image != VK_NULL_HANDLE,
                   fmt::format("render graph: image '{}' imported with a null VkImage", image.name).c_str());
  SALAMANDER_CHECK(
      image.range.aspectMask != 0 && image.range.levelCount != 0 && image.range.layerCount != 0,
      fmt::format("render graph: image '{}' imported with an empty subresource range", image.name).c_str());
  images_.push_back(std::move(image));
  compiled_ = false;
  return ImageHandle{static_cast<std::uint32_t>(images_.size() - 1)};
}

BufferHandle RenderGraph::importBuffer(ImportedBuffer buffer) {
  SALAMANDER_CHECK(
      buffer.buffer != VK_NULL_HANDLE,
      fmt::format("render graph: buffer '{}' imported with a null VkBuffer", buffer.name).c_str());
  SALAMANDER_CHECK(buffer.size != 0,
                   fmt::format("render graph: buffer '{}' imported with size 0", buffer.name).c_str());
  buffers_.push_back(std::move(buffer));
  compiled_ = false;
  return BufferHandle{static_cast<std::uint32_t>(buffers_.size() - 1)};
}

void RenderGraph::addPass(std::string name, std::vector<ImageUse> images, std::vector<BufferUse> buffers,
                          RecordFunction record) {
  passes_.push_back(Pass{std::move(name), std::move(images), std::move(buffers), std::move(record)});
  compiled_ = false;
}

void RenderGraph::finalUse(ImageHandle image, Use use) {
  finalImageUses_.push_back(ImageUse{image, use});
  compiled_ = false;
}

void RenderGraph::finalUse(BufferHandle buffer, Use use) {
  finalBufferUses_.push_back(BufferUse{buffer, use});
  compiled_ = false;
}

void RenderGraph::setLabelFunctions(PFN_vkCmdBeginDebugUtilsLabelEXT begin,
                                    PFN_vkCmdEndDebugUtilsLabelEXT end) {
  SALAMANDER_CHECK((begin == nullptr) == (end == nullptr),
                   "render graph: label functions must be set both or neither (unbalanced labels otherwise)");
  beginLabel_ = begin;
  endLabel_ = end;
}

void RenderGraph::compile() {
  // Every call starts from the imported states, so compiling twice gives the same barriers.
  std::vector<ResourceState> imageStates;
  imageStates.reserve(images_.size());
  for (const ImportedImage& image : images_) imageStates.push_back(initialState(image.initial));
  std::vector<ResourceState> bufferStates;
  bufferStates.reserve(buffers_.size());
  for (const ImportedBuffer& buffer : buffers_) bufferStates.push_back(initialState(buffer.initial));
  // Buffers have no layout: their state's layout stays UNDEFINED whatever the import says.
  for (ResourceState& state : bufferStates) state.layout = VK_IMAGE_LAYOUT_UNDEFINED;

  barriers_.assign(passes_.size(), PassBarriers{});
  for (std::size_t pass = 0; pass < passes_.size(); ++pass) {
    derivePass(passes_[pass].name, passes_[pass].images, passes_[pass].buffers, images_, buffers_,
               imageStates, bufferStates, barriers_[pass]);
  }
  derivePass(kFinalUsesName, finalImageUses_, finalBufferUses_, images_, buffers_, imageStates, bufferStates,
             finalBarriers_);

  imageFinalStates_.clear();
  for (const ResourceState& state : imageStates) imageFinalStates_.push_back(summarize(state));
  bufferFinalStates_.clear();
  for (const ResourceState& state : bufferStates) bufferFinalStates_.push_back(summarize(state));
  compiled_ = true;
}

const std::string& RenderGraph::passName(std::size_t pass) const {
  SALAMANDER_CHECK(
      pass < passes_.size(),
      fmt::format("render graph: pass index {} out of range ({} passes)", pass, passes_.size()).c_str());
  return passes_[pass].name;
}

const PassBarriers& RenderGraph::barriersBefore(std::size_t pass) const {
  SALAMANDER_CHECK(compiled_, "render graph: barriersBefore() before compile()");
  SALAMANDER_CHECK(
      pass < barriers_.size(),
      fmt::format("render graph: pass index {} out of range ({} passes)", pass, barriers_.size()).c_str());
  return barriers_[pass];
}

const PassBarriers& RenderGraph::finalBarriers() const {
  SALAMANDER_CHECK(compiled_, "render graph: finalBarriers() before compile()");
  return finalBarriers_;
}

AccessState RenderGraph::finalState(ImageHandle image) const {
  SALAMANDER_CHECK(compiled_, "render graph: finalState() before compile()");
  SALAMANDER_CHECK(image.index < imageFinalStates_.size(),
                   fmt::format("render graph: finalState of unknown image handle {}", image.index).c_str());
  return imageFinalStates_[image.index];
}

AccessState RenderGraph::finalState(BufferHandle buffer) const {
  SALAMANDER_CHECK(compiled_, "render graph: finalState() before compile()");
  SALAMANDER_CHECK(buffer.index < bufferFinalStates_.size(),
                   fmt::format("render graph: finalState of unknown buffer handle {}", buffer.index).c_str());
  return bufferFinalStates_[buffer.index];
}

void RenderGraph::execute(VkCommandBuffer commandBuffer, PassTimer* timer) const {
  SALAMANDER_CHECK(compiled_, "render graph: execute() before compile() (or after a later declaration)");
  for (std::size_t pass = 0; pass < passes_.size(); ++pass) {
    const Pass& current = passes_[pass];
    // A VK_CHECK failure (device lost) then names the last pass recorded.
    detail::setCurrentPassName(permanentPassName(current.name));
    if (beginLabel_ != nullptr) {
      VkDebugUtilsLabelEXT label{};
      label.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT;
      label.pNext = nullptr;
      label.pLabelName = current.name.c_str();
      const std::array<float, 4>& color = kLabelColors[pass % kLabelColors.size()];
      for (std::size_t channel = 0; channel < 4; ++channel) label.color[channel] = color[channel];
      beginLabel_(commandBuffer, &label);
    }
    // Begin before the barriers: a pass's time includes the waits and transitions it asked for.
    if (timer != nullptr) timer->beginPass(commandBuffer, current.name);
    recordBarriers(commandBuffer, barriers_[pass]);
    if (current.record) current.record(commandBuffer);
    if (timer != nullptr) timer->endPass(commandBuffer);
    if (endLabel_ != nullptr) endLabel_(commandBuffer);
  }
  recordBarriers(commandBuffer, finalBarriers_);
}

}  // namespace salamander::frame
