#pragma once
// A small glTF 2.0 writer for tests (our own code, nlohmann-json): build a document with buffers, accessors,
// materials, meshes and nodes, then write it as .gltf with an embedded data-URI buffer, as .gltf + .bin, or as .glb.
// Ready-made test files come from the functions below the class.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/image.hpp"
#include "scene/asset_cache.hpp"

namespace lucerna::test {

class GltfWriter {
public:
    GltfWriter();
    nlohmann::json& doc() { return doc_; }

    // Appends bytes to the one binary buffer (buffer 0, 4-byte aligned); returns the new bufferView. Buffers a test
    // adds to doc()["buffers"] come after it (index 1 on).
    int add_view(const void* data, std::size_t size, std::size_t stride = 0);
    // An accessor over a view (componentType, count, "VEC3" ...). min/max are added when given.
    int add_accessor(int view, int component_type, std::size_t count, const std::string& type, bool normalized = false,
                     std::size_t byte_offset = 0);
    // View + accessor of floats; `type` decides the element size. POSITION accessors get min/max (required).
    int add_floats(const std::vector<float>& values, const std::string& type, bool with_bounds = false);
    // Unsigned indices as UNSIGNED_BYTE (5121), UNSIGNED_SHORT (5123) or UNSIGNED_INT (5125).
    int add_indices(const std::vector<std::uint32_t>& indices, int component_type = 5125);
    // Encodes `image` as PNG: into a bufferView (glb style) or as a data URI; returns the image index.
    int add_png_image(const Image& image, bool as_buffer_view);
    int add_image_uri(const std::string& uri);
    int add_texture(int image, int sampler = -1);
    int add(const char* array, nlohmann::json value);  // appends to doc[array], returns its index

    // The whole file with the buffer as a base64 data URI.
    std::string gltf_embedded() const;
    // Writes `dir/name.gltf` and `dir/name.bin`; returns the .gltf path.
    std::filesystem::path write_gltf_bin(const std::filesystem::path& dir, const std::string& name) const;
    // A binary .glb (JSON chunk + BIN chunk).
    std::string glb() const;

private:
    nlohmann::json with_buffer(nlohmann::json bin) const;
    nlohmann::json doc_;
    std::vector<std::uint8_t> bin_;
};

// Writes `w` as NAME.gltf (embedded buffer) into a fresh temporary folder and loads it as a scene through `assets`.
Scene load_written_gltf(const std::string& name, const GltfWriter& w, AssetCache& assets);

std::string base64(const std::uint8_t* data, std::size_t size);
std::vector<std::uint8_t> png_bytes(const Image& image);
// A w x h RGBA checker of two colours (cells of `cell` pixels), rows bottom-up like every Image.
Image checker_image(int w, int h, int cell, const std::uint8_t a[4], const std::uint8_t b[4]);

// A unit quad in z = 0 split into two primitives (one triangle each) with two materials: material 0 has a base
// colour texture (KHR_texture_transform, clamped nearest sampler) and a normal map (scale 0.5); material 1 is emissive
// (KHR_materials_emissive_strength 4), MASK 0.3, double-sided, with occlusion (0.6) and metallic-roughness maps.
// One node holds the mesh. Images are embedded PNGs: data URIs, or buffer views when `images_in_buffer`.
GltfWriter two_primitive_quad(bool images_in_buffer = false);

// Node hierarchy: root "parent" (TRS: translate (1,0,0), rotate 90 degrees about +Z, scale 2) with child "child"
// (matrix: translate (0,1,0)) holding a one-triangle mesh; a second root "lone" with a matrix node.
GltfWriter node_hierarchy();

// two_primitive_quad with primitive 0's positions and indices in EXT_meshopt_compression views (encoded by
// meshoptimizer; `stride_override` writes a wrong byteStride, `corrupt` damages the data).
GltfWriter meshopt_quad(int stride_override = 0, bool corrupt = false);
// two_primitive_quad with primitive 0 a KHR_draco_mesh_compression triangle (positions and UVs encoded by libdraco;
// `corrupt` cuts the data in half), as a .glb or an embedded .gltf.
std::string draco_quad(bool corrupt, bool glb);

// A cylinder along +Y (y from 0 to 2, radius 0.25, kCylinderRings rings of kCylinderSegments vertices, normals
// outward, no caps) skinned to two joints: "root" at the origin and its child "tip" at y = 1. Vertices below y = 0.5
// follow root, above 1.5 tip, blended linearly between (JOINTS_0 as UNSIGNED_BYTE). Animation 0, "bend", turns tip
// about +Z from 0 degrees at t = 0 to 90 at t = 1 (LINEAR); animation 1, "lift", moves root up by 1 over 2 s
// (CUBICSPLINE, zero tangents). The mesh's node is translated by (5, 0, 0), which a skinned mesh must ignore.
inline constexpr int kCylinderRings = 9, kCylinderSegments = 12;
GltfWriter skinned_cylinder();
// A unit quad in z = 0 (corners (0,0), (1,0), (1,1), (0,1)) with two morph targets: 0 lifts the top edge by +1 in y,
// 1 pushes the right edge by +0.5 in x (and has NORMAL deltas of zero). Mesh weights [0.5, 0]; animation 0, "grow",
// steps the weights from [0, 0] at t = 0 to [1, 1] at t = 1 (STEP).
GltfWriter morph_quad();

// A unit quad in z = 0 centred on the origin (corners (-0.5,-0.5) .. (0.5,0.5)), facing +Z, with COLOR_0 (RGBA
// unsigned byte, normalised) red, green, blue, white at the corners in that order (bottom-left, bottom-right,
// top-right, top-left), TEXCOORD_0 0..1 and TEXCOORD_1 = 2 x TEXCOORD_0. Material 0 ("colour"): white, unlit (or lit
// metallic 0 roughness 0.6 when `lit`). With `texcoord1_checker`, a 2x2 blue/white checker as base colour texture
// read through texCoord 1 (nearest, repeat); `scale_instead` reads it through TEXCOORD_0 with KHR_texture_transform
// scale 2 (the same picture); either way the vertex colours are white.
GltfWriter vertex_colour_quad(bool lit, bool texcoord1_checker = false, bool scale_instead = false);

}  // namespace lucerna::test
