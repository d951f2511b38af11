#version 460
// The spatial denoise of GTAO's raw visibility: a depth-aware 4x4 average (window offsets -2..+1, aligned
// with the 4x4 slice pattern so that every pixel averages all 16 rotations, 32 slice directions). A
// neighbour's weight falls from 1 to 0 as its distance to the centre's tangent plane grows from
// depthTolerance to 2 * depthTolerance of the centre's view distance, so that the average never crosses a
// depth edge. Eight gathers (four of depth, four of the raw visibility) read the 32 texels. Writes the final factor visibility^strength (1 on the background), which the lighting
// multiplies into the indirect light.
#extension GL_EXT_scalar_block_layout : require
#include "lib/frame.glsl"
#include "lib/packing.glsl"
#include "shared/ambient_occlusion_types.h"
#include "ambient_occlusion_view.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 1, binding = kAmbientOcclusionDepthBinding) uniform sampler2D depthTexture;
layout(set = 1, binding = kAmbientOcclusionNormalBinding) uniform sampler2D normalTexture;
layout(set = 1, binding = kAmbientOcclusionSourceBinding) uniform sampler2D rawVisibility;
layout(set = 1, binding = kAmbientOcclusionTargetBinding, r8) uniform writeonly image2D ambientOcclusion;
layout(push_constant, scalar) uniform Push { AmbientOcclusionPushConstants push; };

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = ivec2(frame.viewport.xy);
  if (any(greaterThanEqual(pixel, size))) return;
  float depth = texelFetch(depthTexture, pixel, 0).r;
  if (depth <= 0.0) {
    imageStore(ambientOcclusion, pixel, vec4(1.0));
    return;
  }
  vec3 position = viewPosition(vec2(pixel) + 0.5, depth);
  vec3 worldNormal = decodeNormal(texelFetch(normalTexture, pixel, 0), (frame.flags & kFlagOctahedralNormals) != 0u);
  vec3 normal = normalize(mat3(frame.view) * worldNormal);
  float tolerance = push.depthTolerance * -position.z;
  float sum = 0.0;
  float total = 0.0;
  // Four 2x2 gathers of depth and of the raw visibility cover the window (clamp to edge at the borders):
  // a gather at the corner shared by four texels returns them as (x: -+, y: ++, z: +-, w: --) about it.
  const ivec2 texelOffsets[4] = ivec2[4](ivec2(0, 1), ivec2(1, 1), ivec2(1, 0), ivec2(0, 0));
  for (int block = 0; block < 4; ++block) {
    ivec2 corner = pixel + ivec2(block & 1, block >> 1) * 2 - 1;  // the corner between the block's texels
    vec2 uv = vec2(corner) * frame.viewport.zw;
    vec4 depths = textureGather(depthTexture, uv, 0);
    vec4 visibilities = textureGather(rawVisibility, uv, 0);
    for (int texel = 0; texel < 4; ++texel) {
      if (depths[texel] <= 0.0) continue;
      ivec2 samplePixel = clamp(corner - 1 + texelOffsets[texel], ivec2(0), size - 1);
      float planeDistance = abs(dot(viewPosition(vec2(samplePixel) + 0.5, depths[texel]) - position, normal));
      float weight = clamp(2.0 - planeDistance / tolerance, 0.0, 1.0);
      sum += weight * visibilities[texel];
      total += weight;
    }
  }
  float visibility = (total > 0.0 ? sum / total : texelFetch(rawVisibility, pixel, 0).r) / kAmbientOcclusionRawScale;
  imageStore(ambientOcclusion, pixel, vec4(pow(clamp(visibility, 0.0, 1.0), push.strength)));
}
