#pragma once
// Shader files with `#include "file"`: resolved relative to the including file, then to the shader root; each
// included file becomes a #line source index so compile errors name the real file and line.
#include <filesystem>
#include <string>
#include <vector>

#include "gl/program.hpp"

namespace lucerna::gl {

struct LoadedShaderSource {
    ShaderStageSource stage;
    std::vector<std::filesystem::path> dependencies;  // every file read (for hot reload)
};

// Reads `file` (relative to `root` or absolute), puts `#version 450 core` and the `defines` ("NAME" or "NAME VALUE")
// first, then the resolved text. Throws lucerna::Error naming the file and line of a bad or missing include.
LoadedShaderSource load_shader_source(const std::filesystem::path& root, const std::filesystem::path& file,
                                      GLenum stage, const std::vector<std::string>& defines = {});

}  // namespace lucerna::gl
