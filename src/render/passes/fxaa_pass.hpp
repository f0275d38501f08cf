#pragma once
// Post-process anti-aliasing (docs/antialiasing.md): FXAA over the finished sRGB picture into the output, one
// full-screen triangle, the frame's last step. It sees only the picture, so every mode gets the same filter: a
// mode-independent answer to jagged edges that costs one pass at the output's size, whatever the light count.
#include "gl/framebuffer.hpp"
#include "gl/pipeline_state.hpp"
#include "render/fullscreen_triangle.hpp"
#include "render/passes/render_pass.hpp"

namespace lucerna {

class FxaaPass : public RenderPass {
public:
    static constexpr gl::PipelineState kState{.depth_test = false, .depth_write = false};
    const char* name() const override { return "fxaa"; }
    PlannedPass plan(const FrameFacts&) {
        return {.pass = this,
                .program = {.vertex = "fullscreen.vert", .fragment = "fxaa.frag"},
                .state = kState,
                .target = PassTarget::Output,
                .draws = PassDraws::FullScreen,
                .samples = {FrameResource::Picture},
                .writes = {FrameResource::Output},
                .note = "FXAA: the picture's luma (R8) first, then edges searched along and blended across"};
    }
    void execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) override;

private:
    FullScreenTriangle triangle_;
    gl::Framebuffer luma_;  // the picture's perceptual luma (R8), remade when the size changes
    int width_ = 0, height_ = 0;
};

}  // namespace lucerna
