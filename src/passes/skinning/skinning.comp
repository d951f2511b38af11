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

vec3 normalizedOrZero(vec3 value) {
  float length2 = dot(value, value);
  return length2 > 0.0 ? value * inversesqrt(length2) : value;
}

void main() {
  uint jobIndex = push.jobBase + gl_WorkGroupID.y;
  if (jobIndex >= push.jobCount) return;
  DeformJob job = jobs[jobIndex];
  uint vertex = gl_GlobalInvocationID.x;
  if (vertex >= job.vertexCount) return;

  Vertex base = vertices[job.sourceVertex + vertex];
  vec3 position = base.position;
  vec3 normal = base.normal;
  vec3 tangent = base.tangent.xyz;
  for (uint targetIndex = 0; targetIndex < job.morphTargetCount; ++targetIndex) {
    float weight = weights[job.weightOffset + targetIndex];
    if (weight == 0.0) continue;
    MorphDeltaData delta = deltas[job.morphOffset + targetIndex * job.vertexCount + vertex];
    position += weight * delta.position;
    normal += weight * delta.normal;
    tangent += weight * delta.tangent;
  }
  if (job.influenceSets > 0) {
    mat4 skin = mat4(0.0);
    mat4 normalSkin = mat4(0.0);
    for (uint setIndex = 0; setIndex < job.influenceSets; ++setIndex) {
      SkinInfluenceData influence = influences[job.influenceOffset + vertex * job.influenceSets + setIndex];
      uint joints[4] = uint[4](influence.joints01 & 0xffffu, influence.joints01 >> 16, influence.joints23 & 0xffffu,
                               influence.joints23 >> 16);
      for (int k = 0; k < 4; ++k) {
        float weight = influence.weights[k];
        if (weight == 0.0) continue;
        uint joint = job.jointOffset + joints[k];
        skin += weight * jointMatrices[joint];
        normalSkin += weight * jointMatrices[push.jointMatrixCount + joint];
      }
    }
    position = (skin * vec4(position, 1.0)).xyz;
    normal = mat3(normalSkin) * normal;
    tangent = mat3(skin) * tangent;
  }

  uint outputIndex = job.outputVertex + vertex;
  uint previousIndex = job.previousOffset + vertex;
  previousPositions[previousIndex] = vec4(push.resetHistory != 0u ? position : vertices[outputIndex].position, 1.0);
  vertices[outputIndex].position = position;
  vertices[outputIndex].normal = normalizedOrZero(normal);
  vertices[outputIndex].tangent.xyz = normalizedOrZero(tangent);
}
