#pragma once
// One step of a frame. A pass declares its pipeline state (gl::PipelineState) and applies it itself, reads and
// writes only through the FrameContext, and leaves nothing for the next pass to undo. The frame is the list of
// passes the Renderer runs (Renderer::frame_passes), each timed under its name.
#include "render/frame_context.hpp"

namespace lucerna {

class RenderPass {
public:
    virtual ~RenderPass() = default;
    // The name its GPU time is reported under ("gbuffer", "forward", ...).
    virtual const char* name() const = 0;
    // Whether the pass has anything to do this frame (a skipped pass is not timed).
    virtual bool runs(const FrameContext&) const { return true; }
    virtual void execute(FrameContext& frame) = 0;
};

}  // namespace lucerna
