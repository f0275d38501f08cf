#pragma once
// Deferred MSAA, the step after the G-buffer: marks in the stencil the pixels whose samples lie on different surfaces
// (shaders/msaa_edges.frag says how it decides), so that the once-per-pixel deferred steps leave them out, and lists
// them (FrameResource::EdgeMask: the stencil and the list) for the per-sample steps, which draw one point per listed
// pixel (an indirect draw: the list's length never comes back to the CPU). One full-screen triangle, no colour.
#include "gl/buffer.hpp"
#include "gl/pipeline_state.hpp"
#include "render/fullscreen_triangle.hpp"
#include "render/passes/render_pass.hpp"

namespace lucerna {

class MsaaEdgesPass : public RenderPass {
public:
    // No depth test (every pixel is classified), the triangle kept at the far plane by depth clamp, no colour writes.
    static constexpr gl::PipelineState kState{.depth_test = false,
                                              .depth_write = false,
                                              .depth_clamp = true,
                                              .color_mask = {false, false, false, false},
                                              .stencil = gl::Stencil::Mark};
    const char* name() const override { return "msaa-edges"; }
    PlannedPass plan(const FrameFacts& f) {
        return {.pass = this,
                .program = f.program("fullscreen.vert", "msaa_edges.frag", {"MSAA"}),
                .state = kState,
                .target = PassTarget::Color,
                .draws = PassDraws::FullScreen,
                .samples = {FrameResource::GBufferAlbedo, FrameResource::GBufferSpecular, FrameResource::GBufferNormal,
                            FrameResource::Depth},
                .writes = {FrameResource::EdgeMask},
                .note = "marks the pixels whose samples differ in coverage, depth, normal or material"};
    }
    void execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) override;
    // The pixels the last frame marked (waits for that frame's classification: stats and tests only).
    std::size_t marked_pixels() const;
    // Binds the list (storage buffer and indirect draw command) for a step that draws its points.
    void bind_list() const;

private:
    FullScreenTriangle triangle_;
    gl::Buffer list_;  // DrawArraysIndirectCommand, then one uint per marked pixel
    std::size_t list_pixels_ = 0;
};

}  // namespace lucerna
