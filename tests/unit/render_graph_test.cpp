// GPU-free tests of the render graph: compile() derives barriers from declared uses alone, so fake
// non-null handles stand in for VkImage/VkBuffer and no device exists. execute() is exercised only on graphs
// that need no barriers, so that no Vulkan command is recorded.
#include "frame/render_graph.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace salamander::frame {
namespace {

VkImage fakeImage(std::uintptr_t value) { return reinterpret_cast<VkImage>(value); }
VkBuffer fakeBuffer(std::uintptr_t value) { return reinterpret_cast<VkBuffer>(value); }

constexpr VkPipelineStageFlags2 kFragmentTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkPipelineStageFlags2 kColorOutput = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
constexpr VkPipelineStageFlags2 kFragmentShader = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
constexpr VkPipelineStageFlags2 kComputeShader = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
constexpr VkAccessFlags2 kSampled = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;

ImportedImage colorImage(const std::string& name, std::uintptr_t handle,
                         VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED) {
  ImportedImage image;
  image.name = name;
  image.image = fakeImage(handle);
  image.range = VkImageSubresourceRange{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  image.initial.layout = layout;
  return image;
}

ImportedImage depthImage(const std::string& name, std::uintptr_t handle) {
  ImportedImage image = colorImage(name, handle);
  image.range.aspectMask = VK_IMAGE_ASPECT_DEPTH_BIT;
  return image;
}

ImportedBuffer storageBuffer(const std::string& name, std::uintptr_t handle, VkDeviceSize size) {
  ImportedBuffer buffer;
  buffer.name = name;
  buffer.buffer = fakeBuffer(handle);
  buffer.size = size;
  return buffer;
}

const RenderGraph::RecordFunction kNoRecord = [](VkCommandBuffer) {};

// The barrier a test expects for one image.
struct ExpectedImageBarrier {
  VkImageLayout oldLayout;
  VkImageLayout newLayout;
  VkPipelineStageFlags2 sourceStages;
  VkAccessFlags2 sourceAccess;
  VkPipelineStageFlags2 destinationStages;
  VkAccessFlags2 destinationAccess;
};

const VkImageMemoryBarrier2* findBarrier(const PassBarriers& barriers, VkImage image) {
  const VkImageMemoryBarrier2* found = nullptr;
  for (const VkImageMemoryBarrier2& barrier : barriers.imageBarriers) {
    if (barrier.image == image) {
      EXPECT_EQ(found, nullptr) << "two barriers for one image in one pass";
      found = &barrier;
    }
  }
  return found;
}

void expectImageBarrier(const PassBarriers& barriers, const ImportedImage& image,
                        const ExpectedImageBarrier& expected) {
  SCOPED_TRACE("image " + image.name);
  const VkImageMemoryBarrier2* barrier = findBarrier(barriers, image.image);
  ASSERT_NE(barrier, nullptr) << "no barrier";
  EXPECT_EQ(barrier->sType, VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2);
  EXPECT_EQ(barrier->pNext, nullptr);
  EXPECT_EQ(barrier->oldLayout, expected.oldLayout);
  EXPECT_EQ(barrier->newLayout, expected.newLayout);
  EXPECT_EQ(barrier->srcStageMask, expected.sourceStages);
  EXPECT_EQ(barrier->srcAccessMask, expected.sourceAccess);
  EXPECT_EQ(barrier->dstStageMask, expected.destinationStages);
  EXPECT_EQ(barrier->dstAccessMask, expected.destinationAccess);
  EXPECT_EQ(barrier->srcQueueFamilyIndex, VK_QUEUE_FAMILY_IGNORED);
  EXPECT_EQ(barrier->dstQueueFamilyIndex, VK_QUEUE_FAMILY_IGNORED);
  EXPECT_EQ(barrier->subresourceRange.aspectMask, image.range.aspectMask);
  EXPECT_EQ(barrier->subresourceRange.baseMipLevel, image.range.baseMipLevel);
  EXPECT_EQ(barrier->subresourceRange.levelCount, image.range.levelCount);
  EXPECT_EQ(barrier->subresourceRange.baseArrayLayer, image.range.baseArrayLayer);
  EXPECT_EQ(barrier->subresourceRange.layerCount, image.range.layerCount);
}

bool sameBarrier(const VkImageMemoryBarrier2& a, const VkImageMemoryBarrier2& b) {
  return a.sType == b.sType && a.pNext == b.pNext && a.srcStageMask == b.srcStageMask &&
         a.srcAccessMask == b.srcAccessMask && a.dstStageMask == b.dstStageMask &&
         a.dstAccessMask == b.dstAccessMask && a.oldLayout == b.oldLayout && a.newLayout == b.newLayout &&
         a.srcQueueFamilyIndex == b.srcQueueFamilyIndex && a.dstQueueFamilyIndex == b.dstQueueFamilyIndex &&
         a.image == b.image && a.subresourceRange.aspectMask == b.subresourceRange.aspectMask &&
         a.subresourceRange.levelCount == b.subresourceRange.levelCount &&
         a.subresourceRange.layerCount == b.subresourceRange.layerCount;
}

bool sameBarrier(const VkBufferMemoryBarrier2& a, const VkBufferMemoryBarrier2& b) {
  return a.sType == b.sType && a.pNext == b.pNext && a.srcStageMask == b.srcStageMask &&
         a.srcAccessMask == b.srcAccessMask && a.dstStageMask == b.dstStageMask &&
         a.dstAccessMask == b.dstAccessMask && a.srcQueueFamilyIndex == b.srcQueueFamilyIndex &&
         a.dstQueueFamilyIndex == b.dstQueueFamilyIndex && a.buffer == b.buffer && a.offset == b.offset &&
         a.size == b.size;
}

bool samePassBarriers(const PassBarriers& a, const PassBarriers& b) {
  if (a.imageBarriers.size() != b.imageBarriers.size() ||
      a.bufferBarriers.size() != b.bufferBarriers.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.imageBarriers.size(); ++i) {
    if (!sameBarrier(a.imageBarriers[i], b.imageBarriers[i])) return false;
  }
  for (std::size_t i = 0; i < a.bufferBarriers.size(); ++i) {
    if (!sameBarrier(a.bufferBarriers[i], b.bufferBarriers[i])) return false;
  }
  return true;
}

// The seed's frame: depth prepass -> G-buffer -> lighting -> tonemap -> readback of the output.
struct SeedFrame {
  ImportedImage depth = depthImage("depth", 0x1000);
  ImportedImage albedo = colorImage("gbuffer albedo", 0x2000);
  ImportedImage normal = colorImage("gbuffer normal", 0x3000);
  ImportedImage material = colorImage("gbuffer material", 0x4000);
  ImportedImage hdr = colorImage("hdr", 0x5000);
  ImportedImage output = colorImage("output", 0x6000);
  ImportedBuffer readback = storageBuffer("readback", 0x7000, 64 * 64 * 4);
  RenderGraph graph;
  ImageHandle depthHandle, albedoHandle, normalHandle, materialHandle, hdrHandle, outputHandle;
  BufferHandle readbackHandle;

  SeedFrame() {
    depthHandle = graph.importImage(depth);
    albedoHandle = graph.importImage(albedo);
    normalHandle = graph.importImage(normal);
    materialHandle = graph.importImage(material);
    hdrHandle = graph.importImage(hdr);
    outputHandle = graph.importImage(output);
    readbackHandle = graph.importBuffer(readback);
    graph.addPass("depth prepass", {{depthHandle, Use::DepthAttachmentWrite}}, {}, kNoRecord);
    graph.addPass("gbuffer",
                  {{depthHandle, Use::DepthAttachmentRead},
                   {albedoHandle, Use::ColorAttachmentWrite},
                   {normalHandle, Use::ColorAttachmentWrite},
                   {materialHandle, Use::ColorAttachmentWrite}},
                  {}, kNoRecord);
    graph.addPass("lighting",
                  {{depthHandle, Use::SampledDepthFragment},
                   {albedoHandle, Use::SampledFragment},
                   {normalHandle, Use::SampledFragment},
                   {materialHandle, Use::SampledFragment},
                   {hdrHandle, Use::ColorAttachmentWrite}},
                  {}, kNoRecord);
    graph.addPass("tonemap", {{hdrHandle, Use::SampledFragment}, {outputHandle, Use::ColorAttachmentWrite}},
                  {}, kNoRecord);
    graph.addPass("readback", {{outputHandle, Use::TransferSource}},
                  {{readbackHandle, Use::TransferDestination}}, kNoRecord);
    graph.finalUse(readbackHandle, Use::HostRead);
  }
};

TEST(RenderGraph, AccessStateTable) {
  EXPECT_EQ(accessState(Use::DepthAttachmentWrite).layout, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
  EXPECT_EQ(accessState(Use::DepthAttachmentWrite).stages, kFragmentTests);
  EXPECT_EQ(accessState(Use::DepthAttachmentWrite).access,
            VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
  EXPECT_EQ(accessState(Use::SampledDepthCompute).layout, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
  EXPECT_EQ(accessState(Use::ColorAttachmentReadWrite).access,
            VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  EXPECT_EQ(accessState(Use::StorageReadWriteCompute).layout, VK_IMAGE_LAYOUT_GENERAL);
  EXPECT_EQ(accessState(Use::Present).layout, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
  EXPECT_EQ(accessState(Use::Present).stages, VK_PIPELINE_STAGE_2_NONE);
  EXPECT_EQ(accessState(Use::Present).access, VK_ACCESS_2_NONE);
  EXPECT_EQ(accessState(Use::HostRead).stages, VK_PIPELINE_STAGE_2_HOST_BIT);
  EXPECT_EQ(accessState(Use::HostRead).access, VK_ACCESS_2_HOST_READ_BIT);
  EXPECT_EQ(accessState(Use::UniformRead).stages,
            VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | kFragmentShader | kComputeShader);
  EXPECT_EQ(accessState(Use::UniformRead).access, VK_ACCESS_2_UNIFORM_READ_BIT);
  EXPECT_EQ(accessState(Use::TransferDestination).stages, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT);
  EXPECT_EQ(accessState(Use::TransferDestination).access, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  EXPECT_TRUE(isWrite(Use::ColorAttachmentReadWrite));
  EXPECT_TRUE(isWrite(Use::StorageBufferWriteCompute));
  EXPECT_FALSE(isWrite(Use::DepthAttachmentRead));
  EXPECT_FALSE(isWrite(Use::Present));
  EXPECT_TRUE(isValidForBuffer(Use::TransferDestination));
  EXPECT_FALSE(isValidForBuffer(Use::SampledFragment));
  EXPECT_FALSE(isValidForImage(Use::UniformRead));
}

TEST(RenderGraph, SeedFrameBarriers) {
  SeedFrame frame;
  frame.graph.compile();
  ASSERT_EQ(frame.graph.passCount(), 5u);
  const VkImageLayout undefined = VK_IMAGE_LAYOUT_UNDEFINED;
  const VkImageLayout color = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  const VkImageLayout shaderRead = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
  const VkImageLayout depthWrite = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  const VkImageLayout depthRead = VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL;
  const VkAccessFlags2 depthReadWrite =
      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  const VkAccessFlags2 colorWrite = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;

  // Depth prepass: discard-transition of the depth buffer.
  const PassBarriers& prepass = frame.graph.barriersBefore(0);
  EXPECT_EQ(prepass.imageBarriers.size(), 1u);
  expectImageBarrier(prepass, frame.depth, {undefined, depthWrite, 0, 0, kFragmentTests, depthReadWrite});

  // G-buffer: depth to read-only (RAW on depth writes); three colour targets from UNDEFINED.
  const PassBarriers& gbuffer = frame.graph.barriersBefore(1);
  EXPECT_EQ(gbuffer.imageBarriers.size(), 4u);
  expectImageBarrier(gbuffer, frame.depth,
                     {depthWrite, depthRead, kFragmentTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                      kFragmentTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT});
  for (const ImportedImage* target : {&frame.albedo, &frame.normal, &frame.material}) {
    expectImageBarrier(gbuffer, *target, {undefined, color, 0, 0, kColorOutput, colorWrite});
  }

  // Lighting: the depth stays read-only but its writes must become visible to fragment-shader sampling;
  // the G-buffer targets go to shader-read; HDR from UNDEFINED.
  const PassBarriers& lighting = frame.graph.barriersBefore(2);
  EXPECT_EQ(lighting.imageBarriers.size(), 5u);
  expectImageBarrier(lighting, frame.depth,
                     {depthRead, depthRead, kFragmentTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                      kFragmentShader, kSampled});
  for (const ImportedImage* target : {&frame.albedo, &frame.normal, &frame.material}) {
    expectImageBarrier(lighting, *target,
                       {color, shaderRead, kColorOutput, colorWrite, kFragmentShader, kSampled});
  }
  expectImageBarrier(lighting, frame.hdr, {undefined, color, 0, 0, kColorOutput, colorWrite});

  // Tonemap: HDR to shader-read (RAW), output from UNDEFINED.
  const PassBarriers& tonemap = frame.graph.barriersBefore(3);
  EXPECT_EQ(tonemap.imageBarriers.size(), 2u);
  expectImageBarrier(tonemap, frame.hdr,
                     {color, shaderRead, kColorOutput, colorWrite, kFragmentShader, kSampled});
  expectImageBarrier(tonemap, frame.output, {undefined, color, 0, 0, kColorOutput, colorWrite});

  // Readback: output to transfer-source; the fresh readback buffer needs nothing before its first write.
  const PassBarriers& readback = frame.graph.barriersBefore(4);
  EXPECT_EQ(readback.imageBarriers.size(), 1u);
  EXPECT_TRUE(readback.bufferBarriers.empty());
  expectImageBarrier(readback, frame.output,
                     {color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kColorOutput, colorWrite,
                      VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
  for (std::size_t pass = 0; pass < frame.graph.passCount(); ++pass) {
    EXPECT_TRUE(frame.graph.barriersBefore(pass).bufferBarriers.empty()) << frame.graph.passName(pass);
  }

  // After the frame: the copy's writes become visible to the host.
  const PassBarriers& final = frame.graph.finalBarriers();
  EXPECT_TRUE(final.imageBarriers.empty());
  ASSERT_EQ(final.bufferBarriers.size(), 1u);
  const VkBufferMemoryBarrier2& host = final.bufferBarriers[0];
  EXPECT_EQ(host.sType, VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2);
  EXPECT_EQ(host.buffer, frame.readback.buffer);
  EXPECT_EQ(host.srcStageMask, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT);
  EXPECT_EQ(host.srcAccessMask, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  EXPECT_EQ(host.dstStageMask, VK_PIPELINE_STAGE_2_HOST_BIT);
  EXPECT_EQ(host.dstAccessMask, VK_ACCESS_2_HOST_READ_BIT);
  EXPECT_EQ(host.offset, 0u);
  EXPECT_EQ(host.size, frame.readback.size);

  // Final states: each image in the layout of its last use.
  EXPECT_EQ(frame.graph.finalState(frame.depthHandle).layout, depthRead);
  EXPECT_EQ(frame.graph.finalState(frame.albedoHandle).layout, shaderRead);
  EXPECT_EQ(frame.graph.finalState(frame.hdrHandle).layout, shaderRead);
  const AccessState output = frame.graph.finalState(frame.outputHandle);
  EXPECT_EQ(output.layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  EXPECT_EQ(output.stages, kColorOutput | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT);
  EXPECT_EQ(output.access, colorWrite | VK_ACCESS_2_TRANSFER_READ_BIT);
}

TEST(RenderGraph, NoBarrierBetweenTwoSampledReads) {
  RenderGraph graph;
  const ImportedImage image = colorImage("shadow", 0x1000);
  const ImageHandle handle = graph.importImage(image);
  graph.addPass("write", {{handle, Use::ColorAttachmentWrite}}, {}, kNoRecord);
  graph.addPass("first read", {{handle, Use::SampledFragment}}, {}, kNoRecord);
  graph.addPass("second read", {{handle, Use::SampledFragment}}, {}, kNoRecord);
  graph.compile();
  EXPECT_EQ(graph.barriersBefore(1).imageBarriers.size(), 1u);
  EXPECT_TRUE(graph.barriersBefore(2).imageBarriers.empty());
}

TEST(RenderGraph, ReadOnlyImportNeedsNoBarrierInAnyStage) {
  RenderGraph graph;
  // Uploaded earlier and already synchronized (the uploader's own barrier): nothing to wait for.
  const ImageHandle handle =
      graph.importImage(colorImage("environment", 0x1000, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL));
  graph.addPass("fragment read", {{handle, Use::SampledFragment}}, {}, kNoRecord);
  graph.addPass("compute read", {{handle, Use::SampledCompute}}, {}, kNoRecord);
  graph.compile();
  EXPECT_TRUE(graph.barriersBefore(0).imageBarriers.empty());
  EXPECT_TRUE(graph.barriersBefore(1).imageBarriers.empty());
  EXPECT_EQ(graph.finalState(handle).stages, kFragmentShader | kComputeShader);
}

TEST(RenderGraph, ReadInAStageNotYetSynchronizedNeedsBarrier) {
  RenderGraph graph;
  const ImportedImage image = colorImage("bloom", 0x1000);
  const ImageHandle handle = graph.importImage(image);
  graph.addPass("write", {{handle, Use::ColorAttachmentWrite}}, {}, kNoRecord);
  graph.addPass("fragment read", {{handle, Use::SampledFragment}}, {}, kNoRecord);
  graph.addPass("compute read", {{handle, Use::SampledCompute}}, {}, kNoRecord);
  graph.addPass("fragment read again", {{handle, Use::SampledFragment}}, {}, kNoRecord);
  graph.compile();
  const VkImageLayout shaderRead = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
  // Source: the colour write, chained through the fragment stage that the transition was ordered before.
  expectImageBarrier(graph.barriersBefore(2), image,
                     {shaderRead, shaderRead, kColorOutput | kFragmentShader,
                      VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, kComputeShader, kSampled});
  EXPECT_TRUE(graph.barriersBefore(3).imageBarriers.empty());
}

TEST(RenderGraph, WriteAfterSampledReadWaitsForReaders) {
  RenderGraph graph;
  const ImportedImage image = colorImage("history", 0x1000);
  const ImageHandle handle = graph.importImage(image);
  graph.addPass("write", {{handle, Use::ColorAttachmentWrite}}, {}, kNoRecord);
  graph.addPass("read", {{handle, Use::SampledFragment}}, {}, kNoRecord);
  graph.addPass("compute read", {{handle, Use::SampledCompute}}, {}, kNoRecord);
  graph.addPass("rewrite", {{handle, Use::ColorAttachmentWrite}}, {}, kNoRecord);
  graph.compile();
  expectImageBarrier(graph.barriersBefore(3), image,
                     {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                      kColorOutput | kFragmentShader | kComputeShader, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                      kColorOutput, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
  // After the rewrite only the rewrite is outstanding.
  const AccessState final = graph.finalState(handle);
  EXPECT_EQ(final.layout, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  EXPECT_EQ(final.stages, kColorOutput);
  EXPECT_EQ(final.access, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
}

TEST(RenderGraph, WriteAfterWriteInTheSameLayout) {
  RenderGraph graph;
  const ImportedImage image = colorImage("accumulation", 0x1000, VK_IMAGE_LAYOUT_GENERAL);
  const ImageHandle handle = graph.importImage(image);
  graph.addPass("clear", {{handle, Use::StorageWriteCompute}}, {}, kNoRecord);
  graph.addPass("accumulate", {{handle, Use::StorageReadWriteCompute}}, {}, kNoRecord);
  graph.compile();
  // Already GENERAL with nothing before: the first write needs no barrier.
  EXPECT_TRUE(graph.barriersBefore(0).imageBarriers.empty());
  expectImageBarrier(
      graph.barriersBefore(1), image,
      {VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_GENERAL, kComputeShader, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
       kComputeShader, VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT});
}

TEST(RenderGraph, MergesTwoUsesOfOneImageInOnePass) {
  RenderGraph graph;
  const ImportedImage depth = depthImage("depth", 0x1000);
  const ImageHandle handle = graph.importImage(depth);
  graph.addPass("prepass", {{handle, Use::DepthAttachmentWrite}}, {}, kNoRecord);
  graph.addPass("forward", {{handle, Use::DepthAttachmentRead}, {handle, Use::SampledDepthFragment}}, {},
                kNoRecord);
  graph.addPass("compute", {{handle, Use::SampledDepthCompute}}, {}, kNoRecord);
  graph.compile();
  const PassBarriers& forward = graph.barriersBefore(1);
  ASSERT_EQ(forward.imageBarriers.size(), 1u);
  expectImageBarrier(
      forward, depth,
      {VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL, kFragmentTests,
       VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, kFragmentTests | kFragmentShader,
       VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | kSampled});
  // Compute was not in the merged barrier's destination: it needs its own.
  expectImageBarrier(graph.barriersBefore(2), depth,
                     {VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL,
                      kFragmentTests | kFragmentShader, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                      kComputeShader, kSampled});
}

TEST(RenderGraph, FinalPresentTransitionForSwapchainImage) {
  RenderGraph graph;
  ImportedImage swapchain = colorImage("swapchain", 0x1000);
  // Acquired: the acquire semaphore is waited at colour output, so the discard-transition must wait there.
  swapchain.initial.stages = kColorOutput;
  const ImageHandle handle = graph.importImage(swapchain);
  graph.addPass("tonemap", {{handle, Use::ColorAttachmentWrite}}, {}, kNoRecord);
  graph.addPass("ui", {{handle, Use::ColorAttachmentReadWrite}}, {}, kNoRecord);
  graph.finalUse(handle, Use::Present);
  graph.compile();
  const VkImageLayout color = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  const VkAccessFlags2 colorWrite = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
  expectImageBarrier(
      graph.barriersBefore(0), swapchain,
      {VK_IMAGE_LAYOUT_UNDEFINED, color, kColorOutput, VK_ACCESS_2_NONE, kColorOutput, colorWrite});
  expectImageBarrier(graph.barriersBefore(1), swapchain,
                     {color, color, kColorOutput, colorWrite, kColorOutput,
                      VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | colorWrite});
  const PassBarriers& final = graph.finalBarriers();
  ASSERT_EQ(final.imageBarriers.size(), 1u);
  expectImageBarrier(final, swapchain,
                     {color, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, kColorOutput, colorWrite,
                      VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE});
  EXPECT_EQ(graph.finalState(handle).layout, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
}

TEST(RenderGraph, BufferReadAfterComputeWrite) {
  RenderGraph graph;
  const ImportedBuffer lights = storageBuffer("light list", 0x1000, 4096);
  const BufferHandle handle = graph.importBuffer(lights);
  graph.addPass("light culling", {}, {{handle, Use::StorageBufferWriteCompute}}, kNoRecord);
  graph.addPass("shading", {}, {{handle, Use::StorageBufferReadGraphics}}, kNoRecord);
  graph.addPass("shading again", {}, {{handle, Use::StorageBufferReadGraphics}}, kNoRecord);
  graph.compile();
  EXPECT_TRUE(graph.barriersBefore(0).bufferBarriers.empty());
  const PassBarriers& shading = graph.barriersBefore(1);
  EXPECT_TRUE(shading.imageBarriers.empty());
  ASSERT_EQ(shading.bufferBarriers.size(), 1u);
  const VkBufferMemoryBarrier2& barrier = shading.bufferBarriers[0];
  EXPECT_EQ(barrier.sType, VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2);
  EXPECT_EQ(barrier.pNext, nullptr);
  EXPECT_EQ(barrier.buffer, lights.buffer);
  EXPECT_EQ(barrier.srcStageMask, kComputeShader);
  EXPECT_EQ(barrier.srcAccessMask, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  EXPECT_EQ(barrier.dstStageMask, VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | kFragmentShader);
  EXPECT_EQ(barrier.dstAccessMask, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
  EXPECT_EQ(barrier.srcQueueFamilyIndex, VK_QUEUE_FAMILY_IGNORED);
  EXPECT_EQ(barrier.dstQueueFamilyIndex, VK_QUEUE_FAMILY_IGNORED);
  EXPECT_EQ(barrier.offset, 0u);
  EXPECT_EQ(barrier.size, 4096u);
  EXPECT_TRUE(graph.barriersBefore(2).bufferBarriers.empty());
}

TEST(RenderGraph, BufferWriteAfterReadWaitsForReaders) {
  RenderGraph graph;
  const BufferHandle handle = graph.importBuffer(storageBuffer("particles", 0x1000, 256));
  graph.addPass("draw", {}, {{handle, Use::StorageBufferReadGraphics}}, kNoRecord);
  graph.addPass("simulate", {}, {{handle, Use::StorageBufferWriteCompute}}, kNoRecord);
  graph.compile();
  EXPECT_TRUE(graph.barriersBefore(0).bufferBarriers.empty());
  ASSERT_EQ(graph.barriersBefore(1).bufferBarriers.size(), 1u);
  const VkBufferMemoryBarrier2& barrier = graph.barriersBefore(1).bufferBarriers[0];
  EXPECT_EQ(barrier.srcStageMask, VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | kFragmentShader);
  EXPECT_EQ(barrier.srcAccessMask, VK_ACCESS_2_NONE);  // WAR: an execution dependency suffices
  EXPECT_EQ(barrier.dstStageMask, kComputeShader);
  EXPECT_EQ(barrier.dstAccessMask, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
}

TEST(RenderGraph, CompileIsIdempotent) {
  SeedFrame frame;
  frame.graph.compile();
  std::vector<PassBarriers> first;
  for (std::size_t pass = 0; pass < frame.graph.passCount(); ++pass)
    first.push_back(frame.graph.barriersBefore(pass));
  const PassBarriers firstFinal = frame.graph.finalBarriers();
  const AccessState firstOutput = frame.graph.finalState(frame.outputHandle);
  frame.graph.compile();
  for (std::size_t pass = 0; pass < frame.graph.passCount(); ++pass) {
    EXPECT_TRUE(samePassBarriers(first[pass], frame.graph.barriersBefore(pass)))
        << frame.graph.passName(pass);
  }
  EXPECT_TRUE(samePassBarriers(firstFinal, frame.graph.finalBarriers()));
  const AccessState secondOutput = frame.graph.finalState(frame.outputHandle);
  EXPECT_EQ(firstOutput.layout, secondOutput.layout);
  EXPECT_EQ(firstOutput.stages, secondOutput.stages);
  EXPECT_EQ(firstOutput.access, secondOutput.access);
}

TEST(RenderGraph, FinalStateCarriesIntoTheNextFrame) {
  ImportedImage image = colorImage("temporal history", 0x1000);
  AccessState carried;
  {
    RenderGraph frame;
    const ImageHandle handle = frame.importImage(image);
    frame.addPass("resolve", {{handle, Use::ColorAttachmentWrite}}, {}, kNoRecord);
    frame.compile();
    carried = frame.finalState(handle);
  }
  image.initial = carried;
  RenderGraph next;
  const ImageHandle handle = next.importImage(image);
  next.addPass("reproject", {{handle, Use::SampledFragment}}, {}, kNoRecord);
  next.compile();
  // Last frame's write is still outstanding: RAW with a transition.
  expectImageBarrier(next.barriersBefore(0), image,
                     {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                      kColorOutput, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, kFragmentShader, kSampled});
}

// Records calls made by execute() so that their order can be checked without a device.
std::vector<std::string>* executionLog = nullptr;

void VKAPI_PTR fakeBeginLabel(VkCommandBuffer, const VkDebugUtilsLabelEXT* label) {
  executionLog->push_back(std::string("label ") + label->pLabelName);
}
void VKAPI_PTR fakeEndLabel(VkCommandBuffer) { executionLog->push_back("end label"); }

class LoggingTimer final : public PassTimer {
 public:
  void beginPass(VkCommandBuffer, const std::string& name) override {
    executionLog->push_back("begin " + name);
  }
  void endPass(VkCommandBuffer) override { executionLog->push_back("end"); }
};

TEST(RenderGraph, ExecuteWrapsEachPassInLabelAndTimer) {
  std::vector<std::string> log;
  executionLog = &log;
  RenderGraph graph;
  // Read-only uses of a synchronized image: no barriers, so execute() records no Vulkan command.
  const ImageHandle handle =
      graph.importImage(colorImage("lut", 0x1000, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL));
  graph.addPass("first", {{handle, Use::SampledFragment}}, {},
                [&](VkCommandBuffer) { log.push_back("record first"); });
  graph.addPass("second", {{handle, Use::SampledFragment}}, {},
                [&](VkCommandBuffer) { log.push_back("record second"); });
  graph.setLabelFunctions(fakeBeginLabel, fakeEndLabel);
  graph.compile();
  LoggingTimer timer;
  graph.execute(reinterpret_cast<VkCommandBuffer>(std::uintptr_t{0x2000}), &timer);
  const std::vector<std::string> expected{"label first", "begin first",  "record first", "end",
                                          "end label",   "label second", "begin second", "record second",
                                          "end",         "end label"};
  EXPECT_EQ(log, expected);
  executionLog = nullptr;
}

TEST(RenderGraphDeathTest, ConflictingLayoutsInOnePassAbort) {
  RenderGraph graph;
  const ImageHandle handle = graph.importImage(colorImage("albedo", 0x1000));
  graph.addPass("feedback loop", {{handle, Use::ColorAttachmentWrite}, {handle, Use::SampledFragment}}, {},
                kNoRecord);
  EXPECT_DEATH(graph.compile(),
               "pass 'feedback loop'.*image 'albedo'.*COLOR_ATTACHMENT_OPTIMAL.*SHADER_READ_ONLY");
}

TEST(RenderGraphDeathTest, UnknownHandleAborts) {
  RenderGraph graph;
  graph.addPass("orphan", {{ImageHandle{7}, Use::SampledFragment}}, {}, kNoRecord);
  EXPECT_DEATH(graph.compile(), "pass 'orphan'.*unknown image handle 7");
}

TEST(RenderGraphDeathTest, BufferUseOnAnImageAborts) {
  RenderGraph graph;
  const ImageHandle handle = graph.importImage(colorImage("albedo", 0x1000));
  graph.addPass("confused", {{handle, Use::UniformRead}}, {}, kNoRecord);
  EXPECT_DEATH(graph.compile(), "pass 'confused'.*image 'albedo' as UniformRead");
}

TEST(RenderGraphDeathTest, ExecuteBeforeCompileAborts) {
  RenderGraph graph;
  graph.addPass("early", {}, {}, kNoRecord);
  EXPECT_DEATH(graph.execute(VK_NULL_HANDLE, nullptr), "execute\\(\\) before compile\\(\\)");
}

}  // namespace
}  // namespace salamander::frame
