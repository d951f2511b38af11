// GPU faults. Memory exhaustion, forced with ContextOptions::memoryCapBytes (the allocator refuses beyond
// the cap): upload, IBL bake, session creation and resize each end with an Error naming the exhaustion,
// never an abort, and leave no Vulkan object or allocation behind (the validation layer and the allocator's
// own shutdown check would report them). The caps are derived from what a run without a cap uses, so that
// each stage is the one that fails, whatever the allocator's block size. Device loss: a fatal VK_CHECK
// failure names the render-graph pass that was recorded last.
#include <chrono>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "frame/frame_ring.h"
#include "frame/render_graph.h"
#include "core/check.h"
#include "renderer/camera.h"
#include "scene/default_scene.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"
#include "support/test_scratch.h"

namespace salamander::test {
namespace {

enum class Stage { Upload, Bake, Session, Render, Resize, Done };

const char* stageName(Stage stage) {
  switch (stage) {
    case Stage::Upload: return "upload";
    case Stage::Bake: return "IBL bake";
    case Stage::Session: return "session creation";
    case Stage::Render: return "render";
    case Stage::Resize: return "resize";
    case Stage::Done: return "none";
  }
  return "?";
}

constexpr VkExtent2D kSmallExtent{64, 48};
// The HDR target alone is then 32 MiB: at least half an allocator block, so it always takes new memory.
constexpr VkExtent2D kHugeExtent{2048, 2048};

struct StageRun {
  VkExtent2D sessionExtent = kSmallExtent;
  bool renderAndResize = true;  // render 2 frames, resize to kHugeExtent (no frame at that size: slow here)
};

struct Outcome {
  Stage failed = Stage::Done;
  std::string message;
  std::vector<std::uint64_t> totals;  // the allocator's totalBytes after each stage that succeeded, in order
  std::uint32_t validationErrors = 0;
  std::uint32_t validationWarnings = 0;
};

// Runs the stages on a fresh context capped at `capBytes` (0: no cap) and stops at the first failure. The
// context is destroyed before returning, so the validation counts include what it reports at vkDestroyDevice.
Outcome runStages(std::uint64_t capBytes, const StageRun& run) {
  Outcome outcome;
  auto created = gpu::GpuContext::create({.validation = true, .memoryCapBytes = capBytes});
  EXPECT_TRUE(created.ok()) << created.error().message;
  if (!created) return outcome;
  std::unique_ptr<gpu::GpuContext> context = std::move(created).value();
  const auto counters = context->validationCounters();
  {
    auto fail = [&](Stage stage, const Error& error) {
      outcome.failed = stage;
      outcome.message = error.message;
    };
    auto record = [&] { outcome.totals.push_back(context->allocator().report().totalBytes); };
    const scene::CpuScene cpu = scene::makeDefaultScene();
    std::optional<upload::GpuScene> scene;
    std::optional<passes::Environment> environment;
    std::unique_ptr<output::HeadlessSession> session;  // declared last: destroyed first
    const renderer::CameraState camera = renderer::fromSceneCamera(cpu.cameras.front(), cpu.bounds);
    [&] {
      auto uploaded = upload::GpuScene::upload(*context, cpu);
      if (!uploaded) return fail(Stage::Upload, uploaded.error());
      scene.emplace(std::move(uploaded).value());
      record();
      auto baked = passes::bakeEnvironment(*context, scene::makeProceduralSky(glm::vec3(0.0f, 1.0f, 0.0f)),
                                           fastEnvironmentSettings());
      if (!baked) return fail(Stage::Bake, baked.error());
      environment.emplace(std::move(baked).value());
      record();
      auto createdSession = output::HeadlessSession::create(*context, *scene, *environment,
                                                            {.extent = run.sessionExtent, .shadowResolution = 256});
      if (!createdSession) return fail(Stage::Session, createdSession.error());
      session = std::move(createdSession).value();
      record();
      if (!run.renderAndResize) return;
      const renderer::RenderSettings settings;
      if (session->render(2, camera, settings).width != run.sessionExtent.width) {
        return fail(Stage::Render, {"a frame of the wrong size"});
      }
      record();
      if (auto resized = session->resize(kHugeExtent); !resized) {
        fail(Stage::Resize, resized.error());
        // After a failed resize the session keeps rendering at its old size.
        const output::ReadbackImage image = session->render(2, camera, settings);
        EXPECT_EQ(image.width, run.sessionExtent.width) << "a failed resize left the session inconsistent";
        EXPECT_EQ(session->extent().width, run.sessionExtent.width);
        return;
      }
      record();
    }();
  }
  context.reset();
  outcome.validationErrors = counters->errors.load();
  outcome.validationWarnings = counters->warnings.load();
  return outcome;
}

// A cap that lets every stage before `stage` finish and makes `stage` itself run out; nothing when that stage
// takes no new memory (what it allocates fits in blocks that earlier stages already hold).
std::optional<std::uint64_t> capFailing(const Outcome& uncapped, std::size_t stage) {
  const std::uint64_t before = stage == 0 ? 0 : uncapped.totals.at(stage - 1);
  const std::uint64_t after = uncapped.totals.at(stage);
  if (after <= before) return std::nullopt;
  return before + (after - before) / 2;
}

void printTotals(const char* label, const Outcome& outcome) {
  std::printf("%s, GPU memory after each stage (MiB):", label);
  for (std::uint64_t total : outcome.totals) std::printf(" %.1f", static_cast<double>(total) / (1 << 20));
  std::printf("\n");
}

TEST(MemoryExhaustion, EachStageFailsCleanlyWhenTheCapIsReached) {
  const auto start = std::chrono::steady_clock::now();
  // Two runs without a cap measure what each stage takes: one with a huge session, one that resizes to it.
  const StageRun hugeSession{.sessionExtent = kHugeExtent, .renderAndResize = false};
  const StageRun resizing{};
  const Outcome uncappedHuge = runStages(0, hugeSession);
  const Outcome uncappedResize = runStages(0, resizing);
  ASSERT_EQ(uncappedHuge.failed, Stage::Done) << uncappedHuge.message;
  ASSERT_EQ(uncappedResize.failed, Stage::Done) << uncappedResize.message;
  ASSERT_EQ(uncappedHuge.totals.size(), 3u);
  ASSERT_EQ(uncappedResize.totals.size(), 5u);
  EXPECT_EQ(uncappedHuge.validationErrors + uncappedResize.validationErrors, 0u);
  printTotals("huge session", uncappedHuge);
  printTotals("small session resized to huge", uncappedResize);

  struct Forced {
    Stage stage;
    const Outcome* uncapped;
    std::size_t index;
    StageRun run;
  };
  const Forced cases[] = {{Stage::Upload, &uncappedHuge, 0, hugeSession},
                          {Stage::Bake, &uncappedHuge, 1, hugeSession},
                          {Stage::Session, &uncappedHuge, 2, hugeSession},
                          {Stage::Resize, &uncappedResize, 4, resizing}};
  int forced = 0;
  for (const Forced& forcedCase : cases) {
    const std::optional<std::uint64_t> cap = capFailing(*forcedCase.uncapped, forcedCase.index);
    if (!cap) {
      std::printf("%s takes no new memory here: not forced\n", stageName(forcedCase.stage));
      continue;
    }
    SCOPED_TRACE(fmt::format("cap {} bytes, meant to fail the {}", *cap, stageName(forcedCase.stage)));
    const Outcome outcome = runStages(*cap, forcedCase.run);
    EXPECT_EQ(outcome.failed, forcedCase.stage) << "failed at: " << stageName(outcome.failed) << ": " << outcome.message;
    EXPECT_CONTAINS(outcome.message, "GPU memory exhausted");
    EXPECT_CONTAINS(outcome.message, "MiB cap in use");
    if (forcedCase.stage == Stage::Session || forcedCase.stage == Stage::Resize) {
      // The session's failures carry the allocator's report: what holds the memory.
      EXPECT_CONTAINS(outcome.message, "GPU memory when it failed");
      EXPECT_CONTAINS(outcome.message, "render targets");
    }
    EXPECT_EQ(outcome.validationErrors, 0u) << "validation errors or leaked objects after the failure";
    EXPECT_EQ(outcome.validationWarnings, 0u);
    std::printf("cap %.1f MiB: the %s failed: %s\n", static_cast<double>(*cap) / (1 << 20), stageName(outcome.failed),
                outcome.message.substr(0, outcome.message.find('\n')).c_str());
    ++forced;
  }
  // Upload, session creation and resize always take new memory (the 2048x2048 HDR target alone is 32 MiB).
  EXPECT_GE(forced, 3) << "too few stages could be forced to fail";
  std::printf("memory exhaustion runs: %.1f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

TEST(MemoryExhaustion, ATinyCapFailsTheFirstAllocation) {
  const Outcome outcome = runStages(1 << 20, {});
  EXPECT_EQ(outcome.failed, Stage::Upload) << outcome.message;
  EXPECT_CONTAINS(outcome.message, "GPU memory exhausted");
  EXPECT_EQ(outcome.validationErrors, 0u);
}

// --- device loss. A real VK_ERROR_DEVICE_LOST cannot be provoked on lavapipe; what matters is that the
// report of the fatal check names the pass, also after the graph that recorded it is gone (the loss
// surfaces at the submission or at a later wait). So: record real passes, destroy the graph, then fail a
// VK_CHECK with the result a lost device returns.
void recordPassesThenLoseTheDevice() {
  auto created = gpu::GpuContext::create({.validation = false});
  if (!created) std::abort();
  std::unique_ptr<gpu::GpuContext> context = std::move(created).value();
  frame::FrameRing ring(*context, 1);
  const frame::FrameRing::Frame frame = ring.begin();
  {
    frame::RenderGraph graph;
    graph.addPass("first pass", {}, {}, [](VkCommandBuffer) {});
    graph.addPass(std::string("exploding") + " pass", {}, {}, [](VkCommandBuffer) {});
    graph.compile();
    graph.execute(frame.commandBuffer, nullptr);
  }
  ring.submit(frame, {}, {});
  ring.waitAll();
  const VkResult lost = VK_ERROR_DEVICE_LOST;
  VK_CHECK(lost);
}

TEST(DeviceLost, TheReportNamesTheLastPassRecorded) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");  // the child re-executes: Vulkan's threads are not forked
  EXPECT_DEATH(recordPassesThenLoseTheDevice(), "VK_ERROR_DEVICE_LOST.*last pass recorded: exploding pass");
}

}  // namespace
}  // namespace salamander::test
