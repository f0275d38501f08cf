#pragma once
// Transparent materials, forward with blending, back to front, after everything opaque (forward or deferred) and
// testing against its depth without writing it.
#include "gl/pipeline_state.hpp"
#include "render/passes/forward_pass.hpp"

namespace lucerna {

class TransparentPass : public RenderPass {
public:
    // Blend colour over what is there; alpha accumulates coverage (gl::Blend::Alpha), so it stays 1 over an opaque
    // background and becomes the surface's opacity over a transparent one.
    static constexpr gl::PipelineState kState{.depth_write = false, .blend = gl::Blend::Alpha};

    const char* name() const override { return "transparent"; }
    PlannedPass plan(const FrameFacts& f) {
        // Transparent surfaces may lie in front of the tile depth ranges of tiled culling (taken from opaque depth),
        // and the oracle's lists are for the opaque surface: there they loop over every light; clusters cover every
        // depth.
        const bool grid = f.light_grid && f.settings.culling == LightCulling::Clustered;
        PlannedPass step{
            .pass = this,
            .program = f.program("mesh.vert", "forward.frag",
                                 grid ? std::vector<std::string>{"LIGHT_GRID"} : std::vector<std::string>{}),
            .state = kState,
            .target = PassTarget::Color,
            .draws = PassDraws::Transparent,
            .reads = {FrameResource::Depth},
            .writes = {FrameResource::Color}};
        if (grid) step.reads.push_back(FrameResource::LightGrid);
        return step;
    }
    void execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) override;
};

}  // namespace lucerna
