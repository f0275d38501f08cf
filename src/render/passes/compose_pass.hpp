#pragma once
// Deferred, step 3: ambient and directional light from the G-buffer plus the accumulated point lights, written to
// the final target with one full-screen triangle. Pixels without deferred geometry are left alone.
#include "gl/pipeline_state.hpp"
#include "gl/vertex_array.hpp"
#include "render/passes/render_pass.hpp"

namespace lucerna {

class ComposePass : public RenderPass {
public:
    // The triangle lies on the far plane (fullscreen.vert): GREATER passes only where deferred geometry wrote depth,
    // so uncovered pixels are never shaded (a `discard` there saved nothing on llvmpipe). Depth clamp keeps the
    // triangle from being clipped at the far plane. The depth buffer is sampled too, read-only as in the light pass.
    static constexpr gl::PipelineState kState{
        .depth_test = true, .depth_write = false, .depth_func = GL_GREATER, .depth_clamp = true};

    const char* name() const override { return "compose"; }
    bool runs(const FrameContext& frame) const override { return !frame.lists.deferred_opaque.empty(); }
    void execute(FrameContext& frame) override;

private:
    gl::VertexArray empty_vao_;  // the triangle's vertices are made in the shader; core profile still wants a VAO
};

}  // namespace lucerna
