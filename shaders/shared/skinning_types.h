// Skinning and morph targets (src/passes/skinning, issue 14): the data its compute shader reads, laid out
// once for C++ and GLSL. The influence and delta layouts are scene::SkinInfluence and scene::MorphDelta's
// (upload/gpu_deformation.cpp asserts it and uploads them byte for byte).
#ifndef SALAMANDER_SKINNING_TYPES_H
#define SALAMANDER_SKINNING_TYPES_H

#include "shared/shared_types.h"

SHARED_BEGIN

// Set 0 of skinning.comp.
SHARED_CONST(uint, kSkinningVerticesBinding, 0u);        // the scene's vertex buffer: base vertices read, outputs written
SHARED_CONST(uint, kSkinningInfluencesBinding, 1u);      // SkinInfluenceData[]
SHARED_CONST(uint, kSkinningMorphDeltasBinding, 2u);     // MorphDeltaData[]
SHARED_CONST(uint, kSkinningJobsBinding, 3u);            // DeformJob[]
SHARED_CONST(uint, kSkinningJointMatricesBinding, 4u);   // this frame's mat4 joint matrices, then their normal matrices
SHARED_CONST(uint, kSkinningWeightsBinding, 5u);         // this frame's morph weights
SHARED_CONST(uint, kSkinningPreviousBinding, 6u);        // vec4 previous positions, one per output vertex

SHARED_CONST(uint, kSkinningGroupSize, 64u);  // vertices a workgroup; a job's vertices span ceil(count / 64) groups
// A workgroup copies its job's joint and normal matrices into shared memory first when the skin has at most
// this many joints (8 KiB of matrices); larger skins read them from the buffer.
SHARED_CONST(uint, kSkinningSharedJoints, 64u);

// Four joint influences of one vertex: joint indices as 16-bit halves (joints01 = j0 | j1 << 16).
struct SkinInfluenceData {
  uint joints01;
  uint joints23;
  vec4 weights;
};
SHARED_CHECK(SkinInfluenceData, 24);
SHARED_OFFSET(SkinInfluenceData, weights, 8);

// One morph target's displacement of one vertex.
struct MorphDeltaData {
  vec3 position;
  vec3 normal;
  vec3 tangent;
};
SHARED_CHECK(MorphDeltaData, 36);

// DeformJob::flags: the primitive had no normals (flat ones were made at load, its triangles unwelded):
// the posed triangles' face normals replace them.
SHARED_CONST(uint, kDeformFlatNormals, 1u);

// One deformed primitive of one instance: its base vertices, where its posed vertices go (in the same vertex
// buffer, so every geometry pass reads them like any other), and its inputs.
struct DeformJob {
  uint sourceVertex;      // first base vertex
  uint outputVertex;      // first output vertex
  uint vertexCount;
  uint influenceOffset;   // first SkinInfluenceData; vertex v's set s at influenceOffset + v * influenceSets + s
  uint influenceSets;     // 0: not skinned (morph only)
  uint jointOffset;       // first joint matrix of its skin in this frame's matrices
  uint morphOffset;       // first MorphDeltaData; target t of vertex v at morphOffset + t * vertexCount + v
  uint morphTargetCount;  // 0: not morphed
  uint weightOffset;      // first of its morphTargetCount weights in this frame's weights
  uint previousOffset;    // first of its vertexCount previous positions
  uint flags;             // kDeformFlatNormals
  uint jointCount;        // its skin's joints (0: not skinned)
};
SHARED_CHECK(DeformJob, 48);

struct SkinningPushConstants {
  uint jobCount;
  uint jointMatrixCount;  // the normal matrices follow the joint matrices at this offset
  uint resetHistory;      // 1: the previous positions are set to this frame's (first frame, after a reset)
  uint jobBase;           // the job of gl_WorkGroupID.y == 0 (dispatches cover at most 65535 jobs each)
};
SHARED_CHECK(SkinningPushConstants, 16);

SHARED_END

#endif
