#pragma once
// Shader hot reload: notices when any file under the shader folder changes and asks the renderer's ShaderLibrary
// to rebuild. The library keeps the old program when a rebuild fails; the error stays on show until the next
// change compiles.
#include <filesystem>
#include <string>

#include "render/shader_library.hpp"

namespace lucerna::viewer {

class ShaderWatcher {
public:
    explicit ShaderWatcher(std::filesystem::path root);
    // Looks at the file times at most every `interval_ms`; returns true when something changed and was rebuilt.
    bool poll(ShaderLibrary& shaders, double now_ms, double interval_ms = 250.0);

    const std::string& error() const { return error_; }
    int reloads() const { return reloads_; }

private:
    std::filesystem::file_time_type newest() const;
    std::filesystem::path root_;
    std::filesystem::file_time_type seen_{};
    double last_check_ms_ = -1e9;
    std::string error_;
    int reloads_ = 0;
};

}  // namespace lucerna::viewer
