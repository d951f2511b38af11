#include "app/report.h"

#include <algorithm>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/files.h"

namespace salamander::app {

namespace {

nlohmann::json summaryJson(const stats::Summary& summary) {
  return {{"min", summary.minimum}, {"median", summary.median}, {"p95", summary.p95}, {"max", summary.maximum},
          {"mean", summary.mean}, {"samples", summary.samples}};
}

std::string sceneName(const Options& options) { return options.scenePath.empty() ? "built-in default scene" : options.scenePath; }

}  // namespace

std::string formatReport(const RunReport& report) {
  const auto& capabilities = report.context->capabilities();
  const auto& statistics = report.scene->gpu.statistics;
  const LoadTimes& times = report.scene->times;
  std::string text;
  text += fmt::format("Salamander on {} ({})\n", capabilities.deviceName, capabilities.driverName);
  text += fmt::format("scene: {}: {} nodes, {} primitives, {} triangles, {} materials, {} textures, {} lights\n",
                      sceneName(*report.options), statistics.nodes, statistics.primitives, statistics.triangles,
                      statistics.materials, statistics.textures, report.lightCount);
  const scene::SceneMeshlets& meshlets = report.scene->cpu.meshlets;
  text += fmt::format("meshlets: {} ({:.1f} triangles a meshlet, at most {} vertices / {} triangles)\n",
                      meshlets.meshlets.size(), meshlets.trianglesPerMeshlet(), scene::kMeshletMaximumVertices,
                      scene::kMeshletMaximumTriangles);
  text += fmt::format("resolution {}x{}, lighting {}, G-buffer {}\n", report.options->width, report.options->height,
                      report.lightingPath, report.gbufferPath);
  const LoadedScene& loaded = *report.scene;
  if (!loaded.cpu.animations.empty()) {
    text += fmt::format("animation: {} of {} animations playing, {} animated nodes, {} moving draws, at {:.3f} s\n",
                        loaded.animator.activeAnimations().size(), loaded.cpu.animations.size(),
                        loaded.animator.animatedNodeCount(), statistics.movingDraws, loaded.animationTime);
  }
  const upload::DeformationStatistics& deformation = loaded.gpu.deformation.statistics;
  if (!loaded.gpu.deformation.empty()) {
    text += fmt::format("skinning: {} skins, {} joints, {} skinned and {} morphed instances, {} morph targets, "
                        "{} vertices posed a frame\n",
                        loaded.cpu.skins.size(), deformation.joints, deformation.skinnedInstances,
                        deformation.morphedInstances, deformation.morphTargets, deformation.vertices);
  }
  if (!loaded.poseMilliseconds.empty()) {
    std::vector<double> sorted = loaded.poseMilliseconds;
    std::sort(sorted.begin(), sorted.end());
    text += fmt::format("animation CPU pose per frame: median {:.3f} ms, max {:.3f} ms over {} frames\n",
                        sorted[sorted.size() / 2], sorted.back(), sorted.size());
  }
  text += fmt::format("load: parse {:.0f} ms, decode {:.0f} ms, process {:.0f} ms, upload {:.0f} ms, environment "
                      "{:.0f} ms (cube {:.0f}, irradiance {:.0f}, prefilter {:.0f}, BRDF LUT {:.0f}), total {:.0f} ms\n",
                      times.sceneParseMs, times.sceneDecodeMs, times.sceneProcessMs, times.uploadMs,
                      times.environmentLoadMs, times.environmentBake.cubeMs, times.environmentBake.irradianceMs,
                      times.environmentBake.prefilterMs, times.environmentBake.brdfLutMs, times.totalMs);
  text += report.frames->formatTable();
  text += "GPU memory:\n" + report.context->allocator().report().format();
  return text;
}

Status writeReportJson(const RunReport& report, const std::string& path) {
  const auto& capabilities = report.context->capabilities();
  const auto& statistics = report.scene->gpu.statistics;
  const LoadTimes& times = report.scene->times;
  nlohmann::json json;
  json["device"] = capabilities.deviceName;
  json["driver"] = capabilities.driverName;
  json["vulkanApi"] = fmt::format("{}.{}.{}", VK_API_VERSION_MAJOR(capabilities.apiVersion),
                                  VK_API_VERSION_MINOR(capabilities.apiVersion), VK_API_VERSION_PATCH(capabilities.apiVersion));
  json["resolution"] = {{"width", report.options->width}, {"height", report.options->height}};
  json["lightingPath"] = report.lightingPath;
  json["gbufferPath"] = report.gbufferPath;
  json["scene"] = {{"name", sceneName(*report.options)},  {"nodes", statistics.nodes},
                   {"primitives", statistics.primitives}, {"triangles", statistics.triangles},
                   {"materials", statistics.materials},   {"textures", statistics.textures},
                   {"lights", report.lightCount},
                   {"meshlets", report.scene->cpu.meshlets.meshlets.size()},
                   {"trianglesPerMeshlet", report.scene->cpu.meshlets.trianglesPerMeshlet()}};
  if (report.cameraPath != nullptr) json["cameraPath"] = report.cameraPath;
  const LoadedScene& loaded = *report.scene;
  nlohmann::json playing = nlohmann::json::array();
  for (const std::uint32_t index : loaded.animator.activeAnimations()) playing.push_back(index);
  const upload::DeformationStatistics& deformation = loaded.gpu.deformation.statistics;
  // Animation (issue 14): what plays, how much of the scene it moves, and the last frame's time.
  json["animation"] = {{"animations", loaded.cpu.animations.size()},
                       {"playing", playing},
                       {"animatedNodes", loaded.animator.animatedNodeCount()},
                       {"movingInstances", loaded.animator.movingInstances().size()},
                       {"movingDraws", statistics.movingDraws},
                       {"duration", loaded.animator.duration()},
                       {"time", loaded.animationTime},
                       {"skins", loaded.cpu.skins.size()},
                       {"joints", deformation.joints},
                       {"skinnedInstances", deformation.skinnedInstances},
                       {"morphedInstances", deformation.morphedInstances},
                       {"morphTargets", deformation.morphTargets},
                       {"posedVertices", deformation.vertices},
                       {"cpuPoseMs", loaded.poseMilliseconds}};
  json["loadMs"] = {{"parse", times.sceneParseMs},
                    {"decode", times.sceneDecodeMs},
                    {"process", times.sceneProcessMs},
                    {"upload", times.uploadMs},
                    {"environmentLoad", times.environmentLoadMs},
                    {"environmentCube", times.environmentBake.cubeMs},
                    {"irradiance", times.environmentBake.irradianceMs},
                    {"prefilter", times.environmentBake.prefilterMs},
                    {"brdfLut", times.environmentBake.brdfLutMs},
                    {"total", times.totalMs}};
  nlohmann::json passes = nlohmann::json::array();
  for (const auto& [name, summary] : report.frames->passSummaries()) {
    nlohmann::json pass = summaryJson(summary);
    pass["name"] = name;
    passes.push_back(pass);
  }
  json["gpuPassesMs"] = passes;
  json["gpuFrameMs"] = summaryJson(report.frames->gpuFrameSummary());
  json["cpuFrameMs"] = summaryJson(report.frames->cpuFrameSummary());
  const gpu::MemoryReport memory = report.context->allocator().report();
  nlohmann::json heaps = nlohmann::json::array();
  for (const gpu::HeapReport& heap : memory.heaps) {
    heaps.push_back({{"size", heap.size},
                     {"deviceLocal", (heap.flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT) != 0},
                     {"allocatorBytes", heap.blockBytes},
                     {"usedBytes", heap.usedBytes},
                     {"budgetBytes", heap.budgetBytes},
                     {"driverUsageBytes", heap.driverUsageBytes}});
  }
  nlohmann::json categories;
  for (std::size_t category = 0; category < memory.categories.size(); ++category) {
    categories[gpu::categoryName(static_cast<gpu::MemoryCategory>(category))] = {
        {"bytes", memory.categories[category].usedBytes}, {"allocations", memory.categories[category].allocationCount}};
  }
  json["memory"] = {{"heaps", heaps},
                    {"categories", categories},
                    {"blocks", memory.blockCount},
                    {"dedicatedAllocations", memory.dedicatedCount},
                    {"totalBytes", memory.totalBytes},
                    {"largestFreeRange", memory.largestFreeRange},
                    {"fragmentation", memory.fragmentation},
                    {"renderTargetBytes", report.renderTargetBytes}};
  return writeTextFile(path, json.dump(2) + "\n");
}

}  // namespace salamander::app
