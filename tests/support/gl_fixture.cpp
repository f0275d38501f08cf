#include "support/gl_fixture.hpp"

#include "core/paths.hpp"
#include "gl/debug.hpp"
#include "gl/headless_context.hpp"
#include "scene/demo_scene.hpp"

namespace lucerna::test {

namespace {
struct GlState {
    gl::HeadlessContext context{{.debug = true, .echo_debug = true}};
    AssetCache assets;
    Renderer renderer{shader_dir()};
    GlState() { register_builtin_textures(assets.images); }
};
GlState& state() {
    static GlState s;  // one context for the whole test binary: context creation and shader builds are slow
    return s;
}
}  // namespace

void GlTest::SetUp() {
    state();
    gl::reset_debug_errors();
}

void GlTest::TearDown() {
    EXPECT_EQ(gl::debug_error_count(), 0) << "GL debug output reported an error: " << gl::last_debug_error();
}

AssetCache& GlTest::assets() {
    return state().assets;
}
Renderer& GlTest::renderer() {
    return state().renderer;
}

Image GlTest::render(const Scene& scene, const Camera& camera, const RenderSettings& settings, int width, int height) {
    Renderer& r = renderer();
    r.resize(width, height);
    r.render(scene, camera, settings);
    return r.read_color();
}

Scene single_mesh_scene(const std::string& name, const MeshData& mesh) {
    Scene scene;
    scene.name = name;
    scene.ambient = glm::vec3(0.0f);
    SceneObject object{.name = name};
    object.mesh = state().assets.make_mesh(state().assets.model("test:" + name, mesh), scene);
    scene.objects.push_back(std::move(object));
    return scene;
}

Camera camera_looking_at_origin(float d, float fov_deg) {
    Camera c;
    c.eye = glm::vec3(0, 0, d);
    c.target = glm::vec3(0.0f);
    c.fov_y_degrees = fov_deg;
    c.near_plane = d * 0.1f;
    c.far_plane = d * 10.0f;
    return c;
}

}  // namespace lucerna::test
