#include "render/shader_library.hpp"

#include "core/error.hpp"
#include "gl/shader_source.hpp"

namespace lucerna {

namespace {
std::filesystem::file_time_type newest_time(const std::vector<std::filesystem::path>& files) {
    // min(), not {}: libstdc++'s file clock has its epoch in 2174, so today's file times are negative.
    std::filesystem::file_time_type t = std::filesystem::file_time_type::min();
    for (const auto& f : files) {
        std::error_code ec;
        auto ft = std::filesystem::last_write_time(f, ec);
        if (!ec && ft > t) t = ft;
    }
    return t;
}
}  // namespace

ShaderLibrary::ShaderLibrary(std::filesystem::path root) : root_(std::move(root)) {}

ShaderLibrary::Entry ShaderLibrary::build(const ProgramKey& key) const {
    std::vector<gl::ShaderStageSource> stages;
    Entry entry;
    for (auto [file, stage] :
         {std::pair{key.vertex, GLenum(GL_VERTEX_SHADER)}, std::pair{key.fragment, GLenum(GL_FRAGMENT_SHADER)},
          std::pair{key.compute, GLenum(GL_COMPUTE_SHADER)}}) {
        if (file.empty()) continue;
        auto loaded = gl::load_shader_source(root_, file, stage, key.defines);
        stages.push_back(std::move(loaded.stage));
        entry.files.insert(entry.files.end(), loaded.dependencies.begin(), loaded.dependencies.end());
    }
    std::string name = key.compute.empty() ? key.vertex + "+" + key.fragment : key.compute;
    for (const auto& d : key.defines) name += " " + d;
    // Stamp before compiling: an edit saved while the driver compiles must still count as newer.
    entry.newest = newest_time(entry.files);
    entry.program = gl::Program::build(stages, name);
    return entry;
}

const gl::Program& ShaderLibrary::get(const ProgramKey& key) {
    auto it = programs_.find(key);
    if (it == programs_.end()) it = programs_.emplace(key, std::make_unique<Entry>(build(key))).first;
    return it->second->program;
}

std::string ShaderLibrary::reload_changed() {
    std::string errors;
    for (auto& [key, entry] : programs_) {
        if (newest_time(entry->files) <= entry->newest) continue;
        try {
            // Move-assign into the existing Entry so references handed out by get() stay valid.
            *entry = build(key);
            ++reloads_;
        } catch (const Error& e) {
            entry->newest = newest_time(entry->files);  // do not retry until the file changes again
            errors += std::string(e.what()) + "\n";
        }
    }
    return errors;
}

}  // namespace lucerna
