#pragma once
// The gridlights view's legend: the heat map's colour bar and scale (0 to 32 lights) over the bottom of the picture,
// after everything else, so it shows wherever the scene covers nothing too (shaders/grid_legend.frag).
#include "gl/pipeline_state.hpp"
#include "render/fullscreen_triangle.hpp"
#include "render/passes/render_pass.hpp"

namespace lucerna {

class GridLegendPass : public RenderPass {
public:
    static constexpr gl::PipelineState kState{
        .depth_test = false, .depth_write = false, .color_mask = gl::ColorMask::rgb()};

    const char* name() const override { return "legend"; }
    PlannedPass plan(const FrameFacts&) {
        return {.pass = this,
                .program = {.vertex = "fullscreen.vert", .fragment = "grid_legend.frag"},
                .state = kState,
                .target = PassTarget::Color,
                .draws = PassDraws::FullScreen,
                .writes = {FrameResource::Color},
                .note = "the bottom band only (the rest is discarded)"};
    }
    void execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) override;

private:
    FullScreenTriangle triangle_;
};

}  // namespace lucerna
