#include "render/passes/tonemap_pass.hpp"

#include <cmath>

namespace lucerna {

void TonemapPass::execute(FrameContext& frame, const PlannedPass&, const gl::Program& program) {
    // The MSAA resolve runs without HDR too (debug views, default display): then neither exposure nor a tone map.
    const bool hdr = frame.settings.hdr();
    program.set("u_exposure_scale", hdr ? std::exp2(frame.settings.exposure) : 1.0f);
    program.set("u_tonemap", int(hdr ? frame.settings.tonemap : Tonemap::None));
    triangle_.draw(frame.stats);
}

}  // namespace lucerna
