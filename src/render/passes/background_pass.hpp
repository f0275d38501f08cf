#pragma once
// The environment as the background (--background environment): one full-screen triangle on the far plane after the
// opaque passes, so depth test LEQUAL against the cleared depth (1) reaches exactly the pixels no opaque geometry
// covers; transparent meshes then blend over it. Colour and transparent backgrounds are the clear and need no pass.
#include "gl/pipeline_state.hpp"
#include "render/fullscreen_triangle.hpp"
#include "render/passes/render_pass.hpp"

namespace lucerna {

class BackgroundPass : public RenderPass {
public:
    static constexpr gl::PipelineState kState{
        .depth_test = true, .depth_write = false, .depth_func = GL_LEQUAL, .depth_clamp = true};
    const char* name() const override { return "background"; }
    PlannedPass plan(const FrameFacts&) {
        return {.pass = this,
                .program = {.vertex = "fullscreen.vert", .fragment = "background.frag"},
                .state = kState,
                .target = PassTarget::Color,
                .draws = PassDraws::FullScreen,
                .reads = {FrameResource::Depth, FrameResource::Environment},
                .writes = {FrameResource::Color},
                .note = "the environment where no opaque geometry is (pre-filtered mip when blurred)"};
    }
    void execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) override;

private:
    FullScreenTriangle triangle_;
};

}  // namespace lucerna
