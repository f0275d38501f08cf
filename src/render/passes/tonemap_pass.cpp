#include "render/passes/tonemap_pass.hpp"

#include <cmath>

namespace lucerna {

void TonemapPass::execute(FrameContext& frame, const PlannedPass&, const gl::Program& program) {
    program.set("u_exposure_scale", std::exp2(frame.settings.exposure));
    program.set("u_tonemap", int(frame.settings.tonemap));
    triangle_.draw(frame.stats);
}

}  // namespace lucerna
