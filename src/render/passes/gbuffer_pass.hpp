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
    bool runs(const FrameContext& frame) const override { return !frame.lists.deferred_opaque.empty(); }
    void execute(FrameContext& frame) override;
};

}  // namespace lucerna
