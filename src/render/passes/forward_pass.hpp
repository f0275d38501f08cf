#pragma once
// Forward shading of the opaque forward meshes: every light in one shader (lights from a storage buffer).
#include <vector>

#include "gl/pipeline_state.hpp"
#include "render/passes/render_pass.hpp"

namespace lucerna {

class ForwardPass : public RenderPass {
public:
    // Opaque surfaces leave the cleared alpha (1) alone: the image is opaque whatever the shaders write there.
    static constexpr gl::PipelineState kState{.color_mask = gl::ColorMask::rgb()};

    const char* name() const override { return "forward"; }
    void execute(FrameContext& frame) override;
};

// Draws `items` with the forward shader into the final target under `state` (forward and transparent passes).
void draw_forward(FrameContext& frame, const std::vector<DrawItem>& items, const gl::PipelineState& state);

}  // namespace lucerna
