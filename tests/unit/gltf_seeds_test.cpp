// Writes the glTF fuzz seeds (fuzz/corpus/gltf/) from our test writer when LUCERNA_GLTF_SEED_DIR is set:
//   LUCERNA_GLTF_SEED_DIR=fuzz/corpus/gltf build/release/tests/lucerna_unit_tests --gtest_filter='GltfSeeds.*'
// Without it the test only checks that every seed it would write loads.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "assets/gltf_loader.hpp"
#include "support/gltf_writer.hpp"

namespace lucerna {
namespace {

TEST(GltfSeeds, WriterFilesLoad) {
    test::GltfWriter strip;
    strip.add("meshes",
              {{"primitives",
                {{{"attributes", {{"POSITION", strip.add_floats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, "VEC3", true)}}},
                  {"mode", 5}}}}});
    // The material extensions we read, every texture of them on TEXCOORD_1 or 0.
    test::GltfWriter materials = test::vertex_colour_quad(true, true);
    const nlohmann::json map = {{"index", 0}, {"texCoord", 1}};
    materials.doc()["materials"][0]["extensions"] = {
        {"KHR_materials_ior", {{"ior", 1.7}}},
        {"KHR_materials_specular", {{"specularFactor", 0.8}, {"specularTexture", map}, {"specularColorTexture", map}}},
        {"KHR_materials_clearcoat",
         {{"clearcoatFactor", 1.0},
          {"clearcoatRoughnessFactor", 0.2},
          {"clearcoatTexture", map},
          {"clearcoatRoughnessTexture", {{"index", 0}}},
          {"clearcoatNormalTexture", {{"index", 0}, {"scale", 0.7}}}}}};
    materials.doc()["extensionsUsed"] = {"KHR_materials_ior", "KHR_materials_specular", "KHR_materials_clearcoat"};
    const std::vector<std::pair<std::string, std::string>> seeds = {
        {"quad.gltf", test::two_primitive_quad(false).gltf_embedded()},
        {"quad_views.gltf", test::two_primitive_quad(true).gltf_embedded()},
        {"quad.glb", test::two_primitive_quad(true).glb()},
        {"tree.gltf", test::node_hierarchy().gltf_embedded()},
        {"tree.glb", test::node_hierarchy().glb()},
        {"strip.gltf", strip.gltf_embedded()},
        {"meshopt.glb", test::meshopt_quad().glb()},
        {"draco.glb", test::draco_quad(false, true)},
        {"skin.glb", test::skinned_cylinder().glb()},
        {"morph.gltf", test::morph_quad().gltf_embedded()},
        {"colours.gltf", test::vertex_colour_quad(true).gltf_embedded()},
        {"texcoord1.gltf", test::vertex_colour_quad(false, true).gltf_embedded()},
        {"materials.gltf", materials.gltf_embedded()}};
    const char* dir = std::getenv("LUCERNA_GLTF_SEED_DIR");
    for (const auto& [name, bytes] : seeds) {
        EXPECT_NO_THROW(load_gltf_from_memory(bytes, name, {})) << name;
        if (dir) std::ofstream(std::filesystem::path(dir) / name, std::ios::binary) << bytes;
    }
}

}  // namespace
}  // namespace lucerna
