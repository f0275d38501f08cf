#include "app/bench/plot_script.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "core/error.hpp"

extern char** environ;

namespace lucerna::bench {

namespace {

constexpr const char* kInstall =
    "install python3 and python3-matplotlib (Debian: apt-get install python3-matplotlib, or scripts/setup.sh)";
constexpr int kNoMatplotlib = 3;  // plot_bench.py's exit status when `import matplotlib` fails

std::string python() {
    return std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

// Runs argv (searched on PATH) and returns its exit status; 127 when it could not be started.
int run(const std::vector<std::string>& args) {
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid_t pid = 0;
    if (posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return 127;
    int status = 0;
    if (waitpid(pid, &status, 0) < 0) return 127;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

std::string script() {
    const std::string path = plot_script_path();
    if (!std::filesystem::is_regular_file(path))
        throw Error(path, 0, "the plot script is missing (set LUCERNA_PLOT_SCRIPT to scripts/plot_bench.py)");
    return path;
}

void explain(int status, const std::string& what) {
    if (status == 0) return;
    if (status == 127) throw Error(what + ": cannot run " + python() + ": " + kInstall);
    if (status == kNoMatplotlib) throw Error(what + ": " + python() + " has no matplotlib: " + kInstall);
    throw Error(what + ": " + plot_script_path() + " failed (exit status " + std::to_string(status) + ")");
}

}  // namespace

std::string plot_script_path() {
    if (const char* env = std::getenv("LUCERNA_PLOT_SCRIPT"); env && *env) return env;
#ifdef LUCERNA_PLOT_SCRIPT
    return LUCERNA_PLOT_SCRIPT;
#else
    return "scripts/plot_bench.py";
#endif
}

void check_plot_available() {
    explain(run({python(), script(), "--check"}), "--plot");
}

void run_plot_script(const std::string& json_path, const std::string& out_path) {
    explain(run({python(), script(), json_path, "-o", out_path}), out_path);
}

}  // namespace lucerna::bench
