#pragma once
// Deferred, step 3: ambient and directional light from the G-buffer plus the accumulated point lights, written to
// the final target with one full-screen triangle. Pixels without deferred geometry are left alone.
#include "gl/pipeline_state.hpp"
#include "gl/vertex_array.hpp"
#include "render/passes/render_pass.hpp"

namespace lucerna {

class ComposePass : public RenderPass {
public:
    static constexpr gl::PipelineState kState{.depth_test = false, .depth_write = false};

    const char* name() const override { return "compose"; }
    bool runs(const FrameContext& frame) const override { return !frame.lists.deferred_opaque.empty(); }
    void execute(FrameContext& frame) override;

private:
    gl::VertexArray empty_vao_;  // the triangle's vertices are made in the shader; core profile still wants a VAO
};

}  // namespace lucerna
