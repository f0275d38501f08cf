// The GLSL blocks, as the driver lays them out, against the C++ structs that fill them (render/gpu_layouts.hpp,
// render/light_grid.hpp): every member's offset, the array strides and the block sizes, asked of the linked
// programs with glGetProgramResourceiv. The static_asserts in C++ pin what C++ thinks; this pins what GLSL does.
#include <gtest/gtest.h>

#include <cstddef>

#include "render/gpu_layouts.hpp"
#include "render/light_grid.hpp"
#include "support/gl_fixture.hpp"

namespace lucerna::test {
namespace {

GLint resource_property(GLuint program, GLenum interface, const char* name, GLenum property) {
    const GLuint index = glGetProgramResourceIndex(program, interface, name);
    EXPECT_NE(index, GL_INVALID_INDEX) << name << " is not an active resource";
    if (index == GL_INVALID_INDEX) return -1;
    GLint value = -1;
    glGetProgramResourceiv(program, interface, index, 1, &property, 1, nullptr, &value);
    return value;
}

GLint offset_of(GLuint program, GLenum interface, const char* name) {
    return resource_property(program, interface, name, GL_OFFSET);
}

class BlockLayout : public GlTest {
protected:
    static GLuint drawing(std::vector<std::string> defines = {}) {
        return renderer().shaders().get({"mesh.vert", "forward.frag", std::move(defines)}).id();
    }
    static GLuint culling() { return renderer().shaders().get(ProgramKey::compute_program("light_cull.comp")).id(); }
};

TEST_F(BlockLayout, FrameUniforms) {
    const GLuint p = drawing();
    const struct {
        const char* name;
        std::size_t offset;
    } members[] = {{"u_view", offsetof(FrameUniforms, view)},
                   {"u_proj", offsetof(FrameUniforms, proj)},
                   {"u_view_proj", offsetof(FrameUniforms, view_proj)},
                   {"u_inv_view_proj", offsetof(FrameUniforms, inv_view_proj)},
                   {"u_camera_pos", offsetof(FrameUniforms, camera_pos)},
                   {"u_ambient", offsetof(FrameUniforms, ambient)},
                   {"u_dir_direction[0]", offsetof(FrameUniforms, dir_direction)},
                   {"u_dir_color[0]", offsetof(FrameUniforms, dir_color)},
                   {"u_counts", offsetof(FrameUniforms, counts)},
                   {"u_viewport", offsetof(FrameUniforms, viewport)},
                   {"u_environment", offsetof(FrameUniforms, environment)}};
    for (const auto& m : members) EXPECT_EQ(offset_of(p, GL_UNIFORM, m.name), GLint(m.offset)) << m.name;
    EXPECT_EQ(resource_property(p, GL_UNIFORM, "u_dir_direction[0]", GL_ARRAY_STRIDE), GLint(sizeof(glm::vec4)));
    EXPECT_EQ(resource_property(p, GL_UNIFORM_BLOCK, "Frame", GL_BUFFER_DATA_SIZE), GLint(sizeof(FrameUniforms)));
}

TEST_F(BlockLayout, MaterialsAndPointLights) {
    const GLuint p = drawing();
    const struct {
        const char* name;
        std::size_t offset;
    } members[] = {{"u_materials[0].diffuse_opacity", offsetof(MaterialGpu, diffuse_opacity)},
                   {"u_materials[0].specular_shininess", offsetof(MaterialGpu, specular_shininess)},
                   {"u_materials[0].emission_normal_factor", offsetof(MaterialGpu, emission_normal_factor)},
                   {"u_materials[0].uv_scale_offset", offsetof(MaterialGpu, uv_scale_offset)},
                   {"u_materials[0].flags", offsetof(MaterialGpu, flags)},
                   {"u_materials[0].pbr", offsetof(MaterialGpu, pbr)},
                   {"u_materials[0].uv_rows[0]", offsetof(MaterialGpu, uv_rows)},
                   {"u_materials[1].diffuse_opacity", sizeof(MaterialGpu)}};
    for (const auto& m : members) EXPECT_EQ(offset_of(p, GL_UNIFORM, m.name), GLint(m.offset)) << m.name;
    EXPECT_EQ(resource_property(p, GL_UNIFORM_BLOCK, "Materials", GL_BUFFER_DATA_SIZE),
              GLint(sizeof(MaterialGpu) * MATERIALS_PER_PAGE));
    EXPECT_EQ(offset_of(p, GL_BUFFER_VARIABLE, "u_point_lights[0].position_radius"),
              GLint(offsetof(PointLightGpu, position_radius)));
    EXPECT_EQ(offset_of(p, GL_BUFFER_VARIABLE, "u_point_lights[0].color"), GLint(offsetof(PointLightGpu, color)));
    EXPECT_EQ(offset_of(p, GL_BUFFER_VARIABLE, "u_point_lights[0].spot"), GLint(offsetof(PointLightGpu, spot)));
    EXPECT_EQ(resource_property(p, GL_BUFFER_VARIABLE, "u_point_lights[0].color", GL_TOP_LEVEL_ARRAY_STRIDE),
              GLint(sizeof(PointLightGpu)));
}

TEST_F(BlockLayout, LightGrid) {
    const GLuint p = drawing({"LIGHT_GRID"});
    const struct {
        const char* name;
        std::size_t offset;
    } members[] = {{"u_grid_inv_proj", offsetof(LightGridUniforms, inv_proj)},
                   {"u_grid_dims", offsetof(LightGridUniforms, dims)},
                   {"u_grid_depth", offsetof(LightGridUniforms, depth)},
                   {"u_grid_counts", offsetof(LightGridUniforms, counts)},
                   {"u_grid_viewport", offsetof(LightGridUniforms, viewport)}};
    for (const auto& m : members) EXPECT_EQ(offset_of(p, GL_UNIFORM, m.name), GLint(m.offset)) << m.name;
    EXPECT_EQ(resource_property(p, GL_UNIFORM_BLOCK, "LightGrid", GL_BUFFER_DATA_SIZE),
              GLint(sizeof(LightGridUniforms)));
    EXPECT_EQ(offset_of(p, GL_BUFFER_VARIABLE, "u_grid_cells[0].offset"), GLint(offsetof(LightGridCell, offset)));
    EXPECT_EQ(offset_of(p, GL_BUFFER_VARIABLE, "u_grid_cells[0].count"), GLint(offsetof(LightGridCell, count)));
    EXPECT_EQ(resource_property(p, GL_BUFFER_VARIABLE, "u_grid_cells[0].offset", GL_TOP_LEVEL_ARRAY_STRIDE),
              GLint(sizeof(LightGridCell)));
    const GLuint c = culling();
    EXPECT_EQ(offset_of(c, GL_BUFFER_VARIABLE, "u_grid_requested"), GLint(offsetof(LightGridCounters, requested)));
    EXPECT_EQ(offset_of(c, GL_BUFFER_VARIABLE, "u_grid_overflowed_cells"),
              GLint(offsetof(LightGridCounters, overflowed_cells)));
    EXPECT_EQ(offset_of(c, GL_BUFFER_VARIABLE, "u_grid_max_cell_count"),
              GLint(offsetof(LightGridCounters, max_cell_count)));
    EXPECT_EQ(resource_property(c, GL_SHADER_STORAGE_BLOCK, "LightGridCounters", GL_BUFFER_DATA_SIZE),
              GLint(sizeof(LightGridCounters)));
}

}  // namespace
}  // namespace lucerna::test
