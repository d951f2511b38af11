// Material classification of one kVisibilityTileSize^2 tile per workgroup: every bin present in the tile
// (its materials, and the background bin where a pixel shows no surface) is visited once, in increasing
// index order, and handed to visitMaterial(bin, tile) on the first invocation. The includer defines visitMaterial before including this file.
//
// Each round, the pending invocations agree on the smallest material still unvisited (a shared atomicMin);
// the loop runs once per distinct material plus once, and its exit is uniform (all invocations read the
// same shared value between the same barriers).
layout(local_size_x = kVisibilityTileSize, local_size_y = kVisibilityTileSize) in;

shared uint nextMaterial;

void main() {
  uint material = binAt(ivec2(gl_GlobalInvocationID.xy));
  bool pending = material != kVisibilityNone;
  uint tile = gl_WorkGroupID.x | (gl_WorkGroupID.y << 16);
  for (;;) {
    if (gl_LocalInvocationIndex == 0u) nextMaterial = kVisibilityNone;
    barrier();
    if (pending) atomicMin(nextMaterial, material);
    barrier();
    uint current = nextMaterial;
    if (current == kVisibilityNone) break;
    if (material == current) pending = false;
    if (gl_LocalInvocationIndex == 0u) visitMaterial(current, tile);
    barrier();  // every invocation has read nextMaterial before the next round resets it
  }
}
