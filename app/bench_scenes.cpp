#include "app/bench_scenes.h"

#include <charconv>
#include <chrono>

#include <glm/gtc/matrix_transform.hpp>

#include "core/log.h"
#include "renderer/camera.h"
#include "scene/deformation.h"
#include "scene/gltf_loader.h"

namespace salamander::app {

namespace {
constexpr std::string_view kStressPrefix = "stress:";
constexpr std::uint32_t kMaximumGridSize = 256;

double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

Result<std::optional<StressSceneSpec>> parseStressScene(const std::string& scenePath) {
  if (!scenePath.starts_with(kStressPrefix)) return std::optional<StressSceneSpec>{};
  const std::string rest = scenePath.substr(kStressPrefix.size());
  const auto colon = rest.rfind(':');
  if (colon == std::string::npos || colon == 0) return makeError("{}: expected stress:MODEL:N", scenePath);
  StressSceneSpec spec{.modelPath = rest.substr(0, colon)};
  const std::string count = rest.substr(colon + 1);
  const auto [end, error] = std::from_chars(count.data(), count.data() + count.size(), spec.gridSize);
  if (error != std::errc{} || end != count.data() + count.size() || spec.gridSize == 0 ||
      spec.gridSize > kMaximumGridSize) {
    return makeError("{}: N must be 1..{}", scenePath, kMaximumGridSize);
  }
  return std::optional<StressSceneSpec>{spec};
}

scene::CpuScene instanceGrid(scene::CpuScene model, std::uint32_t gridSize) {
  scene::CpuScene grid = std::move(model);
  const scene::Bounds single = grid.bounds.valid() ? grid.bounds : scene::Bounds{glm::vec3(-0.5f), glm::vec3(0.5f)};
  const glm::vec3 size = single.maximum - single.minimum;
  const float spacing = 1.25f * std::max({size.x, size.y, 1e-3f});
  const std::vector<scene::MeshInstance> originals = std::move(grid.instances);
  grid.instances.clear();
  grid.instances.reserve(originals.size() * gridSize * gridSize);
  grid.bounds = {};
  const float half = 0.5f * static_cast<float>(gridSize - 1);
  for (std::uint32_t row = 0; row < gridSize; ++row) {
    for (std::uint32_t column = 0; column < gridSize; ++column) {
      const glm::vec3 offset = glm::vec3(static_cast<float>(column) - half, static_cast<float>(row) - half, 0.0f) * spacing;
      const glm::mat4 shift = glm::translate(glm::mat4(1.0f), offset);
      for (const scene::MeshInstance& original : originals) {
        scene::MeshInstance copy = original;
        copy.world = shift * original.world;
        copy.placement = shift * original.placement;
        grid.instances.push_back(copy);
      }
    }
  }
  scene::finishScenePose(grid);  // the copies' boxes (deformed ones from their joints) and the grid's bounds
  grid.name = grid.name + " x " + std::to_string(gridSize) + "^2";
  grid.lights.clear();
  // A camera on +Z framing the whole wall (the model's front faces +Z, as glTF's convention has it).
  const renderer::CameraState framing = renderer::frameBounds(grid.bounds, glm::radians(45.0f));
  grid.cameras = {scene::Camera{.name = "StressCamera",
                                .yfov = framing.yfov,
                                .znear = framing.znear,
                                .zfar = framing.zfar,
                                .world = glm::inverse(framing.view())}};
  return grid;
}

Result<std::unique_ptr<LoadedScene>> loadBenchScene(gpu::GpuContext& context, const Options& options) {
  auto spec = parseStressScene(options.scenePath);
  if (!spec) return spec.error();
  if (!spec->has_value()) return loadScene(context, options);

  const auto start = std::chrono::steady_clock::now();
  auto loaded = std::make_unique<LoadedScene>();
  auto model = scene::loadGltf((*spec)->modelPath);
  if (!model) return model.error();
  for (const std::string& warning : model->warnings) log::warn("{}", warning);
  loaded->times.sceneParseMs = model->timings.parseMs;
  loaded->times.sceneDecodeMs = model->timings.decodeMs;
  const auto processStart = std::chrono::steady_clock::now();
  loaded->cpu = instanceGrid(std::move(model).value(), (*spec)->gridSize);
  loaded->times.sceneProcessMs = loaded->cpu.timings.processMs + millisecondsSince(processStart);
  // The model's animations play in every copy (one evaluation: the copies share the model's nodes).
  SALAMANDER_TRY(prepareAnimation(*loaded, options));

  auto gpu = upload::GpuScene::upload(context, loaded->cpu,
                                      {.movingInstances = loaded->animator.movingInstances(),
                                       .deformation = &loaded->animator.deformationFrame()});
  if (!gpu) return gpu.error();
  loaded->gpu = std::move(gpu).value();
  loaded->times.uploadMs = loaded->gpu.timings.uploadMs;

  const auto environmentStart = std::chrono::steady_clock::now();
  auto panorama = loadPanorama(options);
  if (!panorama) return panorama.error();
  loaded->times.environmentLoadMs = millisecondsSince(environmentStart);
  auto environment = passes::bakeEnvironment(context, *panorama,
                                             environmentSettingsFor(options, context.capabilities().isLavapipe));
  if (!environment) return environment.error();
  loaded->environment = std::move(environment).value();
  loaded->times.environmentBake = loaded->environment.timings;
  loaded->times.totalMs = millisecondsSince(start);
  return loaded;
}

}  // namespace salamander::app
