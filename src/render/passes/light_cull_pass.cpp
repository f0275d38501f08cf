#include "render/passes/light_cull_pass.hpp"

#include <algorithm>

#include "render/light_shape.hpp"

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

LightCullPass::~LightCullPass() {
    for (Grid& g : grids_)
        if (g.fence) glDeleteSync(GLsync(g.fence));
}

void LightCullPass::bind_lists() const {
    const Grid& g = last();
    glBindBufferBase(GL_UNIFORM_BUFFER, light_grid::kGridUniformBinding, uniforms_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, light_grid::kCellBinding, g.cells.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, light_grid::kIndexBinding, g.indices.id());
}

LightGridCounters LightCullPass::counters() const {
    LightGridCounters c{};
    if (last().counters) glGetNamedBufferSubData(last().counters.id(), 0, sizeof c, &c);
    return c;
}

double LightCullPass::mean_list_per_pixel(const DepthImage& depth) const {
    if (!last().cells || last_config_.width != depth.width || last_config_.height != depth.height) return 0.0;
    const LightGrid layout(last_config_, last_proj_);
    std::vector<LightGridCell> cells(layout.cell_count());
    glGetNamedBufferSubData(last().cells.id(), 0, GLsizeiptr(cells.size() * sizeof(LightGridCell)), cells.data());
    const glm::mat4 inv_proj = glm::inverse(last_proj_);
    double sum = 0.0;
    std::size_t covered = 0;
    for (int y = 0; y < depth.height; ++y)
        for (int x = 0; x < depth.width; ++x) {
            const float d = depth.at(x, y);
            if (!(d < 1.0f)) continue;
            const glm::ivec2 tile = layout.tile_of_pixel(x, y);
            const int slice = layout.slices() == 1 ? 0 : layout.slice_of(view_distance_from_depth(d, inv_proj));
            sum += double(cells[layout.cell_index(tile.x, tile.y, slice)].count);
            ++covered;
        }
    return covered ? sum / double(covered) : 0.0;
}

void LightCullPass::fill_stats(FrameStats& stats) const {
    const LightGridCounters c = counters();
    stats.light_list_entries = std::min<std::size_t>(c.requested, last().capacity);
    stats.light_list_capacity = last().capacity;
    stats.light_list_overflowed_cells = c.overflowed_cells;
    stats.light_list_max = c.max_cell_count;
    stats.light_list_grown = last().grown;
}

// Sizes the buffers for this frame: from cells x lights for a new grid (and at least that for a new light count),
// else from what the last frame measured (its counters, read without waiting: a copy not ready yet is skipped).
void LightCullPass::prepare(Grid& g, const LightGrid& layout, std::size_t lights, std::uint32_t limit) {
    if (!g.counters) {
        g.counters = gl::Buffer(sizeof(LightGridCounters), nullptr, GL_DYNAMIC_STORAGE_BIT, "light grid counters");
        const GLbitfield map = GL_MAP_READ_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
        g.readback = gl::Buffer(sizeof(LightGridCounters), nullptr, map, "light grid counters (read back)");
        g.mapped = static_cast<const LightGridCounters*>(
            glMapNamedBufferRange(g.readback.id(), 0, sizeof(LightGridCounters), map));
    }
    g.grown = 0;
    if (layout.cell_count() != g.cell_count) {
        g.cell_count = layout.cell_count();
        g.cells = gl::Buffer(g.cell_count * sizeof(LightGridCell), nullptr, GL_DYNAMIC_STORAGE_BIT, "light grid cells");
        g.capacity = 0;
    }
    std::uint32_t wanted = g.capacity;
    if (g.capacity == 0) {
        wanted = initial_index_capacity(g.cell_count, lights);
    } else if (lights != g.light_count) {  // never below the first-frame guess for this many lights
        wanted = std::max(g.capacity, initial_index_capacity(g.cell_count, lights));
    } else if (g.fence) {
        const GLenum r = glClientWaitSync(GLsync(g.fence), 0, 0);
        if (r == GL_ALREADY_SIGNALED || r == GL_CONDITION_SATISFIED) {
            const LightGridCounters c = *g.mapped;
            if (c.overflowed_cells > 0) wanted = grown_index_capacity(c.requested, g.capacity, g.cell_count, lights);
            glDeleteSync(GLsync(g.fence));
            g.fence = nullptr;
        }
    }
    if (limit) wanted = std::min(wanted, limit);
    if (wanted != g.capacity || !g.indices) {
        if (g.capacity != 0 && wanted > g.capacity) ++g.grown;
        g.capacity = wanted;
        g.indices = gl::Buffer(std::size_t(g.capacity) * 4, nullptr, GL_DYNAMIC_STORAGE_BIT, "light grid indices");
        if (g.fence) glDeleteSync(GLsync(g.fence));  // counters of the old size: not a measure of this one
        g.fence = nullptr;
    }
    g.light_count = lights;
}

void LightCullPass::dispatch(const LightGrid& layout, Grid& g) {
    LightGridUniforms u = layout.uniforms(g.capacity);
    u.counts.z = spots_ ? 1u : 0u;  // light_cull.comp reads the cones only then
    u.counts.w = tight_ ? 1u : 0u;  // the shading takes a pixel's slice from its depth, as the pass did
    uniforms_.update(0, sizeof u, &u);
    const LightGridCounters zero{};
    if (g.fence) {  // an earlier copy not read yet: this frame's counters replace it
        glDeleteSync(GLsync(g.fence));
        g.fence = nullptr;
    }
    g.counters.update(0, sizeof zero, &zero);
    glDispatchCompute(GLuint(layout.tiles_x()), GLuint(layout.tiles_y()), 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    // The counters, for the next frame's sizing: copied and fenced, never waited for here.
    glCopyNamedBufferSubData(g.counters.id(), g.readback.id(), 0, 0, sizeof(LightGridCounters));
    g.fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
}

void LightCullPass::upload_shapes(const FrameContext& frame) {
    // The lights in view space, once per frame (as the CPU reference transforms them).
    const std::size_t lights = frame.lights.size();
    cone_scratch_.clear();
    spots_ = std::any_of(frame.lights.begin(), frame.lights.end(),
                         [](const PointLightGpu& l) { return light_shape::ls_is_spot(l.spot); });
    light_view_spheres(frame.lights, frame.view, sphere_scratch_);
    if (spots_)
        for (const PointLightGpu& l : frame.lights) {
            const bool spot = light_shape::ls_is_spot(l.spot);
            const glm::vec3 apex = glm::vec3(frame.view * glm::vec4(glm::vec3(l.position_radius), 1.0f));
            const glm::vec3 axis =
                spot ? glm::normalize(glm::vec3(frame.view * glm::vec4(glm::vec3(l.spot), 0.0f))) : glm::vec3(0.0f);
            cone_scratch_.emplace_back(apex, l.position_radius.w);
            cone_scratch_.emplace_back(axis, spot ? light_shape::ls_cos_outer(l.spot) : -2.0f);
        }
    if (lights > sphere_capacity_ || !spheres_) {  // at least one sphere: a light-grid view culls zero lights too
        sphere_capacity_ = std::max<std::size_t>({lights, 2 * sphere_capacity_, 1});
        spheres_ = gl::Buffer(sphere_capacity_ * sizeof(glm::vec4), nullptr, GL_DYNAMIC_STORAGE_BIT, "light spheres");
    }
    spheres_.update(0, lights * sizeof(glm::vec4), sphere_scratch_.data());
    if (cone_scratch_.size() > cone_capacity_ || !cones_) {  // bound every frame, so never empty
        cone_capacity_ = std::max<std::size_t>({cone_scratch_.size(), 2 * cone_capacity_, 2});
        cones_ = gl::Buffer(cone_capacity_ * sizeof(glm::vec4), nullptr, GL_DYNAMIC_STORAGE_BIT, "light cones");
    }
    if (!cone_scratch_.empty()) cones_.update(0, cone_scratch_.size() * sizeof(glm::vec4), cone_scratch_.data());
}

void LightCullPass::execute(FrameContext& frame, const PlannedPass& step, const gl::Program&) {
    const LightGrid layout(light_grid_config(frame), frame.proj);
    last_config_ = layout.config();
    last_proj_ = frame.proj;
    const std::size_t lights = frame.lights.size();
    if (!uniforms_)
        uniforms_ = gl::Buffer(sizeof(LightGridUniforms), nullptr, GL_DYNAMIC_STORAGE_BIT, "light grid uniforms");
    upload_shapes(frame);
    // Coarse bins, so that a tile tests the lights near it rather than every light.
    bins_.update(sphere_scratch_, frame.proj, frame.near_plane, layout.tiles_x(), layout.tiles_y(),
                 light_grid::kDefaultTileSize, frame.target.width(), frame.target.height());

    last_ = frame.settings.culling == LightCulling::Tiled ? 0 : 1;
    Grid& g = grids_[last_];
    prepare(g, layout, lights, frame.settings.light_list_limit);
    glBindBufferBase(GL_UNIFORM_BUFFER, light_grid::kGridUniformBinding, uniforms_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, light_grid::kCellBinding, g.cells.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, light_grid::kCounterBinding, g.counters.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, light_grid::kIndexBinding, g.indices.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, light_grid::kSphereBinding, spheres_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, light_grid::kConeBinding, cones_.id());
    bins_.bind();
    const auto& d = step.program.defines;
    tight_ = std::find(d.begin(), d.end(), "LIGHT_GRID_TIGHT") != d.end();
    dispatch(layout, g);
    frame.stats.light_list_capacity = g.capacity;
    frame.stats.light_list_grown = g.grown;
    frame.stats.light_culled = true;
}

}  // namespace lucerna
