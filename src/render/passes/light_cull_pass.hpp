#pragma once
// Light culling (docs/light-culling.md): a compute pass (shaders/light_cull.comp) that builds, per screen tile
// (tiled: depth range from the depth buffer) or per cluster (tile x exponential depth slice), the list of point
// lights that may reach it, as offset + count per cell into one index list (FrameResource::LightGrid: the Renderer
// binds it, with bind_lists(), for the shading passes that read it). A frame without point lights plans no culling
// (the shading passes then use their every-light variant, which loops over none).
//
// Overflow: the index buffer is sized from the cell and light counts; when a frame needs more entries than it holds,
// the cells that did not fit loop over every light in that same frame (correct, slower) and are counted. The pass
// never waits for its counters: it copies them into a mapped buffer with a fence and reads them a frame later,
// growing the list for the next frame when that one overflowed. No light is ever dropped.
#include <array>

#include "gl/buffer.hpp"
#include "gl/pipeline_state.hpp"
#include "render/light_bin_buffer.hpp"
#include "render/light_coverage.hpp"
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
    PlannedPass plan(const FrameFacts& f) {
        const bool tiled = f.settings.culling == LightCulling::Tiled;
        std::vector<std::string> defines;
        if (tiled) defines.emplace_back("LIGHT_GRID_TILED");
        if (tiled && f.msaa) defines.emplace_back("MSAA");  // the tile depth range over every sample
        if (f.tight_clusters) defines.emplace_back("LIGHT_GRID_TIGHT");
        PlannedPass step{.pass = this,
                         .program = ProgramKey::compute_program("light_cull.comp", std::move(defines)),
                         .draws = PassDraws::Compute,
                         .writes = {FrameResource::LightGrid},
                         .note = tiled ? "one work group per 16x16 tile, depth range from the depth buffer"
                                 : f.tight_clusters
                                     ? "one work group per 16x16 tile, 24 exponential depth slices: only the clusters "
                                       "covered pixels fall into, each bounded by their depths"
                                     : "one work group per 16x16 tile, 24 exponential depth slices"};
        if (tiled || f.tight_clusters) step.samples.push_back(FrameResource::Depth);
        return step;
    }
    void execute(FrameContext& frame, const PlannedPass& step, const gl::Program& program) override;
    // Binds the last culled frame's lists (uniforms, cells, indices) for a pass that shades from them.
    void bind_lists() const;

    // The grid the last frame was culled on (tests compare its lists with the CPU reference).
    std::uint32_t index_capacity() const { return last().capacity; }
    const gl::Buffer& cells() const { return last().cells; }
    const gl::Buffer& indices() const { return last().indices; }
    // The last culled frame's lists in memory: cells and indices.
    std::size_t list_bytes() const { return last().cells.size() + last().indices.size(); }
    // The last culled frame's counters, read now (waits for that frame's culling: stats and tests only).
    LightGridCounters counters() const;
    // Fills the light_list_* statistics of the last culled frame (reads the counters: see counters()).
    void fill_stats(FrameStats& stats) const;
    // The lights each covered pixel of `depth` (that frame's, read back) loops over: its cell's list length, averaged
    // (reads the cells back: stats and the bench only).
    double mean_list_per_pixel(const DepthImage& depth) const;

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
    void dispatch(const LightGrid& layout, Grid& grid);
    // The lights' view-space bounding spheres (and, when some are spots, their cones) for this frame.
    void upload_shapes(const FrameContext& frame);
    const Grid& last() const { return grids_[last_]; }

    gl::Buffer uniforms_, spheres_, cones_;
    std::size_t sphere_capacity_ = 0, cone_capacity_ = 0;
    LightBinBuffer bins_;
    std::vector<glm::vec4> sphere_scratch_;
    std::vector<glm::vec4> cone_scratch_;  // 2 per light when the frame has spots, else empty
    bool spots_ = false;
    bool tight_ = false;         // this frame's clusters are bounded by their pixels' depths (LIGHT_GRID_TIGHT)
    std::array<Grid, 2> grids_;  // tiled, clustered
    int last_ = 0;
    LightGridConfig last_config_;  // the last culled frame's grid
    glm::mat4 last_proj_{1.0f};
};

// The grid a frame culls on: the target's size, the camera's projection, one slice for tiled culling.
LightGridConfig light_grid_config(const FrameContext& frame);

}  // namespace lucerna
