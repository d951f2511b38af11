// glTF meshes -> CpuScene meshes: one Primitive per drawable glTF primitive, its vertices appended to
// CpuScene::vertices and its indices (relative to Primitive::vertexOffset) to CpuScene::indices.
//
// Primitive modes: TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN are drawn (strips and fans become lists).
// POINTS, LINES, LINE_LOOP and LINE_STRIP are skipped with one warning each: the renderer only rasterises
// triangles. A skipped primitive does not appear in Mesh::primitives, so primitive numbers in messages are the
// file's.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

#include "scene/gltf_deformation.h"
#include "scene/gltf_internal.h"
#include "scene/mesh_processing.h"

namespace salamander::scene::gltf {
namespace {

const char* modeName(int mode) {
  switch (mode) {
    case TINYGLTF_MODE_POINTS: return "POINTS";
    case TINYGLTF_MODE_LINE: return "LINES";
    case TINYGLTF_MODE_LINE_LOOP: return "LINE_LOOP";
    case TINYGLTF_MODE_LINE_STRIP: return "LINE_STRIP";
    case TINYGLTF_MODE_TRIANGLES: return "TRIANGLES";
    case TINYGLTF_MODE_TRIANGLE_STRIP: return "TRIANGLE_STRIP";
    case TINYGLTF_MODE_TRIANGLE_FAN: return "TRIANGLE_FAN";
    default: return "unknown";
  }
}

bool finite(const glm::vec4& value) {
  return std::isfinite(value.x) && std::isfinite(value.y) && std::isfinite(value.z) && std::isfinite(value.w);
}

// The UV set a material's normal texture uses: normalTexture.texCoord, or the KHR_texture_transform
// override, as gltf_materials.cpp resolves it (sets other than 0 and 1 fall back to 0 there too).
int normalTextureTexCoord(const tinygltf::Material& material) {
  int texCoord = material.normalTexture.texCoord;
  const auto transform = material.normalTexture.extensions.find("KHR_texture_transform");
  if (transform != material.normalTexture.extensions.end() && transform->second.IsObject() &&
      transform->second.Has("texCoord") && transform->second.Get("texCoord").IsNumber()) {
    texCoord = static_cast<int>(transform->second.Get("texCoord").GetNumberAsDouble());
  }
  return texCoord == 1 ? 1 : 0;
}

// The vertex attributes the renderer uses, each either absent (empty) or with one value per vertex.
struct PrimitiveStreams {
  AttributeStream position, normal, tangent, uv0, uv1, color;
  bool hasNormal = false, hasTangent = false, hasUv0 = false, hasUv1 = false, hasColor = false;
};

class PrimitiveLoader {
 public:
  PrimitiveLoader(const tinygltf::Model& model, const tinygltf::Primitive& primitive, const DracoPrimitive* draco,
                  std::string what, Warnings& warnings)
      : model_(model), primitive_(primitive), draco_(draco), what_(std::move(what)), warnings_(warnings) {}

  // Appends the primitive to `scene` and `mesh`, or skips it with a warning.
  Status load(CpuScene& scene, Mesh& mesh) {
    const int mode = primitive_.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive_.mode;
    if (mode >= TINYGLTF_MODE_POINTS && mode <= TINYGLTF_MODE_LINE_STRIP) {
      warnings_.add(fmt::format("{}: mode {} is not drawn (only triangles are); primitive skipped", what_,
                                modeName(mode)));
      return success();
    }
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        mode != TINYGLTF_MODE_TRIANGLE_FAN) {
      return makeError("{}: unknown primitive mode {}", what_, mode);
    }
    const int material = primitive_.material;
    if (material < -1 || material >= static_cast<int>(model_.materials.size())) {
      return makeError("{}: material {} does not exist ({} materials)", what_, material, model_.materials.size());
    }

    if (draco_ != nullptr) {
      auto decoded = decodeDraco(model_, primitive_, *draco_, what_);
      if (!decoded.ok()) return decoded.error();
      dracoGeometry_ = std::move(decoded).value();
    }
    PrimitiveStreams streams;
    SALAMANDER_TRY(readStreams(streams));
    const std::size_t vertexCount = streams.position.values.size();

    std::vector<std::uint32_t> indices;
    SALAMANDER_TRY(readIndices(vertexCount, indices));
    // Draco stores faces, i.e. an already expanded triangle list, whatever the mode says.
    if (!dracoGeometry_) {
      if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) indices = triangleStripToList(indices);
      if (mode == TINYGLTF_MODE_TRIANGLE_FAN) indices = triangleFanToList(indices);
    }
    if (indices.size() % 3 != 0) {
      warnings_.add(fmt::format("{}: {} indices is not a multiple of 3; the last {} are ignored", what_,
                                indices.size(), indices.size() % 3));
      indices.resize(indices.size() - indices.size() % 3);
    }
    if (indices.empty()) {
      warnings_.add(fmt::format("{}: no triangles; primitive skipped", what_));
      return success();
    }
    for (std::size_t position = 0; position < indices.size(); ++position) {
      if (indices[position] >= vertexCount) {
        return makeError("{}: index {} (at {}) is not below the vertex count {}", what_, indices[position], position,
                         vertexCount);
      }
    }

    const StreamReader reader{model_, [this](const char* name, AttributeStream& out, bool& present) {
                                return readStream(name, out, present);
                              }};
    auto deformation = readPrimitiveDeformation(primitive_, vertexCount, reader, what_, warnings_);
    if (!deformation.ok()) return deformation.error();

    std::vector<Vertex> vertices = assembleVertices(streams);
    const bool normalMapped =
        material >= 0 && model_.materials[static_cast<std::size_t>(material)].normalTexture.index >= 0;
    const int normalTexCoord =
        normalMapped ? normalTextureTexCoord(model_.materials[static_cast<std::size_t>(material)]) : 0;
    bool hasTangent = streams.hasTangent;
    if (!streams.hasNormal) {
      // glTF: without normals the client computes flat normals and MUST ignore supplied tangents.
      const std::vector<std::uint32_t> corners = indices;
      vertices = unweldTriangles(vertices, indices);
      deformation->reorder(vertexCount, corners);
      computeFlatNormals(vertices, indices);
      for (Vertex& vertex : vertices) vertex.tangent = glm::vec4(0.0f);
      hasTangent = false;
    }
    // Tangents must follow the UV set the normal texture is sampled with; a set the primitive lacks reads
    // as zeros (assembleVertices), which generateTangents treats as degenerate UVs.
    if (!hasTangent && normalMapped) generateTangents(vertices, indices, normalTexCoord);

    constexpr std::size_t kLimit = std::numeric_limits<std::uint32_t>::max();
    if (vertices.size() > kLimit - scene.vertices.size() || indices.size() > kLimit - scene.indices.size()) {
      return makeError("{}: the scene has more than 2^32 vertices or indices", what_);
    }
    Primitive out;
    out.vertexOffset = static_cast<std::uint32_t>(scene.vertices.size());
    out.vertexCount = static_cast<std::uint32_t>(vertices.size());
    out.firstIndex = static_cast<std::uint32_t>(scene.indices.size());
    out.indexCount = static_cast<std::uint32_t>(indices.size());
    out.material = material;
    out.bounds = computeBounds(vertices);
    out.flatNormals = !streams.hasNormal;
    appendDeformation(std::move(deformation).value(), vertices, scene, out);
    scene.vertices.insert(scene.vertices.end(), vertices.begin(), vertices.end());
    scene.indices.insert(scene.indices.end(), indices.begin(), indices.end());
    mesh.primitives.push_back(out);
    return success();
  }

 private:
  // One attribute from the Draco data when it is compressed there, else from its accessor.
  Status readStream(const char* name, AttributeStream& out, bool& present) {
    present = false;
    if (dracoGeometry_) {
      auto found = dracoGeometry_->attributes.find(name);
      if (found != dracoGeometry_->attributes.end()) {
        out = std::move(found->second);
        present = true;
        return success();
      }
    }
    const auto found = primitive_.attributes.find(name);
    if (found == primitive_.attributes.end()) return success();
    auto stream = readFloatAccessor(model_, found->second, fmt::format("{} {}", what_, name));
    if (!stream.ok()) return stream.error();
    out = std::move(stream).value();
    present = true;
    return success();
  }

  Status checkStream(const char* name, const AttributeStream& stream, std::size_t vertexCount, int minimumComponents,
                     int maximumComponents) {
    if (stream.components < minimumComponents || stream.components > maximumComponents) {
      return makeError("{} {}: {} components per element (expected {}..{})", what_, name, stream.components,
                       minimumComponents, maximumComponents);
    }
    if (stream.values.size() != vertexCount) {
      return makeError("{} {}: {} elements, but POSITION has {}", what_, name, stream.values.size(), vertexCount);
    }
    return success();
  }

  // Non-finite values outside POSITION are replaced by 0 with one warning: they would poison shading, but
  // the geometry itself is still sound.
  void sanitise(const char* name, AttributeStream& stream) {
    std::size_t replaced = 0;
    for (glm::vec4& value : stream.values) {
      if (finite(value)) continue;
      for (int component = 0; component < 4; ++component) {
        if (!std::isfinite(value[component])) value[component] = 0.0f;
      }
      ++replaced;
    }
    if (replaced > 0) {
      warnings_.add(fmt::format("{} {}: {} non-finite values replaced by 0", what_, name, replaced));
    }
  }

  Status readStreams(PrimitiveStreams& streams) {
    bool hasPosition = false;
    SALAMANDER_TRY(readStream("POSITION", streams.position, hasPosition));
    if (!hasPosition) return makeError("{}: no POSITION attribute", what_);
    const std::size_t vertexCount = streams.position.values.size();
    SALAMANDER_TRY(checkStream("POSITION", streams.position, vertexCount, 3, 3));
    for (std::size_t vertex = 0; vertex < vertexCount; ++vertex) {
      const glm::vec4& position = streams.position.values[vertex];
      if (!finite(position)) {
        return makeError("{}: POSITION of vertex {} is not finite ({}, {}, {})", what_, vertex, position.x,
                         position.y, position.z);
      }
    }
    struct Optional {
      const char* name;
      AttributeStream& stream;
      bool& present;
      int minimumComponents;
      int maximumComponents;
    };
    const Optional optionals[] = {
        {"NORMAL", streams.normal, streams.hasNormal, 3, 3},
        {"TANGENT", streams.tangent, streams.hasTangent, 4, 4},
        {"TEXCOORD_0", streams.uv0, streams.hasUv0, 2, 2},
        {"TEXCOORD_1", streams.uv1, streams.hasUv1, 2, 2},
        {"COLOR_0", streams.color, streams.hasColor, 3, 4},
    };
    for (const Optional& optional : optionals) {
      SALAMANDER_TRY(readStream(optional.name, optional.stream, optional.present));
      if (!optional.present) continue;
      SALAMANDER_TRY(checkStream(optional.name, optional.stream, vertexCount, optional.minimumComponents,
                                 optional.maximumComponents));
      sanitise(optional.name, optional.stream);
    }
    return success();
  }

  Status readIndices(std::size_t vertexCount, std::vector<std::uint32_t>& indices) {
    if (dracoGeometry_) {
      indices = std::move(dracoGeometry_->indices);
      return success();
    }
    if (primitive_.indices >= 0) {
      auto read = readIndexAccessor(model_, primitive_.indices, what_);
      if (!read.ok()) return read.error();
      indices = std::move(read).value();
      return success();
    }
    // Non-indexed: vertices in order.
    indices.resize(vertexCount);
    std::iota(indices.begin(), indices.end(), 0u);
    return success();
  }

  static std::vector<Vertex> assembleVertices(const PrimitiveStreams& streams) {
    const std::size_t vertexCount = streams.position.values.size();
    std::vector<Vertex> vertices(vertexCount);
    for (std::size_t index = 0; index < vertexCount; ++index) {
      Vertex& vertex = vertices[index];
      vertex.position = glm::vec3(streams.position.values[index]);
      vertex.normal = streams.hasNormal ? glm::vec3(streams.normal.values[index]) : glm::vec3(0.0f);
      const glm::vec4 uv0 = streams.hasUv0 ? streams.uv0.values[index] : glm::vec4(0.0f);
      vertex.uv0x = uv0.x;
      vertex.uv0y = uv0.y;
      vertex.uv1 = streams.hasUv1 ? glm::vec2(streams.uv1.values[index]) : glm::vec2(0.0f);
      vertex.tangent = streams.hasTangent ? streams.tangent.values[index] : glm::vec4(0.0f);
      if (!streams.hasColor) {
        vertex.color = glm::vec4(1.0f);
      } else {
        // COLOR_0 is linear in glTF already; a VEC3 colour is opaque.
        vertex.color = streams.color.values[index];
        if (streams.color.components == 3) vertex.color.w = 1.0f;
      }
    }
    return vertices;
  }

  const tinygltf::Model& model_;
  const tinygltf::Primitive& primitive_;
  const DracoPrimitive* draco_;
  std::string what_;
  Warnings& warnings_;
  std::optional<DracoGeometry> dracoGeometry_;
};

}  // namespace

Status loadMeshes(const tinygltf::Model& model, const JsonPrepass& prepass, CpuScene& scene, Warnings& warnings) {
  scene.meshes.reserve(model.meshes.size());
  for (std::size_t meshIndex = 0; meshIndex < model.meshes.size(); ++meshIndex) {
    const tinygltf::Mesh& source = model.meshes[meshIndex];
    Mesh mesh;
    mesh.name = source.name.empty() ? fmt::format("mesh {}", meshIndex) : source.name;
    for (std::size_t primitiveIndex = 0; primitiveIndex < source.primitives.size(); ++primitiveIndex) {
      const auto draco = prepass.draco.find({static_cast<int>(meshIndex), static_cast<int>(primitiveIndex)});
      PrimitiveLoader loader(model, source.primitives[primitiveIndex],
                             draco == prepass.draco.end() ? nullptr : &draco->second,
                             fmt::format("mesh {} '{}' primitive {}", meshIndex, source.name, primitiveIndex),
                             warnings);
      SALAMANDER_TRY(loader.load(scene, mesh));
    }
    // glTF: every primitive of a mesh has the same number of morph targets, which mesh.weights matches.
    mesh.morphTargetCount = mesh.primitives.empty() ? 0 : mesh.primitives.front().morphTargetCount;
    for (std::size_t index = 0; index < mesh.primitives.size(); ++index) {
      if (mesh.primitives[index].morphTargetCount != mesh.morphTargetCount) {
        return makeError("mesh {} '{}': primitive {} has {} morph targets, primitive 0 has {}", meshIndex, source.name,
                         index, mesh.primitives[index].morphTargetCount, mesh.morphTargetCount);
      }
    }
    mesh.weights.assign(mesh.morphTargetCount, 0.0f);
    if (!source.weights.empty() && source.weights.size() != mesh.morphTargetCount) {
      warnings.add(fmt::format("mesh {} '{}': {} default weights for {} morph targets; the missing ones are 0, "
                               "the extra ones ignored",
                               meshIndex, source.name, source.weights.size(), mesh.morphTargetCount));
    }
    for (std::size_t index = 0; index < std::min<std::size_t>(source.weights.size(), mesh.morphTargetCount); ++index) {
      const float weight = static_cast<float>(source.weights[index]);
      if (!std::isfinite(weight)) return makeError("mesh {} '{}': default weight {} is not finite", meshIndex, source.name, index);
      mesh.weights[index] = weight;
    }
    scene.meshes.push_back(std::move(mesh));
  }
  return success();
}

}  // namespace salamander::scene::gltf
