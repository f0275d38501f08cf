#include "render/passes/oracle_lists_pass.hpp"

#include "core/fnv1a.hpp"
#include "render/pixel_light_lists.hpp"

namespace lucerna {

namespace {

// What the lists depend on: the size, the camera, every light as uploaded, the scene's geometry and materials, and
// whether a skin or morph target moved this frame (then it changes every frame anyway).
std::uint64_t lists_key(const FrameContext& frame) {
    Fnv1a h;
    h.add(frame.target.width());
    h.add(frame.target.height());
    h.add(frame.view);
    h.add(frame.proj);
    h.add_bytes(frame.lights.data(), frame.lights.size_bytes());
    h.add(frame.resources.version());
    h.add(frame.stats.deformed_vertices);
    return h.value;
}

}  // namespace

void OracleListsPass::bind_lists() const {
    glBindBufferBase(GL_UNIFORM_BUFFER, light_grid::kGridUniformBinding, uniforms_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, light_grid::kCellBinding, cells_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, light_grid::kIndexBinding, indices_.id());
}

void OracleListsPass::fill_stats(FrameStats& stats) const {
    stats.light_list_entries = entries_;
    stats.light_list_capacity = entries_;
    stats.light_list_max = std::size_t(max_count_);
    stats.light_list_overflowed_cells = 0;
    stats.light_list_grown = 0;
}

void OracleListsPass::execute(FrameContext& frame, const PlannedPass&, const gl::Program&) {
    const std::uint64_t key = lists_key(frame);
    frame.stats.light_culled = true;  // the light_list_* figures are this pass's (Renderer::stats)
    if (built_ && key == key_) return;
    const int width = frame.target.width(), height = frame.target.height();
    std::vector<LightSphere> lights;
    lights.reserve(frame.lights.size());
    for (const PointLightGpu& l : frame.lights)
        lights.push_back({glm::vec3(l.position_radius), l.position_radius.w, l.spot});
    const SurfaceImage surface =
        surface_from_depth({width, height, frame.target.read_depth()}, glm::inverse(frame.proj * frame.view));
    const PixelLightLists lists = exact_pixel_lists(surface, lights);

    const LightGrid layout({.width = width,
                            .height = height,
                            .tile_size = 1,
                            .slices = 1,
                            .near_plane = frame.near_plane,
                            .far_plane = frame.far_plane},
                           frame.proj);
    const LightGridUniforms u = layout.uniforms(std::uint32_t(lists.indices.size()));
    uniforms_ = gl::Buffer(sizeof u, &u, 0, "oracle light grid uniforms");
    cells_ = gl::Buffer(lists.cells.size() * sizeof(LightGridCell), lists.cells.data(), 0, "oracle light cells");
    // Never empty: a buffer of no bytes cannot be bound.
    const std::uint32_t none = 0;
    indices_ = lists.indices.empty() ? gl::Buffer(sizeof none, &none, 0, "oracle light indices")
                                     : gl::Buffer(lists.indices.size() * sizeof(std::uint32_t), lists.indices.data(), 0,
                                                  "oracle light indices");
    entries_ = lists.indices.size();
    covered_ = lists.covered;
    max_count_ = lists.max_count;
    key_ = key;
    built_ = true;
    ++builds_;
}

}  // namespace lucerna
