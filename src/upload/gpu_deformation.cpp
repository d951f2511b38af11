#include "upload/gpu_deformation.h"

#include <cstddef>
#include <limits>

#include "gpu/upload.h"

namespace salamander::upload {

namespace {

// The CPU records are uploaded byte for byte: their layouts are the shared structs'.
static_assert(sizeof(scene::SkinInfluence) == sizeof(shared::SkinInfluenceData));
static_assert(offsetof(scene::SkinInfluence, weights) == offsetof(shared::SkinInfluenceData, weights));
static_assert(sizeof(scene::MorphDelta) == sizeof(shared::MorphDeltaData));
static_assert(offsetof(scene::MorphDelta, normal) == offsetof(shared::MorphDeltaData, normal));
static_assert(offsetof(scene::MorphDelta, tangent) == offsetof(shared::MorphDeltaData, tangent));

template <typename T>
std::span<const std::uint8_t> bytesOf(const std::vector<T>& values) {
  return {reinterpret_cast<const std::uint8_t*>(values.data()), values.size() * sizeof(T)};
}

Result<gpu::Buffer> storageBuffer(gpu::GpuContext& context, std::size_t bytes, const std::string& name) {
  return gpu::Buffer::create(context, {.size = std::max<std::size_t>(bytes, 16),
                                       .usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                                VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                       .category = gpu::MemoryCategory::Geometry,
                                       .name = name});
}

}  // namespace

Result<DeformationPlan> planDeformation(const scene::CpuScene& scene, const scene::DeformationLayout& layout,
                                        std::uint32_t firstOutputVertex) {
  DeformationPlan plan;
  plan.instanceFirstJob.assign(scene.instances.size(), std::numeric_limits<std::uint32_t>::max());
  std::uint64_t output = firstOutputVertex;
  for (const std::uint32_t index : layout.deformedInstances) {
    const scene::MeshInstance& instance = scene.instances[index];
    plan.instanceFirstJob[index] = static_cast<std::uint32_t>(plan.jobs.size());
    for (const scene::Primitive& primitive : scene.meshes[static_cast<std::size_t>(instance.mesh)].primitives) {
      if (primitive.indexCount == 0) continue;
      if (output + primitive.vertexCount - firstOutputVertex > kMaxDeformedVertices ||
          output + primitive.vertexCount > std::uint64_t{std::numeric_limits<std::int32_t>::max()}) {
        return makeError("'{}': the skinned and morphed instances need more than {} posed vertices", scene.name,
                         kMaxDeformedVertices);
      }
      const bool skinned = instance.skinned() && primitive.influenceSets > 0;
      const std::int32_t weightOffset = layout.instanceWeightOffsets[index];
      plan.jobs.push_back(shared::DeformJob{
          .sourceVertex = primitive.vertexOffset,
          .outputVertex = static_cast<std::uint32_t>(output),
          .vertexCount = primitive.vertexCount,
          .influenceOffset = primitive.influenceOffset,
          .influenceSets = skinned ? primitive.influenceSets : 0u,
          .jointOffset = skinned ? layout.skinJointOffsets[static_cast<std::size_t>(instance.skin)] : 0u,
          .morphOffset = primitive.morphOffset,
          .morphTargetCount = weightOffset < 0 ? 0u : primitive.morphTargetCount,
          .weightOffset = weightOffset < 0 ? 0u : static_cast<std::uint32_t>(weightOffset),
          .previousOffset = static_cast<std::uint32_t>(output - firstOutputVertex),
          .flags = primitive.flatNormals ? shared::kDeformFlatNormals : 0u,
          .jointCount = skinned ? static_cast<std::uint32_t>(scene.skins[static_cast<std::size_t>(instance.skin)].joints.size())
                                : 0u,
      });
      plan.maxJobVertices = std::max(plan.maxJobVertices, primitive.vertexCount);
      output += primitive.vertexCount;
    }
  }
  plan.outputVertexCount = static_cast<std::uint32_t>(output - firstOutputVertex);
  return plan;
}

Result<GpuDeformation> uploadDeformation(gpu::GpuContext& context, gpu::Uploader& uploader,
                                         const scene::CpuScene& scene, const scene::DeformationLayout& layout,
                                         DeformationPlan plan, const scene::DeformationFrame& initial,
                                         const gpu::Buffer& vertices) {
  GpuDeformation deformation;
  if (plan.jobs.empty()) return deformation;
  auto influences = storageBuffer(context, scene.skinInfluences.size() * sizeof(scene::SkinInfluence),
                                  scene.name + " skin influences");
  if (!influences) return influences.error();
  deformation.influences = std::move(influences).value();
  SALAMANDER_TRY(uploader.uploadBuffer(deformation.influences, 0, bytesOf(scene.skinInfluences)));
  auto deltas = storageBuffer(context, scene.morphDeltas.size() * sizeof(scene::MorphDelta), scene.name + " morph deltas");
  if (!deltas) return deltas.error();
  deformation.morphDeltas = std::move(deltas).value();
  SALAMANDER_TRY(uploader.uploadBuffer(deformation.morphDeltas, 0, bytesOf(scene.morphDeltas)));
  auto jobs = storageBuffer(context, plan.jobs.size() * sizeof(shared::DeformJob), scene.name + " deformation jobs");
  if (!jobs) return jobs.error();
  deformation.jobs = std::move(jobs).value();
  SALAMANDER_TRY(uploader.uploadBuffer(deformation.jobs, 0, bytesOf(plan.jobs)));
  auto previous = storageBuffer(context, std::size_t{plan.outputVertexCount} * sizeof(glm::vec4),
                                scene.name + " previous positions");
  if (!previous) return previous.error();
  deformation.previousPositions = std::move(previous).value();
  // The outputs start as the rest vertices: their texture coordinates and colours are never rewritten.
  for (const shared::DeformJob& job : plan.jobs) {
    const auto* first = reinterpret_cast<const std::uint8_t*>(scene.vertices.data() + job.sourceVertex);
    SALAMANDER_TRY(uploader.uploadBuffer(vertices, std::uint64_t{job.outputVertex} * sizeof(scene::Vertex),
                                         {first, std::size_t{job.vertexCount} * sizeof(scene::Vertex)}));
  }

  deformation.jobCount = static_cast<std::uint32_t>(plan.jobs.size());
  if (!plan.jobs.empty()) deformation.firstPosedVertex = plan.jobs.front().outputVertex - plan.jobs.front().previousOffset;
  deformation.maxJobVertices = plan.maxJobVertices;
  deformation.jointMatrixCount = layout.jointMatrixCount;
  deformation.weightCount = layout.weightCount;
  deformation.frame = initial;
  DeformationStatistics& statistics = deformation.statistics;
  for (const scene::Skin& skin : scene.skins) statistics.joints += skin.joints.size();
  for (const std::uint32_t index : layout.deformedInstances) {
    const scene::MeshInstance& instance = scene.instances[index];
    const std::uint32_t targets = scene.meshes[static_cast<std::size_t>(instance.mesh)].morphTargetCount;
    statistics.skinnedInstances += instance.skinned() ? 1 : 0;
    statistics.morphedInstances += targets > 0 ? 1 : 0;
    statistics.morphTargets += targets;
  }
  statistics.vertices = plan.outputVertexCount;
  return deformation;
}

}  // namespace salamander::upload
