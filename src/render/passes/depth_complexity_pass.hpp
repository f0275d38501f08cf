#pragma once
// The scene's depth complexity (Renderer::count_fragments): an occlusion query over a depth-only draw of every mesh
// with the depth test off, so each rasterised fragment counts (what a renderer without a depth pre-pass would shade
// in the worst draw order). Leaves colour and depth alone. Planned alone, never as part of a frame.
#include <cstdint>

#include "gl/pipeline_state.hpp"
#include "render/passes/render_pass.hpp"

namespace lucerna {

class DepthComplexityPass : public RenderPass {
public:
    static constexpr gl::PipelineState kState{
        .depth_test = false, .depth_write = false, .color_mask = {false, false, false, false}};

    const char* name() const override { return "depth-complexity"; }
    PlannedPass plan(const FrameFacts& f) {
        return {.pass = this,
                .program = f.program("mesh.vert", "depth_only.frag"),
                .state = kState,
                .target = PassTarget::Color,
                .draws = PassDraws::AllMeshes,
                .note = "counts the fragments rasterised (GL_SAMPLES_PASSED)"};
    }
    void execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) override;
    std::uint64_t fragments() const { return fragments_; }

private:
    std::uint64_t fragments_ = 0;
};

}  // namespace lucerna
