#pragma once
// Deferred, step 1: the deferred meshes' materials into the G-buffer (docs/gbuffer.md) and their depth into the
// shared depth buffer that forward and transparent meshes later test against. No lighting.
#include "gl/pipeline_state.hpp"
#include "render/passes/render_pass.hpp"

namespace lucerna {

class GBufferPass : public RenderPass {
public:
    static constexpr gl::PipelineState kState{};

    const char* name() const override { return "gbuffer"; }
    PlannedPass plan(const FrameFacts& f) {
        return {.pass = this,
                .program = f.program("mesh.vert", "gbuffer.frag"),
                .state = kState,
                .target = PassTarget::GBuffer,
                .clear_target = true,
                .draws = PassDraws::DeferredOpaque,
                .writes = {FrameResource::GBufferAlbedo, FrameResource::GBufferSpecular, FrameResource::GBufferNormal,
                           FrameResource::Depth}};
    }
    void execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) override;
};

}  // namespace lucerna
