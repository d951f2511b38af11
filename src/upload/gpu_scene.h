// 2 UPLOAD: CpuScene -> GpuScene. One device-local vertex buffer (read in shaders through its buffer device
// address), one index buffer, the material table, textures with full mip chains, samplers, and one
// descriptor set per material (lavapipe has no descriptor indexing). Draws are pre-sorted into the lists
// the passes consume. Immutable after upload.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/result.h"
#include "gpu/descriptors.h"
#include "gpu/resources.h"
#include "scene/cpu_scene.h"

namespace salamander::upload {

struct GpuDraw {
  std::uint32_t firstIndex = 0;
  std::uint32_t indexCount = 0;
  std::int32_t vertexOffset = 0;
  std::uint32_t material = 0;  // index into the material table (the default material is last)
  glm::mat4 world{1.0f};
  scene::Bounds worldBounds;
  bool doubleSided = false;
  bool mirrored = false;
  scene::AlphaMode alphaMode = scene::AlphaMode::Opaque;
  std::uint32_t drawIndex = 0;  // position in its list (opaqueDraws or blendDraws): the visibility buffer's draw id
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
};

struct UploadOptions {
  // How material textures are filtered (upload/material_samplers.h). Off (the default): as the file's glTF
  // samplers say, by OpenGL's definitions. On: as the Khronos Sample Viewer renders them (16x anisotropy,
  // and so linear filtering, on mipmapped samplers whose magFilter is not NEAREST and whose minFilter
  // blends levels), for comparisons with it (docs/FIDELITY.md).
  bool sampleViewerFiltering = false;
};

class GpuScene {
 public:
  static Result<GpuScene> upload(gpu::GpuContext& context, const scene::CpuScene& scene,
                                 const UploadOptions& options = {});

  gpu::Buffer vertices;
  gpu::Buffer indices;   // also a storage buffer: the visibility path's resolve fetches triangles from it
  gpu::Buffer materials;  // MaterialData[]
  std::vector<gpu::Image> textures;
  std::vector<gpu::UniqueSampler> samplers;  // [0] is the default sampler
  gpu::DescriptorTable materialTable;          // set layout "material textures"
  std::vector<VkDescriptorSet> materialSets;   // one per material table entry
  std::vector<GpuDraw> opaqueDraws;  // OPAQUE and MASK
  std::vector<GpuDraw> blendDraws;   // BLEND, sorted per frame by the forward pass
  std::vector<scene::Light> lights;
  std::vector<scene::Camera> cameras;
  scene::Bounds bounds;
  GpuSceneStatistics statistics;
  UploadTimings timings;
};

}  // namespace salamander::upload
