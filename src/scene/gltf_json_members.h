// JSON helpers of the glTF pre-pass (gltf_json.cpp), shared with the parts of it that live with their
// extension (gltf_meshopt.cpp). Only the loader's translation units include this.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "core/result.h"
#include "scene/gltf_internal.h"

namespace salamander::scene::gltf {

using Json = nlohmann::json;

// A member that glTF defines as a non-negative integer: an error naming `where` for any other JSON type;
// absent is not an error (`present` says which).
Status readUnsigned(const Json& object, const char* key, const std::string& where, std::uint64_t& value,
                    bool& present);

// The member `key` when it is an array, else nullptr.
const Json* arrayMember(const Json& object, const char* key);

// EXT_meshopt_compression's part of the pre-pass (gltf_meshopt.cpp): validates the compressed bufferViews
// into prepass.meshoptViews and replaces their fallback buffers by 1-byte placeholders.
Status takeMeshoptViews(Json& document, bool binary, JsonPrepass& prepass);

}  // namespace salamander::scene::gltf
