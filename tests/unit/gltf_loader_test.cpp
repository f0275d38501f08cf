// glTF loading on files our own writer makes (tests/support/gltf_writer.*): materials and texture slots, one set per
// primitive, hierarchy matrices, strips/fans, non-indexed primitives, and bad input with its JSON-path message.
#include "assets/gltf_loader.hpp"

#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>
#include <gtest/gtest.h>
#include <meshoptimizer.h>

#include <array>
#include <cmath>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>

#include "core/error.hpp"
#include "support/gltf_writer.hpp"
#include "support/test_support.hpp"

namespace lucerna {
namespace {

using test::GltfWriter;

GltfModel load(const std::string& bytes, const std::filesystem::path& dir = {}) {
    return load_gltf_from_memory(bytes, "model.gltf", dir);
}

// Loads and expects lucerna::Error with `needle` in its message.
void expect_error(const std::string& bytes, const std::string& needle) {
    try {
        load(bytes);
        FAIL() << "no error; expected: " << needle;
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        EXPECT_EQ(std::string(e.what()).rfind("model.gltf: ", 0), 0u) << e.what();
    }
}

std::string dump_warnings(const GltfModel& m) {
    std::string s;
    for (const auto& d : m.diagnostics.items()) s += d.text() + "\n";
    return s;
}

TEST(GltfLoader, QuadWithTwoPrimitivesGivesOneSetPerPrimitive) {
    const GltfModel m = load(test::two_primitive_quad().gltf_embedded());
    ASSERT_EQ(m.meshes.size(), 1u);
    const MeshData& d = m.meshes[0].data;
    ASSERT_EQ(d.sets.size(), 2u);
    EXPECT_EQ(d.sets[0], (MaterialSet{0, 3, 0}));
    EXPECT_EQ(d.sets[1], (MaterialSet{3, 3, 1}));
    EXPECT_EQ(d.vertices.size(), 6u);
    EXPECT_EQ(d.materials.size(), 2u);
    EXPECT_EQ(m.meshes[0].material_indices, (std::vector<int>{0, 1}));
    EXPECT_EQ(d.materials[1].name, "glowing");
    EXPECT_TRUE(d.has_normals);
    EXPECT_TRUE(d.has_uvs);
    // glTF v (down) is flipped to our v (up): the corner at y = 1 has glTF v = 0 -> ours 1.
    EXPECT_FLOAT_EQ(d.vertices[2].uv.y, 1.0f);
    EXPECT_FLOAT_EQ(d.vertices[0].uv.y, 0.0f);
    EXPECT_EQ(m.meshes[0].primitives.size(), 2u);
    EXPECT_EQ(m.meshes[0].primitives[1].set, 1);
    EXPECT_TRUE(m.diagnostics.empty()) << dump_warnings(m);
}

TEST(GltfLoader, MaterialFactorsAndTextureSlots) {
    const GltfModel m = load(test::two_primitive_quad().gltf_embedded());
    ASSERT_EQ(m.materials.size(), 2u);
    const Material& a = m.materials[0];
    EXPECT_EQ(a.shading, ShadingModel::MetallicRoughness);
    EXPECT_EQ(a.base_color, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
    EXPECT_EQ(a.diffuse, glm::vec3(0.5f, 0.25f, 1.0f));  // the Blinn-Phong view of the base colour
    EXPECT_FLOAT_EQ(a.metallic, 0.25f);
    EXPECT_FLOAT_EQ(a.roughness, 0.75f);
    ASSERT_TRUE(a.diffuse_map);
    EXPECT_EQ(a.diffuse_map->image, 0);
    EXPECT_TRUE(a.diffuse_map->gltf_uv);
    EXPECT_EQ(a.diffuse_map->offset, glm::vec2(0.5f, 0.0f));
    EXPECT_EQ(a.diffuse_map->scale, glm::vec2(2.0f, 3.0f));
    EXPECT_FLOAT_EQ(a.diffuse_map->rotation, 0.5f);
    EXPECT_EQ(a.diffuse_map->sampler.wrap_s, WrapMode::ClampToEdge);
    EXPECT_EQ(a.diffuse_map->sampler.wrap_t, WrapMode::MirroredRepeat);
    EXPECT_EQ(a.diffuse_map->sampler.mag_filter, TextureFilter::Nearest);
    EXPECT_EQ(a.diffuse_map->sampler.min_filter, TextureFilter::Nearest);
    EXPECT_FALSE(a.diffuse_map->sampler.mipmaps());
    ASSERT_TRUE(a.normal_map);
    EXPECT_FLOAT_EQ(a.normal_factor, 0.5f);
    EXPECT_EQ(a.bump_kind, BumpKind::NormalMap);
    EXPECT_TRUE(a.normal_map->sampler.mipmaps());  // no sampler: trilinear
    EXPECT_FALSE(a.occlusion_map);
    EXPECT_EQ(a.alpha_mode, AlphaMode::Opaque);
    EXPECT_FALSE(a.double_sided);

    const Material& b = m.materials[1];
    EXPECT_EQ(b.emission, glm::vec3(1.0f, 0.5f, 0.0f));
    EXPECT_FLOAT_EQ(b.emissive_strength, 4.0f);
    EXPECT_EQ(b.alpha_mode, AlphaMode::Mask);
    EXPECT_FLOAT_EQ(b.alpha_cutoff, 0.3f);
    EXPECT_TRUE(b.double_sided);
    ASSERT_TRUE(b.occlusion_map);
    EXPECT_FLOAT_EQ(b.occlusion_strength, 0.6f);
    ASSERT_TRUE(b.metallic_roughness_map);
    EXPECT_EQ(b.metallic_roughness_map->image, 0);
    EXPECT_FLOAT_EQ(b.metallic, 1.0f);  // glTF defaults
    EXPECT_FLOAT_EQ(b.roughness, 1.0f);
    EXPECT_FALSE(b.transparent());  // MASK is not blended
}

TEST(GltfLoader, EmbeddedImagesDecodeFromDataUrisAndBufferViews) {
    for (bool in_buffer : {false, true}) {
        const GltfModel m = load(test::two_primitive_quad(in_buffer).gltf_embedded());
        ASSERT_EQ(m.images.size(), 2u);
        ASSERT_TRUE(m.images[0].image) << dump_warnings(m);
        EXPECT_TRUE(m.images[0].embedded);
        EXPECT_EQ(m.images[0].image->width, 4);
        // Bottom-left pixel of the checker (red cell), rows bottom-up after the round trip.
        EXPECT_EQ(m.images[0].image->at(0, 0)[0], 255);
        EXPECT_EQ(m.images[0].image->at(0, 0)[1], 0);
        EXPECT_EQ(m.images[0].image->at(2, 0)[1], 255);  // white cell
    }
}

TEST(GltfLoader, GlbAndGltfPlusBinLoadTheSame) {
    const GltfWriter w = test::two_primitive_quad(true);
    const GltfModel glb = load(w.glb());
    const auto dir = test::temp_dir("gltf_bin");
    const GltfModel bin = load_gltf(w.write_gltf_bin(dir, "quad"));
    for (const GltfModel* m : {&glb, &bin}) {
        ASSERT_EQ(m->meshes.size(), 1u);
        EXPECT_EQ(m->meshes[0].data.indices.size(), 6u);
        EXPECT_EQ(m->meshes[0].data.vertices[1].position, glm::vec3(1, 0, 0));
        ASSERT_TRUE(m->images[0].image) << dump_warnings(*m);
        EXPECT_TRUE(m->diagnostics.empty()) << dump_warnings(*m);
    }
}

TEST(GltfLoader, ExternalImageFilesLoadAndMissingOnesWarn) {
    GltfWriter w = test::two_primitive_quad();
    const auto dir = test::temp_dir("gltf_images");
    const std::uint8_t g[4] = {0, 255, 0, 255};
    const std::vector<std::uint8_t> png = test::png_bytes(test::checker_image(2, 2, 1, g, g));
    test::write_file(dir / "tex dir" / "green.png", std::string(png.begin(), png.end()));
    w.doc()["images"][0] = {{"uri", "tex%20dir/green.png"}};
    w.doc()["images"][1] = {{"uri", "missing.png"}};
    std::ofstream(dir / "m.gltf") << w.gltf_embedded();
    const GltfModel m = load_gltf(dir / "m.gltf");
    ASSERT_TRUE(m.images[0].image) << dump_warnings(m);
    EXPECT_EQ(m.images[0].image->at(0, 0)[1], 255);
    EXPECT_FALSE(m.images[0].embedded);
    EXPECT_FALSE(m.images[1].image);
    EXPECT_TRUE(m.diagnostics.contains("/images/1: texture not found")) << dump_warnings(m);
    EXPECT_EQ(m.materials[0].normal_map->path, (dir / "missing.png").string());
}

TEST(GltfLoader, CorruptEmbeddedImageWarnsAndKeepsTheSlot) {
    GltfWriter w = test::two_primitive_quad();
    w.doc()["images"][0] = {{"uri", "data:image/png;base64," + test::base64((const std::uint8_t*)"notapng", 7)}};
    const GltfModel m = load(w.gltf_embedded());
    EXPECT_FALSE(m.images[0].image);
    EXPECT_TRUE(m.diagnostics.contains("/images/0: cannot read texture")) << dump_warnings(m);
    EXPECT_TRUE(m.materials[0].diffuse_map);
}

TEST(GltfLoader, HierarchyWorldMatrices) {
    const GltfModel m = load(test::node_hierarchy().gltf_embedded());
    ASSERT_EQ(m.nodes.size(), 3u);
    EXPECT_EQ(m.roots, (std::vector<int>{0, 2}));
    Diagnostics d;
    const GltfFlattened f = flatten_nodes(m, d);
    EXPECT_TRUE(d.empty());
    ASSERT_EQ(f.meshes.size(), 2u);
    EXPECT_EQ(f.meshes[0].node, 1);
    // child origin: T(1,0,0) * Rz(90) * S(2) * T(0,1,0) * 0 = (1,0,0) + Rz(90) (0,2,0) = (-1, 0, 0)
    const glm::vec4 o = f.meshes[0].world * glm::vec4(0, 0, 0, 1);
    EXPECT_NEAR(o.x, -1.0f, 1e-5f);
    EXPECT_NEAR(o.y, 0.0f, 1e-5f);
    const glm::vec4 x = f.meshes[0].world * glm::vec4(1, 0, 0, 0);  // +X -> 2 * +Y
    EXPECT_NEAR(x.y, 2.0f, 1e-5f);
    EXPECT_NEAR(x.x, 0.0f, 1e-5f);
    EXPECT_EQ(f.meshes[1].world[3], glm::vec4(5, 6, 7, 1));
    // Primitive without normals: flat normals, vertices per triangle; +Z for this counter-clockwise triangle.
    EXPECT_EQ(m.meshes[0].data.vertices[0].normal, glm::vec3(0, 0, 1));
    EXPECT_FALSE(m.meshes[0].data.has_normals);
    // No material: the glTF default material is appended.
    ASSERT_EQ(m.materials.size(), 1u);
    EXPECT_EQ(m.materials[0].name, "default");
}

TEST(GltfLoader, NodeCycleWarnsAndTerminates) {
    GltfWriter w = test::node_hierarchy();
    w.doc()["nodes"][1]["children"] = {0};  // child -> parent: a cycle
    const GltfModel m = load(w.gltf_embedded());
    Diagnostics d;
    const GltfFlattened f = flatten_nodes(m, d);
    EXPECT_EQ(f.meshes.size(), 2u);
    EXPECT_TRUE(d.contains("/nodes/0: reached twice")) << (d.empty() ? "" : d.items()[0].text());
}

// Points, lines, line loops and line strips (modes 0-3) load as sets of points and line pairs; without normals
// their material is an unlit copy, with normals it is the material itself.
TEST(GltfLoader, PointsAndLinesLoadAsPairsAndUnlitWithoutNormals) {
    GltfWriter w;
    const std::vector<float> four = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    const std::vector<float> up = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    w.add("materials", {{"name", "red"}, {"pbrMetallicRoughness", {{"baseColorFactor", {1, 0, 0, 1}}}}});
    auto prim = [&](int mode, bool normals) {
        nlohmann::json attributes = {{"POSITION", w.add_floats(four, "VEC3", true)}};
        if (normals) attributes["NORMAL"] = w.add_floats(up, "VEC3");
        return nlohmann::json{{"attributes", attributes}, {"mode", mode}, {"material", 0}};
    };
    w.add("meshes", {{"primitives", {prim(0, false), prim(1, false), prim(2, false), prim(3, false), prim(1, true)}}});
    const GltfModel m = load(w.gltf_embedded());
    EXPECT_TRUE(m.diagnostics.empty()) << dump_warnings(m);
    const MeshData& d = m.meshes[0].data;
    ASSERT_EQ(d.sets.size(), 5u);
    auto elements = [&](std::size_t s) {
        const MaterialSet& set = d.sets[s];
        std::vector<std::uint32_t> local;  // indices relative to the primitive's first vertex (4 vertices each)
        for (std::uint32_t i = 0; i < set.index_count; ++i)
            local.push_back(d.indices[set.first_index + i] - 4 * std::uint32_t(s));
        return local;
    };
    EXPECT_EQ(d.sets[0].primitive, Primitive::Points);
    EXPECT_EQ(elements(0), (std::vector<std::uint32_t>{0, 1, 2, 3}));
    EXPECT_EQ(d.sets[1].primitive, Primitive::Lines);
    EXPECT_EQ(elements(1), (std::vector<std::uint32_t>{0, 1, 2, 3}));
    EXPECT_EQ(d.sets[2].primitive, Primitive::Lines);  // LINE_LOOP: closed back to the first vertex
    EXPECT_EQ(elements(2), (std::vector<std::uint32_t>{0, 1, 1, 2, 2, 3, 3, 0}));
    EXPECT_EQ(d.sets[3].primitive, Primitive::Lines);  // LINE_STRIP
    EXPECT_EQ(elements(3), (std::vector<std::uint32_t>{0, 1, 1, 2, 2, 3}));
    for (int s = 0; s < 4; ++s) EXPECT_TRUE(d.materials[d.sets[std::size_t(s)].material].unlit) << s;
    EXPECT_FALSE(d.materials[d.sets[4].material].unlit);  // lines with normals are lit
    EXPECT_EQ(d.triangle_count(), 0u);
}

TEST(GltfLoader, StripsFansAndNonIndexedPrimitives) {
    GltfWriter w;
    const std::vector<float> strip = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};  // zig-zag quad
    const std::vector<float> fan = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, -1, 1, 0};
    const std::vector<float> six = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0};
    w.add("meshes", {{"primitives",
                      {{{"attributes", {{"POSITION", w.add_floats(strip, "VEC3", true)}}}, {"mode", 5}},
                       {{"attributes", {{"POSITION", w.add_floats(fan, "VEC3", true)}}},
                        {"indices", w.add_indices({0, 1, 2, 3, 4}, 5121)},
                        {"mode", 6}},
                       {{"attributes", {{"POSITION", w.add_floats(six, "VEC3", true)}}}},
                       {{"attributes", {{"POSITION", w.add_floats(six, "VEC3", true)}}}, {"mode", 1}}}}});
    const GltfModel m = load(w.gltf_embedded());
    const MeshData& d = m.meshes[0].data;
    ASSERT_EQ(d.sets.size(), 4u);
    EXPECT_EQ(d.sets[0].index_count, 6u);
    EXPECT_EQ(d.sets[1].index_count, 9u);
    EXPECT_EQ(d.sets[2].index_count, 6u);
    EXPECT_EQ(d.sets[3].index_count, 6u);  // six vertices as three lines
    EXPECT_EQ(d.sets[3].primitive, Primitive::Lines);
    EXPECT_EQ(d.sets[3].triangle_count(), 0u);
    EXPECT_EQ(m.meshes[0].primitives[3].set, 3);
    EXPECT_TRUE(m.diagnostics.empty()) << dump_warnings(m);
    // Every triangle of the strip and the fan faces +Z (winding kept counter-clockwise).
    for (std::size_t t = 0; t < d.sets[3].first_index; t += 3) {
        const glm::vec3 a = d.vertices[d.indices[t]].position, b = d.vertices[d.indices[t + 1]].position,
                        c = d.vertices[d.indices[t + 2]].position;
        EXPECT_GT(glm::cross(b - a, c - a).z, 0.0f) << "triangle " << t / 3;
    }
}

TEST(GltfLoader, NormalMappedPrimitiveWithoutTangentsGetsMikkTSpace) {
    const GltfModel m = load(test::two_primitive_quad().gltf_embedded());
    EXPECT_TRUE(m.meshes[0].primitives[0].tangents_generated);
    EXPECT_FALSE(m.meshes[0].primitives[1].tangents_generated);  // material 1 has no normal map
    const Vertex& v = m.meshes[0].data.vertices[0];
    EXPECT_NEAR(v.tangent.x, 1.0f, 1e-5f);  // +u runs along +X
    EXPECT_FLOAT_EQ(v.tangent.w, 1.0f);
    EXPECT_TRUE(m.meshes[0].data.has_tangents);
}

TEST(GltfLoader, SuppliedTangentsAreKept) {
    GltfWriter w = test::two_primitive_quad();
    const int t = w.add_floats({0, 1, 0, -1, 0, 1, 0, -1, 0, 1, 0, -1}, "VEC4");
    w.doc()["meshes"][0]["primitives"][0]["attributes"]["TANGENT"] = t;
    const GltfModel m = load(w.gltf_embedded());
    EXPECT_TRUE(m.meshes[0].primitives[0].tangents_supplied);
    EXPECT_FALSE(m.meshes[0].primitives[0].tangents_generated);
    EXPECT_EQ(m.meshes[0].data.vertices[0].tangent, glm::vec4(0, 1, 0, -1));
}

TEST(GltfLoader, NormalizedIntegerTexcoordsAndSparseAccessors) {
    GltfWriter w = test::two_primitive_quad();
    const std::uint16_t uv[6] = {0, 65535, 65535, 65535, 65535, 0};
    const int a = w.add_accessor(w.add_view(uv, sizeof uv), 5123, 3, "VEC2", true);
    w.doc()["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = a;
    // Sparse POSITION for primitive 1: vertex 2 moved to (0, 2, 0).
    const std::uint8_t idx[1] = {2};
    const float val[3] = {0, 2, 0};
    const int iv = w.add_view(idx, 1), vv = w.add_view(val, sizeof val);
    auto& pos = w.doc()["accessors"][w.doc()["meshes"][0]["primitives"][1]["attributes"]["POSITION"].get<int>()];
    pos["sparse"] = {
        {"count", 1}, {"indices", {{"bufferView", iv}, {"componentType", 5121}}}, {"values", {{"bufferView", vv}}}};
    const GltfModel m = load(w.gltf_embedded());
    const MeshData& d = m.meshes[0].data;
    EXPECT_FLOAT_EQ(d.vertices[1].uv.x, 1.0f);
    EXPECT_FLOAT_EQ(d.vertices[1].uv.y, 0.0f);
    EXPECT_EQ(d.vertices[5].position, glm::vec3(0, 2, 0));
}

// KHR_mesh_quantization (gltfpack's default output): integer positions (the node's transform dequantizes them),
// normalized byte normals and short tangents, byte texture coordinates; without the extension the same file is refused.
TEST(GltfLoader, MeshQuantizationReadsIntegerAttributes) {
    GltfWriter w = test::two_primitive_quad();
    const std::uint16_t positions[9] = {0, 0, 0, 4, 0, 0, 4, 4, 0};  // x 0.25 by the node: the unit quad's corners
    const std::int8_t normals[12] = {0, 0, 127, 0, 0, 0, 127, 0, 0, 0, 127, 0};  // VEC3 elements padded to 4 bytes
    const std::int16_t tangents[12] = {32767, 0, 0, -32767, 32767, 0, 0, -32767, 32767, 0, 0, -32767};
    const std::uint8_t uvs[6] = {0, 2, 2, 2, 2, 0};  // not normalized: the texture transform would scale them
    nlohmann::json& attributes = w.doc()["meshes"][0]["primitives"][0]["attributes"];
    attributes["POSITION"] = w.add_accessor(w.add_view(positions, sizeof positions), 5123, 3, "VEC3");
    w.doc()["accessors"][attributes["POSITION"].get<int>()]["min"] = {0, 0, 0};
    w.doc()["accessors"][attributes["POSITION"].get<int>()]["max"] = {4, 4, 0};
    attributes["NORMAL"] = w.add_accessor(w.add_view(normals, sizeof normals, 4), 5120, 3, "VEC3", true);
    attributes["TANGENT"] = w.add_accessor(w.add_view(tangents, sizeof tangents), 5122, 3, "VEC4", true);
    attributes["TEXCOORD_0"] = w.add_accessor(w.add_view(uvs, sizeof uvs), 5121, 3, "VEC2");
    w.doc()["nodes"][0]["scale"] = {0.25, 0.25, 0.25};
    const std::string unquantized = w.gltf_embedded();
    expect_error(unquantized, "POSITION has component type UNSIGNED_SHORT");
    w.doc()["extensionsUsed"].push_back("KHR_mesh_quantization");
    w.doc()["extensionsRequired"] = {"KHR_mesh_quantization"};
    const GltfModel m = load(w.gltf_embedded());
    EXPECT_TRUE(m.diagnostics.empty()) << dump_warnings(m);
    const MeshData& d = m.meshes[0].data;
    EXPECT_EQ(d.vertices[1].position, glm::vec3(4, 0, 0));
    EXPECT_EQ(d.vertices[0].normal, glm::vec3(0, 0, 1));
    EXPECT_EQ(d.vertices[0].tangent, glm::vec4(1, 0, 0, -1));
    EXPECT_FLOAT_EQ(d.vertices[1].uv.x, 2.0f);
    EXPECT_FLOAT_EQ(d.vertices[1].uv.y, -1.0f);  // glTF v = 2 is ours 1 - 2
    // Normals must stay normalized integers, even with the extension.
    w.doc()["accessors"][attributes["NORMAL"].get<int>()]["normalized"] = false;
    expect_error(w.gltf_embedded(), "NORMAL uses BYTE without normalized: true");
}

// EXT_meshopt_compression (gltfpack -c): compressed views decode to what they hold; bad parameters and corrupt data
// are errors naming the view, never a decoder assertion.
TEST(GltfLoader, MeshoptCompressedViewsDecode) {
    const GltfModel m = load(test::meshopt_quad().glb());
    EXPECT_TRUE(m.diagnostics.empty()) << dump_warnings(m);
    const MeshData& d = m.meshes[0].data;
    ASSERT_GE(d.vertices.size(), 3u);
    EXPECT_EQ(d.vertices[1].position, glm::vec3(1, 0, 0));
    EXPECT_EQ(d.vertices[2].position, glm::vec3(1, 1, 0));
    expect_error(test::meshopt_quad(6).glb(),
                 "EXT_meshopt_compression: ATTRIBUTES need a byteStride that is a multiple of 4");
    expect_error(test::meshopt_quad(0, true).glb(), "EXT_meshopt_compression: the compressed data is corrupt");
    expect_error(test::meshopt_quad().gltf_embedded(),
                 "the fallback buffer has no uri, which is read only from .glb files");
}

// KHR_draco_mesh_compression: primitive 0 of the quad replaced by a Draco-encoded triangle (positions and UVs; its
// accessors have no bufferView, as Draco files have them). It decodes to the triangle; corrupt data is an error
// naming the primitive.
TEST(GltfLoader, DracoCompressedPrimitivesDecode) {
    for (bool glb : {true, false}) {
        SCOPED_TRACE(glb ? "glb" : "gltf");
        const GltfModel m = load(test::draco_quad(false, glb));
        EXPECT_TRUE(m.diagnostics.empty()) << dump_warnings(m);
        const MeshData& d = m.meshes[0].data;
        ASSERT_EQ(d.sets.size(), 2u);
        ASSERT_EQ(d.sets[0].index_count, 3u);
        std::vector<glm::vec3> corners;
        for (std::uint32_t k = 0; k < 3; ++k)
            corners.push_back(d.vertices[d.indices[d.sets[0].first_index + k]].position);
        for (const glm::vec3 expected : {glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(1, 1, 0)})
            EXPECT_NE(std::find(corners.begin(), corners.end(), expected), corners.end())
                << expected.x << "," << expected.y;
        // glTF v = 1 at (0,0,0): our v = 0 there.
        for (std::uint32_t k = 0; k < 3; ++k) {
            const Vertex& v = d.vertices[d.indices[d.sets[0].first_index + k]];
            if (v.position == glm::vec3(0)) {
                EXPECT_EQ(v.uv, glm::vec2(0, 0));
            }
        }
        expect_error(test::draco_quad(true, glb),
                     "/meshes/0/primitives/0/extensions/KHR_draco_mesh_compression: cannot decode");
    }
}

TEST(GltfLoader, ExtensionsRequiredAndUsed) {
    GltfWriter w = test::two_primitive_quad();
    w.doc()["extensionsUsed"].push_back("KHR_materials_sheen");
    w.doc()["extensionsUsed"].push_back("EXT_texture_webp");
    const GltfModel m = load(w.gltf_embedded());
    EXPECT_TRUE(m.diagnostics.contains("unsupported extensions ignored: KHR_materials_sheen, EXT_texture_webp"))
        << dump_warnings(m);
    EXPECT_EQ(m.diagnostics.size(), 1u);
    w.doc()["extensionsRequired"] = {"KHR_texture_transform", "KHR_materials_volume"};
    expect_error(w.gltf_embedded(), "/extensionsRequired/1: required extension KHR_materials_volume is not supported");
}

// Draco files have accessors without a bufferView (the data is in the extension): what is wrong with the Draco data is
// what to report, not tinygltf's "accessor[0] invalid bufferView" (assimp's draco/2CylinderEngine.gltf).
TEST(GltfLoader, DracoProblemsAreReportedNotTinygltfsBufferView) {
    GltfWriter w = test::two_primitive_quad();
    nlohmann::json& primitive = w.doc()["meshes"][0]["primitives"][0];
    const int indices = primitive["indices"].get<int>();
    w.doc()["accessors"][std::size_t(indices)].erase("bufferView");
    primitive["extensions"]["KHR_draco_mesh_compression"] = {{"bufferView", 0}, {"attributes", {{"POSITION", 0}}}};
    w.doc()["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    w.doc()["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    const char* expected =
        "/meshes/0/primitives/0/extensions/KHR_draco_mesh_compression: cannot decode the Draco data: Not a Draco file";
    expect_error(w.gltf_embedded(), expected);
    expect_error(w.glb(), expected);
}

// "scene": 0 in a file without scenes (the Khronos NoScene sample): every root node is drawn, and the warning says so.
TEST(GltfLoader, DefaultSceneWithoutScenesDrawsEveryRoot) {
    GltfWriter w = test::node_hierarchy();
    w.doc().erase("scenes");
    w.doc()["scene"] = 0;
    const GltfModel m = load(w.gltf_embedded());
    EXPECT_FALSE(m.roots.empty());
    EXPECT_TRUE(m.diagnostics.contains("scene 0 does not exist; the file has no scenes: drawing every root node"))
        << dump_warnings(m);
    EXPECT_FALSE(m.diagnostics.contains("using scene 0")) << dump_warnings(m);
}

// KHR_materials_unlit marks the material unlit (required or not); materials without it stay lit.
TEST(GltfLoader, UnlitExtension) {
    GltfWriter w = test::two_primitive_quad();
    w.doc()["materials"][0]["extensions"]["KHR_materials_unlit"] = nlohmann::json::object();
    w.doc()["extensionsUsed"].push_back("KHR_materials_unlit");
    w.doc()["extensionsRequired"] = {"KHR_materials_unlit"};
    const GltfModel m = load(w.gltf_embedded());
    ASSERT_GE(m.materials.size(), 2u);
    EXPECT_TRUE(m.materials[0].unlit);
    EXPECT_FALSE(m.materials[1].unlit);
    EXPECT_FALSE(m.diagnostics.contains("not supported")) << dump_warnings(m);
}

TEST(GltfLoader, SpotConesOutOfRangeAreWarnedAndDefaulted) {
    GltfWriter w = test::node_hierarchy();
    w.doc()["extensionsUsed"] = {"KHR_lights_punctual"};
    w.doc()["extensions"]["KHR_lights_punctual"]["lights"] = {
        {{"type", "spot"}, {"spot", {{"innerConeAngle", 0.9}, {"outerConeAngle", 0.6}}}},
        {{"type", "spot"}, {"spot", {{"outerConeAngle", 2.0}}}}};
    const GltfModel m = load(w.gltf_embedded());
    ASSERT_EQ(m.lights.size(), 2u);
    EXPECT_TRUE(m.diagnostics.contains("/extensions/KHR_lights_punctual/lights/0/spot/innerConeAngle"))
        << dump_warnings(m);
    EXPECT_FLOAT_EQ(m.lights[0].inner_cone, 0.0f);
    EXPECT_FLOAT_EQ(m.lights[0].outer_cone, 0.6f);
    EXPECT_TRUE(m.diagnostics.contains("/extensions/KHR_lights_punctual/lights/1/spot/outerConeAngle"));
    EXPECT_NEAR(m.lights[1].outer_cone, 0.785398f, 1e-6f);
}

TEST(GltfLoader, LightsAndCameras) {
    GltfWriter w = test::node_hierarchy();
    w.doc()["extensionsUsed"] = {"KHR_lights_punctual"};
    w.doc()["extensions"]["KHR_lights_punctual"]["lights"] = {
        {{"type", "point"}, {"color", {1, 0.5, 0.5}}, {"intensity", 4.0}},
        {{"type", "directional"}, {"intensity", 2.0}},
        {{"type", "spot"}, {"range", 7.0}, {"spot", {{"outerConeAngle", 0.5}}}}};
    w.doc()["nodes"][2]["extensions"]["KHR_lights_punctual"]["light"] = 2;
    w.doc()["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.6}, {"znear", 0.05}}}}};
    w.doc()["nodes"][0]["camera"] = 0;
    const GltfModel m = load(w.gltf_embedded());
    ASSERT_EQ(m.lights.size(), 3u);
    EXPECT_EQ(m.lights[0].type, GltfLight::Type::Point);
    EXPECT_FLOAT_EQ(m.lights[0].radius, std::sqrt(256.0f * 4.0f));  // derived: no range
    EXPECT_EQ(m.lights[1].type, GltfLight::Type::Directional);
    EXPECT_EQ(m.lights[2].type, GltfLight::Type::Spot);
    EXPECT_FLOAT_EQ(m.lights[2].radius, 7.0f);
    EXPECT_FLOAT_EQ(m.lights[2].outer_cone, 0.5f);
    EXPECT_FLOAT_EQ(m.lights[2].inner_cone, 0.0f);  // the spec's default
    EXPECT_TRUE(m.diagnostics.empty()) << dump_warnings(m);
    ASSERT_EQ(m.cameras.size(), 1u);
    EXPECT_FLOAT_EQ(m.cameras[0].yfov, 0.6f);
    EXPECT_FLOAT_EQ(m.cameras[0].zfar, 0.0f);
    Diagnostics d;
    const GltfFlattened f = flatten_nodes(m, d);
    ASSERT_EQ(f.lights.size(), 1u);
    EXPECT_EQ(f.lights[0].world[3], glm::vec4(5, 6, 7, 1));
    ASSERT_EQ(f.cameras.size(), 1u);
}

// --- bad input: each case gives an error (or warning) naming the JSON path -------------------------------------

TEST(GltfLoaderBadInput, MalformedJson) {
    expect_error("{\"asset\": {\"version\": \"2.0\"", "cannot parse glTF");
    expect_error("", "cannot parse glTF");
    expect_error("glTF\x02\0\0\0garbage", "cannot parse glTF");
}

TEST(GltfLoaderBadInput, VersionOne) {
    GltfWriter w;
    w.doc()["asset"]["version"] = "1.0";
    expect_error(w.gltf_embedded(), "/asset/version: glTF 1.0 is not supported");
}

TEST(GltfLoaderBadInput, MissingBufferFile) {
    const auto dir = test::temp_dir("gltf_missing_bin");
    const auto path = test::two_primitive_quad().write_gltf_bin(dir, "q");
    std::filesystem::remove(dir / "q.bin");
    EXPECT_THROW(load_gltf(path), Error);
    try {
        load_gltf(path);
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("q.bin"), std::string::npos) << e.what();
    }
}

TEST(GltfLoaderBadInput, AccessorOutOfRange) {
    GltfWriter w = test::two_primitive_quad();
    w.doc()["accessors"][0]["count"] = 300;
    expect_error(w.gltf_embedded(),
                 "/meshes/0/primitives/0/attributes/POSITION (accessor 0): 300 elements need 3600 bytes");
}

TEST(GltfLoaderBadInput, MissingAccessorAndBufferView) {
    GltfWriter w = test::two_primitive_quad();
    w.doc()["meshes"][0]["primitives"][1]["indices"] = 99;
    // tinygltf rejects this one itself (its message has no JSON path).
    expect_error(w.gltf_embedded(), "cannot parse glTF: primitive indices accessor out of bounds");
    GltfWriter v = test::two_primitive_quad();
    v.doc()["accessors"][0]["bufferView"] = 77;
    expect_error(v.gltf_embedded(), "bufferView 77 does not exist");
}

TEST(GltfLoaderBadInput, WrongComponentType) {
    GltfWriter w = test::two_primitive_quad();
    w.doc()["accessors"][0]["componentType"] = 5123;
    expect_error(w.gltf_embedded(),
                 "/meshes/0/primitives/0/attributes/POSITION (accessor 0): POSITION has component type UNSIGNED_SHORT");
    GltfWriter f = test::two_primitive_quad();
    const int a = f.doc()["meshes"][0]["primitives"][0]["indices"].get<int>();
    f.doc()["accessors"][std::size_t(a)]["componentType"] = 5126;
    expect_error(f.gltf_embedded(), "indices have component type FLOAT");
}

TEST(GltfLoaderBadInput, IndexPastVertexCount) {
    GltfWriter w = test::two_primitive_quad();
    w.doc()["meshes"][0]["primitives"][1]["indices"] = w.add_indices({0, 1, 512});
    expect_error(w.gltf_embedded(), "model.gltf: /meshes/0/primitives/1/indices: index 512 past vertex count 3");
}

TEST(GltfLoaderBadInput, NonFinitePosition) {
    GltfWriter w;
    const float nan = std::nanf("");
    const int p = w.add_floats({0, 0, 0, 1, nan, 0, 0, 1, 0}, "VEC3");
    w.add("meshes", {{"primitives", {{{"attributes", {{"POSITION", p}}}}}}});
    expect_error(w.gltf_embedded(), "/meshes/0/primitives/0/attributes/POSITION: vertex 1 is not finite");
}

TEST(GltfLoaderBadInput, NonFiniteNormalsWarnAndAreReplaced) {
    GltfWriter w = test::two_primitive_quad();
    const float inf = INFINITY;
    w.doc()["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = w.add_floats({0, 0, inf, 0, 0, 1, 0, 0, 1}, "VEC3");
    const GltfModel m = load(w.gltf_embedded());
    EXPECT_TRUE(m.diagnostics.contains("/meshes/0/primitives/0/attributes/NORMAL: 1 non-finite values"))
        << dump_warnings(m);
    EXPECT_EQ(m.meshes[0].data.vertices[0].normal, glm::vec3(0, 0, 1));
}

TEST(GltfLoaderBadInput, HugeCount) {
    GltfWriter w = test::two_primitive_quad();
    w.doc()["accessors"][0]["count"] = 4000000000u;
    w.doc()["accessors"][0].erase("bufferView");
    expect_error(w.gltf_embedded(), "count 4000000000 is too large");
    GltfWriter z = test::two_primitive_quad();
    z.doc()["accessors"][0]["count"] = 50000000;  // under the general limit, but no data behind it
    z.doc()["accessors"][0].erase("bufferView");
    expect_error(z.gltf_embedded(), "accessor without bufferView has count 50000000");
}

TEST(GltfLoaderBadInput, BufferViewPastItsBuffer) {
    GltfWriter w = test::two_primitive_quad();
    w.doc()["bufferViews"][2]["byteLength"] = 100000;
    expect_error(w.gltf_embedded(), "/bufferViews/2: bytes [");
}

TEST(GltfLoaderBadInput, MismatchedAttributeCount) {
    GltfWriter w = test::two_primitive_quad();
    w.doc()["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = w.add_floats({0, 0, 1, 0, 0, 1}, "VEC3");
    expect_error(w.gltf_embedded(), "/meshes/0/primitives/0/attributes/NORMAL: count 2 differs from POSITION's 3");
}

TEST(GltfLoaderBadInput, BadReferencesWarn) {
    GltfWriter w = test::two_primitive_quad();
    w.doc()["materials"][0]["normalTexture"]["index"] = 42;
    w.doc()["nodes"][0]["children"] = {0, 9};
    w.doc()["meshes"][0]["primitives"][1]["material"] = 5;
    const GltfModel m = load(w.gltf_embedded());
    EXPECT_TRUE(m.diagnostics.contains("/materials/0/normalTexture/index: texture 42 does not exist"))
        << dump_warnings(m);
    EXPECT_TRUE(m.diagnostics.contains("/nodes/0/children/0: a node cannot be its own child")) << dump_warnings(m);
    EXPECT_TRUE(m.diagnostics.contains("/nodes/0/children/1: node 9 does not exist")) << dump_warnings(m);
    EXPECT_TRUE(m.diagnostics.contains("/meshes/0/primitives/1/material: material 5 does not exist"))
        << dump_warnings(m);
    EXPECT_FALSE(m.materials[0].normal_map);
}

// Values of the wrong JSON type (assimp's glTF2/wrongTypes files) are warnings with their JSON path, not silently
// absent; a violation that leaves nothing to draw is an error.
TEST(GltfLoaderBadInput, WrongTypesWarnWithTheirJsonPath) {
    {  // badArray: `primitives` an object
        GltfWriter w = test::two_primitive_quad();
        nlohmann::json& mesh = w.doc()["meshes"][0];
        mesh["primitives"] = {{"not an array", mesh["primitives"][0]}};
        expect_error(w.gltf_embedded(),
                     "/meshes/0/primitives: expected an array, got an object; ignored (nothing left to draw)");
    }
    {  // badObject: `pbrMetallicRoughness` an array
        GltfWriter w = test::two_primitive_quad();
        w.doc()["materials"][0]["pbrMetallicRoughness"] = {"not an object"};
        const GltfModel m = load(w.gltf_embedded());
        EXPECT_TRUE(m.diagnostics.contains("/materials/0/pbrMetallicRoughness: expected an object, got an array"))
            << dump_warnings(m);
    }
    {  // badUint: a texture index of -1, in a .glb too
        GltfWriter w = test::two_primitive_quad();
        w.doc()["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] = -1;
        for (const std::string& bytes : {w.gltf_embedded(), w.glb()}) {
            const GltfModel m = load(bytes);
            EXPECT_TRUE(m.diagnostics.contains(
                "/materials/0/pbrMetallicRoughness/baseColorTexture/index: expected an unsigned integer, got -1"))
                << dump_warnings(m);
            EXPECT_FALSE(m.materials[0].diffuse_map);
        }
    }
    {  // the same in other places: an element of the wrong type, a string for a number, a float for an index
        GltfWriter w = test::two_primitive_quad();
        w.doc()["meshes"][0]["primitives"][1]["material"] = 1.5;
        w.doc()["materials"][1]["alphaCutoff"] = "half";
        w.doc()["nodes"][0]["children"] = {"x"};
        w.doc()["nodes"][0]["name"] = 42;  // badString
        w.doc()["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"]["KHR_texture_transform"] =
            "Not an object";  // badExtension
        const GltfModel m = load(w.gltf_embedded());
        for (const char* message : {"/meshes/0/primitives/1/material: expected an unsigned integer, got 1.5",
                                    "/materials/1/alphaCutoff: expected a number, got a string",
                                    "/nodes/0/children/0: expected an unsigned integer, got a string",
                                    "/nodes/0/name: expected a string, got 42",
                                    "/materials/0/pbrMetallicRoughness/baseColorTexture/extensions/"
                                    "KHR_texture_transform: expected an object, got a string"})
            EXPECT_TRUE(m.diagnostics.contains(message)) << message << "\n" << dump_warnings(m);
        // What tinygltf refuses outright is its error, followed by the schema problems.
        w.doc()["samplers"].push_back(7);
        expect_error(w.gltf_embedded(), "/samplers/1: expected an object, got 7");
    }
}

TEST(GltfLoaderBadInput, MissingFile) {
    EXPECT_THROW(load_gltf("/nonexistent/x.gltf"), Error);
}

TEST(TextureMapUv, ObjMatrixIsScaleThenOffset) {
    TextureMap t;
    t.scale = {2, 3};
    t.offset = {0.5f, 0.25f};
    const glm::vec3 p = t.uv_matrix() * glm::vec3(1, 1, 1);
    EXPECT_FLOAT_EQ(p.x, 2.5f);
    EXPECT_FLOAT_EQ(p.y, 3.25f);
}

TEST(TextureMapUv, GltfTransformAppliesInGltfSpaceThroughTheFlip) {
    TextureMap t;
    t.gltf_uv = true;
    t.scale = {2, 2};
    t.offset = {0.25f, 0.5f};
    t.rotation = 0.3f;
    // Reference in glTF space: uv' = offset + R * (scale * uv) with R: (c u + s v, -s u + c v).
    const glm::vec2 g(0.2f, 0.7f);
    const float c = std::cos(0.3f), s = std::sin(0.3f);
    const glm::vec2 sg = g * 2.0f;
    const glm::vec2 expect = glm::vec2(0.25f, 0.5f) + glm::vec2(c * sg.x + s * sg.y, -s * sg.x + c * sg.y);
    const glm::vec3 ours = t.uv_matrix() * glm::vec3(g.x, 1.0f - g.y, 1.0f);  // our vertex UV is (u, 1 - v)
    EXPECT_NEAR(ours.x, expect.x, 1e-5f);
    EXPECT_NEAR(ours.y, 1.0f - expect.y, 1e-5f);  // our image lookup: v up
}

}  // namespace
}  // namespace lucerna
