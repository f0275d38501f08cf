#pragma once
// The fixed-function state a pass draws with, as one description that apply() sets in full. Every pass applies its
// own before drawing, so no pass depends on (or has to undo) what the previous one left.
#include "gl/handle.hpp"

namespace lucerna::gl {

enum class Blend {
    None,
    Alpha,     // colour: src * a + dst * (1 - a); destination alpha kept
    Additive,  // src + dst (light accumulation, multi-pass lights)
};
enum class Cull { None, Back, Front };
enum class Winding { CounterClockwise, Clockwise };  // which winding is the front face

// The stencil as one bit per pixel, "marked" (the deferred MSAA steps: pixels whose samples differ, shaded per sample).
enum class Stencil {
    Off,
    Mark,      // every fragment drawn sets the bit (no test)
    Unmarked,  // draw only where the bit is clear
    Marked,    // draw only where it is set
};

struct ColorMask {
    bool r = true, g = true, b = true, a = true;
    static constexpr ColorMask rgb() { return {true, true, true, false}; }
};

struct PipelineState {
    bool depth_test = true;
    bool depth_write = true;
    GLenum depth_func = GL_LESS;
    bool depth_clamp = false;  // keep geometry beyond the far plane (light volumes seen from inside)
    Blend blend = Blend::None;
    Cull cull = Cull::None;
    Winding front_face = Winding::CounterClockwise;
    ColorMask color_mask{};  // draw buffer 0
    bool srgb_write = true;  // encode linear colour into sRGB targets
    Stencil stencil = Stencil::Off;
    // MSAA: the fragment's alpha (draw buffer 0) becomes its sample coverage, and the stored alpha 1 (MASK materials'
    // cut-out edges anti-aliased like geometry edges).
    bool alpha_to_coverage = false;
};

// Sets every field of `state` (a few cheap calls; done once per pass, not per draw).
void apply(const PipelineState& state);
// Sets only face culling and winding: the part of the state that changes per draw (single-sided materials cull back
// faces, mirroring model matrices turn the winding around; render/draw_items.cpp).
void apply_faces(Cull cull, Winding front_face);

}  // namespace lucerna::gl
