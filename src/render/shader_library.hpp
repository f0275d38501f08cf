#pragma once
// Programs built from shader files, cached by (stage files, defines): vertex + fragment programs for drawing and
// compute programs for GPU work that is not drawing (light culling). reload_changed() rebuilds the programs whose
// files changed on disk; a program that fails to rebuild keeps the old one and reports the error.
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gl/program.hpp"

namespace lucerna {

struct ProgramKey {
    std::string vertex;
    std::string fragment;
    std::vector<std::string> defines;
    std::string compute;  // set alone, for a compute program
    auto operator<=>(const ProgramKey&) const = default;

    static ProgramKey compute_program(std::string file, std::vector<std::string> defines = {}) {
        return {.defines = std::move(defines), .compute = std::move(file)};
    }
};

class ShaderLibrary {
public:
    explicit ShaderLibrary(std::filesystem::path root);
    // Builds on first use; throws lucerna::Error with the compile log if the first build fails.
    const gl::Program& get(const ProgramKey& key);
    // Rebuilds programs whose source files changed; returns the error text of those that failed ("" if none).
    std::string reload_changed();
    // Counts the rebuilds reload_changed() made: what was drawn with the old programs may differ (the shadow cache).
    std::uint64_t reloads() const { return reloads_; }
    const std::filesystem::path& root() const { return root_; }

private:
    std::uint64_t reloads_ = 0;
    struct Entry {
        gl::Program program;
        std::vector<std::filesystem::path> files;
        std::filesystem::file_time_type newest{};
    };
    Entry build(const ProgramKey& key) const;
    std::filesystem::path root_;
    std::map<ProgramKey, std::unique_ptr<Entry>> programs_;
};

}  // namespace lucerna
