// The GLSL light grid (shaders/common/light_grid.glsl) against the CPU reference: cluster lists built on the GPU with
// the same test are the same lists, cell by cell, and a too-small index buffer falls back and counts exactly as the
// policy says.
#include <gtest/gtest.h>

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>

#include "core/paths.hpp"
#include "gl/buffer.hpp"
#include "gl/program.hpp"
#include "gl/shader_source.hpp"
#include "render/light_culling_reference.hpp"
#include "scene/hall_scene.hpp"
#include "support/gl_fixture.hpp"

namespace lucerna::test {
namespace {

struct GpuLists {
    LightLists lists;
    std::uint32_t capacity = 0;
};

class LightGridGpu : public GlTest {
protected:
    static const gl::Program& kernel() {
        static const gl::Program program = gl::Program::build(
            {gl::load_shader_source(shader_dir(), LUCERNA_SOURCE_DIR "/tests/gl/light_grid_cull.comp",
                                    GL_COMPUTE_SHADER, {"LIGHT_GRID_ACCESS"})
                 .stage},
            "light grid cull test");
        return program;
    }

    static GpuLists cull(const LightGrid& grid, const glm::mat4& view, const std::vector<CullLight>& lights,
                         std::uint32_t capacity) {
        std::vector<glm::vec4> packed;  // PointLight: position_radius, colour
        for (const CullLight& l : lights) packed.insert(packed.end(), {glm::vec4(l.position, l.radius), glm::vec4(1)});
        const LightGridUniforms uniforms = grid.uniforms(capacity);
        const LightGridCounters zero{};
        gl::Buffer ubo(sizeof uniforms, &uniforms, GL_DYNAMIC_STORAGE_BIT, "grid uniforms");
        gl::Buffer light_buffer(packed.size() * sizeof(glm::vec4), packed.data(), GL_DYNAMIC_STORAGE_BIT, "lights");
        gl::Buffer cells(grid.cell_count() * sizeof(LightGridCell), nullptr, GL_DYNAMIC_STORAGE_BIT, "cells");
        gl::Buffer indices(std::size_t(capacity) * 4, nullptr, GL_DYNAMIC_STORAGE_BIT, "indices");
        gl::Buffer counters(sizeof zero, &zero, GL_DYNAMIC_STORAGE_BIT, "counters");
        glBindBufferBase(GL_UNIFORM_BUFFER, light_grid::kGridUniformBinding, ubo.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BINDING_POINT_LIGHTS, light_buffer.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, light_grid::kCellBinding, cells.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, light_grid::kIndexBinding, indices.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, light_grid::kCounterBinding, counters.id());
        kernel().use();
        kernel().set("u_view", view);
        kernel().set("u_light_count", unsigned(lights.size()));
        glDispatchCompute(GLuint((grid.cell_count() + 63) / 64), 1, 1);
        glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        GpuLists out;
        out.capacity = capacity;
        out.lists.cells.resize(grid.cell_count());
        out.lists.indices.resize(capacity);
        glGetNamedBufferSubData(cells.id(), 0, GLsizeiptr(cells.size()), out.lists.cells.data());
        glGetNamedBufferSubData(indices.id(), 0, GLsizeiptr(indices.size()), out.lists.indices.data());
        glGetNamedBufferSubData(counters.id(), 0, sizeof zero, &out.lists.counters);
        glUseProgram(0);
        return out;
    }

    // Same lists per cell as the CPU (as sets: the GPU's allocation order varies); fallback cells hold every light.
    static void expect_same(const GpuLists& gpu, const CellLightSets& cpu, std::size_t light_count) {
        std::size_t total = 0, fallback = 0, differing = 0;
        for (const auto& c : cpu) total += c.size();
        EXPECT_EQ(gpu.lists.counters.requested, total);
        for (std::size_t c = 0; c < cpu.size(); ++c) {
            std::vector<std::uint32_t> lights = gpu.lists.lights_of(c, light_count);
            if (gpu.lists.cells[c].offset == light_grid::kAllLights) {
                ++fallback;
                EXPECT_EQ(lights.size(), light_count);
                continue;
            }
            std::sort(lights.begin(), lights.end());
            differing += lights != cpu[c];
        }
        EXPECT_EQ(differing, 0u);
        EXPECT_EQ(gpu.lists.counters.overflowed_cells, fallback);
        if (total <= gpu.capacity) {
            EXPECT_EQ(fallback, 0u);
        } else {
            EXPECT_GT(fallback, 0u);
        }
    }
};

std::vector<CullLight> hall_lights(const HallScene& hall, int extra) {
    std::vector<CullLight> lights;
    for (const HallPointLight& l : hall.lights) lights.push_back({l.position, l.radius});
    std::uint64_t s = 99;
    auto next = [&] {
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        return float(s >> 40) / float(1ull << 24);
    };
    for (int i = 0; i < extra; ++i) {
        const glm::vec3 t(next(), next(), next());
        lights.push_back({glm::mix(hall.bounds.min - 3.0f, hall.bounds.max + 3.0f, t), 0.01f + 6.0f * next() * next()});
    }
    return lights;
}

TEST_F(LightGridGpu, ClusterListsEqualTheCpuReferenceAndOverflowFallsBack) {
    const HallScene hall = make_hall_scene();
    const std::vector<CullLight> lights = hall_lights(hall, 1024);
    const glm::mat4 view = glm::lookAt(hall.eye, hall.target, {0, 1, 0});
    for (auto [w, h] : {std::pair{320, 180}, std::pair{333, 201}}) {  // 333x201: partial edge tiles
        SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
        const glm::mat4 proj =
            glm::perspective(glm::radians(hall.fov_y_degrees), float(w) / float(h), hall.near_plane, hall.far_plane);
        const LightGrid grid(
            {.width = w, .height = h, .slices = 24, .near_plane = hall.near_plane, .far_plane = hall.far_plane}, proj);
        const CellLightSets cpu = cull_clusters(grid, view, lights);
        std::size_t total = 0;
        for (const auto& c : cpu) total += c.size();
        ASSERT_GT(total, grid.cell_count()) << "the lights must fill the lists";
        expect_same(cull(grid, view, lights, std::uint32_t(total)), cpu, lights.size());
        expect_same(cull(grid, view, lights, std::uint32_t(total / 2)), cpu, lights.size());  // overflows
    }
}

TEST_F(LightGridGpu, CameraInsideLightsWithAnOffCentreFrustum) {
    const HallScene hall = make_hall_scene();
    std::vector<CullLight> lights;
    for (int i = 0; i < 300; ++i) {
        const float a = float(i) * 2.399f, r = 0.1f + 0.006f * float(i);
        lights.push_back({hall.eye + glm::vec3(std::cos(a) * r, std::sin(a * 0.7f) * r, std::sin(a) * r),
                          0.02f + 0.01f * float(i % 300)});
    }
    const glm::mat4 view = glm::lookAt(hall.eye, hall.target, {0, 1, 0});
    const glm::mat4 proj = glm::frustum(-0.03f, 0.08f, -0.02f, 0.04f, 0.05f, 40.0f);
    const LightGrid grid({.width = 256, .height = 144, .slices = 16, .near_plane = 0.05f, .far_plane = 40.0f}, proj);
    const CellLightSets cpu = cull_clusters(grid, view, lights);
    expect_same(cull(grid, view, lights, initial_index_capacity(grid.cell_count(), lights.size())), cpu, lights.size());
}

}  // namespace
}  // namespace lucerna::test
