#include "render/passes/compose_pass.hpp"

#include <algorithm>

#include "render/light_grid.hpp"

namespace lucerna {

void ComposePass::execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) {
    if (std::find(step.program.defines.begin(), step.program.defines.end(), "EDGE_BINS") !=
        step.program.defines.end()) {
        // The coarse bins of the light-cull pass, for this step alone (plain deferred culls nothing else): the
        // listed samples loop over ~1/10 of the lights at 1024 (docs/antialiasing.md).
        light_view_spheres(frame.lights, frame.view, spheres_);
        const int tile = light_grid::kDefaultTileSize;
        const int w = frame.target.width(), h = frame.target.height();
        bins_.update(spheres_, frame.proj, frame.near_plane, (w + tile - 1) / tile, (h + tile - 1) / tile, tile, w, h);
        bins_.bind();
        program.set("u_bins_x", unsigned(bins_.bins().bins_x));
        program.set("u_bin_lights", unsigned(bins_.bins().bins_x * bins_.bins().bins_y + 1));
    }
    if (step.draws != PassDraws::EdgePoints) {
        triangle_.draw(frame.stats);
        return;
    }
    // The list's points (bound with FrameResource::EdgeMask), as many as the classification appended.
    if (!points_) points_ = gl::VertexArray::create("msaa edge points");
    glBindVertexArray(points_.id());
    glDrawArraysIndirect(GL_POINTS, nullptr);
    ++frame.stats.draw_calls;
}

}  // namespace lucerna
