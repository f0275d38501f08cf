#pragma once
// Depth pre-pass for the opaque forward meshes (`--depth-prepass`, and always in tiled modes, whose tile depth
// ranges come from it): depth only, so the forward pass then shades each pixel once (depth test LEQUAL).
#include "gl/pipeline_state.hpp"
#include "render/passes/render_pass.hpp"

namespace lucerna {

class DepthPrepass : public RenderPass {
public:
    static constexpr gl::PipelineState kState{.color_mask = {false, false, false, false}};

    // Whether the frame's forward meshes get a depth pre-pass (tiled culling needs none without point lights).
    static bool wanted(const FrameContext& frame) {
        return frame.settings.depth_prepass ||
               (frame.settings.culling == LightCulling::Tiled && frame.point_lights > 0);
    }

    const char* name() const override { return "depth-prepass"; }
    bool runs(const FrameContext& frame) const override { return wanted(frame) && !frame.lists.forward_opaque.empty(); }
    void execute(FrameContext& frame) override;
};

}  // namespace lucerna
