// The visibility pass's vertex stage for opaque draws (the body of visibility.vert and
// visibility_no_bda.vert): the position only. The ids need no varyings, and scene.vert's five outputs
// would be exported for nothing by the few graphics multiprocessors. gl_Position is invariant and computed
// exactly as scene.vert computes it, so the alpha-mask draws (scene.vert) and later depth tests agree.
#include "lib/scene_vertex.glsl"
#include "lib/frame.glsl"

invariant gl_Position;

void main() {
  Vertex vertex = pullVertex();
  vec4 world = draw.model * vec4(vertex.position, 1.0);
  gl_Position = frame.viewProjection * world;
}
