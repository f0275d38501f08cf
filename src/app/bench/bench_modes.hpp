#pragma once
// The rendering strategies `lucerna bench` compares, as a small registry: each mode names itself, sets up the
// RenderSettings that select it, says how far its image may drift from single-pass forward (the reference) and,
// optionally, the largest light count worth timing. Tiled and clustered shading plug in here as further rows.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "render/render_settings.hpp"

namespace lucerna::bench {

// How close a mode's image must be to the reference. A pixel "differs" when any RGB channel is off by more than
// `channel`/255; the image matches when at most `fraction` of the pixels differ.
struct ImageTolerance {
    int channel = 0;
    double fraction = 0.0;
    std::string why;  // one line for the report
};

struct ModeSpec {
    std::string name;         // command-line name, e.g. "deferred" (also the plot legend)
    std::string description;  // one line for --help and the report
    void (*configure)(RenderSettings&) = nullptr;
    ImageTolerance tolerance;
    int default_max_lights = 0;  // 0: no limit; above it the mode is skipped (slow by construction)
    std::uint32_t colour = 0;    // 0xRRGGBB in plots
};

// Every mode, in the order they are run and listed. The first is the reference (single-pass forward).
const std::vector<ModeSpec>& all_modes();
const ModeSpec& reference_mode();
// nullptr when there is no such mode.
const ModeSpec* find_mode(std::string_view name);
// "forward, forward-multipass, deferred"
std::string mode_names();

}  // namespace lucerna::bench
