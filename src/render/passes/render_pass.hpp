#pragma once
// One step of a frame. A pass says what it needs in its plan() (a PlannedPass: program variant, pipeline state,
// target, resources sampled, read and written; render/frame_plan.hpp); the Renderer binds exactly that, applies the
// state, makes the program current and calls execute(), which only issues the pass's own work (draws, dispatches,
// per-light uniforms). Whether a pass runs at all is decided in plan_frame, not here.
#include "gl/program.hpp"
#include "render/frame_context.hpp"
#include "render/frame_plan.hpp"

namespace lucerna {

class RenderPass {
public:
    virtual ~RenderPass() = default;
    // The name its GPU time is reported under ("gbuffer", "forward", ...).
    virtual const char* name() const = 0;
    virtual void execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) = 0;
};

}  // namespace lucerna
