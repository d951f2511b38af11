// Window mode on a real X server: ctest runs these under `xvfb-run -a` (test window_under_xvfb, see the
// end of tests/CMakeLists.txt). Without a display they skip, unless SALAMANDER_REQUIRE_DISPLAY is set
// (the xvfb wrapper sets it), in which case a missing or unusable display fails them. The controllers'
// and the shader compiler's tests need no display.
#include <gtest/gtest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <thread>

#include "gpu/pipelines.h"
#include "output/image_file.h"
#include "output/swapchain.h"
#include "output/window.h"
#include "passes/ibl_bake/environment.h"
#include "renderer/camera.h"
#include "scene/default_scene.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"
#include "support/test_paths.h"
#include "ui/camera_controller.h"
#include "ui/key_bindings.h"
#include "ui/shader_compiler.h"
#include "ui/window_session.h"

namespace salamander::test {
namespace {

// Waits for the X server poll every 10 ms, 3000 times (30 s) at most: Xvfb answers in milliseconds even on
// a busy machine, so the bound only ends a wait for a size that never comes.
constexpr int kWindowWaitAttempts = 3000;

bool displayRequired() { return std::getenv("SALAMANDER_REQUIRE_DISPLAY") != nullptr; }

class WindowTest : public GpuTest {
 protected:
  void SetUp() override {
    const bool display = std::getenv("DISPLAY") != nullptr || std::getenv("WAYLAND_DISPLAY") != nullptr;
    auto extensions = display ? output::Window::requiredInstanceExtensions()
                              : Result<std::vector<std::string>>(makeError("DISPLAY is not set"));
    if (!extensions) {
      if (displayRequired()) FAIL() << "no usable display: " << extensions.error().message;
      GTEST_SKIP() << "needs a display (ctest runs this under xvfb-run: window_under_xvfb): "
                   << extensions.error().message;
    }
    extensions_ = *extensions;
    GpuTest::SetUp();
  }
  gpu::ContextOptions contextOptions() const override {
    gpu::ContextOptions options = GpuTest::contextOptions();
    options.instanceExtensions = extensions_;
    options.presentation = true;
    return options;
  }

  // Processes events until the framebuffer has `size` (X servers resize asynchronously), for up to
  // kWindowWaitAttempts: far more than a busy machine's X server takes, only a guard against a size never set.
  static bool waitForSize(output::Window& window, VkExtent2D size) {
    for (int attempt = 0; attempt < kWindowWaitAttempts; ++attempt) {
      window.pollEvents();
      const VkExtent2D extent = window.framebufferExtent();
      if (extent.width == size.width && extent.height == size.height) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

  std::vector<std::string> extensions_;
};

struct SceneOnGpu {
  scene::CpuScene cpu;
  std::unique_ptr<upload::GpuScene> gpu;
  std::unique_ptr<passes::Environment> environment;
};

SceneOnGpu uploadDefaultScene(gpu::GpuContext& context) {
  SceneOnGpu scene;
  scene.cpu = scene::makeDefaultScene();
  auto uploaded = upload::GpuScene::upload(context, scene.cpu);
  EXPECT_TRUE(uploaded.ok());
  if (uploaded) scene.gpu = std::make_unique<upload::GpuScene>(std::move(uploaded).value());
  auto baked = passes::bakeEnvironment(context, testSky(),
                                       fastEnvironmentSettings());
  EXPECT_TRUE(baked.ok());
  if (baked) scene.environment = std::make_unique<passes::Environment>(std::move(baked).value());
  return scene;
}

double meanAbsoluteDifference(const output::ReadbackImage& a, const output::ReadbackImage& b, std::uint32_t x0,
                              std::uint32_t y0, std::uint32_t x1, std::uint32_t y1) {
  double sum = 0.0;
  std::size_t count = 0;
  for (std::uint32_t y = y0; y < y1; ++y) {
    for (std::uint32_t x = x0; x < x1; ++x) {
      for (int channel = 0; channel < 3; ++channel) {
        const std::size_t index = (static_cast<std::size_t>(y) * a.width + x) * 4 + channel;
        sum += std::abs(static_cast<int>(a.rgba8[index]) - static_cast<int>(b.rgba8[index]));
        ++count;
      }
    }
  }
  return count ? sum / static_cast<double>(count) : 0.0;
}

// 100 presented frames with the overlay, two resizes, a vsync toggle, minimise + restore, screenshots
// with and without the overlay, a shader reload, close; the fixture fails on any validation message.
TEST_F(WindowTest, PresentsResizesMinimizesRestoresAndCloses) {
  auto window = output::Window::create({.title = "salamander window test", .size = {480, 270}});
  ASSERT_TRUE(window.ok()) << window.error().message;
  SceneOnGpu scene = uploadDefaultScene(context());
  ASSERT_TRUE(scene.gpu && scene.environment);
  auto session = ui::WindowSession::create(context(), **window, *scene.gpu, *scene.environment,
                                           {.shadowResolution = 512, .vsync = true});
  ASSERT_TRUE(session.ok()) << session.error().message;
  ui::WindowSession& windowSession = **session;
  EXPECT_EQ(windowSession.swapchain().presentMode(), VK_PRESENT_MODE_FIFO_KHR);
  EXPECT_TRUE(windowSession.swapchain().format() == VK_FORMAT_B8G8R8A8_SRGB ||
              windowSession.swapchain().format() == VK_FORMAT_R8G8B8A8_SRGB)
      << "an sRGB swapchain format is preferred";
  EXPECT_GE(windowSession.swapchain().imageCount(), 2u);

  ui::CameraRig camera;
  camera.reset(renderer::fromSceneCamera(scene.cpu.cameras.front(), scene.cpu.bounds), scene.cpu.bounds);
  camera.setMode(ui::CameraMode::Orbit);
  renderer::RenderSettings settings;
  bool vsync = true;
  auto frame = [&](bool overlay, std::filesystem::path screenshot = {}) -> ui::FrameOutcome {
    (*window)->pollEvents();
    ui::OverlayModel model{.history = &windowSession.history(),
                           .memory = context().allocator().report(),
                           .scene = &scene.gpu->statistics,
                           .deviceName = context().capabilities().deviceName,
                           .extent = windowSession.swapchain().extent(),
                           .presentMode = output::presentModeName(windowSession.swapchain().presentMode()),
                           .settings = &settings,
                           .camera = &camera,
                           .vsync = &vsync,
                           .status = "window test"};
    ui::CameraInput input;
    input.rotating = true;  // orbits slowly around the scene: every frame differs, the scene stays in view
    input.cursorDelta = {1.0f, 0.0f};
    auto outcome = windowSession.renderFrame({.camera = camera.update(input, 1.0f / 60.0f),
                                              .settings = &settings,
                                              .overlay = overlay ? &model : nullptr,
                                              .seconds = 1.0f / 60.0f,
                                              .screenshotPath = screenshot});
    EXPECT_TRUE(outcome.ok()) << (outcome.ok() ? "" : outcome.error().message);
    return outcome.ok() ? *outcome : ui::FrameOutcome{};
  };

  std::uint32_t presented = 0;
  auto present = [&](std::uint32_t count) {
    for (std::uint32_t index = 0; index < count; ++index) presented += frame(true).presented ? 1 : 0;
  };
  present(40);
  EXPECT_EQ(presented, 40u);

  (*window)->setSize({400, 224});
  ASSERT_TRUE(waitForSize(**window, {400, 224})) << "the X server did not resize the window";
  present(20);
  EXPECT_EQ(windowSession.swapchain().extent().width, 400u);
  EXPECT_EQ(windowSession.renderer().extent().height, 224u);

  (*window)->setSize({960, 540});
  ASSERT_TRUE(waitForSize(**window, {960, 540}));
  present(20);
  EXPECT_EQ(windowSession.swapchain().extent().width, 960u);
  EXPECT_EQ(windowSession.renderer().extent().width, 960u);
  EXPECT_GE(windowSession.swapchainRecreations(), 2u);

  // Vsync off: MAILBOX or IMMEDIATE where the surface offers them (recreates the swapchain).
  windowSession.setVsync(false);
  present(5);
  const auto modes = windowSession.swapchain().supportedPresentModes();
  const bool hasFast = std::find(modes.begin(), modes.end(), VK_PRESENT_MODE_MAILBOX_KHR) != modes.end() ||
                       std::find(modes.begin(), modes.end(), VK_PRESENT_MODE_IMMEDIATE_KHR) != modes.end();
  if (hasFast) {
    EXPECT_NE(windowSession.swapchain().presentMode(), VK_PRESENT_MODE_FIFO_KHR);
  }
  windowSession.setVsync(true);
  present(5);
  EXPECT_EQ(windowSession.swapchain().presentMode(), VK_PRESENT_MODE_FIFO_KHR);

  // Minimise and restore. Without a window manager (plain Xvfb) iconifying may change nothing; either
  // way every frame must be presented or reported as minimised, never crash or stall.
  (*window)->iconify();
  for (int index = 0; index < 5; ++index) {
    (*window)->pollEvents();
    const ui::FrameOutcome outcome = frame(true);
    EXPECT_TRUE(outcome.presented || outcome.minimized);
    presented += outcome.presented ? 1 : 0;
  }
  (*window)->restore();
  present(5);

  // F11: fullscreen on the (Xvfb) monitor and back; each is a swapchain recreation at the new size.
  const VkExtent2D windowed = (*window)->framebufferExtent();
  (*window)->toggleFullscreen();
  for (int attempt = 0; attempt < kWindowWaitAttempts && (*window)->framebufferExtent().width == windowed.width;
       ++attempt) {
    (*window)->pollEvents();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE((*window)->fullscreen());
  present(2);
  EXPECT_EQ(windowSession.swapchain().extent().width, (*window)->framebufferExtent().width);
  (*window)->toggleFullscreen();
  ASSERT_TRUE(waitForSize(**window, windowed)) << "leaving fullscreen restores the window's size";
  present(2);
  EXPECT_EQ(windowSession.swapchain().extent().width, windowed.width);

  // The shaders' SPIR-V is read again; the session keeps rendering.
  const Status reloaded = windowSession.reloadRenderer();
  EXPECT_TRUE(reloaded.ok()) << (reloaded.ok() ? "" : reloaded.error().message);

  // Screenshots (the F12 path) of the same view without and with the overlay.
  const std::filesystem::path plainPath = outputDirectory() / "window_no_overlay.png";
  const std::filesystem::path overlayPath = outputDirectory() / "window_overlay.png";
  present(3);
  ui::FrameOutcome plain = frame(false, plainPath);
  ui::FrameOutcome withOverlay = frame(true, overlayPath);
  presented += (plain.presented ? 1 : 0) + (withOverlay.presented ? 1 : 0);
  ASSERT_TRUE(plain.screenshot && plain.screenshot->ok()) << (plain.screenshot ? plain.screenshot->error().message : "none");
  ASSERT_TRUE(withOverlay.screenshot && withOverlay.screenshot->ok());
  auto plainImage = output::readPng(plainPath);
  auto overlayImage = output::readPng(overlayPath);
  ASSERT_TRUE(plainImage.ok() && overlayImage.ok());
  ASSERT_EQ(plainImage->width, 960u);
  ASSERT_EQ(plainImage->height, 540u);
  // The sky at the top shows through where no overlay window is: bluish and bright.
  const std::size_t sky = (static_cast<std::size_t>(4) * plainImage->width + 480) * 4;
  EXPECT_GT(plainImage->rgba8[sky + 2], plainImage->rgba8[sky]) << "the plain screenshot should show the sky";
  // The statistics window covers the top-left corner: it darkens the sky there.
  EXPECT_GT(meanAbsoluteDifference(*plainImage, *overlayImage, 16, 16, 200, 80), 20.0)
      << "the overlay should be visible in the top-left corner";
  // Between the two pinned overlay windows, the images match (the camera turns a little between them).
  EXPECT_LT(meanAbsoluteDifference(*plainImage, *overlayImage, 440, 400, 520, 530), 12.0);

  EXPECT_GE(presented, 100u) << "at least 100 frames are presented";
  EXPECT_GE(windowSession.presentedFrames(), 100u);
  // Timings reached the overlay's history: every renderer pass plus the overlay pass (the skybox pass only
  // after fragment lighting: compute lighting writes the background itself).
  std::vector<std::string> names;
  for (const auto& series : windowSession.history().passes()) names.push_back(series.name);
  std::vector<const char*> expectedPasses = {"shadow cascades", "depth prepass", "gbuffer", "lighting", "tonemap", "overlay"};
  if (settings.lighting == renderer::LightingPath::Fragment) expectedPasses.push_back("skybox");
  for (const char* expected : expectedPasses) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << "no GPU time for pass " << expected;
  }

  (*window)->requestClose();
  (*window)->pollEvents();
  EXPECT_TRUE((*window)->shouldClose());
  session->reset();
}

// The R key's path end to end: a copy of tonemap.frag edited to output pure red is compiled by the
// ShaderCompiler into a copy of the shader folder, the renderer is recreated from it, and the presented
// image turns red; a broken edit is reported and the running shaders stay. The build's own sources
// and SPIR-V are never touched (SALAMANDER_SHADER_DIR points the pipelines at the copy).
TEST_F(WindowTest, EditedShaderIsRecompiledAndReloaded) {
  const std::filesystem::path sourceRoot = SALAMANDER_SOURCE_DIR;
  const std::filesystem::path tonemapSource = sourceRoot / "src" / "passes" / "tonemap" / "tonemap.frag";
  if (!std::filesystem::exists(tonemapSource)) GTEST_SKIP() << "needs the source tree at " << sourceRoot;
  const std::filesystem::path root = outputDirectory() / "window_reload";
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root / "src" / "tonemap");
  std::filesystem::copy(gpu::shaderDirectory(), root / "spv", std::filesystem::copy_options::recursive);
  ui::ShaderCompiler compiler(root / "src", sourceRoot / "shaders", root / "spv");
  if (!compiler.available()) GTEST_SKIP() << "glslc is not on PATH";
  struct ShaderDirectoryOverride {
    explicit ShaderDirectoryOverride(const std::filesystem::path& path) { setenv("SALAMANDER_SHADER_DIR", path.c_str(), 1); }
    ~ShaderDirectoryOverride() { unsetenv("SALAMANDER_SHADER_DIR"); }
  } shaderDirectory(root / "spv");

  auto window = output::Window::create({.title = "salamander reload test", .size = {192, 108}});
  ASSERT_TRUE(window.ok()) << window.error().message;
  SceneOnGpu scene = uploadDefaultScene(context());
  ASSERT_TRUE(scene.gpu && scene.environment);
  auto session = ui::WindowSession::create(context(), **window, *scene.gpu, *scene.environment, {.shadowResolution = 256});
  ASSERT_TRUE(session.ok()) << session.error().message;
  const renderer::CameraState camera = renderer::fromSceneCamera(scene.cpu.cameras.front(), scene.cpu.bounds);
  const renderer::RenderSettings settings;
  auto centre = [&](const std::string& name) -> glm::ivec3 {
    const std::filesystem::path path = outputDirectory() / (name + ".png");
    auto outcome = (*session)->renderFrame({.camera = camera, .settings = &settings, .screenshotPath = path});
    EXPECT_TRUE(outcome.ok() && outcome->screenshot && outcome->screenshot->ok());
    auto image = output::readPng(path);
    EXPECT_TRUE(image.ok());
    if (!image) return glm::ivec3(-1);
    const std::size_t index = (static_cast<std::size_t>(image->height / 2) * image->width + image->width / 2) * 4;
    return {image->rgba8[index], image->rgba8[index + 1], image->rgba8[index + 2]};
  };
  const glm::ivec3 before = centre("window_reload_before");
  EXPECT_FALSE(before.r == 255 && before.g == 0 && before.b == 0);

  auto writeTonemap = [&](const std::string& from, const std::string& to, int secondsAhead) {
    std::ifstream input(tonemapSource);
    std::string text((std::istreambuf_iterator<char>(input)), std::istreambuf_iterator<char>());
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << "tonemap.frag no longer contains: " << from;
    text.replace(at, from.size(), to);
    const std::filesystem::path copy = root / "src" / "tonemap" / "tonemap.frag";
    std::ofstream(copy) << text;
    // Newer than every .spv in the copy, whatever the file system's time resolution.
    std::filesystem::last_write_time(copy, std::filesystem::file_time_type::clock::now() + std::chrono::seconds(secondsAhead));
  };

  writeTonemap("outColor = vec4(color, 1.0);", "outColor = vec4(1.0, 0.0, 0.0, 1.0);", 2);
  const ui::ShaderCompileReport compiled = compiler.compileChanged();
  ASSERT_TRUE(compiled.ok()) << compiled.messages;
  EXPECT_EQ(compiled.compiled, std::vector<std::string>{"tonemap.frag"});
  const Status reloaded = (*session)->reloadRenderer();
  ASSERT_TRUE(reloaded.ok()) << reloaded.error().message;
  EXPECT_EQ(centre("window_reload_red"), glm::ivec3(255, 0, 0)) << "the recompiled tone mapper draws pure red";

  writeTonemap("outColor = vec4(color, 1.0);", "outColor = vec4(color, 1.0) + missingFunction();", 4);
  const ui::ShaderCompileReport broken = compiler.compileChanged();
  EXPECT_FALSE(broken.ok());
  EXPECT_NE(broken.messages.find("missingFunction"), std::string::npos) << broken.messages;
  // What the application does on a failed compile: nothing is reloaded, the red shader keeps running.
  EXPECT_EQ(centre("window_reload_still_red"), glm::ivec3(255, 0, 0));
}

// A 0x0 framebuffer (what a minimised window reports on most platforms) creates no swapchain, acquires
// nothing, and recovers at the next real size.
TEST_F(WindowTest, ZeroSizedSurfaceHasNoSwapchainAndRecovers) {
  auto window = output::Window::create({.title = "salamander zero-size test", .size = {160, 90}});
  ASSERT_TRUE(window.ok()) << window.error().message;
  auto surface = (*window)->createSurface(context().instance());
  ASSERT_TRUE(surface.ok()) << surface.error().message;
  auto swapchain = output::Swapchain::create(context(), *surface, {0, 0}, {});
  ASSERT_TRUE(swapchain.ok()) << swapchain.error().message;
  EXPECT_FALSE((*swapchain)->valid());
  EXPECT_FALSE((*swapchain)->acquire(0).has_value());
  auto minimized = (*swapchain)->recreate({0, 0});
  ASSERT_TRUE(minimized.ok());
  EXPECT_FALSE(*minimized);
  auto restored = (*swapchain)->recreate((*window)->framebufferExtent());
  ASSERT_TRUE(restored.ok()) << restored.error().message;
  EXPECT_TRUE(*restored);
  EXPECT_TRUE((*swapchain)->valid());
  EXPECT_EQ((*swapchain)->extent().width, 160u);
  // Back to 0x0 after having had images: they are released again.
  auto again = (*swapchain)->recreate({0, 0});
  ASSERT_TRUE(again.ok());
  EXPECT_FALSE(*again);
  EXPECT_EQ((*swapchain)->imageCount(), 0u);
}

TEST(WindowKeyBindingsTest, NumberKeysTabAndTCycleViewsAndToneMappers) {
  renderer::RenderSettings settings;
  EXPECT_EQ(ui::applyKey(GLFW_KEY_2, 0, settings), ui::KeyAction::None);
  EXPECT_EQ(settings.debugView, shared::kViewAlbedo);
  ui::applyKey(GLFW_KEY_1, 0, settings);
  EXPECT_EQ(settings.debugView, shared::kViewFinal);
  ui::applyKey(GLFW_KEY_0, 0, settings);
  EXPECT_EQ(settings.debugView, shared::kViewShadowCascades);
  ui::applyKey(GLFW_KEY_TAB, 0, settings);
  ui::applyKey(GLFW_KEY_TAB, 0, settings);
  EXPECT_EQ(settings.debugView, shared::kViewLightCount);
  settings.debugView = shared::kViewSheenRoughness;
  ui::applyKey(GLFW_KEY_TAB, 0, settings);
  EXPECT_EQ(settings.debugView, shared::kViewScreenSpaceAmbientOcclusion);
  ui::applyKey(GLFW_KEY_TAB, 0, settings);
  EXPECT_EQ(settings.debugView, shared::kViewMeshlets);
  ui::applyKey(GLFW_KEY_TAB, 0, settings);
  EXPECT_EQ(settings.debugView, shared::kViewMotion);
  ui::applyKey(GLFW_KEY_TAB, 0, settings);
  EXPECT_EQ(settings.debugView, shared::kViewTransmission);
  ui::applyKey(GLFW_KEY_TAB, 0, settings);
  EXPECT_EQ(settings.debugView, shared::kViewThickness);
  ui::applyKey(GLFW_KEY_TAB, 0, settings);
  EXPECT_EQ(settings.debugView, shared::kViewFinal) << "Tab wraps around";
  ui::applyKey(GLFW_KEY_TAB, GLFW_MOD_SHIFT, settings);
  EXPECT_EQ(settings.debugView, shared::kViewThickness) << "Shift+Tab goes back";
  settings.tonemapper = shared::kTonemapReinhard;
  ui::applyKey(GLFW_KEY_T, 0, settings);
  EXPECT_EQ(settings.tonemapper, shared::kTonemapNone);
  ui::applyKey(GLFW_KEY_T, GLFW_MOD_SHIFT, settings);
  EXPECT_EQ(settings.tonemapper, shared::kTonemapReinhard);
  EXPECT_EQ(ui::applyKey(GLFW_KEY_F1, 0, settings), ui::KeyAction::ToggleOverlay);
  EXPECT_EQ(ui::applyKey(GLFW_KEY_GRAVE_ACCENT, 0, settings), ui::KeyAction::ToggleOverlay);
  EXPECT_EQ(ui::applyKey(GLFW_KEY_V, 0, settings), ui::KeyAction::ToggleVsync);
  EXPECT_EQ(ui::applyKey(GLFW_KEY_F11, 0, settings), ui::KeyAction::ToggleFullscreen);
  EXPECT_EQ(ui::applyKey(GLFW_KEY_F12, 0, settings), ui::KeyAction::Screenshot);
  EXPECT_EQ(ui::applyKey(GLFW_KEY_R, 0, settings), ui::KeyAction::ReloadShaders);
  EXPECT_EQ(ui::applyKey(GLFW_KEY_ESCAPE, 0, settings), ui::KeyAction::Quit);
  EXPECT_EQ(ui::applyKey(GLFW_KEY_SPACE, 0, settings), ui::KeyAction::ToggleAnimation);
  EXPECT_EQ(ui::applyKey(GLFW_KEY_W, 0, settings), ui::KeyAction::None) << "movement keys are polled, not pressed";
}

// Movement is speed x time: the same second of input at 10 and at 200 frames per second ends in the
// same place.
TEST(WindowCameraTest, FlyMotionIsFrameRateIndependent) {
  const scene::Bounds bounds{glm::vec3(-5.0f), glm::vec3(5.0f)};
  renderer::CameraState start;
  start.eye = {0.0f, 1.0f, 5.0f};
  start.target = {0.0f, 1.0f, 0.0f};
  ui::CameraInput input;
  input.forward = true;
  input.right = true;
  auto travel = [&](int framesPerSecond) {
    ui::FlyController fly;
    fly.reset(start, bounds);
    for (int index = 0; index < framesPerSecond; ++index) fly.update(input, 1.0f / static_cast<float>(framesPerSecond));
    return fly.camera().eye;
  };
  const glm::vec3 slow = travel(10);
  const glm::vec3 fast = travel(200);
  EXPECT_NEAR(glm::length(slow - fast), 0.0f, 1e-3f);
  ui::FlyController fly;
  fly.reset(start, bounds);
  EXPECT_NEAR(glm::length(slow - start.eye), fly.speed(), 1e-3f) << "one second at the base speed";
  // Looking straight ahead (-Z) and strafing right moves towards +X.
  EXPECT_GT(slow.x, 0.0f);
  EXPECT_LT(slow.z, start.eye.z);

  // Shift is 4x; the wheel changes the speed.
  input = {};
  input.forward = true;
  input.fast = true;
  fly.update(input, 0.5f);
  EXPECT_NEAR(glm::length(fly.camera().eye - start.eye), fly.speed() * 4.0f * 0.5f, 1e-3f);
  const float before = fly.speed();
  fly.update({.wheel = 2.0f}, 0.0f);
  EXPECT_GT(fly.speed(), before);

  // Mouse look turns the view; the pitch stays short of the poles.
  ui::CameraInput look;
  look.rotating = true;
  look.cursorDelta = {0.0f, -100000.0f};
  fly.update(look, 0.016f);
  const glm::vec3 forward = glm::normalize(fly.camera().target - fly.camera().eye);
  EXPECT_GT(forward.y, 0.99f);
  EXPECT_LT(forward.y, 1.0f);
}

TEST(WindowCameraTest, OrbitKeepsTheSceneCentreAndZoomsWithTheWheel) {
  const scene::Bounds bounds{glm::vec3(-2.0f, 0.0f, -2.0f), glm::vec3(2.0f, 2.0f, 2.0f)};
  renderer::CameraState start;
  start.eye = {0.0f, 3.0f, 8.0f};
  ui::OrbitController orbit;
  orbit.reset(start, bounds);
  const float distance = orbit.distance();
  ui::CameraInput drag;
  drag.rotating = true;
  drag.cursorDelta = {250.0f, 40.0f};
  orbit.update(drag, 0.016f);
  EXPECT_NEAR(glm::length(orbit.camera().eye - glm::vec3(0.0f, 1.0f, 0.0f)), distance, 1e-3f);
  EXPECT_EQ(orbit.camera().target, glm::vec3(0.0f, 1.0f, 0.0f));
  orbit.update({.wheel = 3.0f}, 0.016f);
  EXPECT_LT(orbit.distance(), distance) << "wheel up zooms in";

  // Switching modes hands the camera over without a jump.
  ui::CameraRig rig;
  rig.reset(start, bounds);
  rig.setMode(ui::CameraMode::Orbit);
  rig.update(drag, 0.016f);
  const glm::vec3 eye = rig.camera().eye;
  rig.setMode(ui::CameraMode::Fly);
  EXPECT_NEAR(glm::length(rig.camera().eye - eye), 0.0f, 1e-4f);
}

// R in the window: a broken shader is reported with glslc's message and leaves the old .spv in place; a
// fixed one replaces it. Runs on a copy in the test output folder, never on the build's shaders.
TEST(WindowShaderReloadTest, CompilesChangedShadersAndKeepsTheOldOnError) {
  const std::filesystem::path root = outputDirectory() / "shader_reload";
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root / "src" / "pass");
  std::filesystem::create_directories(root / "include");
  std::filesystem::create_directories(root / "spv");
  ui::ShaderCompiler compiler(root / "src", root / "include", root / "spv");
  if (!compiler.available()) GTEST_SKIP() << "glslc is not on PATH";
  const std::filesystem::path source = root / "src" / "pass" / "reload_probe.frag";
  const std::filesystem::path header = root / "include" / "probe_colour.glsl";
  const std::filesystem::path spirv = root / "spv" / "reload_probe.frag.spv";
  std::ofstream(header) << "const vec4 kProbeColour = vec4(1.0, 0.5, 0.25, 1.0);\n";
  std::ofstream(source) << "#version 460\n#include \"probe_colour.glsl\"\nlayout(location = 0) out vec4 colour;\n"
                           "void main() { colour = kProbeColour; }\n";
  ui::ShaderCompileReport first = compiler.compileChanged();
  ASSERT_TRUE(first.ok()) << first.messages;
  ASSERT_EQ(first.compiled, std::vector<std::string>{"reload_probe.frag"});
  ASSERT_TRUE(std::filesystem::exists(spirv));
  EXPECT_TRUE(compiler.changedSources().empty()) << "an up-to-date shader is not rebuilt";
  const auto goodTime = std::filesystem::last_write_time(spirv);

  // Touching only the included header makes the shader changed (newer than its .spv).
  std::filesystem::last_write_time(header, goodTime + std::chrono::seconds(2));
  EXPECT_EQ(compiler.changedSources().size(), 1u);

  std::ofstream(source) << "#version 460\nlayout(location = 0) out vec4 colour;\n"
                           "void main() { colour = undefinedThing; }\n";
  std::filesystem::last_write_time(source, goodTime + std::chrono::seconds(4));
  ui::ShaderCompileReport broken = compiler.compileChanged();
  EXPECT_FALSE(broken.ok());
  EXPECT_NE(broken.messages.find("undefinedThing"), std::string::npos) << broken.messages;
  EXPECT_EQ(std::filesystem::last_write_time(spirv), goodTime) << "the previous .spv must stay";

  std::ofstream(source) << "#version 460\nlayout(location = 0) out vec4 colour;\nvoid main() { colour = vec4(1.0); }\n";
  std::filesystem::last_write_time(source, goodTime + std::chrono::seconds(6));
  ui::ShaderCompileReport fixed = compiler.compileChanged();
  EXPECT_TRUE(fixed.ok()) << fixed.messages;
  EXPECT_GT(std::filesystem::last_write_time(spirv), goodTime);
}

}  // namespace
}  // namespace salamander::test
