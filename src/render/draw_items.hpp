#pragma once
// The one loop that draws meshes, shared by every pass that does: the material (its index and its maps) only when
// it changes, the model matrix only when the object changes, and one draw call per material set.
#include <vector>

#include "gl/pipeline_state.hpp"
#include "gl/program.hpp"
#include "render/frame_context.hpp"

namespace lucerna {

// `state` is the pass's pipeline state, already applied: per draw only its face culling and winding change (back
// faces of single-sided materials culled, winding flipped under a mirroring model matrix), and are restored after.
void draw_items(const gl::Program& program, const std::vector<DrawItem>& items, const gl::PipelineState& state,
                FrameContext& frame);

}  // namespace lucerna
