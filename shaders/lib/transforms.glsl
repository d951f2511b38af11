// Small transform helpers shared by the vertex stage and the visibility path's resolve.
#ifndef SALAMANDER_TRANSFORMS_GLSL
#define SALAMANDER_TRANSFORMS_GLSL

// The cofactor matrix of m's upper 3x3: transpose(inverse(m)) * det(m), without the division (so it stays
// finite for nearly singular m). It carries normals the way triangle winding goes:
// cross(m a, m b) = cofactor(m) * cross(a, b).
mat3 cofactor(mat4 m) {
  return mat3(cross(m[1].xyz, m[2].xyz), cross(m[2].xyz, m[0].xyz), cross(m[0].xyz, m[1].xyz));
}

// True when m mirrors (det < 0): the test MeshInstance::mirrored makes on the CPU, which flips the
// draw's front face (passes/common/recording.cpp).
bool mirrors(mat4 m) { return dot(m[0].xyz, cross(m[1].xyz, m[2].xyz)) < 0.0; }

// Object-space normals to world space: transpose(inverse(m)) up to a positive factor (|det m|; normalize
// afterwards), so correct under non-uniform scale and mirroring. A mirrored draw's front faces are the
// mirror images of the original's (the front face state turns with the winding), and its normals must
// keep pointing out of them: the cofactor alone, which follows the winding, would turn them to the back of
// the surface (lit from behind). Hence the cofactor negated where m mirrors. (Filament does the same.)
mat3 normalMatrix(mat4 m) {
  mat3 c = cofactor(m);
  return mirrors(m) ? -c : c;
}

// A tangent's handedness w in world space. The object-space bitangent B = w * cross(n, t) goes with the
// surface to m * B. In world space, with n' = normalMatrix(m) * n and t' = m * t,
// cross(n', t') = cross(m^-T n, m t) points along sign(det m) * m * B (within the plane perpendicular to t';
// for a pure mirror m it is exactly -m * B), so a mirrored draw negates w: w' * cross(n', t') then points
// along m * B, as the bitangent of the same geometry mirrored on the CPU does (MikkTSpace gives that
// mesh -w). The Khronos Sample Viewer keeps w, which tilts a mirrored node's normal map the wrong way along v.
float worldHandedness(float w, mat4 m) { return mirrors(m) ? -w : w; }

#endif
