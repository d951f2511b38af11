// glTF accessors -> arrays, with every byte range checked against the real buffer sizes first, before
// anything is allocated for the elements: the memory a read takes is bounded by the bytes the file holds.
// All arithmetic on file-supplied sizes is done in 64 bits after bounding the factors, so it cannot wrap:
// counts are limited to kMaxElements (2^26) and strides to 252 (tinygltf rejects larger), so
// count * stride < 2^34; offsets are compared against lengths before anything is added to them.
#include <algorithm>
#include <cstring>

#include "scene/gltf_internal.h"

namespace salamander::scene::gltf {
namespace {

constexpr std::uint64_t kMaxElements = std::uint64_t{1} << 26;

int componentSizeOf(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;  // INT (5124) and DOUBLE (5130) are not glTF 2.0 accessor component types
  }
}

template <typename T>
T load(const std::uint8_t* bytes) {
  T value;
  std::memcpy(&value, bytes, sizeof(T));  // accessor data need not be aligned in memory
  return value;
}

// glTF's normalised-integer rules: unsigned c / max; signed max(c / max, -1).
float componentAsFloat(const std::uint8_t* bytes, int componentType, bool normalized) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const float value = load<std::int8_t>(bytes);
      return normalized ? std::max(value / 127.0f, -1.0f) : value;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      const float value = load<std::uint8_t>(bytes);
      return normalized ? value / 255.0f : value;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const float value = load<std::int16_t>(bytes);
      return normalized ? std::max(value / 32767.0f, -1.0f) : value;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      const float value = load<std::uint16_t>(bytes);
      return normalized ? value / 65535.0f : value;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return static_cast<float>(load<std::uint32_t>(bytes));
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return load<float>(bytes);
    default: return 0.0f;
  }
}

std::uint32_t componentAsIndex(const std::uint8_t* bytes, int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return load<std::uint8_t>(bytes);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return load<std::uint16_t>(bytes);
    default: return load<std::uint32_t>(bytes);
  }
}

bool isIndexComponentType(int componentType) {
  return componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
         componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
         componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

}  // namespace

Result<std::span<const std::uint8_t>> bufferViewBytes(const tinygltf::Model& model, int viewIndex,
                                                       const std::string& what) {
  if (viewIndex < 0 || static_cast<std::size_t>(viewIndex) >= model.bufferViews.size()) {
    return makeError("{}: bufferView {} does not exist ({} bufferViews)", what, viewIndex, model.bufferViews.size());
  }
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(viewIndex)];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) {
    return makeError("{}: bufferView {} names buffer {}, which does not exist", what, viewIndex, view.buffer);
  }
  const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
  const std::uint64_t bufferSize = data.size();
  const std::uint64_t viewOffset = view.byteOffset;
  const std::uint64_t viewLength = view.byteLength;
  if (viewLength > bufferSize || viewOffset > bufferSize - viewLength) {
    return makeError("{}: bufferView {} (byteOffset {}, byteLength {}) exceeds buffer {} of {} bytes", what,
                     viewIndex, viewOffset, viewLength, view.buffer, bufferSize);
  }
  return std::span<const std::uint8_t>(data.data() + viewOffset, static_cast<std::size_t>(viewLength));
}

namespace {

// `count` elements of `elementSize` bytes, `stride` apart, all inside their buffer.
struct ElementRange {
  const std::uint8_t* data = nullptr;
  std::size_t stride = 0;
  std::size_t count = 0;
};

// Locates `count` elements at `byteOffset` inside bufferView `viewIndex`; the view's byteStride applies
// unless `tightlyPacked` (sparse indices and values always are).
Result<ElementRange> locateElements(const tinygltf::Model& model, int viewIndex, std::uint64_t byteOffset,
                                    std::uint64_t count, std::size_t elementSize, bool tightlyPacked,
                                    const std::string& what) {
  auto viewBytes = bufferViewBytes(model, viewIndex, what);
  if (!viewBytes.ok()) return viewBytes.error();
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(viewIndex)];
  const std::uint64_t viewLength = viewBytes->size();
  const std::size_t stride = (tightlyPacked || view.byteStride == 0) ? elementSize : view.byteStride;
  if (stride < elementSize) {
    return makeError("{}: bufferView {} byteStride {} is smaller than one element ({} bytes)", what, viewIndex,
                     stride, elementSize);
  }
  if (count == 0) return ElementRange{nullptr, stride, 0};
  const std::uint64_t needed = (count - 1) * stride + elementSize;  // < 2^35: see the top of this file
  if (byteOffset > viewLength || needed > viewLength - byteOffset) {
    return makeError("{}: {} elements of {} bytes (stride {}) from byteOffset {} need {} bytes, but bufferView {} "
                     "has {}",
                     what, count, elementSize, stride, byteOffset, needed, viewIndex, viewLength);
  }
  return ElementRange{viewBytes->data() + byteOffset, stride, static_cast<std::size_t>(count)};
}

// Where an accessor's elements are, every byte range checked against its buffer: the dense elements (from
// its bufferView, if any) and the sparse substitutions (indices and values). Located before the caller
// allocates anything for the elements, so that a count the file cannot back is an error, not an allocation.
struct AccessorElements {
  ElementRange dense;           // count 0 when the accessor has no bufferView (its elements start as zero)
  ElementRange sparseIndices;   // count 0 when the accessor is not sparse
  ElementRange sparseValues;
  int sparseIndexType = 0;
  std::size_t sparseIndexSize = 0;
};

// An accessor with no bufferView is zeros plus its sparse substitutions: the file holds almost nothing of
// it, so its count is bounded separately (2^20 elements, 16 MiB as vec4) instead of by a buffer's size.
constexpr std::uint64_t kMaxElementsWithoutBufferView = std::uint64_t{1} << 20;

Result<AccessorElements> locateAccessorElements(const tinygltf::Model& model, const tinygltf::Accessor& accessor,
                                                std::size_t elementSize, const std::string& what) {
  AccessorElements elements;
  if (accessor.bufferView >= 0) {
    auto range = locateElements(model, accessor.bufferView, accessor.byteOffset, accessor.count, elementSize,
                                /*tightlyPacked=*/false, what);
    if (!range.ok()) return range.error();
    elements.dense = *range;
  } else if (accessor.count > kMaxElementsWithoutBufferView) {
    return makeError("{}: {} elements without a bufferView (all zeros but for sparse substitutions) are more than "
                     "the supported {}",
                     what, accessor.count, kMaxElementsWithoutBufferView);
  }
  if (!accessor.sparse.isSparse) return elements;

  const auto& sparse = accessor.sparse;
  if (sparse.count <= 0 || static_cast<std::uint64_t>(sparse.count) > accessor.count) {
    return makeError("{}: sparse count {} is not in 1..{}", what, sparse.count, accessor.count);
  }
  if (!isIndexComponentType(sparse.indices.componentType)) {
    return makeError("{}: sparse indices have componentType {}, not an unsigned integer type", what,
                     sparse.indices.componentType);
  }
  if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0) {
    return makeError("{}: negative sparse byteOffset", what);
  }
  elements.sparseIndexType = sparse.indices.componentType;
  elements.sparseIndexSize = static_cast<std::size_t>(componentSizeOf(sparse.indices.componentType));
  auto indices = locateElements(model, sparse.indices.bufferView, static_cast<std::uint64_t>(sparse.indices.byteOffset),
                                static_cast<std::uint64_t>(sparse.count), elements.sparseIndexSize, true,
                                what + " sparse indices");
  if (!indices.ok()) return indices.error();
  auto values = locateElements(model, sparse.values.bufferView, static_cast<std::uint64_t>(sparse.values.byteOffset),
                               static_cast<std::uint64_t>(sparse.count), elementSize, true, what + " sparse values");
  if (!values.ok()) return values.error();
  elements.sparseIndices = *indices;
  elements.sparseValues = *values;
  return elements;
}

// Calls decode(elementBytes, elementIndex) for every element located by locateAccessorElements, dense ones
// first and then the sparse substitutions. Elements with neither keep the caller's initial value, which glTF
// defines as zero. Fails on a sparse index that is not below `count`.
template <typename Decode>
Status forEachElement(const AccessorElements& elements, std::uint64_t count, const std::string& what,
                      Decode&& decode) {
  const ElementRange& dense = elements.dense;
  for (std::size_t index = 0; index < dense.count; ++index) decode(dense.data + index * dense.stride, index);
  const ElementRange& indices = elements.sparseIndices;
  for (std::size_t entry = 0; entry < indices.count; ++entry) {
    const std::uint32_t target = componentAsIndex(indices.data + entry * indices.stride, elements.sparseIndexType);
    if (target >= count) {
      return makeError("{}: sparse index {} (entry {}) is not below the accessor count {}", what, target, entry, count);
    }
    decode(elements.sparseValues.data + entry * elements.sparseValues.stride, target);
  }
  return success();
}

Result<const tinygltf::Accessor*> findAccessor(const tinygltf::Model& model, int accessorIndex,
                                               const std::string& what) {
  if (accessorIndex < 0 || static_cast<std::size_t>(accessorIndex) >= model.accessors.size()) {
    return makeError("{}: accessor {} does not exist ({} accessors)", what, accessorIndex, model.accessors.size());
  }
  const tinygltf::Accessor& accessor = model.accessors[static_cast<std::size_t>(accessorIndex)];
  if (accessor.count > kMaxElements) {
    return makeError("{}: accessor {} count {} is larger than the supported {}", what, accessorIndex, accessor.count,
                     kMaxElements);
  }
  return &accessor;
}

}  // namespace

int componentCountOf(int accessorType) {
  switch (accessorType) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0;
  }
}

Result<AttributeStream> readFloatAccessor(const tinygltf::Model& model, int accessorIndex, const std::string& what) {
  const std::string where = fmt::format("{} (accessor {})", what, accessorIndex);
  auto found = findAccessor(model, accessorIndex, where);
  if (!found.ok()) return found.error();
  const tinygltf::Accessor& accessor = **found;
  const int components = componentCountOf(accessor.type);
  const int componentSize = componentSizeOf(accessor.componentType);
  if (components == 0) return makeError("{}: type {} is not SCALAR or VEC2..4", where, accessor.type);
  if (componentSize == 0) return makeError("{}: unsupported componentType {}", where, accessor.componentType);

  const auto elementSize = static_cast<std::size_t>(components * componentSize);
  auto elements = locateAccessorElements(model, accessor, elementSize, where);
  if (!elements.ok()) return elements.error();
  AttributeStream stream;
  stream.components = components;
  stream.values.assign(accessor.count, glm::vec4(0.0f));
  const int componentType = accessor.componentType;
  const bool normalized = accessor.normalized;
  SALAMANDER_TRY(forEachElement(*elements, accessor.count, where,
                                [&](const std::uint8_t* element, std::size_t index) {
                                  glm::vec4& value = stream.values[index];
                                  for (int component = 0; component < components; ++component) {
                                    value[component] = componentAsFloat(element + component * componentSize,
                                                                        componentType, normalized);
                                  }
                                }));
  return stream;
}

Result<std::vector<std::uint32_t>> readIndexAccessor(const tinygltf::Model& model, int accessorIndex,
                                                     const std::string& what) {
  const std::string where = fmt::format("{} indices (accessor {})", what, accessorIndex);
  auto found = findAccessor(model, accessorIndex, where);
  if (!found.ok()) return found.error();
  const tinygltf::Accessor& accessor = **found;
  if (accessor.type != TINYGLTF_TYPE_SCALAR || !isIndexComponentType(accessor.componentType)) {
    return makeError("{}: indices must be SCALAR unsigned byte/short/int (type {}, componentType {})", where,
                     accessor.type, accessor.componentType);
  }
  const int componentType = accessor.componentType;
  const auto elementSize = static_cast<std::size_t>(componentSizeOf(componentType));
  auto elements = locateAccessorElements(model, accessor, elementSize, where);
  if (!elements.ok()) return elements.error();
  std::vector<std::uint32_t> indices(accessor.count, 0u);
  SALAMANDER_TRY(forEachElement(*elements, accessor.count, where,
                                [&](const std::uint8_t* element, std::size_t index) {
                                  indices[index] = componentAsIndex(element, componentType);
                                }));
  return indices;
}

}  // namespace salamander::scene::gltf
