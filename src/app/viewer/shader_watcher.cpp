#include "app/viewer/shader_watcher.hpp"

namespace lucerna::viewer {

ShaderWatcher::ShaderWatcher(std::filesystem::path root) : root_(std::move(root)), seen_(newest()) {}

std::filesystem::file_time_type ShaderWatcher::newest() const {
    // min(), not {}: libstdc++'s file clock has its epoch in 2174, so today's file times are negative.
    auto t = std::filesystem::file_time_type::min();
    std::error_code ec;
    for (auto it = std::filesystem::recursive_directory_iterator(root_, ec);
         !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
        std::error_code file_ec;
        const auto ft = it->last_write_time(file_ec);
        if (!file_ec && it->is_regular_file(file_ec) && ft > t) t = ft;
    }
    return t;
}

bool ShaderWatcher::poll(ShaderLibrary& shaders, double now_ms, double interval_ms) {
    if (now_ms - last_check_ms_ < interval_ms) return false;
    last_check_ms_ = now_ms;
    const auto t = newest();
    if (t <= seen_) return false;
    seen_ = t;
    error_ = shaders.reload_changed();
    ++reloads_;
    return true;
}

}  // namespace lucerna::viewer
