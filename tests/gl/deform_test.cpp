// Skins and morph targets on the GPU (shaders/deform.comp, render/mesh_deformer.hpp) against the CPU's sum
// (assets/mesh_deformation.cpp): the vertices written, and pictures. A skinned object must look in every mode exactly
// like a static mesh made of the CPU-posed vertices; a pose that did not change must cost no deform work.
#include <gtest/gtest.h>

#include "render/render_modes.hpp"
#include "scene/scene_loader.hpp"
#include "support/gl_fixture.hpp"
#include "support/gltf_writer.hpp"
#include "support/image_compare.hpp"
#include "support/test_support.hpp"

namespace lucerna::test {
namespace {

class Deform : public GlTest {
protected:
    static Scene load(const std::string& name, const GltfWriter& w) {
        return load_written_gltf("deform_" + name, w, assets());
    }
    // What the GPU wrote into object `index`'s vertex buffer in the last frame.
    static std::vector<Vertex> gpu_vertices(std::size_t index, std::size_t count) {
        const Geometry* g = renderer().resources().geometry(index);
        std::vector<Vertex> out(count);
        if (g) glGetNamedBufferSubData(g->vertex_buffer(), 0, GLsizeiptr(count * sizeof(Vertex)), out.data());
        return out;
    }
    static void expect_gpu_equals_cpu(const std::string& label, const Scene& scene) {
        const SceneObject& object = scene.objects[0];
        const MeshData& mesh = *object.mesh.data;
        const std::vector<Vertex> cpu = deform_vertices(mesh.vertices, mesh.deformation, object.pose);
        const std::vector<Vertex> gpu = gpu_vertices(0, cpu.size());
        float position = 0.0f, normal = 0.0f, tangent = 0.0f, uv = 0.0f;
        for (std::size_t v = 0; v < cpu.size(); ++v) {
            position = std::max(position, glm::length(gpu[v].position - cpu[v].position));
            normal = std::max(normal, glm::length(gpu[v].normal - cpu[v].normal));
            tangent = std::max(tangent, glm::length(gpu[v].tangent - cpu[v].tangent));
            uv = std::max(uv, glm::length(gpu[v].uv - cpu[v].uv));
        }
        EXPECT_LT(position, 1e-5f) << label;
        EXPECT_LT(normal, 1e-4f) << label;
        EXPECT_LT(tangent, 1e-4f) << label;
        EXPECT_EQ(uv, 0.0f) << label;
    }
    // The scene with object 0 replaced by a static mesh of its CPU-posed vertices.
    static Scene cpu_posed(const Scene& scene) {
        Scene out = scene;
        SceneObject& object = out.objects[0];
        auto mesh = std::make_shared<MeshData>(*object.mesh.data);
        mesh->vertices = deform_vertices(mesh->vertices, mesh->deformation, object.pose);
        mesh->deformation = MeshDeformation{};
        compute_bounds(*mesh);
        object.mesh.data = mesh;
        object.pose = DeformationPose{};
        return out;
    }
    static Camera cylinder_camera() {
        Camera c;
        c.eye = {0.0f, 1.2f, 5.0f};
        c.target = {-0.3f, 1.0f, 0.0f};
        return c;
    }
};

TEST_F(Deform, GpuVerticesEqualTheCpuSkinAndMorph) {
    Scene cylinder = load("cylinder", skinned_cylinder());
    for (auto [clip, time] : {std::pair{0, 0.0f}, {0, 0.37f}, {0, 1.0f}, {1, 1.3f}}) {
        cylinder.animate(time, clip);
        render(cylinder, cylinder_camera());
        expect_gpu_equals_cpu("cylinder clip " + std::to_string(clip) + " t " + std::to_string(time), cylinder);
    }
    Scene quad = load("quad", morph_quad());
    for (float time : {0.0f, 1.0f}) {
        quad.animate(time, 0);
        render(quad, camera_looking_at_origin(4.0f));
        expect_gpu_equals_cpu("morph t " + std::to_string(time), quad);
    }
    quad.animate(0.0f, -1);  // the mesh's own weights [0.5, 0]
    render(quad, camera_looking_at_origin(4.0f));
    expect_gpu_equals_cpu("morph rest", quad);
}

TEST_F(Deform, SkinnedCylinderLooksLikeItsCpuPoseInEveryMode) {
    Scene scene = load("modes", skinned_cylinder());
    add_random_point_lights(scene, 24, 5);
    scene.animate(0.6f, 0);
    const Scene reference_scene = cpu_posed(scene);
    RenderSettings forward;
    apply_mode(forward_mode(), forward);
    const Image reference = render(reference_scene, cylinder_camera(), forward, 160, 160);
    expect_not_blank("deform_reference", reference, 0.05);
    for (const RenderModeInfo* mode : uniform_render_modes()) {
        RenderSettings settings;
        apply_mode(*mode, settings);
        const Image image = render(scene, cylinder_camera(), settings, 160, 160);
        EXPECT_IMAGES_CLOSE(std::string("deform_") + mode->name, image, reference, 2, 0.001);
    }
}

TEST_F(Deform, APoseThatDidNotChangeIsNotDeformedAgain) {
    Scene scene = load("paused", skinned_cylinder());
    const std::size_t vertices = scene.objects[0].mesh.data->vertices.size();
    scene.animate(0.25f, 0);
    render(scene, cylinder_camera());
    EXPECT_EQ(renderer().stats().deformed_vertices, vertices);
    render(scene, cylinder_camera());  // paused: the same pose
    EXPECT_EQ(renderer().stats().deformed_vertices, 0u);
    for (const PlannedPass& step : renderer().last_plan().steps) EXPECT_STRNE(step.name(), "deform");
    scene.animate(0.5f, 0);
    render(scene, cylinder_camera());
    EXPECT_EQ(renderer().stats().deformed_vertices, vertices);
    EXPECT_STREQ(renderer().last_plan().steps.front().name(), "deform");
}

TEST_F(Deform, TwoInstancesDrawTheirOwnPoses) {
    // One skinned mesh, two objects: one bent, one moved by its own pose. Each must draw its own buffer.
    Scene scene = load("instances", skinned_cylinder());
    scene.animate(1.0f, 0);
    Scene both = scene;
    both.objects.push_back(scene.objects[0]);
    both.objects[1].pose.joint_matrices.assign(2, glm::mat4(1.0f));  // the bind pose
    const Image image = render(both, cylinder_camera(), {}, 120, 120);
    render(both, cylinder_camera(), {}, 120, 120);
    const std::vector<Vertex> bent = gpu_vertices(0, 4), straight = gpu_vertices(1, 4);
    const std::size_t top = scene.objects[0].mesh.data->vertices.size() - 1;
    const std::vector<Vertex> bent_all = gpu_vertices(0, top + 1), straight_all = gpu_vertices(1, top + 1);
    EXPECT_LT(bent_all[top].position.x, -0.5f);                              // bent along -X
    EXPECT_NEAR(straight_all[top].position.y, 2.0f, 1e-5f);                  // straight up
    EXPECT_LT(glm::length(bent[0].position - straight[0].position), 1e-5f);  // the foot does not move
    expect_not_blank("two_instances", image, 0.02);
}

}  // namespace
}  // namespace lucerna::test
