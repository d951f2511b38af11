// The overlay's widgets: a "Statistics" window (frame time, per-pass GPU time, memory, scene) on the
// left and a "Controls" window (render settings, camera, animation, window) on the right.
#include <imgui.h>

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>

#include "core/check.h"
#include "renderer/render_settings.h"
#include "ui/key_bindings.h"
#include "ui/overlay.h"

namespace salamander::ui {

namespace {

constexpr float kPanelWidth = 360.0f;

std::string bytesText(VkDeviceSize bytes) {
  char text[32];
  if (bytes >= (1ull << 30)) {
    std::snprintf(text, sizeof(text), "%.2f GiB", static_cast<double>(bytes) / (1ull << 30));
  } else if (bytes >= (1ull << 20)) {
    std::snprintf(text, sizeof(text), "%.1f MiB", static_cast<double>(bytes) / (1ull << 20));
  } else {
    std::snprintf(text, sizeof(text), "%.1f KiB", static_cast<double>(bytes) / 1024.0);
  }
  return text;
}

// The top of a time graph: a little above the 95th percentile, so one long frame (a screenshot, a
// shader reload) does not flatten everything else; such spikes are clipped.
float graphScale(const std::vector<float>& values) {
  if (values.empty()) return 1.0f;
  std::vector<float> sorted = values;
  const std::size_t index = std::min(sorted.size() - 1, sorted.size() * 95 / 100);
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(index), sorted.end());
  return std::max(sorted[index] * 1.25f, 1e-3f);
}

void frameSection(const OverlayModel& model) {
  const FrameHistory& history = *model.history;
  const double meanMs = history.meanCpuFrameMs();
  ImGui::Text("%.1f FPS  (%.2f ms)   %ux%u", meanMs > 0.0 ? 1000.0 / meanMs : 0.0, meanMs, model.extent.width,
              model.extent.height);
  ImGui::TextDisabled("%s%s%s", model.deviceName.c_str(), model.presentMode.empty() ? "" : ", present ",
                      model.presentMode.c_str());
  const std::vector<float>& cpu = history.cpuFrameMs();
  if (!cpu.empty()) {
    char label[48];
    std::snprintf(label, sizeof(label), "frame %.2f ms", cpu.back());
    ImGui::PlotLines("##frame", cpu.data(), static_cast<int>(cpu.size()), 0, label, 0.0f, graphScale(cpu),
                     ImVec2(ImGui::GetContentRegionAvail().x, 50.0f));
  }
}

void passesSection(const OverlayModel& model, std::string& selectedPass) {
  const FrameHistory& history = *model.history;
  const std::vector<gpu::PassTime>& passes = history.lastGpuFrame();
  if (passes.empty()) {
    ImGui::TextDisabled("no GPU timestamps yet (or the device has none)");
    return;
  }
  double total = 0.0;
  for (const gpu::PassTime& pass : passes) total += pass.milliseconds;
  if (ImGui::BeginTable("passes", 3, ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_RowBg)) {
    ImGui::TableSetupColumn("pass", ImGuiTableColumnFlags_WidthFixed, 120.0f);
    ImGui::TableSetupColumn("ms", ImGuiTableColumnFlags_WidthFixed, 64.0f);
    ImGui::TableSetupColumn("share", ImGuiTableColumnFlags_WidthStretch);
    for (const gpu::PassTime& pass : passes) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      if (ImGui::Selectable(pass.name.c_str(), selectedPass == pass.name, ImGuiSelectableFlags_SpanAllColumns)) {
        selectedPass = selectedPass == pass.name ? std::string() : pass.name;
      }
      ImGui::TableNextColumn();
      ImGui::Text("%.3f", pass.milliseconds);
      ImGui::TableNextColumn();
      ImGui::ProgressBar(total > 0.0 ? static_cast<float>(pass.milliseconds / total) : 0.0f, ImVec2(-FLT_MIN, 0.0f), "");
    }
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted("GPU total");
    ImGui::TableNextColumn();
    ImGui::Text("%.3f", total);
    ImGui::EndTable();
  }
  const std::vector<float>* series = &history.gpuFrameMs();
  for (const FrameHistory::Series& pass : history.passes()) {
    if (pass.name == selectedPass) series = &pass.milliseconds;
  }
  char label[96];
  std::snprintf(label, sizeof(label), "%s %.3f ms (click a pass)", selectedPass.empty() ? "GPU frame" : selectedPass.c_str(),
                series->empty() ? 0.0 : series->back());
  ImGui::PlotLines("##passHistory", series->data(), static_cast<int>(series->size()), 0, label, 0.0f,
                   graphScale(*series), ImVec2(ImGui::GetContentRegionAvail().x, 50.0f));
}

void memorySection(const gpu::MemoryReport& memory) {
  if (ImGui::BeginTable("heaps", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchSame)) {
    ImGui::TableSetupColumn("heap");
    ImGui::TableSetupColumn("used");
    ImGui::TableSetupColumn("blocks");
    ImGui::TableSetupColumn("budget");
    ImGui::TableHeadersRow();
    for (std::size_t index = 0; index < memory.heaps.size(); ++index) {
      const gpu::HeapReport& heap = memory.heaps[index];
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("%zu %s", index, (heap.flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT) ? "device" : "host");
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(bytesText(heap.usedBytes).c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(bytesText(heap.blockBytes).c_str());
      ImGui::TableNextColumn();
      if (heap.budgetBytes > 0) {
        ImGui::Text("%s / %s", bytesText(heap.driverUsageBytes).c_str(), bytesText(heap.budgetBytes).c_str());
      } else {
        ImGui::TextDisabled("of %s", bytesText(heap.size).c_str());
      }
    }
    ImGui::EndTable();
  }
  if (ImGui::BeginTable("categories", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchSame)) {
    for (std::size_t index = 0; index < memory.categories.size(); ++index) {
      const gpu::CategoryReport& category = memory.categories[index];
      if (category.allocationCount == 0) continue;
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(gpu::categoryName(static_cast<gpu::MemoryCategory>(index)));
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(bytesText(category.usedBytes).c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%u allocs", category.allocationCount);
    }
    ImGui::EndTable();
  }
  ImGui::Text("%u blocks (%s, %s used), %u dedicated", memory.blockCount, bytesText(memory.blockBytes).c_str(),
              bytesText(memory.blockUsedBytes).c_str(), memory.dedicatedCount);
  ImGui::Text("largest free range %s, fragmentation %.1f%%", bytesText(memory.largestFreeRange).c_str(),
              memory.fragmentation * 100.0);
}

void sceneSection(const OverlayModel& model) {
  if (model.scene == nullptr) return;
  const upload::GpuSceneStatistics& scene = *model.scene;
  ImGui::Text("%zu nodes, %zu primitives, %zu triangles", scene.nodes, scene.primitives, scene.triangles);
  ImGui::Text("%zu materials, %zu textures, %zu lights", scene.materials, scene.textures, model.lightCount);
  ImGui::Text("uploaded %s", bytesText(scene.uploadedBytes).c_str());
}

void settingsSection(renderer::RenderSettings& settings) {
  const char* view = renderer::debugViewName(settings.debugView);
  if (ImGui::BeginCombo("view (1-0, Tab)", view)) {
    for (std::uint32_t index = 0; index < kDebugViewCount; ++index) {
      if (ImGui::Selectable(renderer::debugViewName(index), index == settings.debugView)) settings.debugView = index;
    }
    ImGui::EndCombo();
  }
  if (ImGui::BeginCombo("tone map (T)", renderer::tonemapperName(settings.tonemapper))) {
    for (std::uint32_t index = 0; index < kTonemapperCount; ++index) {
      if (ImGui::Selectable(renderer::tonemapperName(index), index == settings.tonemapper)) settings.tonemapper = index;
    }
    ImGui::EndCombo();
  }
  ImGui::Checkbox("auto exposure", &settings.autoExposure);  // then the EV below is a compensation
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-FLT_MIN);
  ImGui::SliderFloat("##exposureEv", &settings.exposureEv, -10.0f, 10.0f, "EV %.2f");
  ImGui::SliderFloat("bloom", &settings.bloomStrength, 0.0f, 0.5f, "%.3f");  // 0: the bloom passes do not run
  // --aa: temporal (the default), FXAA or none; TAA starts a new history when switched on.
  int antiAliasing = static_cast<int>(settings.antiAliasing);
  ImGui::TextUnformatted("anti-aliasing");
  for (const renderer::AntiAliasing mode :
       {renderer::AntiAliasing::Taa, renderer::AntiAliasing::Fxaa, renderer::AntiAliasing::None}) {
    ImGui::SameLine();
    ImGui::RadioButton(renderer::antiAliasingName(mode), &antiAliasing, static_cast<int>(mode));
  }
  settings.antiAliasing = static_cast<renderer::AntiAliasing>(antiAliasing);
  ImGui::Checkbox("AO", &settings.ambientOcclusion);  // off: the ambient occlusion passes do not run
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-FLT_MIN);
  ImGui::SliderFloat("##aoRadius", &settings.ambientOcclusionRadius, 0.05f, 5.0f, "radius %.2f m", ImGuiSliderFlags_Logarithmic);
  ImGui::SliderFloat("AO strength", &settings.ambientOcclusionStrength, 0.0f, 4.0f, "%.2f");
  ImGui::Checkbox("sun", &settings.sun.enabled);
  ImGui::SliderFloat("azimuth", &settings.sun.azimuthDegrees, -180.0f, 180.0f, "%.0f deg");
  ImGui::SliderFloat("elevation", &settings.sun.elevationDegrees, -10.0f, 90.0f, "%.1f deg");
  ImGui::SliderFloat("sun lux", &settings.sun.illuminanceLux, 0.01f, 200000.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
  ImGui::Checkbox("shadows", &settings.shadows);
  ImGui::SameLine();
  ImGui::Checkbox("multi-scatter", &settings.multiScatter);
  ImGui::Checkbox("IBL", &settings.imageBasedLighting);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-FLT_MIN);
  ImGui::SliderFloat("##iblIntensity", &settings.iblIntensity, 0.0f, 4.0f, "IBL x%.2f");
  ImGui::SliderFloat("env rotation", &settings.environmentRotationDegrees, -180.0f, 360.0f, "%.0f deg");
  int lighting = settings.lighting == renderer::LightingPath::Compute ? 1 : 0;
  ImGui::TextUnformatted("lighting");
  ImGui::SameLine();
  ImGui::RadioButton("fragment", &lighting, 0);
  ImGui::SameLine();
  ImGui::RadioButton("compute", &lighting, 1);
  settings.lighting = lighting == 1 ? renderer::LightingPath::Compute : renderer::LightingPath::Fragment;
}

void cameraSection(CameraRig& camera) {
  int mode = camera.mode() == CameraMode::Fly ? 0 : 1;
  ImGui::RadioButton("fly", &mode, 0);
  ImGui::SameLine();
  ImGui::RadioButton("orbit (C)", &mode, 1);
  camera.setMode(mode == 0 ? CameraMode::Fly : CameraMode::Orbit);
  ImGui::SameLine();
  if (ImGui::Button("home (H)")) camera.home();
  const renderer::CameraState& state = camera.camera();
  ImGui::Text("eye %.2f %.2f %.2f  speed %.2f m/s", state.eye.x, state.eye.y, state.eye.z, camera.flySpeed());
  ImGui::TextDisabled("fly: WASD, Q/E down/up, right mouse look,\nwheel speed, Shift faster");
}

void animationSection(AnimationControls& animation) {
  if (ImGui::Button(animation.playing ? "pause (Space)" : "play (Space)")) animation.playing = !animation.playing;
  ImGui::SameLine();
  if (ImGui::Button("restart")) animation.time = 0.0;
  float time = static_cast<float>(animation.time);
  // The timeline shows the clock within the longest animation's loop; dragging sets the clock.
  if (animation.duration > 0.0f) time = std::fmod(std::max(time, 0.0f), animation.duration);
  if (ImGui::SliderFloat("time", &time, 0.0f, std::max(animation.duration, 1e-3f), "%.3f s")) animation.time = time;
  float speed = static_cast<float>(animation.speed);
  if (ImGui::SliderFloat("speed", &speed, -2.0f, 4.0f, "x%.2f")) animation.speed = speed;
  ImGui::Text("%zu animated nodes, CPU pose %.3f ms", animation.animatedNodes, animation.poseMilliseconds);
  if (animation.skinnedInstances + animation.morphedInstances > 0) {
    ImGui::Text("%zu joints, %zu skinned, %zu morphed (%zu targets)", animation.joints, animation.skinnedInstances,
                animation.morphedInstances, animation.morphTargets);
  }
  for (const AnimationControls::Entry& entry : animation.animations) {
    if (entry.playing) {
      ImGui::Text("%s  (%.2f s)", entry.name.c_str(), entry.duration);
    } else {
      ImGui::TextDisabled("%s  (%.2f s, not playing)", entry.name.c_str(), entry.duration);
    }
  }
  ImGui::TextDisabled("which animations play: --animation");
}

}  // namespace

void Overlay::build(OverlayModel& model) {
  SALAMANDER_CHECK(frameStarted_ && model.history != nullptr, "Overlay::build() needs newFrame() and a history");
  // Both windows are pinned to the top corners and fit their contents' height, so that they follow
  // resizes and leave the middle of the image free; sections collapse to make room.
  const ImGuiIO& io = ImGui::GetIO();
  const float width = std::min(kPanelWidth, std::max(io.DisplaySize.x * 0.5f - 12.0f, 160.0f));
  const float maximumHeight = std::max(io.DisplaySize.y - 16.0f, 64.0f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize;
  ImGui::SetNextWindowPos(ImVec2(8.0f, 8.0f), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(width, 0.0f), ImGuiCond_Always);
  ImGui::SetNextWindowSizeConstraints(ImVec2(width, 0.0f), ImVec2(width, maximumHeight));
  if (ImGui::Begin("Statistics", nullptr, flags)) {
    frameSection(model);
    if (ImGui::CollapsingHeader("GPU passes", ImGuiTreeNodeFlags_DefaultOpen)) passesSection(model, selectedPass_);
    if (ImGui::CollapsingHeader("Memory", ImGuiTreeNodeFlags_DefaultOpen)) memorySection(model.memory);
    if (ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) sceneSection(model);
  }
  ImGui::End();

  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - 8.0f, 8.0f), ImGuiCond_Always, ImVec2(1.0f, 0.0f));
  ImGui::SetNextWindowSize(ImVec2(width, 0.0f), ImGuiCond_Always);
  ImGui::SetNextWindowSizeConstraints(ImVec2(width, 0.0f), ImVec2(width, maximumHeight));
  if (ImGui::Begin("Controls", nullptr, flags)) {
    if (model.settings && ImGui::CollapsingHeader("Rendering", ImGuiTreeNodeFlags_DefaultOpen)) settingsSection(*model.settings);
    if (model.camera && ImGui::CollapsingHeader("Camera", ImGuiTreeNodeFlags_DefaultOpen)) cameraSection(*model.camera);
    if (model.animation && ImGui::CollapsingHeader("Animation", ImGuiTreeNodeFlags_DefaultOpen)) {
      animationSection(*model.animation);
    }
    if (model.vsync && ImGui::CollapsingHeader("Window", ImGuiTreeNodeFlags_DefaultOpen)) {
      ImGui::Checkbox("vsync (V)", model.vsync);
      ImGui::SameLine();
      if (ImGui::Button("reload shaders (R)")) model.reloadRequested = true;
      ImGui::SameLine();
      if (ImGui::Button("screenshot (F12)")) model.screenshotRequested = true;
      ImGui::TextDisabled("F1/` overlay, F11 fullscreen, Esc quit");
    }
    if (!model.status.empty()) ImGui::TextWrapped("%s", model.status.c_str());
    if (!model.error.empty()) {
      ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.35f, 1.0f));
      ImGui::TextWrapped("%s", model.error.c_str());
      ImGui::PopStyleColor();
    }
  }
  ImGui::End();
}

}  // namespace salamander::ui
