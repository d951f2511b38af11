// Small transform helpers shared by the vertex stage and the visibility path's resolve.
#ifndef SALAMANDER_TRANSFORMS_GLSL
#define SALAMANDER_TRANSFORMS_GLSL

// Transforms normals correctly under non-uniform scale and mirroring: the cofactor matrix equals
// transpose(inverse(m)) * det(m), and the normalization afterwards removes the scale.
mat3 cofactor(mat4 m) {
  return mat3(cross(m[1].xyz, m[2].xyz), cross(m[2].xyz, m[0].xyz), cross(m[0].xyz, m[1].xyz));
}

#endif
