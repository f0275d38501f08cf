// Renderer::count_fragments: the scene's depth complexity, measured with an occlusion query over a depth-only draw
// of every mesh with the depth test off, so each rasterised fragment counts (what a renderer without a depth
// pre-pass would shade in the worst draw order).
#include "gl/pipeline_state.hpp"
#include "gl/query.hpp"
#include "render/draw_items.hpp"
#include "render/renderer.hpp"

namespace lucerna {

std::uint64_t Renderer::count_fragments(const Scene& scene, const Camera& camera) {
    RenderSettings settings;
    settings.mode = ModeOverride::AllForward;
    prepare_frame(scene, camera, settings);
    target_.bind();
    gl::apply({.depth_test = false, .depth_write = false, .color_mask = {false, false, false, false}});
    FrameStats stats;
    FrameContext frame{.shaders = shaders_,
                       .resources = resources_,
                       .lists = lists_,
                       .settings = settings,
                       .target = target_,
                       .gbuffer = gbuffer_,
                       .stats = stats};
    gl::Query query(GL_SAMPLES_PASSED);
    query.begin();
    const gl::Program& program = frame.use_program({"mesh.vert", "depth_only.frag", {}});
    draw_items(program, lists_.forward_opaque, frame);
    draw_items(program, lists_.transparent, frame);
    query.end();
    return query.result();
}

}  // namespace lucerna
