// Which shadow cascades a frame must render. A static scene is immutable after upload (upload::GpuScene), so
// a cascade whose view-projection is bit-for-bit the one its layer was last rendered with would render the
// same depths again: its layer is kept. When an animation moves draws (GpuScene::transformVersion()
// advances), the renderer invalidates the cache, so every cascade renders on such frames. With coarse cascade snapping (CascadeInput::cacheSnapTexels) a
// cascade's matrix changes only when the camera has moved tens of texels of it or the sun has moved, so
// most frames render no cascade at all. CPU only, unit-tested without a GPU.
//
// Contract: the owner calls invalidate() whenever the map's contents are lost or stale for another
// reason (targets recreated); the layers of the cascades returned by cascadesToRender() must then be
// rendered that frame, and the map must be imported with its previous contents kept (not UNDEFINED).
#pragma once

#include <array>
#include <cstdint>

#include <glm/glm.hpp>

#include "shared/frame_types.h"

namespace salamander::passes {

class ShadowCache {
 public:
  static constexpr std::uint32_t kAllCascades = (1u << shared::kCascadeCount) - 1u;

  // Bit i set: cascade i must be rendered this frame (and is then recorded as rendered with `matrices[i]`).
  // `caching` false renders every cascade every frame (and keeps nothing).
  std::uint32_t cascadesToRender(const std::array<glm::mat4, shared::kCascadeCount>& matrices, bool caching);
  void invalidate() { validCascades_ = 0; }
  // Whether any layer holds contents a later frame may keep.
  [[nodiscard]] bool holdsContents() const { return validCascades_ != 0; }

 private:
  std::array<glm::mat4, shared::kCascadeCount> rendered_{};
  std::uint32_t validCascades_ = 0;
};

}  // namespace salamander::passes
