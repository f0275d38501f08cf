#include "app/bench/environment.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/paths.hpp"
#include "gl/headless_context.hpp"

namespace lucerna::bench {

namespace {

std::string trim(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
    std::size_t start = 0;
    while (start < s.size() && (s[start] == ' ' || s[start] == '\t')) ++start;
    return s.substr(start);
}

// Runs a command, returns its stdout and whether it exited with 0.
std::pair<std::string, bool> run_command(const std::string& command) {
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) return {"", false};
    std::string out;
    std::array<char, 256> buffer{};
    while (std::fgets(buffer.data(), int(buffer.size()), pipe)) out += buffer.data();
    const int status = ::pclose(pipe);
    return {trim(out), status == 0};
}

std::string shell_quote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

std::string cpu_model() {
    std::ifstream in("/proc/cpuinfo");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("model name", 0) == 0) {
            const auto colon = line.find(':');
            if (colon != std::string::npos) return trim(line.substr(colon + 1));
        }
    return "unknown";
}

// The repository root: the parent of the shader folder recorded at build time (or given in $LUCERNA_SHADER_DIR).
std::string source_dir() {
    return shader_dir().parent_path().string();
}

}  // namespace

Environment capture_environment(const std::string& gl_platform) {
    Environment env;
    env.gl_renderer = gl::renderer_string();
    env.gl_version = gl::version_string();
    env.gl_platform = gl_platform;
    env.cpu = cpu_model();
    env.cpu_threads = std::thread::hardware_concurrency();
    if (const char* lp = std::getenv("LP_NUM_THREADS")) env.lp_num_threads = lp;

    const std::string git = "git -C " + shell_quote(source_dir());
    auto [commit, ok] = run_command(git + " rev-parse --short HEAD 2>/dev/null");
    env.commit = ok && !commit.empty() ? commit : "unknown";
    if (ok) env.tree_modified = !run_command(git + " diff --quiet HEAD -- 2>/dev/null").second;

    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    char date[32];
    std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &utc);
    env.date_utc = date;
    return env;
}

}  // namespace lucerna::bench
