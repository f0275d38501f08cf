#pragma once
// Skins and morph targets (render/mesh_deformer.hpp): the frame's first step, a compute dispatch per deformed
// object whose pose changed, writing its own vertex buffer; every later step draws the result. Planned only in
// frames where some pose changed.
#include "render/passes/render_pass.hpp"

namespace lucerna {

class DeformPass : public RenderPass {
public:
    const char* name() const override { return "deform"; }
    PlannedPass plan(const FrameFacts&) {
        return {.pass = this,
                .program = ProgramKey::compute_program("deform.comp"),
                .draws = PassDraws::Compute,
                .writes = {FrameResource::Vertices},
                .note =
                    "skinned and morphed objects whose pose changed: one invocation per vertex into their own "
                    "vertex buffers"};
    }
    void execute(FrameContext& frame, const PlannedPass&, const gl::Program& program) override {
        frame.stats.deformed_vertices += frame.deformer.run(program);
    }
};

}  // namespace lucerna
