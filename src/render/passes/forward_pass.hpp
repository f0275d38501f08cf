#pragma once
// Forward shading of the opaque forward meshes: every light in one shader (lights from a storage buffer).
#include "gl/pipeline_state.hpp"
#include "render/passes/render_pass.hpp"

namespace lucerna {

class ForwardPass : public RenderPass {
public:
    // Opaque surfaces leave the cleared alpha (1) alone: the image is opaque whatever the shaders write there.
    static constexpr gl::PipelineState kState{.color_mask = gl::ColorMask::rgb()};
    // After a depth pre-pass (render/passes/depth_prepass.hpp): only the visible surface passes, and the depth is
    // already the pre-pass's (the same meshes), so it is not written again.
    static constexpr gl::PipelineState kAfterPrepassState{
        .depth_write = false, .depth_func = GL_LEQUAL, .color_mask = gl::ColorMask::rgb()};

    const char* name() const override { return "forward"; }
    void execute(FrameContext& frame) override;
};

}  // namespace lucerna
