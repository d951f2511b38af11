// 2 UPLOAD, skins and morph targets (issue 14): what the skinning pass (passes/skinning) reads. Each
// deformed primitive of each instance (scene/deformation.h) is one job; its posed vertices live in the
// scene's own vertex buffer after the file's vertices (GpuScene::vertices), so every geometry pass, both
// G-buffer paths and the no-BDA vertex stages read them like any other vertex: the draw's vertexOffset
// points at them. Those output vertices start as a copy of the base vertices (texture coordinates and
// colours are never rewritten); the pass rewrites positions, normals and tangents every frame.
// Immutable after upload except `frame`, the pose's CPU inputs (joint matrices, weights), which
// GpuScene::updateDeformation replaces and the skinning pass copies into its frame slot's buffers.
#pragma once

#include <cstdint>
#include <vector>

#include "gpu/resources.h"
#include "scene/cpu_scene.h"
#include "scene/deformation.h"
#include "shared/skinning_types.h"

namespace salamander::gpu {
class Uploader;
}

namespace salamander::upload {

// The most posed vertices a scene may have (72 bytes each on the GPU, plus 16 for the previous position).
inline constexpr std::uint64_t kMaxDeformedVertices = std::uint64_t{1} << 26;

// The jobs of a scene, before anything is uploaded.
struct DeformationPlan {
  std::vector<shared::DeformJob> jobs;
  std::vector<std::uint32_t> instanceFirstJob;  // per instance: its first job (then one per drawn primitive), or UINT32_MAX
  std::uint32_t outputVertexCount = 0;
  std::uint32_t maxJobVertices = 0;
};

// Jobs for every drawn primitive (indexCount > 0) of every deformed instance, in instance then primitive
// order; outputs from vertex `firstOutputVertex` on. Fails when the outputs exceed kMaxDeformedVertices.
Result<DeformationPlan> planDeformation(const scene::CpuScene& scene, const scene::DeformationLayout& layout,
                                        std::uint32_t firstOutputVertex);

struct DeformationStatistics {
  std::size_t skinnedInstances = 0;
  std::size_t morphedInstances = 0;
  std::size_t joints = 0;        // over the skins of the scene
  std::size_t morphTargets = 0;  // over the deformed instances' meshes
  std::size_t vertices = 0;      // posed a frame
};

struct GpuDeformation {
  gpu::Buffer influences;         // SkinInfluenceData[]
  gpu::Buffer morphDeltas;        // MorphDeltaData[]
  gpu::Buffer jobs;               // DeformJob[]
  gpu::Buffer previousPositions;  // vec4 per output vertex: where each was the frame before
  std::uint32_t jobCount = 0;
  // The vertex buffer index of the first posed vertex: previousPositions[v - firstPosedVertex] is posed
  // vertex v's previous position, and a draw whose vertexOffset is at or after it is deformed.
  std::uint32_t firstPosedVertex = 0;
  std::uint32_t maxJobVertices = 0;
  std::uint32_t jointMatrixCount = 0;
  std::uint32_t weightCount = 0;
  scene::DeformationFrame frame;  // the current pose
  std::uint64_t version = 0;      // advances with every new pose
  DeformationStatistics statistics;
  [[nodiscard]] bool empty() const { return jobCount == 0; }
};

// Uploads the influences, deltas and jobs of `plan`, copies each job's base vertices to its outputs in
// `vertices` (sized for them by the caller), and keeps `initial` as the first pose.
Result<GpuDeformation> uploadDeformation(gpu::GpuContext& context, gpu::Uploader& uploader,
                                         const scene::CpuScene& scene, const scene::DeformationLayout& layout,
                                         DeformationPlan plan, const scene::DeformationFrame& initial,
                                         const gpu::Buffer& vertices);

}  // namespace salamander::upload
