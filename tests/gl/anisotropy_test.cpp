// Anisotropic filtering as a setting: a checker plane seen at a grazing angle changes with it (the OBJ path, whose
// maps sample with the texture's own parameters, and a linear glTF sampler), and a glTF sampler with NEAREST filters
// never gets it (the picture is the same at 1 and 16).
#include <gtest/gtest.h>

#include "scene/procedural_meshes.hpp"
#include "scene/procedural_textures.hpp"
#include "support/gl_fixture.hpp"
#include "support/image_compare.hpp"
#include "support/lit_plane.hpp"

namespace lucerna::test {
namespace {

constexpr int kSize = 96;

class Anisotropy : public GlTest {
protected:
    // A large checker plane (64 cells) with only ambient light, seen almost edge-on.
    Image grazing(const Material& material, float anisotropy) {
        Scene scene = single_mesh_scene(material.name, make_plane(8.0f, 8.0f, material));
        scene.ambient = glm::vec3(1.0f);
        scene.lights.clear();
        Camera camera = camera_looking_at_origin(4.0f, 40.0f);
        camera.eye = glm::vec3(0.0f, -3.9f, 0.6f);
        RenderSettings settings;
        settings.anisotropy = anisotropy;
        return render(scene, camera, settings, kSize, kSize);
    }
    TextureMap checker(bool gltf) {
        return test_texture(assets(), gltf ? "test:aniso_checker_gltf" : "test:aniso_checker",
                            make_checker(256, 64, {255, 255, 255, 255}, {0, 0, 0, 255}), gltf);
    }
};

TEST_F(Anisotropy, ChangesGrazingTexturesWhereTheSamplerAllowsIt) {
    Material obj;
    obj.name = "aniso_obj";
    obj.diffuse = glm::vec3(1.0f);
    obj.diffuse_map = checker(false);
    Material gltf_linear;
    gltf_linear.name = "aniso_gltf_linear";
    gltf_linear.shading = ShadingModel::MetallicRoughness;
    gltf_linear.metallic = 0.0f;
    gltf_linear.double_sided = true;
    gltf_linear.diffuse_map = checker(true);
    Material gltf_nearest = gltf_linear;
    gltf_nearest.name = "aniso_gltf_nearest";
    gltf_nearest.diffuse_map->sampler.min_filter = TextureFilter::Nearest;
    gltf_nearest.diffuse_map->sampler.mag_filter = TextureFilter::Nearest;

    for (const Material* m : {&obj, &gltf_linear}) {
        const Image off = grazing(*m, 1.0f), on = grazing(*m, 16.0f);
        expect_not_blank(m->name, off);
        EXPECT_GT(compare_images(off, on, 2).fraction_over, 0.01) << m->name << ": --anisotropy changed nothing";
    }
    const Image off = grazing(gltf_nearest, 1.0f), on = grazing(gltf_nearest, 16.0f);
    expect_not_blank("aniso_gltf_nearest", off);
    EXPECT_IMAGES_CLOSE("aniso_gltf_nearest", off, on, 0, 0.0);
}

}  // namespace
}  // namespace lucerna::test
