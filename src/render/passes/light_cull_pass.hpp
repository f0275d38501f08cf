#pragma once
// Light culling (docs/light-culling.md): a compute pass (shaders/light_cull.comp) that builds, per screen tile
// (tiled: depth range from the depth buffer) or per cluster (tile x exponential depth slice), the list of point
// lights that may reach it, as offset + count per cell into one index list. The lists stay bound at their binding
// points (BINDING_LIGHT_GRID*) for the shading passes that follow.
//
// Overflow: the index buffer is sized from the cell and light counts; when a frame needs more entries than it holds,
// the cells that did not fit loop over every light (correct), the pass grows the buffer to the measured need and
// culls again, and FrameStats counts both. No light is ever dropped.
#include "gl/buffer.hpp"
#include "gl/pipeline_state.hpp"
#include "render/light_grid.hpp"
#include "render/passes/render_pass.hpp"

namespace lucerna {

class LightCullPass : public RenderPass {
public:
    const char* name() const override { return "light-cull"; }
    bool runs(const FrameContext& frame) const override;
    void execute(FrameContext& frame) override;

    // The grid the last frame was culled on (tests compare its lists with the CPU reference).
    std::uint32_t index_capacity() const { return capacity_; }
    const gl::Buffer& cells() const { return cells_; }
    const gl::Buffer& indices() const { return indices_; }
    LightGridCounters counters() const;

private:
    void dispatch(FrameContext& frame, const LightGrid& grid);

    gl::Buffer uniforms_, cells_, indices_, counters_;
    std::uint32_t capacity_ = 0;
    std::size_t cell_count_ = 0, light_count_ = 0;
};

// The grid a frame culls on: the target's size, the camera's projection, one slice for tiled culling.
LightGridConfig light_grid_config(const FrameContext& frame);

}  // namespace lucerna
