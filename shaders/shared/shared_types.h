// Bridges C++ and GLSL so that a struct shared by both is written once. Included first by every header in
// shaders/shared/. Every shared block uses the scalar layout (GL_EXT_scalar_block_layout, core in Vulkan
// 1.2 and enabled at device creation), which matches C++'s natural layout for these types; each struct
// still has static_asserts on size and offsets next to it.
#ifndef SALAMANDER_SHARED_TYPES_H
#define SALAMANDER_SHARED_TYPES_H

#ifdef __cplusplus
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
namespace salamander::shared {
using vec2 = glm::vec2;
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using uvec2 = glm::uvec2;
using uvec4 = glm::uvec4;
using mat4 = glm::mat4;
using uint = std::uint32_t;
using uint64_t = std::uint64_t;
}  // namespace salamander::shared
#define SHARED_BEGIN namespace salamander::shared {
#define SHARED_END }
#define SHARED_CONST(type, name, value) inline constexpr type name = value
#define SHARED_CHECK(type, size) static_assert(sizeof(type) == (size), #type " layout changed")
#define SHARED_OFFSET(type, member, offset) static_assert(offsetof(type, member) == (offset), #type "." #member)
#else
#extension GL_EXT_scalar_block_layout : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#define SHARED_BEGIN
#define SHARED_END
#define SHARED_CONST(type, name, value) const type name = value
#define SHARED_CHECK(type, size)
#define SHARED_OFFSET(type, member, offset)
#endif

#endif
