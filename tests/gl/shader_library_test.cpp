// Shader files: #include resolution with file names in errors, and hot reload that keeps the old program when the
// new source does not compile.
#include "render/shader_library.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "core/error.hpp"
#include "core/paths.hpp"
#include "gl/buffer.hpp"
#include "gl/shader_source.hpp"
#include "render/gpu_layouts.hpp"
#include "support/gl_fixture.hpp"
#include "support/test_support.hpp"

namespace lucerna::test {
namespace {

class ShaderFiles : public GlTest {
protected:
    static void touch_later(const std::filesystem::path& file, const std::string& text) {
        // File times can be coarse: make sure the rewrite is seen as newer.
        const auto before = std::filesystem::last_write_time(file);
        write_file(file, text);
        std::filesystem::last_write_time(file, before + std::chrono::seconds(2));
    }
};

std::string read_text(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

const char* kVertex = "void main() { gl_Position = vec4(0.0, 0.0, 0.0, 1.0); }\n";

TEST_F(ShaderFiles, IncludesResolveRelativeToTheIncludingFile) {
    const auto dir = temp_dir("shader_include");
    write_file(dir / "lib/colour.glsl", "vec4 colour() { return vec4(1.0); }\n");
    write_file(dir / "lib/outer.glsl", "#include \"colour.glsl\"\n");
    write_file(
        dir / "main.frag",
        "#include \"lib/outer.glsl\"\n#include \"lib/colour.glsl\"\nout vec4 o;\nvoid main() { o = colour(); }\n");
    const auto source = gl::load_shader_source(dir, "main.frag", GL_FRAGMENT_SHADER, {"FOO 1"});
    EXPECT_EQ(source.dependencies.size(), 3u);  // colour.glsl once: included files have #pragma once semantics
    EXPECT_EQ(source.stage.source.rfind("#version 450 core\n#define FOO 1\n", 0), 0u);
    write_file(dir / "vs.vert", kVertex);
    ShaderLibrary library(dir);
    EXPECT_NO_THROW(library.get({"vs.vert", "main.frag", {}}));
}

TEST_F(ShaderFiles, MissingIncludeNamesFileAndLine) {
    const auto dir = temp_dir("shader_missing");
    write_file(dir / "main.frag", "// comment\n#include \"nope.glsl\"\n");
    try {
        gl::load_shader_source(dir, "main.frag", GL_FRAGMENT_SHADER);
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("main.frag:2"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("nope.glsl"), std::string::npos) << e.what();
    }
}

TEST_F(ShaderFiles, CompileErrorNamesTheIncludedFile) {
    const auto dir = temp_dir("shader_error");
    write_file(dir / "vs.vert", kVertex);
    write_file(dir / "broken.glsl", "vec4 colour() {\n  return vec4(1.0) +;\n}\n");
    write_file(dir / "main.frag", "#include \"broken.glsl\"\nout vec4 o;\nvoid main() { o = colour(); }\n");
    ShaderLibrary library(dir);
    try {
        library.get({"vs.vert", "main.frag", {}});
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("broken.glsl"), std::string::npos) << e.what();
    }
}

TEST_F(ShaderFiles, HotReloadKeepsTheOldProgramOnError) {
    const auto dir = temp_dir("shader_reload");
    write_file(dir / "vs.vert", kVertex);
    write_file(dir / "fs.frag", "out vec4 o;\nvoid main() { o = vec4(1.0); }\n");
    ShaderLibrary library(dir);
    const gl::Program& program = library.get({"vs.vert", "fs.frag", {}});
    const GLuint first = program.id();
    EXPECT_EQ(library.reload_changed(), "");  // nothing changed

    touch_later(dir / "fs.frag", "out vec4 o;\nvoid main() { o = vec4(1.0) +; }\n");
    const std::string error = library.reload_changed();
    EXPECT_NE(error.find("fs.frag"), std::string::npos) << error;
    EXPECT_EQ(program.id(), first);  // old program kept
    EXPECT_TRUE(glIsProgram(first));

    touch_later(dir / "fs.frag", "out vec4 o;\nvoid main() { o = vec4(0.5); }\n");
    EXPECT_EQ(library.reload_changed(), "");
    EXPECT_NE(program.id(), first);  // the same reference now holds the rebuilt program
    EXPECT_FALSE(glIsProgram(first));
}

// Every stage file in shaders/ (common/ holds includes only) compiles on its own, found by listing the folder so a
// new shader cannot be forgotten; the programs the renderer links are checked by every render test.
TEST_F(ShaderFiles, EveryProjectShaderCompiles) {
    const std::map<std::string, GLenum> stages = {
        {".vert", GL_VERTEX_SHADER}, {".frag", GL_FRAGMENT_SHADER}, {".comp", GL_COMPUTE_SHADER}};
    int compiled = 0;
    for (const auto& entry : std::filesystem::directory_iterator(shader_dir())) {
        const auto stage = stages.find(entry.path().extension().string());
        if (!entry.is_regular_file() || stage == stages.end()) continue;
        for (const std::vector<std::string>& defines :
             {std::vector<std::string>{}, std::vector<std::string>{"FORWARD_MULTIPASS"}}) {
            const auto source = gl::load_shader_source(shader_dir(), entry.path().filename(), stage->second, defines);
            EXPECT_NO_THROW(gl::Program::build({source.stage}, entry.path().filename().string()))
                << entry.path() << (defines.empty() ? "" : " with " + defines[0]);
        }
        ++compiled;
    }
    EXPECT_GE(compiled, 7);  // mesh.vert, forward/gbuffer/deferred_* stages, fullscreen.vert at least
}

// Compute programs come from the same library: a kernel that writes a storage buffer runs and is read back.
TEST_F(ShaderFiles, ComputeProgramsBuildAndRun) {
    const auto dir = temp_dir("compute_shader");
    write_file(dir / "fill.comp", R"(#include "common/bindings.h"
layout(local_size_x = 64) in;
layout(std430, binding = 0) writeonly buffer Out { uint values[]; };
void main() { values[gl_GlobalInvocationID.x] = gl_GlobalInvocationID.x * 3u + MAT_NORMAL_MAP; }
)");
    write_file(dir / "common/bindings.h", read_text(shader_dir() / "common/bindings.h"));
    ShaderLibrary library(dir);
    const gl::Program& program = library.get(ProgramKey::compute_program("fill.comp"));
    gl::Buffer buffer(256 * sizeof(std::uint32_t), nullptr, GL_DYNAMIC_STORAGE_BIT, "compute test");
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buffer.id());
    program.use();
    glDispatchCompute(4, 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<std::uint32_t> values(256);
    glGetNamedBufferSubData(buffer.id(), 0, GLsizeiptr(values.size() * sizeof(std::uint32_t)), values.data());
    for (std::uint32_t i = 0; i < values.size(); ++i) ASSERT_EQ(values[i], i * 3u + MAT_NORMAL_MAP) << i;
}

}  // namespace
}  // namespace lucerna::test
