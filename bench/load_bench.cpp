// OBJ loading time and peak memory: tinyobjloader's LoadObj alone vs lucerna::load_obj (our single-pass parser + MTL
// + deduplication/grouping/normals/tangents, i.e. a ready-to-upload MeshData) with 1 and 2 parser threads, on Nanosuit
// and on a generated grid of >= 1M triangles.
// Every measurement runs in a fresh child process (fork + exec of this program), so each peak RSS (wait4's
// ru_maxrss) belongs to one case alone.
//
//   load_bench [--runs N] [--grid-quads N] [--grid PATH] [--nanosuit PATH] [--json PATH]
//   --json: every row as JSON (with the CPU, commit, date and load average), the input of scripts/perf_tables.py
//   load_bench --child CASE FILE      (internal: run one case, print its milliseconds)
//   load_bench --child hash FILE      (FNV-1a of the loaded vertices, indices and sets: checks that a change to the
//                                      loader keeps its result byte for byte, for 1 and 2 threads)
#include <sys/resource.h>
#include <sys/wait.h>
#include <tiny_obj_loader.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "assets/obj_loader.hpp"
#include "bench_environment.hpp"
#include "core/error.hpp"
#include "core/paths.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// --- the cases, run inside the child ------------------------------------------------------------------------------

struct Counts {
    std::size_t triangles = 0, vertices = 0;
};

Counts run_tinyobj(const std::string& file) {
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    const std::string dir = std::filesystem::path(file).parent_path().string() + "/";
    if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, file.c_str(), dir.c_str(), true))
        throw std::runtime_error(err);
    Counts c;
    for (const auto& s : shapes) c.triangles += s.mesh.indices.size() / 3;
    c.vertices = attrib.vertices.size() / 3;  // positions: tinyobjloader does not build a vertex array
    return c;
}

Counts run_lucerna(const std::string& file, bool tangents, int threads) {
    lucerna::ObjLoadOptions options;
    options.compute_tangents = tangents;
    options.threads = threads;
    const lucerna::MeshData mesh = lucerna::load_obj(file, options);
    return {mesh.triangle_count(), mesh.vertices.size()};
}

std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t h) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

int print_hashes(const std::string& file) {
    for (const bool tangents : {true, false})
        for (int threads : {1, 2}) {
            lucerna::ObjLoadOptions options;
            options.threads = threads;
            options.compute_tangents = tangents;
            const lucerna::MeshData mesh = lucerna::load_obj(file, options);
            std::uint64_t h = 14695981039346656037ull;
            h = fnv1a(mesh.vertices.data(), mesh.vertices.size() * sizeof(lucerna::Vertex), h);
            h = fnv1a(mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t), h);
            h = fnv1a(mesh.sets.data(), mesh.sets.size() * sizeof(lucerna::MaterialSet), h);
            std::printf("%d thread(s)%s: %016llx (%zu vertices, %zu triangles, %zu messages)\n", threads,
                        tangents ? "" : ", no tangents", static_cast<unsigned long long>(h), mesh.vertices.size(),
                        mesh.triangle_count(), mesh.diagnostics.items().size());
        }
    return 0;
}

int child(const std::string& which, const std::string& file) {
    try {
        if (which == "hash") return print_hashes(file);
        const auto start = Clock::now();
        Counts c;
        if (which == "tinyobj")
            c = run_tinyobj(file);
        else if (which == "lucerna-1-thread")
            c = run_lucerna(file, true, 1);
        else if (which == "lucerna-2-threads")
            c = run_lucerna(file, true, 2);
        else if (which == "lucerna-no-tangents")
            c = run_lucerna(file, false, 2);
        else if (which != "noop")
            throw std::runtime_error("unknown case " + which);
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        std::printf("%.3f %zu %zu\n", ms, c.triangles, c.vertices);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
}

// --- the parent: generate input, spawn children, report -----------------------------------------------------------

// A wavy n x n grid of quads with uvs and analytic normals: 2 n^2 triangles after triangulation.
void write_grid(const std::string& path, int n) {
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (!f) throw std::runtime_error("cannot write " + path);
    std::fprintf(f, "# generated by load_bench: %d x %d quads\n", n, n);
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const double x = double(i) / n * 10.0, y = double(j) / n * 10.0;
            std::fprintf(f, "v %.6f %.6f %.6f\n", x, y, 0.2 * std::sin(x) * std::cos(y));
        }
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) std::fprintf(f, "vt %.6f %.6f\n", double(i) / n, double(j) / n);
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const double x = double(i) / n * 10.0, y = double(j) / n * 10.0;
            const double dx = 0.2 * std::cos(x) * std::cos(y), dy = -0.2 * std::sin(x) * std::sin(y);
            const double len = std::sqrt(dx * dx + dy * dy + 1.0);
            std::fprintf(f, "vn %.6f %.6f %.6f\n", -dx / len, -dy / len, 1.0 / len);
        }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const int a = j * (n + 1) + i + 1, b = a + 1, c = a + n + 2, d = a + n + 1;
            std::fprintf(f, "f %d/%d/%d %d/%d/%d %d/%d/%d %d/%d/%d\n", a, a, a, b, b, b, c, c, c, d, d, d);
        }
    std::fclose(f);
}

struct Run {
    bool ok = false;
    double ms = 0;
    long max_rss_kb = 0;
    std::size_t triangles = 0, vertices = 0;
};

Run spawn(const std::string& self, const std::string& which, const std::string& file) {
    int fd[2];
    if (pipe(fd) != 0) throw std::runtime_error("pipe failed");
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
        dup2(fd[1], STDOUT_FILENO);
        close(fd[0]);
        close(fd[1]);
        execl(self.c_str(), self.c_str(), "--child", which.c_str(), file.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    close(fd[1]);
    std::string out;
    char buf[256];
    for (ssize_t n; (n = read(fd[0], buf, sizeof buf)) > 0;) out.append(buf, std::size_t(n));
    close(fd[0]);
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    Run r;
    r.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 &&
           std::sscanf(out.c_str(), "%lf %zu %zu", &r.ms, &r.triangles, &r.vertices) == 3;
    r.max_rss_kb = usage.ru_maxrss;  // kilobytes on Linux
    return r;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc == 4 && std::strcmp(argv[1], "--child") == 0) return child(argv[2], argv[3]);

    int runs = 5, quads = 710;  // 710^2 quads = 1,008,200 triangles
    std::string grid = (std::filesystem::temp_directory_path() / "lucerna_bench_grid.obj").string();
    std::string nanosuit = (lucerna::assets_dir() / "nanosuit" / "nanosuit.obj").string();
    std::string json_path;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string key = argv[i];
        if (key == "--runs")
            runs = std::max(1, std::atoi(argv[i + 1]));
        else if (key == "--grid-quads")
            quads = std::max(1, std::atoi(argv[i + 1]));
        else if (key == "--grid")
            grid = argv[i + 1];
        else if (key == "--nanosuit")
            nanosuit = argv[i + 1];
        else if (key == "--json")
            json_path = argv[i + 1];
        else {
            std::fprintf(stderr,
                         "usage: %s [--runs N] [--grid-quads N] [--grid PATH] [--nanosuit PATH] [--json PATH]\n",
                         argv[0]);
            return 2;
        }
    }
    const std::string self = std::filesystem::canonical("/proc/self/exe").string();

    const std::string expected_header =
        "# generated by load_bench: " + std::to_string(quads) + " x " + std::to_string(quads) + " quads";
    std::string header;
    if (std::ifstream in(grid); in) std::getline(in, header);
    if (header != expected_header) {
        std::printf("writing %s (%d x %d quads)...\n", grid.c_str(), quads, quads);
        write_grid(grid, quads);
    }

    std::printf(
        "CPU: %s\nruns per case: %d, cases interleaved (median and min time; peak RSS = max over runs; speed-up =\n"
        "median over the rounds of LoadObj's time / the case's time in the same round)\n\n",
        lucerna::bench_env::cpu_model().c_str(), runs);
    std::printf("%-10s %-20s %10s %10s %10s %10s %12s %9s\n", "file", "case", "triangles", "vertices", "median ms",
                "min ms", "peak RSS MB", "speed-up");
    const Run idle = spawn(self, "noop", grid);
    std::printf("%-10s %-20s %10s %10s %10s %10s %12.1f %9s\n", "-", "noop (process)", "-", "-", "-", "-",
                idle.max_rss_kb / 1024.0, "-");

    struct Input {
        const char* label;
        std::string path;
    };
    // Cases alternate within each round, so drift in machine speed (shared VMs) hits all of them alike.
    const char* cases[] = {"tinyobj", "lucerna-1-thread", "lucerna-2-threads", "lucerna-no-tangents"};
    int failures = 0;
    const double load_before = lucerna::bench_env::load_average();
    nlohmann::json rows = nlohmann::json::array();
    for (const Input& input : {Input{"nanosuit", nanosuit}, Input{"grid", grid}}) {
        if (!std::filesystem::exists(input.path)) {
            std::printf("%-10s (missing: %s)\n", input.label, input.path.c_str());
            continue;
        }
        spawn(self, "lucerna-2-threads", input.path);  // warm-up: file in the page cache, binaries paged in
        std::vector<std::vector<double>> times(std::size(cases)), speedups(std::size(cases));
        std::vector<Run> last(std::size(cases));
        std::vector<long> rss(std::size(cases), 0);
        for (int r = 0; r < runs; ++r)
            for (std::size_t c = 0; c < std::size(cases); ++c) {
                last[c] = spawn(self, cases[c], input.path);
                if (!last[c].ok) continue;
                times[c].push_back(last[c].ms);
                rss[c] = std::max(rss[c], last[c].max_rss_kb);
                // Against LoadObj of the same round: the machine's speed drifts less within a round than across.
                if (last[0].ok && last[c].ms > 0) speedups[c].push_back(last[0].ms / last[c].ms);
            }
        for (std::size_t c = 0; c < std::size(cases); ++c) {
            if (times[c].size() != std::size_t(runs)) {
                std::printf("%-10s %-20s FAILED\n", input.label, cases[c]);
                ++failures;
                continue;
            }
            std::sort(times[c].begin(), times[c].end());
            std::sort(speedups[c].begin(), speedups[c].end());
            const double speedup = speedups[c].empty() ? 0.0 : speedups[c][speedups[c].size() / 2];
            std::printf("%-10s %-20s %10zu %10zu %10.1f %10.1f %12.1f %8.2fx\n", input.label, cases[c],
                        last[c].triangles, last[c].vertices, times[c][times[c].size() / 2], times[c].front(),
                        rss[c] / 1024.0, speedup);
            rows.push_back({{"file", input.label},
                            {"case", cases[c]},
                            {"triangles", last[c].triangles},
                            {"vertices", last[c].vertices},
                            {"median_ms", times[c][times[c].size() / 2]},
                            {"min_ms", times[c].front()},
                            {"peak_rss_mb", rss[c] / 1024.0},
                            {"speedup", speedup},
                            {"times_ms", times[c]}});
        }
    }
    std::printf(
        "\nvertices: tinyobj = positions in the file; lucerna = deduplicated vertices (no-tangents: 2 threads)\n");
    if (!json_path.empty()) {
        lucerna::bench_env::write_report(json_path, "load_bench", runs, load_before, rows);
    }
    return failures ? 1 : 0;
}
