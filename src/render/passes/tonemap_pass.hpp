#pragma once
// The last pass when exposure or a tone map is on (but for anti-aliasing): the linear HDR target the other passes
// drew into, scaled by 2^exposure and tone mapped, into the sRGB output target, or the picture target the
// anti-aliasing step reads (one full-screen triangle). Off by default and for debug
// views, so the default path draws straight into the sRGB target as before.
#include "gl/pipeline_state.hpp"
#include "render/fullscreen_triangle.hpp"
#include "render/passes/render_pass.hpp"

namespace lucerna {

class TonemapPass : public RenderPass {
public:
    static constexpr gl::PipelineState kState{.depth_test = false, .depth_write = false};
    const char* name() const override { return "tonemap"; }
    PlannedPass plan(const FrameFacts& f) {
        // Into the output, or the picture an anti-aliasing step then filters.
        const FrameResource into = f.fxaa ? FrameResource::Picture : FrameResource::Output;
        return {.pass = this,
                .program = {.vertex = "fullscreen.vert", .fragment = "tonemap.frag"},
                .state = kState,
                .target = f.fxaa ? PassTarget::Picture : PassTarget::Output,
                .draws = PassDraws::FullScreen,
                .samples = {FrameResource::Color},
                .writes = {into}};
    }
    void execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) override;

private:
    FullScreenTriangle triangle_;
};

}  // namespace lucerna
