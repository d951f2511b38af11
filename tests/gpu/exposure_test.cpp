// Automatic exposure (passes/exposure) on lavapipe, validation on:
//  - a uniform scene of known luminance (the white furnace: albedo-1 spheres in a uniform environment,
//    every pixel at the environment's radiance) adapts with the time constant: after one tau the
//    remaining difference in log2 is 1/e of the start's (within 2%), and after 8 tau the output is middle
//    grey (0.18) within 2%; the adaptation is deterministic per frame in headless (1/60 s a frame);
//  - pass level: NaN, infinite and negative pixels in the HDR image do not poison the histogram: the
//    measured luminance is the other pixels' exactly, the multiplier finite;
//  - with the setting off, the image is byte for byte the fixed-exposure one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/packing.hpp>

#include "gpu/resources.h"
#include "passes/exposure/exposure_pass.h"
#include "renderer/camera.h"
#include "scene/default_scene.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"

namespace salamander::test {
namespace {

class ExposureTest : public GpuTest {};

constexpr float kRadiance = 4.0f;  // the uniform environment: every pixel's luminance
constexpr float kTau = 0.25f;      // seconds; headless frames are 1/60 s

// The mean green value of the image (every pixel shows the environment's radiance, exposed).
double meanGreen(const output::ReadbackImage& image) {
  double sum = 0.0;
  for (std::size_t index = 1; index < image.rgbaFloat.size(); index += 4) sum += image.rgbaFloat[index];
  return sum / (double(image.width) * image.height);
}

TEST_F(ExposureTest, UniformSceneAdaptsToMiddleGreyWithTheTimeConstant) {
  const scene::CpuScene scene = scene::makeFurnaceScene(6);
  TestRender render = prepareRender(context(), scene, scene::makeUniformEnvironment(glm::vec3(kRadiance)), {96, 96});
  ASSERT_TRUE(render.session);
  const renderer::CameraState camera = renderer::fromSceneCamera(scene.cameras.front(), scene.bounds);
  renderer::RenderSettings settings = linearSettings();
  settings.sun.enabled = false;
  const output::ReadbackImage fixed = render.session->render(1, camera, settings);
  ASSERT_NEAR(meanGreen(fixed), 1.0, 1e-6) << "radiance 4 at exposure 1 clips to 1";

  settings.autoExposure = true;
  settings.exposureTimeConstantSeconds = kTau;
  // Start: the multiplier is 1 (middle grey maps to itself), so log2(output / 0.18) = log2(4 / 0.18).
  const double start = std::log2(kRadiance / passes::ExposurePass::kMiddleGrey);
  const std::uint32_t framesPerTau = std::uint32_t(std::lround(kTau * 60.0f));
  render.session->renderer().resetExposure();
  const output::ReadbackImage afterTau = render.session->render(framesPerTau, camera, settings);
  const double remaining = std::log2(meanGreen(afterTau) / passes::ExposurePass::kMiddleGrey);
  EXPECT_NEAR(remaining / start, std::exp(-1.0), 0.02) << "after one time constant, 1/e of the way is left";

  render.session->renderer().resetExposure();
  const output::ReadbackImage converged = render.session->render(8 * framesPerTau, camera, settings);
  saveForInspection(converged, "exposure_uniform_converged");
  const double grey = meanGreen(converged);
  EXPECT_NEAR(grey / passes::ExposurePass::kMiddleGrey, 1.0, 0.02) << "converged to middle grey";

  // The compensation shifts the result by exactly its EV.
  settings.exposureEv = 1.0f;
  const output::ReadbackImage compensated = render.session->render(1, camera, settings);
  EXPECT_NEAR(meanGreen(compensated) / grey, 2.0, 0.02);

  // Off again: the fixed exposure's image, byte for byte.
  settings = linearSettings();
  settings.sun.enabled = false;
  const output::ReadbackImage fixedAgain = render.session->render(1, camera, settings);
  EXPECT_EQ(std::memcmp(fixed.rgbaFloat.data(), fixedAgain.rgbaFloat.data(), fixed.rgbaFloat.size() * sizeof(float)), 0);
  std::printf("uniform luminance %.1f: after tau (%u frames) %.4f of the start's log2 difference left (1/e = %.4f); "
              "after 8 tau output %.5f (middle grey %.2f)\n",
              kRadiance, framesPerTau, remaining / start, std::exp(-1.0), grey, passes::ExposurePass::kMiddleGrey);
}

TEST_F(ExposureTest, NanAndInfinitePixelsDoNotPoisonTheHistogram) {
  constexpr std::uint32_t kSize = 64;
  constexpr float kValue = 2.0f;  // luminance 2: log2 = 1
  auto pass = passes::ExposurePass::create(context());
  ASSERT_TRUE(pass) << pass.error().message;
  auto hdr = gpu::Image::create(context(), {.format = VK_FORMAT_R16G16B16A16_SFLOAT,
                                            .extent = {kSize, kSize},
                                            .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                            .name = "exposure test hdr"});
  ASSERT_TRUE(hdr) << hdr.error().message;
  const VkDeviceSize bytes = VkDeviceSize(kSize) * kSize * 4 * sizeof(std::uint16_t);
  auto upload = gpu::Buffer::create(context(), {.size = bytes, .usage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                                .memory = gpu::MemoryUsage::Upload, .name = "exposure test upload"});
  auto readback = gpu::Buffer::create(context(), {.size = sizeof(shared::ExposureState),
                                                  .usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                  .memory = gpu::MemoryUsage::Readback, .name = "exposure test readback"});
  ASSERT_TRUE(upload && readback);
  std::vector<std::uint16_t> texels(std::size_t(kSize) * kSize * 4, glm::packHalf1x16(kValue));
  auto setPixel = [&](std::size_t pixel, float value) {
    for (int channel = 0; channel < 3; ++channel) texels[pixel * 4 + channel] = glm::packHalf1x16(value);
  };
  setPixel(100, std::numeric_limits<float>::quiet_NaN());
  setPixel(2000, std::numeric_limits<float>::infinity());
  setPixel(3000, -5.0f);
  texels[500 * 4 + 1] = glm::packHalf1x16(std::numeric_limits<float>::quiet_NaN());  // one NaN channel
  ASSERT_TRUE(std::isnan(glm::unpackHalf1x16(texels[100 * 4])));
  ASSERT_TRUE(std::isinf(glm::unpackHalf1x16(texels[2000 * 4])));
  std::memcpy(upload->mapped(), texels.data(), bytes);
  upload->flush();

  shared::ExposureState state{};
  for (int frame = 0; frame < 3; ++frame) {  // the histogram is zeroed between frames: each measures the same
    frame::RenderGraph graph;
    passes::TargetImage target{.handle = graph.importImage({.name = "exposure test hdr", .image = hdr->handle(),
                                                            .range = hdr->fullRange(), .initial = {}}),
                               .image = hdr->handle(), .view = hdr->view(), .format = hdr->format()};
    const frame::BufferHandle uploadHandle = graph.importBuffer({.name = "upload", .buffer = upload->handle(), .size = bytes});
    const frame::BufferHandle readbackHandle =
        graph.importBuffer({.name = "readback", .buffer = readback->handle(), .size = sizeof(shared::ExposureState)});
    const VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1}, .imageExtent = {kSize, kSize, 1}};
    graph.addPass("fill", {{target.handle, frame::Use::TransferDestination}}, {{uploadHandle, frame::Use::TransferSource}},
                  [&](VkCommandBuffer commandBuffer) {
                    vkCmdCopyBufferToImage(commandBuffer, upload->handle(), hdr->handle(),
                                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
                  });
    const frame::BufferHandle stateHandle = pass->importState(graph);
    // Time constant 0: the adapted value is this frame's measurement.
    pass->addTo(graph, target, {kSize, kSize}, {.frameSeconds = 1.0f / 60.0f, .timeConstantSeconds = 0.0f});
    const VkBuffer stateBuffer = pass->stateBuffer();
    graph.addPass("read", {}, {{stateHandle, frame::Use::TransferSource}, {readbackHandle, frame::Use::TransferDestination}},
                  [&](VkCommandBuffer commandBuffer) {
                    const VkBufferCopy copy{.srcOffset = 0, .dstOffset = 0, .size = sizeof(shared::ExposureState)};
                    vkCmdCopyBuffer(commandBuffer, stateBuffer, readback->handle(), 1, &copy);
                  });
    graph.finalUse(readbackHandle, frame::Use::HostRead);
    graph.compile();
    context().immediateSubmit([&](VkCommandBuffer commandBuffer) { graph.execute(commandBuffer, nullptr); }, "exposure test");
    pass->finishFrame(graph);
    readback->invalidate();
    std::memcpy(&state, readback->mapped(), sizeof(state));
    EXPECT_EQ(state.frames, std::uint32_t(frame + 1));
    EXPECT_TRUE(std::isfinite(state.multiplier) && std::isfinite(state.adaptedLog2Luminance));
    // The in-bin position is kept to 1/64 of a bin (1/8 EV): within 1/1024 EV.
    EXPECT_NEAR(state.targetLog2Luminance, std::log2(kValue), 2e-3) << "frame " << frame;
    EXPECT_NEAR(state.multiplier, passes::ExposurePass::kMiddleGrey / kValue, 1e-3) << "frame " << frame;
  }
  std::printf("NaN, inf, negative pixels among %u of luminance %.1f: measured log2 %.6f (exact %.6f), multiplier %.6f\n",
              kSize * kSize, kValue, state.targetLog2Luminance, std::log2(kValue), state.multiplier);
}

}  // namespace
}  // namespace salamander::test
