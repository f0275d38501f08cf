// Shader files: #include resolution with file names in errors, and hot reload that keeps the old program when the
// new source does not compile.
#include "render/shader_library.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "core/error.hpp"
#include "core/paths.hpp"
#include "gl/shader_source.hpp"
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

TEST_F(ShaderFiles, EveryProjectShaderCompiles) {
    ShaderLibrary library(shader_dir());
    for (const ProgramKey& key : std::vector<ProgramKey>{{"mesh.vert", "forward.frag", {}},
                                                         {"mesh.vert", "forward.frag", {"FORWARD_MULTIPASS"}},
                                                         {"mesh.vert", "gbuffer.frag", {}},
                                                         {"deferred_lights.vert", "deferred_lights.frag", {}},
                                                         {"fullscreen.vert", "deferred_compose.frag", {}}})
        EXPECT_NO_THROW(library.get(key)) << key.vertex << " + " << key.fragment;
}

}  // namespace
}  // namespace lucerna::test
