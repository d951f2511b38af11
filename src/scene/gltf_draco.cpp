// KHR_draco_mesh_compression: decodes one primitive's Draco bufferView with libdraco into the same
// AttributeStream form as plain accessors. Every id and index coming from the file is checked (this is why
// we do not use tinygltf's Draco support; see gltf_internal.h).
#include <algorithm>
#include <limits>

#include <draco/compression/decode.h>
#include <draco/core/decoder_buffer.h>

#include "scene/gltf_internal.h"

namespace salamander::scene::gltf {
namespace {

constexpr std::size_t kMaxPoints = std::size_t{1} << 26;

// Largest value of an integral Draco type, for normalising; 0 for non-integral types.
float integralMaximum(draco::DataType type) {
  switch (type) {
    case draco::DT_INT8: return std::numeric_limits<std::int8_t>::max();
    case draco::DT_UINT8: return std::numeric_limits<std::uint8_t>::max();
    case draco::DT_INT16: return std::numeric_limits<std::int16_t>::max();
    case draco::DT_UINT16: return std::numeric_limits<std::uint16_t>::max();
    default: return 0.0f;
  }
}

bool isSigned(draco::DataType type) { return type == draco::DT_INT8 || type == draco::DT_INT16; }

Result<AttributeStream> readAttribute(const draco::Mesh& mesh, const draco::PointAttribute& attribute,
                                      bool accessorNormalized, const std::string& where) {
  const int components = attribute.num_components();
  if (components < 1 || components > 4) {
    return makeError("{}: {} components per value (1..4 supported)", where, components);
  }
  // glTF's `normalized` flag on the accessor is what counts; Draco only normalises on its own when its
  // attribute says so, so the remaining case is done here.
  const float maximum = integralMaximum(attribute.data_type());
  const bool normaliseHere = accessorNormalized && !attribute.normalized() && maximum > 0.0f;
  const bool signedType = isSigned(attribute.data_type());

  AttributeStream stream;
  stream.components = components;
  stream.values.assign(mesh.num_points(), glm::vec4(0.0f));
  for (draco::PointIndex::ValueType point = 0; point < mesh.num_points(); ++point) {
    const draco::AttributeValueIndex valueIndex = attribute.mapped_index(draco::PointIndex(point));
    if (valueIndex.value() >= attribute.size()) {
      return makeError("{}: point {} maps to value {} of {}", where, point, valueIndex.value(), attribute.size());
    }
    float value[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    if (!attribute.ConvertValue<float>(valueIndex, static_cast<std::int8_t>(components), value)) {
      return makeError("{}: value {} cannot be converted to float", where, valueIndex.value());
    }
    glm::vec4& out = stream.values[point];
    for (int component = 0; component < components; ++component) {
      float converted = value[component];
      if (normaliseHere) {
        converted /= maximum;
        if (signedType) converted = std::max(converted, -1.0f);
      }
      out[component] = converted;
    }
  }
  return stream;
}

}  // namespace

Result<DracoGeometry> decodeDraco(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                                  const DracoPrimitive& draco, const std::string& what) {
  const std::string where = what + " KHR_draco_mesh_compression";
  auto bytes = bufferViewBytes(model, draco.bufferView, where);
  if (!bytes.ok()) return bytes.error();

  draco::DecoderBuffer decoderBuffer;
  decoderBuffer.Init(reinterpret_cast<const char*>(bytes->data()), bytes->size());
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&decoderBuffer);
  if (!decoded.ok()) {
    return makeError("{}: Draco decoding failed: {}", where, decoded.status().error_msg_string());
  }
  const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
  if (!mesh) return makeError("{}: Draco decoding produced no mesh", where);

  DracoGeometry geometry;
  geometry.pointCount = mesh->num_points();
  if (geometry.pointCount > kMaxPoints) {
    return makeError("{}: {} points is more than the supported {}", where, geometry.pointCount, kMaxPoints);
  }

  geometry.indices.reserve(static_cast<std::size_t>(mesh->num_faces()) * 3);
  for (draco::FaceIndex::ValueType face = 0; face < mesh->num_faces(); ++face) {
    const draco::Mesh::Face& corners = mesh->face(draco::FaceIndex(face));
    for (int corner = 0; corner < 3; ++corner) {
      const std::uint32_t point = corners[corner].value();
      if (point >= geometry.pointCount) {
        return makeError("{}: face {} uses point {} of {}", where, face, point, geometry.pointCount);
      }
      geometry.indices.push_back(point);
    }
  }

  for (const auto& [name, uniqueId] : draco.attributes) {
    const std::string attributeWhere = fmt::format("{} attribute {} (Draco id {})", where, name, uniqueId);
    const draco::PointAttribute* attribute = mesh->GetAttributeByUniqueId(static_cast<std::uint32_t>(uniqueId));
    if (attribute == nullptr) return makeError("{}: not present in the Draco data", attributeWhere);
    bool normalized = false;
    const auto accessorEntry = primitive.attributes.find(name);
    if (accessorEntry != primitive.attributes.end() && accessorEntry->second >= 0 &&
        static_cast<std::size_t>(accessorEntry->second) < model.accessors.size()) {
      normalized = model.accessors[static_cast<std::size_t>(accessorEntry->second)].normalized;
    }
    auto stream = readAttribute(*mesh, *attribute, normalized, attributeWhere);
    if (!stream.ok()) return stream.error();
    geometry.attributes.emplace(name, std::move(stream).value());
  }
  return geometry;
}

}  // namespace salamander::scene::gltf
