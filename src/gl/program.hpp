#pragma once
#include <glm/glm.hpp>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "gl/handle.hpp"

namespace lucerna::gl {

struct ShaderStageSource {
    GLenum stage = GL_VERTEX_SHADER;
    std::string source;                   // complete GLSL, includes resolved
    std::vector<std::string> file_names;  // #line file index -> file, for readable compile errors
};

// A linked program. Uniform locations are looked up once and cached; setters use glProgramUniform* (DSA) so the
// program need not be bound.
class Program {
public:
    Program() = default;
    // Compiles and links; throws lucerna::Error with the driver's log (file names restored) on failure.
    static Program build(const std::vector<ShaderStageSource>& stages, const std::string& debug_name);

    void use() const { glUseProgram(handle_.id()); }
    GLuint id() const { return handle_.id(); }
    explicit operator bool() const { return bool(handle_); }

    GLint location(const char* name) const;
    void set(const char* name, int v) const { glProgramUniform1i(id(), location(name), v); }
    void set(const char* name, unsigned v) const { glProgramUniform1ui(id(), location(name), v); }
    void set(const char* name, float v) const { glProgramUniform1f(id(), location(name), v); }
    void set(const char* name, const glm::vec2& v) const { glProgramUniform2fv(id(), location(name), 1, &v.x); }
    void set(const char* name, const glm::vec3& v) const { glProgramUniform3fv(id(), location(name), 1, &v.x); }
    void set(const char* name, const glm::vec4& v) const { glProgramUniform4fv(id(), location(name), 1, &v.x); }
    void set(const char* name, const glm::mat3& m) const {
        glProgramUniformMatrix3fv(id(), location(name), 1, GL_FALSE, &m[0][0]);
    }
    void set(const char* name, const glm::mat4& m) const {
        glProgramUniformMatrix4fv(id(), location(name), 1, GL_FALSE, &m[0][0]);
    }

private:
    Handle<detail::delete_program> handle_;
    // Transparent hashing: setters run per draw, and looking a `const char*` up must not build a std::string.
    struct NameHash {
        using is_transparent = void;
        std::size_t operator()(std::string_view name) const { return std::hash<std::string_view>{}(name); }
    };
    mutable std::unordered_map<std::string, GLint, NameHash, std::equal_to<>> locations_;
};

}  // namespace lucerna::gl
