#pragma once
// glTF 2.0 loading (.gltf with .bin and image files, .glb, data URIs) through tinygltf; images are decoded by our
// image_io so bad pictures get a warning and the placeholder. See gltf_model.hpp for what comes out.
#include <filesystem>
#include <string>

#include "assets/gltf_model.hpp"

namespace lucerna {

struct GltfLoadOptions {
    bool decode_images = true;  // decode every image into GltfImage::image (else metadata only)
    // MikkTSpace tangents for primitives whose material has a normal map and that have no TANGENT attribute.
    bool generate_tangents = true;
};

// Throws lucerna::Error("file: /json/path: message") for files that cannot be used: malformed JSON or GLB, missing
// buffers, accessors out of range or of the wrong type, indices past the vertex count, non-finite positions,
// required extensions we lack. Recoverable problems (unsupported used extensions, missing or corrupt images, points
// and lines, morph targets, skins, bad factors) are warnings in GltfModel::diagnostics.
GltfModel load_gltf(const std::filesystem::path& path, const GltfLoadOptions& options = {});

// Same, from memory (tests, fuzzer): `bytes` is a .gltf (JSON) or a .glb (binary, told apart by its magic); `name`
// is used in messages and relative URIs resolve against `base_dir`.
GltfModel load_gltf_from_memory(const std::string& bytes, const std::string& name,
                                const std::filesystem::path& base_dir, const GltfLoadOptions& options = {});

// True for .gltf/.glb paths (case-insensitive).
bool is_gltf_path(const std::filesystem::path& path);

}  // namespace lucerna
