#pragma once
// The one loop that draws meshes, shared by every pass that does: the material (its index and its maps) only when
// it changes, the model matrix only when the object changes, and one draw call per material set.
#include <span>
#include <vector>

#include "gl/pipeline_state.hpp"
#include "gl/program.hpp"
#include "render/frame_context.hpp"

namespace lucerna {

// `state` is the pass's pipeline state, already applied: per draw only its face culling and winding change (back
// faces of single-sided materials culled, winding flipped under a mirroring model matrix), and are restored after.
void draw_items(const gl::Program& program, std::span<const DrawItem> items, const gl::PipelineState& state,
                FrameContext& frame);

// An opaque list's draws without alpha test, and its MASK materials' (last in the list, build_draw_lists): the
// depth-only steps draw the second with their ALPHA_TEST program, so that only those draws pay for a texture
// lookup and a discard (a shader that can discard loses early depth testing on GPUs).
std::span<const DrawItem> solid_items(const std::vector<DrawItem>& items);
std::span<const DrawItem> alpha_tested_items(const std::vector<DrawItem>& items);

}  // namespace lucerna
