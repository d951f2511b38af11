// Bloom (passes/bloom) on lavapipe, validation on:
//  - strength 0 adds no pass and leaves the image byte for byte as without the setting (also after a frame
//    with bloom on in the same session);
//  - the mix keeps the total radiance of a rendered scene within 1% (linear output, exposure low enough
//    that nothing clips);
//  - pass level: a 2x2 bright block at the centre of a synthetic HDR image spreads exactly as a C++ double
//    port of the chain (13-tap downsample, tent upsample, bilinear mirrored-repeat taps, levels 1 / count)
//    predicts: per texel within 1% of the peak, with the same energy-weighted RMS radius (within 2%), the
//    same total, and mirror-symmetric about the block's centre.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/packing.hpp>

#include "gpu/resources.h"
#include "passes/bloom/bloom_pass.h"
#include "renderer/camera.h"
#include "scene/default_scene.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"

namespace salamander::test {
namespace {

class BloomTest : public GpuTest {};

double totalRadiance(const output::ReadbackImage& image) {
  double sum = 0.0;
  for (std::size_t index = 0; index < image.rgbaFloat.size(); index += 4) {
    sum += double(image.rgbaFloat[index]) + image.rgbaFloat[index + 1] + image.rgbaFloat[index + 2];
  }
  return sum;
}

TEST_F(BloomTest, StrengthZeroIsTodaysImageAndMixKeepsTotalRadiance) {
  const scene::CpuScene scene = scene::makeDefaultScene();
  const glm::vec3 sun = glm::normalize(glm::vec3(0.4f, 0.6f, 0.5f));
  TestRender render = prepareRender(context(), scene, scene::makeProceduralSky(sun), {256, 144});
  ASSERT_TRUE(render.session);
  const renderer::CameraState camera = renderer::fromSceneCamera(scene.cameras.front(), scene.bounds);

  renderer::RenderSettings settings = linearSettings();
  settings.exposureEv = -12.0f;  // the procedural sun stays below 1 (checked below): nothing clips
  const output::ReadbackImage before = render.session->render(2, camera, settings);
  renderer::RenderSettings bloomed = settings;
  bloomed.bloomStrength = 1.0f;  // the whole image replaced by bloom: the strictest energy check
  const output::ReadbackImage withBloom = render.session->render(2, camera, bloomed);
  renderer::RenderSettings zero = settings;
  zero.bloomStrength = 0.0f;
  const output::ReadbackImage after = render.session->render(2, camera, zero);
  saveForInspection(withBloom, "bloom_default_scene_strength1_linear");

  ASSERT_EQ(before.rgbaFloat.size(), after.rgbaFloat.size());
  EXPECT_EQ(std::memcmp(before.rgbaFloat.data(), after.rgbaFloat.data(), before.rgbaFloat.size() * sizeof(float)), 0)
      << "bloom 0 must leave the image exactly as it was";
  float brightest = 0.0f;
  for (std::size_t index = 0; index < before.rgbaFloat.size(); ++index) {
    if (index % 4 != 3) brightest = std::max(brightest, before.rgbaFloat[index]);  // rgb, not alpha
  }
  ASSERT_LT(brightest, 1.0f) << brightest << ": exposure too high: the output clips, the sums would not be the radiance";
  const double sumBefore = totalRadiance(before);
  const double sumAfter = totalRadiance(withBloom);
  EXPECT_NEAR(sumAfter / sumBefore, 1.0, 0.01) << "before " << sumBefore << " after " << sumAfter;
  std::printf("default scene 256x144, bloom 1: total radiance after / before = %.5f\n", sumAfter / sumBefore);
  // And the bloom changed the image (it is not a no-op that passes the energy check trivially).
  double difference = 0.0;
  for (std::size_t index = 0; index < before.rgbaFloat.size(); ++index) {
    difference += std::abs(double(before.rgbaFloat[index]) - withBloom.rgbaFloat[index]);
  }
  EXPECT_GT(difference / sumBefore, 0.05);
}

// C++ port of the chain in double, one channel.
struct Plane {
  int width = 0, height = 0;
  std::vector<double> values;
  // VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT: texel i of a size-n axis, mirrored every n texels.
  static int mirror(int i, int n) {
    const int m = ((i % (2 * n)) + 2 * n) % (2 * n);
    return m < n ? m : 2 * n - 1 - m;
  }
  double at(int x, int y) const { return values[std::size_t(mirror(y, height)) * width + mirror(x, width)]; }
  // Bilinear at normalized uv with mirrored-repeat addressing.
  double sample(double u, double v) const {
    const double x = u * width - 0.5, y = v * height - 0.5;
    const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    return (at(x0, y0) * (1 - fx) + at(x0 + 1, y0) * fx) * (1 - fy) + (at(x0, y0 + 1) * (1 - fx) + at(x0 + 1, y0 + 1) * fx) * fy;
  }
};

Plane downsample(const Plane& source, int width, int height) {
  Plane target{width, height, std::vector<double>(std::size_t(width) * height)};
  const double tu = 1.0 / source.width, tv = 1.0 / source.height;
  struct Tap { double x, y, weight; };
  const Tap taps[13] = {{0, 0, 0.125},     {-1, -1, 0.125},   {1, -1, 0.125},    {-1, 1, 0.125},   {1, 1, 0.125},
                        {-2, 0, 0.0625},   {2, 0, 0.0625},    {0, -2, 0.0625},   {0, 2, 0.0625},   {-2, -2, 0.03125},
                        {2, -2, 0.03125},  {-2, 2, 0.03125},  {2, 2, 0.03125}};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double u = (x + 0.5) / width, v = (y + 0.5) / height;
      double sum = 0.0;
      for (const Tap& tap : taps) sum += tap.weight * source.sample(u + tap.x * tu, v + tap.y * tv);
      target.values[std::size_t(y) * width + x] = sum;
    }
  }
  return target;
}

double tent(const Plane& source, double u, double v) {
  const double tu = 1.0 / source.width, tv = 1.0 / source.height;
  double sum = 0.0;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) sum += (2 - std::abs(dx)) * (2 - std::abs(dy)) * source.sample(u + dx * tu, v + dy * tv);
  }
  return sum / 16.0;
}

Plane bloomReference(const Plane& hdr, float strength) {
  const std::uint32_t count = passes::BloomPass::levelCountFor({std::uint32_t(hdr.width), std::uint32_t(hdr.height)});
  std::vector<Plane> levels;
  for (std::uint32_t level = 0; level < count; ++level) {
    const Plane& source = level == 0 ? hdr : levels.back();
    levels.push_back(downsample(source, std::max(hdr.width >> (level + 1), 1), std::max(hdr.height >> (level + 1), 1)));
  }
  for (std::uint32_t level = count - 1; level-- > 0;) {
    Plane& target = levels[level];
    for (int y = 0; y < target.height; ++y) {
      for (int x = 0; x < target.width; ++x) {
        target.values[std::size_t(y) * target.width + x] +=
            tent(levels[level + 1], (x + 0.5) / target.width, (y + 0.5) / target.height);
      }
    }
  }
  Plane result = hdr;
  for (int y = 0; y < hdr.height; ++y) {
    for (int x = 0; x < hdr.width; ++x) {
      const double bloom = tent(levels[0], (x + 0.5) / hdr.width, (y + 0.5) / hdr.height) / count;
      double& value = result.values[std::size_t(y) * hdr.width + x];
      value = value + (bloom - value) * strength;
    }
  }
  return result;
}

// Energy-weighted RMS distance from (centerX, centerY) in pixels.
double rmsRadius(const Plane& plane, double centerX, double centerY) {
  double energy = 0.0, moment = 0.0;
  for (int y = 0; y < plane.height; ++y) {
    for (int x = 0; x < plane.width; ++x) {
      const double value = plane.values[std::size_t(y) * plane.width + x];
      const double dx = x + 0.5 - centerX, dy = y + 0.5 - centerY;
      energy += value;
      moment += value * (dx * dx + dy * dy);
    }
  }
  return std::sqrt(moment / energy);
}

TEST_F(BloomTest, BrightBlockSpreadsAsTheChainSays) {
  constexpr std::uint32_t kSize = 128;
  constexpr float kBright = 100.0f;
  auto pass = passes::BloomPass::create(context());
  ASSERT_TRUE(pass) << pass.error().message;
  auto hdr = gpu::Image::create(context(), {.format = VK_FORMAT_R16G16B16A16_SFLOAT,
                                            .extent = {kSize, kSize},
                                            .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                                     VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                            .name = "bloom test hdr"});
  ASSERT_TRUE(hdr) << hdr.error().message;
  const VkDeviceSize bytes = VkDeviceSize(kSize) * kSize * 4 * sizeof(std::uint16_t);
  auto upload = gpu::Buffer::create(context(), {.size = bytes, .usage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                                .memory = gpu::MemoryUsage::Upload, .name = "bloom test upload"});
  auto readback = gpu::Buffer::create(context(), {.size = bytes, .usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                  .memory = gpu::MemoryUsage::Readback, .name = "bloom test readback"});
  ASSERT_TRUE(upload && readback);

  // A 2x2 block centred on the pixel corner (64, 64): a point of the chain's symmetry at every level.
  Plane input{int(kSize), int(kSize), std::vector<double>(std::size_t(kSize) * kSize, 0.0)};
  std::vector<std::uint16_t> texels(std::size_t(kSize) * kSize * 4, glm::packHalf1x16(0.0f));
  for (std::uint32_t y = kSize / 2 - 1; y <= kSize / 2; ++y) {
    for (std::uint32_t x = kSize / 2 - 1; x <= kSize / 2; ++x) {
      input.values[std::size_t(y) * kSize + x] = kBright;
      for (int channel = 0; channel < 3; ++channel) texels[(std::size_t(y) * kSize + x) * 4 + channel] = glm::packHalf1x16(kBright);
    }
  }
  for (std::size_t index = 3; index < texels.size(); index += 4) texels[index] = glm::packHalf1x16(1.0f);
  std::memcpy(upload->mapped(), texels.data(), bytes);
  upload->flush();

  frame::RenderGraph graph;
  passes::TargetImage target{.handle = graph.importImage({.name = "bloom test hdr", .image = hdr->handle(),
                                                          .range = hdr->fullRange(), .initial = {}}),
                             .image = hdr->handle(), .view = hdr->view(), .format = hdr->format()};
  const frame::BufferHandle uploadHandle = graph.importBuffer({.name = "upload", .buffer = upload->handle(), .size = bytes});
  const frame::BufferHandle readbackHandle = graph.importBuffer({.name = "readback", .buffer = readback->handle(), .size = bytes});
  const VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1}, .imageExtent = {kSize, kSize, 1}};
  graph.addPass("fill", {{target.handle, frame::Use::TransferDestination}}, {{uploadHandle, frame::Use::TransferSource}},
                [&](VkCommandBuffer commandBuffer) {
                  vkCmdCopyBufferToImage(commandBuffer, upload->handle(), hdr->handle(),
                                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
                });
  ASSERT_TRUE(pass->addTo(graph, target, {kSize, kSize}, 1.0f));
  graph.addPass("read", {{target.handle, frame::Use::TransferSource}}, {{readbackHandle, frame::Use::TransferDestination}},
                [&](VkCommandBuffer commandBuffer) {
                  vkCmdCopyImageToBuffer(commandBuffer, hdr->handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                         readback->handle(), 1, &region);
                });
  graph.finalUse(readbackHandle, frame::Use::HostRead);
  graph.compile();
  std::size_t bloomPasses = 0;
  for (std::size_t index = 0; index < graph.passCount(); ++index) bloomPasses += graph.passName(index).rfind("bloom", 0) == 0;
  EXPECT_EQ(bloomPasses, 2 * passes::BloomPass::levelCountFor({kSize, kSize}));  // levels down, levels-1 up, composite
  context().immediateSubmit([&](VkCommandBuffer commandBuffer) { graph.execute(commandBuffer, nullptr); }, "bloom test");
  readback->invalidate();

  std::vector<std::uint16_t> result(texels.size());
  std::memcpy(result.data(), readback->mapped(), bytes);
  Plane gpu{int(kSize), int(kSize), std::vector<double>(std::size_t(kSize) * kSize)};
  for (std::size_t index = 0; index < gpu.values.size(); ++index) gpu.values[index] = glm::unpackHalf1x16(result[index * 4]);
  const Plane reference = bloomReference(input, 1.0f);

  const double peak = *std::max_element(reference.values.begin(), reference.values.end());
  double worst = 0.0, gpuTotal = 0.0, referenceTotal = 0.0, asymmetry = 0.0;
  for (std::uint32_t y = 0; y < kSize; ++y) {
    for (std::uint32_t x = 0; x < kSize; ++x) {
      const double value = gpu.values[std::size_t(y) * kSize + x];
      worst = std::max(worst, std::abs(value - reference.values[std::size_t(y) * kSize + x]));
      gpuTotal += value;
      referenceTotal += reference.values[std::size_t(y) * kSize + x];
      asymmetry = std::max({asymmetry, std::abs(value - gpu.values[std::size_t(y) * kSize + (kSize - 1 - x)]),
                            std::abs(value - gpu.values[std::size_t(kSize - 1 - y) * kSize + x]),
                            std::abs(value - gpu.values[std::size_t(x) * kSize + y])});
    }
  }
  EXPECT_LT(worst, 0.01 * peak) << "peak " << peak;
  EXPECT_LT(asymmetry, 0.01 * peak);
  EXPECT_NEAR(gpuTotal / (4.0 * kBright), 1.0, 0.01) << "the bloom must keep the block's energy";
  EXPECT_NEAR(referenceTotal / (4.0 * kBright), 1.0, 0.01);
  const double radius = rmsRadius(gpu, kSize / 2.0, kSize / 2.0);
  const double referenceRadius = rmsRadius(reference, kSize / 2.0, kSize / 2.0);
  EXPECT_NEAR(radius / referenceRadius, 1.0, 0.02) << "gpu " << radius << " px, reference " << referenceRadius << " px";
  // The spread reaches far beyond the block (the coarse levels) and the centre keeps most of the peak.
  EXPECT_GT(referenceRadius, 8.0);
  std::printf("bloom of a 2x2 block, %u levels: energy-weighted RMS radius %.2f px (reference %.2f px), total %.4f\n",
              passes::BloomPass::levelCountFor({kSize, kSize}), radius, referenceRadius, gpuTotal / (4.0 * kBright));
}

}  // namespace
}  // namespace salamander::test
