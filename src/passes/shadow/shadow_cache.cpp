#include "passes/shadow/shadow_cache.h"

namespace salamander::passes {

std::uint32_t ShadowCache::cascadesToRender(const std::array<glm::mat4, shared::kCascadeCount>& matrices, bool caching) {
  if (!caching) {
    validCascades_ = 0;
    return kAllCascades;
  }
  std::uint32_t dirty = 0;
  for (std::uint32_t cascade = 0; cascade < shared::kCascadeCount; ++cascade) {
    const std::uint32_t bit = 1u << cascade;
    if ((validCascades_ & bit) != 0 && rendered_[cascade] == matrices[cascade]) continue;
    dirty |= bit;
    rendered_[cascade] = matrices[cascade];
  }
  validCascades_ = kAllCascades;
  return dirty;
}

}  // namespace salamander::passes
