#include "render/passes/background_pass.hpp"

#include <algorithm>

namespace lucerna {

void BackgroundPass::execute(FrameContext& frame, const PlannedPass&, const gl::Program& program) {
    const float mips = float(std::max(frame.environment_mips - 1, 0));
    program.set("u_blur_lod", std::clamp(frame.settings.background_blur, 0.0f, 1.0f) * mips);
    triangle_.draw(frame.stats);
}

}  // namespace lucerna
