#include "render/passes/light_cull_pass.hpp"

#include <algorithm>

namespace lucerna {

LightGridConfig light_grid_config(const FrameContext& frame) {
    const bool tiled = frame.settings.culling == LightCulling::Tiled;
    return {.width = frame.target.width(),
            .height = frame.target.height(),
            .tile_size = light_grid::kDefaultTileSize,
            .slices = tiled ? 1 : light_grid::kDefaultSlices,
            .near_plane = frame.near_plane,
            .far_plane = frame.far_plane};
}

bool LightCullPass::runs(const FrameContext& frame) const {
    const DrawLists& l = frame.lists;
    return frame.settings.culling != LightCulling::None &&
           !(l.forward_opaque.empty() && l.deferred_opaque.empty() && l.transparent.empty());
}

LightGridCounters LightCullPass::counters() const {
    LightGridCounters c{};
    if (counters_) glGetNamedBufferSubData(counters_.id(), 0, sizeof c, &c);
    return c;
}

void LightCullPass::dispatch(FrameContext& frame, const LightGrid& grid) {
    const LightGridUniforms u = grid.uniforms(capacity_);
    uniforms_.update(0, sizeof u, &u);
    const LightGridCounters zero{};
    counters_.update(0, sizeof zero, &zero);
    const bool tiled = frame.settings.culling == LightCulling::Tiled;
    frame.use_program(ProgramKey::compute_program(
        "light_cull.comp", tiled ? std::vector<std::string>{"LIGHT_GRID_TILED"} : std::vector<std::string>{}));
    if (tiled) glBindTextureUnit(UNIT_GBUFFER_DEPTH, frame.target.framebuffer().depth().id());
    glDispatchCompute(GLuint(grid.tiles_x()), GLuint(grid.tiles_y()), 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    if (tiled) glBindTextureUnit(UNIT_GBUFFER_DEPTH, 0);  // later passes write depth: no feedback loop
}

void LightCullPass::execute(FrameContext& frame) {
    const LightGrid grid(light_grid_config(frame), frame.proj);
    const std::size_t lights = std::size_t(std::max(frame.point_lights, 0));
    if (!uniforms_) {
        uniforms_ = gl::Buffer(sizeof(LightGridUniforms), nullptr, GL_DYNAMIC_STORAGE_BIT, "light grid uniforms");
        counters_ = gl::Buffer(sizeof(LightGridCounters), nullptr, GL_DYNAMIC_STORAGE_BIT, "light grid counters");
    }
    if (grid.cell_count() != cell_count_) {
        cell_count_ = grid.cell_count();
        cells_ = gl::Buffer(cell_count_ * sizeof(LightGridCell), nullptr, GL_DYNAMIC_STORAGE_BIT, "light grid cells");
        capacity_ = 0;
    }
    // Sized from cells x lights on the first frame (and when the light count changes), from the need afterwards.
    const std::uint32_t limit = frame.settings.light_list_limit;
    if (capacity_ == 0 || lights != light_count_ || (limit && capacity_ > limit)) {
        light_count_ = lights;
        capacity_ = initial_index_capacity(cell_count_, lights);
        if (limit) capacity_ = std::min(capacity_, limit);
        indices_ = gl::Buffer(std::size_t(capacity_) * 4, nullptr, GL_DYNAMIC_STORAGE_BIT, "light grid indices");
    }
    glBindBufferBase(GL_UNIFORM_BUFFER, light_grid::kGridUniformBinding, uniforms_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, light_grid::kCellBinding, cells_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, light_grid::kCounterBinding, counters_.id());
    for (int attempt = 0;; ++attempt) {
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, light_grid::kIndexBinding, indices_.id());
        dispatch(frame, grid);
        const LightGridCounters c = counters();
        frame.stats.light_list_entries = std::min<std::size_t>(c.requested, capacity_);
        frame.stats.light_list_capacity = capacity_;
        frame.stats.light_list_overflowed_cells = c.overflowed_cells;
        frame.stats.light_list_max = c.max_cell_count;
        std::uint32_t grown = grown_index_capacity(c.requested, capacity_, cell_count_, lights);
        if (limit) grown = std::min(grown, limit);
        if (c.overflowed_cells == 0 || grown == capacity_ || attempt > 0) break;
        capacity_ = grown;
        indices_ = gl::Buffer(std::size_t(capacity_) * 4, nullptr, GL_DYNAMIC_STORAGE_BIT, "light grid indices");
        ++frame.stats.light_list_grown;
    }
}

}  // namespace lucerna
