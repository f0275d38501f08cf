#pragma once
// Forward shading of the opaque forward meshes: every light in one shader (lights from a storage buffer), or the
// lights of the pixel's light-grid cell in the culled modes.
#include "gl/pipeline_state.hpp"
#include "render/passes/depth_prepass.hpp"

namespace lucerna {

class ForwardPass : public RenderPass {
public:
    // Opaque surfaces write alpha 1 (forward.frag's opacity: opaque materials have 1), which a transparent
    // background needs; over any other background the cleared alpha is 1 already.
    static constexpr gl::PipelineState kState{};
    // After a depth pre-pass (render/passes/depth_prepass.hpp): only the visible surface passes, and the depth is
    // already the pre-pass's (the same meshes), so it is not written again.
    static constexpr gl::PipelineState kAfterPrepassState{.depth_write = false, .depth_func = GL_LEQUAL};

    const char* name() const override { return "forward"; }
    PlannedPass plan(const FrameFacts& f) {
        std::vector<std::string> defines = grid_defines(f);
        if (DepthPrepass::alpha_to_coverage(f)) defines.emplace_back("ALPHA_TO_COVERAGE");
        PlannedPass step{.pass = this,
                         .program = f.program("mesh.vert", "forward.frag", std::move(defines)),
                         .state = DepthPrepass::alpha_state(f.depth_prepass ? kAfterPrepassState : kState, f),
                         .target = PassTarget::Color,
                         .draws = PassDraws::ForwardOpaque,
                         .writes = {FrameResource::Color}};
        if (f.depth_prepass)
            step.reads.push_back(FrameResource::Depth);
        else
            step.writes.push_back(FrameResource::Depth);
        if (f.light_grid) step.reads.push_back(FrameResource::LightGrid);
        return step;
    }
    void execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) override;

    // LIGHT_GRID: loop over the pixel's cell (shaders/common/light_grid_shading.glsl) instead of every light.
    static std::vector<std::string> grid_defines(const FrameFacts& f) {
        return f.light_grid ? std::vector<std::string>{"LIGHT_GRID"} : std::vector<std::string>{};
    }
};

}  // namespace lucerna
