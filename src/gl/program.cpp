#include "gl/program.hpp"

#include <regex>
#include <sstream>

#include "core/error.hpp"

namespace lucerna::gl {

namespace {

std::string info_log(GLuint id, bool is_program) {
    GLint length = 0;
    if (is_program)
        glGetProgramiv(id, GL_INFO_LOG_LENGTH, &length);
    else
        glGetShaderiv(id, GL_INFO_LOG_LENGTH, &length);
    std::string log(std::size_t(std::max(length, 1)), '\0');
    if (is_program)
        glGetProgramInfoLog(id, length, nullptr, log.data());
    else
        glGetShaderInfoLog(id, length, nullptr, log.data());
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
    return log;
}

// Drivers report "N:LINE(COL)" or "N(LINE)" with N the #line file index; put the file name back.
std::string name_files(const std::string& log, const std::vector<std::string>& files) {
    static const std::regex pattern(R"((^|\n)(?:ERROR: |WARNING: )?(\d+):(\d+)(\(\d+\))?)");
    std::string out;
    std::sregex_iterator it(log.begin(), log.end(), pattern), end;
    std::size_t last = 0;
    for (; it != end; ++it) {
        const auto& m = *it;
        std::size_t index = std::stoul(m[2].str());
        out += log.substr(last, std::size_t(m.position(0)) - last);
        out += m[1].str();
        out += (index < files.size() ? files[index] : m[2].str()) + ":" + m[3].str();
        last = std::size_t(m.position(0) + m.length(0));
    }
    out += log.substr(last);
    return out;
}

const char* stage_name(GLenum stage) {
    switch (stage) {
        case GL_VERTEX_SHADER:
            return "vertex";
        case GL_FRAGMENT_SHADER:
            return "fragment";
        case GL_COMPUTE_SHADER:
            return "compute";
        case GL_GEOMETRY_SHADER:
            return "geometry";
        default:
            return "shader";
    }
}

}  // namespace

Program Program::build(const std::vector<ShaderStageSource>& stages, const std::string& debug_name) {
    Program program;
    program.handle_ = Handle<detail::delete_program>(glCreateProgram());
    std::vector<Handle<detail::delete_shader>> shaders;
    for (const auto& stage : stages) {
        Handle<detail::delete_shader> shader(glCreateShader(stage.stage));
        const char* text = stage.source.c_str();
        glShaderSource(shader.id(), 1, &text, nullptr);
        glCompileShader(shader.id());
        GLint ok = GL_FALSE;
        glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
        if (!ok)
            throw Error(debug_name + ": " + stage_name(stage.stage) + " shader failed to compile:\n" +
                        name_files(info_log(shader.id(), false), stage.file_names));
        glAttachShader(program.id(), shader.id());
        shaders.push_back(std::move(shader));
    }
    glLinkProgram(program.id());
    GLint ok = GL_FALSE;
    glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
    for (const auto& shader : shaders) glDetachShader(program.id(), shader.id());
    if (!ok) throw Error(debug_name + ": program failed to link:\n" + info_log(program.id(), true));
    label(GL_PROGRAM, program.id(), debug_name.c_str());
    return program;
}

GLint Program::location(const char* name) const {
    auto it = locations_.find(std::string_view(name));
    if (it != locations_.end()) return it->second;
    GLint loc = glGetUniformLocation(id(), name);
    locations_.emplace(name, loc);
    return loc;
}

}  // namespace lucerna::gl
