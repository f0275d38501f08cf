#pragma once
// Where a load benchmark ran, for its --json output (load_bench, gltf_load_bench): the CPU, the source commit, the
// date and the load average, read by scripts/perf_tables.py.
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/paths.hpp"

namespace lucerna::bench_env {

inline std::string cpu_model() {
    std::ifstream in("/proc/cpuinfo");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
    return "unknown";
}

// `git rev-parse --short HEAD` of the source tree ("unknown" without git), with "+modified" when tracked files differ.
inline std::string source_commit() {
    const std::string git = "git -C '" + lucerna::shader_dir().parent_path().string() + "' ";
    std::string commit;
    if (std::FILE* p = popen((git + "rev-parse --short HEAD 2>/dev/null").c_str(), "r")) {
        char buf[64];
        while (std::fgets(buf, sizeof buf, p)) commit += buf;
        if (pclose(p) != 0) commit.clear();
    }
    while (!commit.empty() && (commit.back() == '\n' || commit.back() == '\r')) commit.pop_back();
    if (commit.empty()) return "unknown";
    if (std::system((git + "diff --quiet HEAD -- 2>/dev/null").c_str()) != 0) commit += "+modified";
    return commit;
}

inline std::string utc_now() {
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    char date[32];
    std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &utc);
    return date;
}

inline double load_average() {
    double load[3] = {0, 0, 0};
    getloadavg(load, 3);
    return load[0];
}

// Writes {tool, format_version, cpu, commit, date_utc, runs, load_average: [before, now], rows} to `path`.
inline void write_report(const std::string& path, const char* tool, int runs, double load_before,
                         const nlohmann::json& rows) {
    const nlohmann::json root = {{"tool", tool},
                                 {"format_version", 1},
                                 {"cpu", cpu_model()},
                                 {"commit", source_commit()},
                                 {"date_utc", utc_now()},
                                 {"runs", runs},
                                 {"load_average", {load_before, load_average()}},
                                 {"rows", rows}};
    std::ofstream(path) << root.dump(1) << "\n";
    std::printf("wrote %s\n", path.c_str());
}

}  // namespace lucerna::bench_env
