#version 460
// Visibility path, step 4: the material resolve. One dispatch per material (its textures bound as set 1,
// as the rasterized G-buffer binds them: lavapipe has no descriptor indexing), one workgroup per tile of
// that material's list; and one for the background bin, which writes zeros where no surface is (what
// the rasterized path's cleared targets hold there: a transfer clear of the four targets cost 2.3 ms at
// 4K on the H100, these stores a fraction of that). Each invocation whose pixel shows this material rebuilds its triangle from the
// visibility id (indices + vertices of the draw), computes perspective-correct barycentrics at the pixel
// centre and one pixel right and down (the analytic counterpart of a fragment shader's derivatives),
// interpolates what scene.vert would have output, and writes the G-buffer texel surfaceTexel() gives,
// exactly as gbuffer.frag does. The alpha mask was applied by the visibility pass.
#define SALAMANDER_NO_DERIVATIVES
#include "lib/gbuffer_surface.glsl"
#include "lib/meshlet_view.glsl"
#include "lib/transforms.glsl"
#include "visibility_set.glsl"

layout(local_size_x = kVisibilityTileSize, local_size_y = kVisibilityTileSize) in;

layout(set = kVisibilitySet, binding = kSceneIndicesBinding) readonly buffer SceneIndices { uint sceneIndices[]; };
layout(set = kVisibilitySet, binding = kSceneVerticesBinding, scalar) readonly buffer SceneVertices {
  Vertex sceneVertices[];
};
layout(set = kVisibilitySet, binding = kAlbedoStorageBinding, rgba8) uniform writeonly image2D albedoImage;
layout(set = kVisibilitySet, binding = kNormalStorageBinding, rgba8) uniform writeonly image2D normalImage;
layout(set = kVisibilitySet, binding = kParametersStorageBinding, rg8) uniform writeonly image2D parametersImage;
layout(set = kVisibilitySet, binding = kEmissiveStorageBinding, r11f_g11f_b10f) uniform writeonly image2D emissiveImage;

// Perspective-correct barycentrics of the triangle point seen through `ndc`, from the clip-space corners:
// the weights b (summing to 1) whose clip-space point sum(b_k c_k) projects to ndc, i.e.
// sum b_k (x_k - ndc.x w_k) = 0 and sum b_k (y_k - ndc.y w_k) = 0. Homogeneous, so corners behind the eye
// (w < 0: triangles the rasterizer clipped) need no special case.
vec3 barycentricsAt(vec4 c0, vec4 c1, vec4 c2, vec2 ndc) {
  vec3 w = vec3(c0.w, c1.w, c2.w);
  vec3 b = cross(vec3(c0.x, c1.x, c2.x) - ndc.x * w, vec3(c0.y, c1.y, c2.y) - ndc.y * w);
  return b / (b.x + b.y + b.z);
}

void main() {
  MaterialBin bin = bins[push.materialIndex];
  uint tile = tiles[min(bin.firstTile + gl_WorkGroupID.x, push.tileCapacity - 1u)];
  ivec2 pixel = ivec2(tile & 0xFFFFu, tile >> 16) * int(kVisibilityTileSize) + ivec2(gl_LocalInvocationID.xy);
  if (any(greaterThanEqual(pixel, visibilitySize()))) return;
  uint id = visibilityAt(pixel);
  // The background bin: pixels without a surface get the cleared G-buffer the rasterized path leaves.
  if (push.materialIndex == push.materialCount) {
    if (id != kVisibilityNone) return;
    imageStore(albedoImage, pixel, vec4(0.0));
    imageStore(normalImage, pixel, vec4(0.0));
    imageStore(parametersImage, pixel, vec4(0.0));
    imageStore(emissiveImage, pixel, vec4(0.0));
    return;
  }
  if (id == kVisibilityNone) return;
  DrawData draw = draws[id >> push.primitiveBits];
  if (draw.materialIndex != push.materialIndex) return;
  uint first = draw.firstIndex + 3u * (id & ((1u << push.primitiveBits) - 1u));
  Vertex v0 = sceneVertices[int(sceneIndices[first]) + draw.vertexOffset];
  Vertex v1 = sceneVertices[int(sceneIndices[first + 1u]) + draw.vertexOffset];
  Vertex v2 = sceneVertices[int(sceneIndices[first + 2u]) + draw.vertexOffset];

  // As scene.vert: world = model * position, clip = viewProjection * world.
  mat3 world = mat3((draw.model * vec4(v0.position, 1.0)).xyz, (draw.model * vec4(v1.position, 1.0)).xyz,
                    (draw.model * vec4(v2.position, 1.0)).xyz);
  vec4 c0 = frame.viewProjection * vec4(world[0], 1.0);
  vec4 c1 = frame.viewProjection * vec4(world[1], 1.0);
  vec4 c2 = frame.viewProjection * vec4(world[2], 1.0);
  vec2 pixelStep = 2.0 * frame.viewport.zw;
  vec2 ndc = (vec2(pixel) + 0.5) * pixelStep - 1.0;
  vec3 b = barycentricsAt(c0, c1, c2, ndc);
  vec3 right = barycentricsAt(c0, c1, c2, ndc + vec2(pixelStep.x, 0.0)) - b;
  vec3 down = barycentricsAt(c0, c1, c2, ndc + vec2(0.0, pixelStep.y)) - b;

  MaterialData material = materials[draw.materialIndex];
  SurfaceInput surface;
  mat3x4 uvs = mat3x4(vec4(v0.uv0x, v0.uv0y, v0.uv1), vec4(v1.uv0x, v1.uv0y, v1.uv1), vec4(v2.uv0x, v2.uv0y, v2.uv1));
  vec4 uv = uvs * b;
  vec4 uvRight = uvs * right;
  vec4 uvDown = uvs * down;
  surface.coordinates.uv[0] = uv.xy;
  surface.coordinates.uv[1] = uv.zw;
  surface.coordinates.ddx[0] = uvRight.xy;
  surface.coordinates.ddx[1] = uvRight.zw;
  surface.coordinates.ddy[0] = uvDown.xy;
  surface.coordinates.ddy[1] = uvDown.zw;
  surface.dpdx = world * right;
  surface.dpdy = world * down;
  // As scene.vert: the normal and the tangent's handedness follow the mirroring (lib/transforms.glsl).
  surface.normal = normalMatrix(draw.model) * (mat3(v0.normal, v1.normal, v2.normal) * b);
  mat3x4 tangents = mat3x4(v0.tangent, v1.tangent, v2.tangent);
  vec4 tangent = tangents * b;
  surface.tangent = vec4(mat3(draw.model) * tangent.xyz, worldHandedness(tangent.w, draw.model));
  // Vulkan's facing: counter-clockwise on screen (the pipelines' front face; clockwise for mirrored draws)
  // is a negative determinant of the homogeneous corners (x, y, w) with y pointing down.
  float orientation = determinant(mat3(c0.xyw, c1.xyw, c2.xyw));
  surface.frontFacing = (draw.flags & kDrawMirrored) != 0u ? orientation > 0.0 : orientation < 0.0;

  vec4 color = mat3x4(v0.color, v1.color, v2.color) * b;
  vec4 baseColor = materialBaseColor(material, surface.coordinates, color);
  GBufferTexel texel = surfaceTexel(material, surface, baseColor);
  if (frame.debugView == kViewMeshlets) texel.albedo.rgb = meshletColor(first / 3u);  // as gbuffer_meshlets.frag
  // The albedo target is R8G8B8A8_SRGB, written through its RGBA8_UNORM view.
  imageStore(albedoImage, pixel, vec4(srgbEncode(texel.albedo.rgb), texel.albedo.a));
  imageStore(normalImage, pixel, texel.normal);
  imageStore(parametersImage, pixel, vec4(texel.parameters, 0.0, 0.0));
  imageStore(emissiveImage, pixel, vec4(texel.emissive, 0.0));
}
