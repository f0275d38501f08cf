#pragma once
// Light culling (docs/light-culling.md): a compute pass (shaders/light_cull.comp) that builds, per screen tile
// (tiled: depth range from the depth buffer) or per cluster (tile x exponential depth slice), the list of point
// lights that may reach it, as offset + count per cell into one index list. The lists stay bound at their binding
// points (BINDING_LIGHT_GRID*) for the shading passes that follow. A frame without point lights skips it (the
// shading passes then use their every-light variant, which loops over none).
//
// Overflow: the index buffer is sized from the cell and light counts; when a frame needs more entries than it holds,
// the cells that did not fit loop over every light in that same frame (correct, slower) and are counted. The pass
// never waits for its counters: it copies them into a mapped buffer with a fence and reads them a frame later,
// growing the list for the next frame when that one overflowed. No light is ever dropped.
#include <array>

#include "gl/buffer.hpp"
#include "gl/pipeline_state.hpp"
#include "render/light_bins.hpp"
#include "render/light_grid.hpp"
#include "render/passes/render_pass.hpp"

namespace lucerna {

class LightCullPass : public RenderPass {
public:
    LightCullPass() = default;
    LightCullPass(const LightCullPass&) = delete;
    LightCullPass& operator=(const LightCullPass&) = delete;
    ~LightCullPass() override;

    const char* name() const override { return "light-cull"; }
    bool runs(const FrameContext& frame) const override;
    void execute(FrameContext& frame) override;

    // The grid the last frame was culled on (tests compare its lists with the CPU reference).
    std::uint32_t index_capacity() const { return last().capacity; }
    const gl::Buffer& cells() const { return last().cells; }
    const gl::Buffer& indices() const { return last().indices; }
    // The last culled frame's counters, read now (waits for that frame's culling: stats and tests only).
    LightGridCounters counters() const;
    // Fills the light_list_* statistics of the last culled frame (reads the counters: see counters()).
    void fill_stats(FrameStats& stats) const;

private:
    // Lists and their sizing, kept per culling kind so that alternating tiled and clustered frames (the bench
    // interleaves modes) neither reallocate nor forget what they have grown to.
    struct Grid {
        gl::Buffer cells, indices, counters;
        std::uint32_t capacity = 0;
        std::size_t cell_count = 0, light_count = 0;
        // The counters of earlier frames: copied into a persistently mapped buffer, with a fence per copy.
        gl::Buffer readback;
        const LightGridCounters* mapped = nullptr;
        void* fence = nullptr;  // GLsync
        int grown = 0;          // growths at the start of the last culled frame
    };
    void prepare(Grid& grid, const LightGrid& layout, std::size_t lights, std::uint32_t limit);
    void dispatch(FrameContext& frame, const LightGrid& layout, Grid& grid);
    const Grid& last() const { return grids_[last_]; }

    gl::Buffer uniforms_, spheres_, bins_;
    std::size_t sphere_capacity_ = 0, bin_capacity_ = 0;
    LightBins bin_scratch_;
    std::vector<glm::vec4> sphere_scratch_;
    std::array<Grid, 2> grids_;  // tiled, clustered
    int last_ = 0;
};

// The grid a frame culls on: the target's size, the camera's projection, one slice for tiled culling.
LightGridConfig light_grid_config(const FrameContext& frame);

// Whether the frame culls its lights: a culled mode with at least one point light.
bool culls_lights(const FrameContext& frame);

}  // namespace lucerna
