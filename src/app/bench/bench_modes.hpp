#pragma once
// The rendering strategies `lucerna bench` compares: the render-mode table's modes that draw every mesh one way
// (render/render_modes.hpp), each with its settings, its tolerance against single-pass forward (the reference) and,
// optionally, the largest light count worth timing. A new mode is a row of that table, not code here.
#include <string>
#include <string_view>
#include <vector>

#include "render/render_modes.hpp"

namespace lucerna::bench {

using ModeSpec = RenderModeInfo;
using ImageTolerance = ModeTolerance;

// Every bench mode, in the order they are run and listed. The first is the default reference (single-pass forward;
// `--reference MODE` picks another).
const std::vector<const ModeSpec*>& all_modes();
const ModeSpec& reference_mode();
// The tolerance `mode`'s image is checked with against `reference`'s: the mode's own (each bounds the mode's drift
// from forward), except forward's against another reference, which has none of its own and takes the reference's.
const ImageTolerance& check_tolerance(const ModeSpec& mode, const ModeSpec& reference);
// FXAA rows allow this share of pixels over the mode's threshold: FXAA's edge tests are thresholds, so a pixel 1/255
// off in the mode's picture can take a different edge decision and a different blend.
inline constexpr double kFxaaFraction = 0.005;
// MSAA rows: deferred shades per sample where a pixel's samples differ, forward once per pixel and triangle at its
// centre; at those pixels (0.03% of the hall at 1280x720, 1-2% at 320x180) the two may differ beyond 2/255.
inline constexpr double kMsaaFraction = 0.02;
// nullptr when there is no such bench mode.
const ModeSpec* find_mode(std::string_view name);
// "forward, forward-multipass, deferred, ..."
std::string mode_names();

}  // namespace lucerna::bench
