// 2 UPLOAD: CpuScene -> GpuScene. One device-local vertex buffer (read in shaders through its buffer device
// address), one index buffer, the material table, textures with full mip chains, samplers, and one
// descriptor set per material (lavapipe has no descriptor indexing). Draws are pre-sorted into the lists
// the passes consume. Immutable after upload, except the transforms of the draws an animation moves
// (UploadOptions::movingInstances, updateTransforms()).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/result.h"
#include "gpu/descriptors.h"
#include "gpu/resources.h"
#include "scene/cpu_scene.h"
#include "scene/deformation.h"
#include "upload/gpu_deformation.h"

namespace salamander::upload {

// One primitive of one mesh instance. The raster passes read `world` on the CPU when they record (push
// constants), the culling reads worldBounds, the visibility path copies them into its draw table. A deformed
// instance's draws read its posed vertices (vertexOffset) and are bounded by MeshInstance::deformedBounds.
struct GpuDraw {
  std::uint32_t firstIndex = 0;
  std::uint32_t indexCount = 0;
  std::int32_t vertexOffset = 0;
  std::uint32_t material = 0;  // index into the material table (the default material is last)
  glm::mat4 world{1.0f};
  // The world matrix of the frame before (the motion vectors of issue 14 will need it): equal to `world` for
  // a draw that does not move; updateTransforms() sets it to the world it replaces.
  glm::mat4 previousWorld{1.0f};
  scene::Bounds worldBounds;
  scene::Bounds objectBounds;  // the primitive's, for recomputing worldBounds
  std::uint32_t instance = 0;  // index into CpuScene::instances
  bool doubleSided = false;
  bool mirrored = false;
  scene::AlphaMode alphaMode = scene::AlphaMode::Opaque;
  // The material uses a KHR_materials_* shading extension (scene::MaterialExtensions::any): after the deferred
  // lighting, the forward materials pass redraws it with the layered material (passes/forward_materials).
  bool shadingExtensions = false;
  // Position in its list (opaqueDraws, blendDraws or transmissionDraws): the visibility buffer's draw id.
  std::uint32_t drawIndex = 0;
};

struct UploadTimings {
  double uploadMs = 0.0;  // buffers + textures (every mip copied from the CPU), waited
};

struct GpuSceneStatistics {
  std::size_t nodes = 0;
  std::size_t primitives = 0;
  std::size_t triangles = 0;  // as drawn (over instances)
  std::size_t materials = 0;
  std::size_t textures = 0;
  std::uint64_t uploadedBytes = 0;
  std::size_t movingDraws = 0;  // draws whose transforms an animation updates (UploadOptions::movingInstances)
};

struct UploadOptions {
  // How material textures are filtered (upload/material_samplers.h). Off (the default): as the file's glTF
  // samplers say, by OpenGL's definitions. On: as the Khronos Sample Viewer renders them (16x anisotropy,
  // and so linear filtering, on mipmapped samplers whose magFilter is not NEAREST and whose minFilter
  // blends levels), for comparisons with it (docs/FIDELITY.md).
  bool sampleViewerFiltering = false;
  // The instances (indices into CpuScene::instances, ascending) whose world matrix changes after upload:
  // scene::SceneAnimator::movingInstances(). Their draws are the ones updateTransforms() rewrites; empty for
  // a static scene, which then never costs anything per frame.
  std::span<const std::uint32_t> movingInstances;
  // The first pose of the deformed instances (SceneAnimator::deformationFrame()); null: posed from the
  // scene's node worlds and its mesh and node weights.
  const scene::DeformationFrame* deformation = nullptr;
};

class GpuScene {
 public:
  static Result<GpuScene> upload(gpu::GpuContext& context, const scene::CpuScene& scene,
                                 const UploadOptions& options = {});

  // The file's vertices, then the posed vertices of the deformed instances (upload/gpu_deformation.h).
  gpu::Buffer vertices;
  gpu::Buffer indices;   // also a storage buffer: the visibility path's resolve fetches triangles from it
  gpu::Buffer materials;  // MaterialData[]
  // uint per triangle of `indices`: its meshlet (scene::SceneMeshlets::triangleMeshlets; zeros for a scene
  // without meshlets), read by --view meshlets.
  gpu::Buffer meshletIds;
  std::vector<gpu::Image> textures;
  std::vector<gpu::UniqueSampler> samplers;  // [0] is the default sampler
  gpu::DescriptorTable materialTable;          // set layout "material textures"
  std::vector<VkDescriptorSet> materialSets;   // one per material table entry
  gpu::Buffer materialExtensions;              // MaterialExtensionData[], one per material table entry
  gpu::DescriptorTable extensionTable;         // set 3, "material extensions" (upload/material_extensions.h)
  std::vector<VkDescriptorSet> extensionSets;  // one per material table entry
  std::vector<GpuDraw> opaqueDraws;  // OPAQUE and MASK
  std::vector<GpuDraw> blendDraws;   // BLEND, sorted per frame by the forward pass
  // OPAQUE and MASK draws of KHR_materials_transmission materials: not in opaqueDraws (so neither in the
  // G-buffer, the depth prepass, the visibility buffer nor the shadow casters), drawn by the transmission
  // pass over a copy of the frame without them (passes/scene_copy, passes/transmission). A transmissive
  // BLEND material stays in blendDraws (layered, without the transmission term).
  std::vector<GpuDraw> transmissionDraws;
  std::vector<scene::Light> lights;
  std::vector<scene::Camera> cameras;
  scene::Bounds bounds;
  GpuDeformation deformation;  // skins and morph targets; empty when nothing deforms
  GpuSceneStatistics statistics;
  UploadTimings timings;

  // Where a moving draw is: in opaqueDraws, blendDraws or transmissionDraws, at `index`.
  enum class DrawList : std::uint8_t { Opaque, Blend, Transmission };
  struct DrawReference {
    DrawList list = DrawList::Opaque;
    std::uint32_t index = 0;
  };
  // Takes this frame's pose from `scene` (the CpuScene uploaded, posed since by its SceneAnimator): for every
  // moving draw previousWorld = world, then world, mirrored and worldBounds from its instance; bounds from
  // scene.bounds; transformVersion() advances. CPU only: the draws are read when a frame is recorded, so a
  // frame still in flight is not affected (its push constants are in its command buffer; the visibility
  // path copies the draw table through a per-slot staging buffer).
  void updateTransforms(const scene::CpuScene& scene);
  // Takes the deformed instances' new pose (SceneAnimator::deformationFrame(), after apply()); CPU only, the
  // skinning pass copies it into the frame slot's buffers when it records.
  void updateDeformation(const scene::DeformationFrame& frame);
  [[nodiscard]] std::span<const DrawReference> movingDraws() const { return movingDraws_; }
  [[nodiscard]] std::vector<GpuDraw>& drawList(DrawList list);
  [[nodiscard]] bool hasMovingOpaqueDraws() const { return movingOpaqueDraws_; }
  // Advances with every updateTransforms(): whoever caches something derived from the draws' transforms
  // (the shadow cache, the visibility draw table) compares it with the version it saw.
  [[nodiscard]] std::uint64_t transformVersion() const { return transformVersion_; }

 private:
  std::vector<DrawReference> movingDraws_;
  bool movingOpaqueDraws_ = false;
  std::uint64_t transformVersion_ = 0;
};

}  // namespace salamander::upload
