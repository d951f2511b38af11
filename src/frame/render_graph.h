// The pass layer. Each frame, the renderer declares passes in order; every pass names the images and
// buffers it touches and how (ResourceUse). compile() derives, from those declarations alone, the
// synchronization2 barriers and layout transitions each pass needs; execute() records them, wraps each pass
// in a debug label and a GPU timestamp pair, and calls the pass's record function. No pass issues barriers
// by hand. compile() touches no GPU object, so it is unit-tested without a device.
//
// Contract: an image's state (layout + last writer's stage/access) is tracked across passes within a graph;
// an imported image starts in the state given at import and the graph reports its final state so that the
// owner can carry it into the next frame. Read-after-read needs no barrier unless the layout changes.
//
// The rules compile() applies, per resource, in pass order (uses of one resource within a pass are merged
// into one use first: stages and access are united, layouts must match):
//   - layout change: a barrier with the transition; src = the last write and every read since it.
//   - a write after any earlier access (WAW, WAR): a barrier; src = the last write and every read since it.
//   - a read after a write (RAW): a barrier, unless the write was already made visible to these exact
//     stages and access types by an earlier barrier (e.g. two passes sampling in the fragment shader share
//     one barrier, but a compute pass sampling after them needs its own). A layout transition counts as a
//     write for this purpose.
//   - read after read with no write in between: no barrier; the readers are remembered so that a later
//     writer waits for them.
// Source access masks hold only write bits (reads need no availability operation).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <vulkan/vulkan.h>

namespace salamander::frame {

// How a pass uses a resource. Each value maps to exactly one (layout, stage, access) triple: accessState().
// Passes must use exactly that layout when they record (rendering attachment info, descriptor image
// layouts): take it from accessState(use).layout rather than spelling it again. Depth uses the Vulkan 1.2
// separate depth layouts (DEPTH_ATTACHMENT_OPTIMAL, DEPTH_READ_ONLY_OPTIMAL), so the device must enable
// VkPhysicalDeviceVulkan12Features::separateDepthStencilLayouts (required to be supported since 1.2).
enum class Use : std::uint8_t {
  ColorAttachmentWrite,       // COLOR_ATTACHMENT_OPTIMAL, colour output, write (load op clear/dont-care/load)
  ColorAttachmentReadWrite,   // COLOR_ATTACHMENT_OPTIMAL, blending onto existing content
  DepthAttachmentWrite,       // DEPTH_ATTACHMENT_OPTIMAL, early+late fragment tests, read+write
  DepthAttachmentRead,        // DEPTH_READ_ONLY_OPTIMAL, depth test without writes (G-buffer, forward)
  SampledFragment,            // SHADER_READ_ONLY_OPTIMAL, fragment shader sampled read
  SampledCompute,             // SHADER_READ_ONLY_OPTIMAL, compute shader sampled read
  SampledDepthFragment,       // DEPTH_READ_ONLY_OPTIMAL sampled in a fragment shader (may overlap DepthAttachmentRead)
  SampledDepthCompute,        // DEPTH_READ_ONLY_OPTIMAL sampled in a compute shader
  StorageWriteCompute,        // GENERAL, compute storage write
  StorageReadWriteCompute,    // GENERAL, compute storage read+write
  TransferSource,             // TRANSFER_SRC_OPTIMAL, copy/blit read
  TransferDestination,        // TRANSFER_DST_OPTIMAL, copy/blit/clear write
  Present,                    // PRESENT_SRC_KHR, no stage/access: the present semaphore signal orders it
  // Buffers (layout is ignored). TransferSource and TransferDestination are valid for buffers too.
  UniformRead,                // vertex+fragment+compute uniform read
  StorageBufferReadGraphics,  // vertex+fragment storage read
  StorageBufferReadCompute,
  StorageBufferWriteCompute,
  StorageBufferReadWriteCompute,  // compute storage read+write (atomics)
  IndirectCommandRead,            // vkCmdDispatchIndirect / vkCmdDrawIndirect arguments
  HostRead,                   // mapped readback on the host after the frame's fence
};

struct AccessState {
  VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_NONE;
  VkAccessFlags2 access = VK_ACCESS_2_NONE;
};

AccessState accessState(Use use);
bool isWrite(Use use);
bool isValidForImage(Use use);   // every use but the buffer-only ones (UniformRead ... HostRead)
bool isValidForBuffer(Use use);  // the buffer-only uses plus TransferSource and TransferDestination

// Typed handles: an index into the graph's resource table, valid for one graph.
struct ImageHandle {
  std::uint32_t index = UINT32_MAX;
  [[nodiscard]] bool valid() const { return index != UINT32_MAX; }
};
struct BufferHandle {
  std::uint32_t index = UINT32_MAX;
  [[nodiscard]] bool valid() const { return index != UINT32_MAX; }
};

struct ImageUse {
  ImageHandle image;
  Use use;
};
struct BufferUse {
  BufferHandle buffer;
  Use use;
};

struct ImportedImage {
  std::string name;
  VkImage image = VK_NULL_HANDLE;
  VkImageSubresourceRange range{};  // aspect, mips and layers the graph tracks as one unit
  AccessState initial;              // layout UNDEFINED means "contents may be discarded"
};

struct ImportedBuffer {
  std::string name;
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceSize size = VK_WHOLE_SIZE;
  AccessState initial;  // stages/access of the last use before this graph (NONE if none)
};

// What compile() computed for one pass: the barriers to record before it.
struct PassBarriers {
  std::vector<VkImageMemoryBarrier2> imageBarriers;
  std::vector<VkBufferMemoryBarrier2> bufferBarriers;
};

// Records a pass's timestamps; implemented by gpu/timestamps (may be null in tests).
class PassTimer {
 public:
  virtual ~PassTimer() = default;
  virtual void beginPass(VkCommandBuffer commandBuffer, const std::string& name) = 0;
  virtual void endPass(VkCommandBuffer commandBuffer) = 0;
};

class RenderGraph {
 public:
  using RecordFunction = std::function<void(VkCommandBuffer)>;

  ImageHandle importImage(ImportedImage image);
  BufferHandle importBuffer(ImportedBuffer buffer);

  // Declares a pass. The order of addPass calls is the execution order. A pass may name the same image
  // twice only with uses that share a layout (e.g. DepthAttachmentRead + SampledDepthFragment).
  void addPass(std::string name, std::vector<ImageUse> images, std::vector<BufferUse> buffers,
               RecordFunction record);

  // Derives barriers for every pass (idempotent). Aborts with a message naming the pass on a contract
  // violation (unknown handle, conflicting layouts within a pass, a buffer use on an image or vice versa).
  // Declaring anything after compile() requires compiling again before execute().
  void compile();

  // compile() must have run (checked). Records: for each pass, a debug label (when labels are enabled), the
  // timer's begin, its barriers, its record function, the timer's end; then finalBarriers(). The timer
  // begins before the barriers so that the waits and layout transitions a pass needs count towards it.
  void execute(VkCommandBuffer commandBuffer, PassTimer* timer) const;

  // The accessors below check their index, and all but passCount/passName that compile() has run.
  [[nodiscard]] std::size_t passCount() const { return passes_.size(); }
  [[nodiscard]] const std::string& passName(std::size_t pass) const;
  [[nodiscard]] const PassBarriers& barriersBefore(std::size_t pass) const;
  // Barriers that bring resources to the state requested by finalUse(), recorded after the last pass.
  [[nodiscard]] const PassBarriers& finalBarriers() const;
  // The state an imported resource is left in after execute() (including finalUse transitions), compile()
  // must have run: the layout, and as stages/access everything a later user must wait for (the last write
  // and every access since it). Passing it as `initial` to the next frame's import is correct.
  [[nodiscard]] AccessState finalState(ImageHandle image) const;
  [[nodiscard]] AccessState finalState(BufferHandle buffer) const;

  // Requests that a resource end the graph in the state of `use` (e.g. Present for the swapchain image,
  // HostRead for a readback buffer). Several final uses of one resource merge like uses within a pass.
  void finalUse(ImageHandle image, Use use);
  void finalUse(BufferHandle buffer, Use use);

  // Debug-utils label functions; null (the default) records no labels. Both or neither (checked).
  void setLabelFunctions(PFN_vkCmdBeginDebugUtilsLabelEXT begin, PFN_vkCmdEndDebugUtilsLabelEXT end);

 private:
  struct Pass {
    std::string name;
    std::vector<ImageUse> images;
    std::vector<BufferUse> buffers;
    RecordFunction record;
  };
  std::vector<ImportedImage> images_;
  std::vector<ImportedBuffer> buffers_;
  std::vector<Pass> passes_;
  std::vector<ImageUse> finalImageUses_;
  std::vector<BufferUse> finalBufferUses_;
  std::vector<PassBarriers> barriers_;
  PassBarriers finalBarriers_;
  std::vector<AccessState> imageFinalStates_;
  std::vector<AccessState> bufferFinalStates_;
  bool compiled_ = false;
  PFN_vkCmdBeginDebugUtilsLabelEXT beginLabel_ = nullptr;
  PFN_vkCmdEndDebugUtilsLabelEXT endLabel_ = nullptr;
};

}  // namespace salamander::frame
