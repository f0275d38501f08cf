#pragma once
// MSAA's last drawing step: the multisampled colour into the output (or the picture an anti-aliasing step then
// filters), each sample exposed and tone mapped before the samples are averaged (shaders/tonemap.frag, MSAA). Runs
// with or without HDR: without, it averages the sRGB samples in linear light.
#include "render/passes/tonemap_pass.hpp"

namespace lucerna {

class ResolvePass : public TonemapPass {
public:
    const char* name() const override { return "resolve"; }
    PlannedPass plan(const FrameFacts& f) {
        PlannedPass step = TonemapPass::plan(f);
        step.pass = this;
        step.program.defines.emplace_back("MSAA");
        step.note = std::to_string(f.settings.msaa) +
                    " samples per pixel, each tone mapped and clamped, then averaged in linear light";
        return step;
    }
};

}  // namespace lucerna
