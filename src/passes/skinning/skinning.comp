#version 460
// Skinning and morph targets (issue 14), one invocation a vertex of one job (gl_WorkGroupID.y = the job):
//   p = base + sum_t w_t * delta_t (likewise the normal and tangent), then, when skinned,
//   p' = (sum_k weight_k * J[joint_k]) p, n' = (sum_k weight_k * N[joint_k]) n, t' = mat3(skin) t,
// with J the joint matrices and N = transpose(inverse(J)) their normal matrices, blended as the Khronos
// Sample Viewer does. The posed vertex overwrites the job's output vertex; the position it replaces (the
// previous frame's) goes to the previous-position buffer first, or this frame's on a history reset.
#extension GL_EXT_scalar_block_layout : require
#include "shared/scene_types.h"
#include "shared/skinning_types.h"

layout(local_size_x = 64) in;

layout(set = 0, binding = kSkinningVerticesBinding, scalar) buffer Vertices { Vertex vertices[]; };
layout(set = 0, binding = kSkinningInfluencesBinding, scalar) readonly buffer Influences { SkinInfluenceData influences[]; };
layout(set = 0, binding = kSkinningMorphDeltasBinding, scalar) readonly buffer Deltas { MorphDeltaData deltas[]; };
layout(set = 0, binding = kSkinningJobsBinding, scalar) readonly buffer Jobs { DeformJob jobs[]; };
layout(set = 0, binding = kSkinningJointMatricesBinding, scalar) readonly buffer Joints { mat4 jointMatrices[]; };
layout(set = 0, binding = kSkinningWeightsBinding, scalar) readonly buffer Weights { float weights[]; };
layout(set = 0, binding = kSkinningPreviousBinding, scalar) buffer Previous { vec4 previousPositions[]; };
layout(push_constant, scalar) uniform Push { SkinningPushConstants push; };

// The job's joint matrices ([0, count)) and normal matrices ([kSkinningSharedJoints, ...)) when its skin fits:
// every vertex reads four of each, so a group reads them from here instead of from the buffer 64 times over.
shared mat4 sharedJoints[2 * kSkinningSharedJoints];
bool jointsShared = false;

mat4 jointMatrix(DeformJob job, uint joint) {
  return jointsShared ? sharedJoints[joint] : jointMatrices[job.jointOffset + joint];
}
mat4 jointNormalMatrix(DeformJob job, uint joint) {
  return jointsShared ? sharedJoints[kSkinningSharedJoints + joint]
                      : jointMatrices[push.jointMatrixCount + job.jointOffset + joint];
}

vec3 normalizedOrZero(vec3 value) {
  float length2 = dot(value, value);
  return length2 > 0.0 ? value * inversesqrt(length2) : value;
}

struct Posed {
  vec3 position;
  vec3 normal;
  vec3 tangent;
  bool changed;  // a weight or a skin applied: the normal and tangent are to be normalized
};

// Vertex `vertex` of `job` morphed and skinned.
Posed pose(DeformJob job, uint vertex) {
  Vertex base = vertices[job.sourceVertex + vertex];
  Posed posed = Posed(base.position, base.normal, base.tangent.xyz, false);
  for (uint targetIndex = 0; targetIndex < job.morphTargetCount; ++targetIndex) {
    float weight = weights[job.weightOffset + targetIndex];
    if (weight == 0.0) continue;
    posed.changed = true;
    MorphDeltaData delta = deltas[job.morphOffset + targetIndex * job.vertexCount + vertex];
    posed.position += weight * delta.position;
    posed.normal += weight * delta.normal;
    posed.tangent += weight * delta.tangent;
  }
  if (job.influenceSets > 0) {
    posed.changed = true;
    mat4 skin = mat4(0.0);
    mat4 normalSkin = mat4(0.0);
    for (uint setIndex = 0; setIndex < job.influenceSets; ++setIndex) {
      SkinInfluenceData influence = influences[job.influenceOffset + vertex * job.influenceSets + setIndex];
      uint joints[4] = uint[4](influence.joints01 & 0xffffu, influence.joints01 >> 16, influence.joints23 & 0xffffu,
                               influence.joints23 >> 16);
      for (int k = 0; k < 4; ++k) {
        float weight = influence.weights[k];
        if (weight == 0.0) continue;
        skin += weight * jointMatrix(job, joints[k]);
        normalSkin += weight * jointNormalMatrix(job, joints[k]);
      }
    }
    posed.position = (skin * vec4(posed.position, 1.0)).xyz;
    posed.normal = mat3(normalSkin) * posed.normal;
    posed.tangent = mat3(skin) * posed.tangent;
  }
  return posed;
}

void main() {
  uint jobIndex = push.jobBase + gl_WorkGroupID.y;
  if (jobIndex >= push.jobCount) return;
  DeformJob job = jobs[jobIndex];
  // The whole group (one job) takes this branch alike, so the barrier is in uniform control flow.
  if (job.jointCount > 0u && job.jointCount <= kSkinningSharedJoints) {
    for (uint joint = gl_LocalInvocationIndex; joint < job.jointCount; joint += gl_WorkGroupSize.x) {
      sharedJoints[joint] = jointMatrices[job.jointOffset + joint];
      sharedJoints[kSkinningSharedJoints + joint] = jointMatrices[push.jointMatrixCount + job.jointOffset + joint];
    }
    barrier();
    jointsShared = true;
  }
  uint vertex = gl_GlobalInvocationID.x;
  if (vertex >= job.vertexCount) return;

  Posed posed = pose(job, vertex);
  vec3 normal = posed.changed ? normalizedOrZero(posed.normal) : posed.normal;
  vec3 tangent = posed.changed ? normalizedOrZero(posed.tangent) : posed.tangent;
  if ((job.flags & kDeformFlatNormals) != 0u && posed.changed) {
    // The primitive had no normals: its triangles were unwelded (vertices 3t, 3t+1, 3t+2) and get the
    // normal of their posed face, as flat shading of the posed mesh gives.
    uint first = vertex - vertex % 3u;
    vec3 corners[3];
    for (uint corner = 0; corner < 3u; ++corner) {
      corners[corner] = first + corner == vertex ? posed.position : pose(job, first + corner).position;
    }
    vec3 face = cross(corners[1] - corners[0], corners[2] - corners[0]);
    normal = dot(face, face) > 0.0 ? normalize(face) : vec3(0.0, 0.0, 1.0);
  }

  uint outputIndex = job.outputVertex + vertex;
  uint previousIndex = job.previousOffset + vertex;
  previousPositions[previousIndex] = vec4(push.resetHistory != 0u ? posed.position : vertices[outputIndex].position, 1.0);
  vertices[outputIndex].position = posed.position;
  vertices[outputIndex].normal = normal;
  vertices[outputIndex].tangent.xyz = tangent;
}
