#pragma once
// Deferred, step 3: ambient and directional light from the G-buffer plus the point lights (accumulated by the light
// volumes, or looped over from the light grid in the culled modes), written to the frame's colour target with one
// full-screen triangle. Pixels without deferred geometry are left alone. With MSAA there are two: the pixels whose
// samples agree, shaded once (sample 0; the stencil leaves out the others), and the pixels the classification listed,
// shaded per sample ("compose-edges": one point per listed pixel, an indirect draw; plain deferred's there loop over
// the lights of their coarse screen bin, render/light_bins.hpp, the volumes having left them out).
#include "gl/pipeline_state.hpp"
#include "gl/vertex_array.hpp"
#include "render/fullscreen_triangle.hpp"
#include "render/light_bin_buffer.hpp"
#include "render/passes/forward_pass.hpp"

namespace lucerna {

class ComposePass : public RenderPass {
public:
    // The triangle lies on the far plane (fullscreen.vert): GREATER passes only where deferred geometry wrote depth,
    // so uncovered pixels are never shaded (a `discard` there saved nothing on llvmpipe). Depth clamp keeps the
    // triangle from being clipped at the far plane. The depth buffer is sampled too, read-only as in the light pass.
    static constexpr gl::PipelineState kState{
        .depth_test = true, .depth_write = false, .depth_func = GL_GREATER, .depth_clamp = true};

    explicit ComposePass(bool per_sample = false) : per_sample_(per_sample) {}
    const char* name() const override { return per_sample_ ? "compose-edges" : "compose"; }
    PlannedPass plan(const FrameFacts& f) {
        PlannedPass step{.pass = this,
                         .program = f.program(per_sample_ ? "msaa_edge_points.vert" : "fullscreen.vert",
                                              "deferred_compose.frag", msaa_defines(f, per_sample_)),
                         .state = msaa_state(kState, f, per_sample_),
                         .target = PassTarget::Color,
                         .draws = per_sample_ ? PassDraws::EdgePoints : PassDraws::FullScreen,
                         .samples = {FrameResource::GBufferAlbedo, FrameResource::GBufferSpecular,
                                     FrameResource::GBufferNormal, FrameResource::Depth},
                         .reads = {FrameResource::Depth},
                         .writes = {FrameResource::Color}};
        if (f.light_grid)
            step.reads.push_back(FrameResource::LightGrid);
        else
            step.samples.push_back(FrameResource::LightAccumulation);
        if (f.msaa) {
            step.reads.push_back(FrameResource::EdgeMask);
            step.note = !per_sample_ ? "once per pixel, unmarked pixels"
                        : edge_bins(f, per_sample_)
                            ? "per sample, the marked pixels only (stencil), the point lights of their coarse bin"
                            : "per sample, the marked pixels only (stencil)";
        }
        return step;
    }
    void execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) override;

    // Plain deferred's edge step with point lights: it loops over the coarse bins (built for it in execute).
    static bool edge_bins(const FrameFacts& f, bool per_sample) {
        return per_sample && f.msaa && !f.light_grid && f.point_lights > 0;
    }
    // The light grid's define, and with MSAA the multisampled reads (and PER_SAMPLE, EDGE_BINS for the edge step).
    static std::vector<std::string> msaa_defines(const FrameFacts& f, bool per_sample) {
        std::vector<std::string> defines = ForwardPass::grid_defines(f);
        if (f.msaa) defines.emplace_back("MSAA");
        if (f.msaa && per_sample) defines.emplace_back("PER_SAMPLE");
        if (edge_bins(f, per_sample)) defines.emplace_back("EDGE_BINS");
        return defines;
    }
    // With MSAA a once-per-pixel deferred step draws where the stencil's edge bit is clear (the per-sample step
    // draws the listed pixels' points: no stencil test needed).
    static gl::PipelineState msaa_state(gl::PipelineState state, const FrameFacts& f, bool per_sample) {
        if (f.msaa && !per_sample) state.stencil = gl::Stencil::Unmarked;
        return state;
    }

private:
    bool per_sample_ = false;
    LightBinBuffer bins_;
    std::vector<glm::vec4> spheres_;
    FullScreenTriangle triangle_;
    gl::VertexArray points_;
};

}  // namespace lucerna
