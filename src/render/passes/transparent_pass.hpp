#pragma once
// Transparent materials, forward with blending, back to front, after everything opaque (forward or deferred) and
// testing against its depth without writing it.
#include "gl/pipeline_state.hpp"
#include "render/passes/render_pass.hpp"

namespace lucerna {

class TransparentPass : public RenderPass {
public:
    // Blend colour over what is there; the target's alpha stays 1 so the PNG is opaque.
    static constexpr gl::PipelineState kState{
        .depth_write = false, .blend = gl::Blend::Alpha, .color_mask = gl::ColorMask::rgb()};

    const char* name() const override { return "transparent"; }
    void execute(FrameContext& frame) override;
};

}  // namespace lucerna
