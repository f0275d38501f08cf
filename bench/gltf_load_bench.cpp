// glTF loading time and peak memory: tinygltf's parse alone vs lucerna::load_gltf (parse + accessor checks + vertex
// building + image decoding + MikkTSpace where a normal map lacks tangents), on NormalTangentTest.glb and on a
// generated grid of >= 1M triangles (.gltf + .bin, with a normal map so MikkTSpace runs on all of it). Every
// measurement runs in a fresh child process (fork + exec), so each peak RSS (wait4's ru_maxrss) is one case's alone.
//
//   gltf_load_bench [--runs N] [--grid-quads N] [--grid PATH] [--model PATH] [--json PATH]
//   --json: every row as JSON (with the CPU, commit, date and load average), the input of scripts/perf_tables.py
//   gltf_load_bench --child CASE FILE      (internal)
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "assets/gltf_loader.hpp"
#include "assets/tinygltf_config.hpp"
#include "bench_environment.hpp"
#include "core/paths.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct Counts {
    std::size_t triangles = 0, vertices = 0;
};

bool keep_nothing(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
    return true;
}

Counts run_tinygltf(const std::string& file) {
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&keep_nothing, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const bool glb = std::filesystem::path(file).extension() == ".glb";
    if (!(glb ? loader.LoadBinaryFromFile(&model, &err, &warn, file)
              : loader.LoadASCIIFromFile(&model, &err, &warn, file)))
        throw std::runtime_error(err);
    Counts c;
    for (const auto& m : model.meshes)
        for (const auto& p : m.primitives) {
            if (p.indices >= 0) c.triangles += model.accessors[std::size_t(p.indices)].count / 3;
            auto it = p.attributes.find("POSITION");
            if (it != p.attributes.end()) c.vertices += model.accessors[std::size_t(it->second)].count;
        }
    return c;
}

Counts run_lucerna(const std::string& file, bool tangents, bool images) {
    lucerna::GltfLoadOptions options;
    options.generate_tangents = tangents;
    options.decode_images = images;
    const lucerna::GltfModel model = lucerna::load_gltf(file, options);
    Counts c;
    for (const auto& m : model.meshes) {
        c.triangles += m.data.triangle_count();
        c.vertices += m.data.vertices.size();
    }
    return c;
}

int child(const std::string& which, const std::string& file) {
    try {
        const auto start = Clock::now();
        Counts c;
        if (which == "tinygltf")
            c = run_tinygltf(file);
        else if (which == "lucerna")
            c = run_lucerna(file, true, true);
        else if (which == "lucerna-no-images")
            c = run_lucerna(file, true, false);
        else if (which == "lucerna-no-tangents")
            c = run_lucerna(file, false, true);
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

// A wavy n x n grid of quads (positions, normals, uvs, uint32 indices) with a material whose normal map names a
// file that is not there: the image fails to load (one warning, no decoding cost) but the slot makes MikkTSpace run.
void write_grid(const std::string& path, int n) {
    std::vector<float> pos, nrm, uv;
    std::vector<std::uint32_t> idx;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const float x = float(i) / float(n) * 10.0f, y = float(j) / float(n) * 10.0f;
            pos.insert(pos.end(), {x, y, 0.2f * std::sin(x) * std::cos(y)});
            const float dx = 0.2f * std::cos(x) * std::cos(y), dy = -0.2f * std::sin(x) * std::sin(y);
            const float len = std::sqrt(dx * dx + dy * dy + 1.0f);
            nrm.insert(nrm.end(), {-dx / len, -dy / len, 1.0f / len});
            uv.insert(uv.end(), {float(i) / float(n), 1.0f - float(j) / float(n)});
        }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const std::uint32_t a = std::uint32_t(j * (n + 1) + i), b = a + 1, c = a + std::uint32_t(n) + 2,
                                d = a + std::uint32_t(n) + 1;
            idx.insert(idx.end(), {a, b, c, a, c, d});
        }
    const std::string bin_path = std::filesystem::path(path).replace_extension(".bin").string();
    std::ofstream bin(bin_path, std::ios::binary);
    std::size_t offset = 0;
    nlohmann::json views = nlohmann::json::array();
    auto put = [&](const void* data, std::size_t size) {
        bin.write(static_cast<const char*>(data), std::streamsize(size));
        views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}});
        offset += size;
    };
    put(pos.data(), pos.size() * 4);
    put(nrm.data(), nrm.size() * 4);
    put(uv.data(), uv.size() * 4);
    put(idx.data(), idx.size() * 4);
    const std::size_t nv = pos.size() / 3;
    nlohmann::json doc = {
        {"asset", {{"version", "2.0"}, {"generator", "gltf_load_bench " + std::to_string(n)}}},
        {"buffers", {{{"byteLength", offset}, {"uri", std::filesystem::path(bin_path).filename().string()}}}},
        {"bufferViews", views},
        {"accessors",
         {{{"bufferView", 0},
           {"componentType", 5126},
           {"count", nv},
           {"type", "VEC3"},
           {"min", {0, 0, -0.2}},
           {"max", {10, 10, 0.2}}},
          {{"bufferView", 1}, {"componentType", 5126}, {"count", nv}, {"type", "VEC3"}},
          {{"bufferView", 2}, {"componentType", 5126}, {"count", nv}, {"type", "VEC2"}},
          {{"bufferView", 3}, {"componentType", 5125}, {"count", idx.size()}, {"type", "SCALAR"}}}},
        {"images", {{{"uri", "no-such-normal-map.png"}}}},
        {"textures", {{{"source", 0}}}},
        {"materials", {{{"name", "grid"}, {"normalTexture", {{"index", 0}}}}}},
        {"meshes",
         {{{"primitives",
            {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}}},
              {"indices", 3},
              {"material", 0}}}}}}},
        {"nodes", {{{"mesh", 0}}}},
        {"scenes", {{{"nodes", {0}}}}},
        {"scene", 0}};
    std::ofstream(path) << doc.dump();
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
    r.max_rss_kb = usage.ru_maxrss;
    return r;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc == 4 && std::strcmp(argv[1], "--child") == 0) return child(argv[2], argv[3]);
    int runs = 5, quads = 710;  // 710^2 quads = 1,008,200 triangles
    std::string grid = (std::filesystem::temp_directory_path() / "lucerna_bench_grid.gltf").string();
    std::string model = (lucerna::assets_dir() / "gltf" / "NormalTangentTest.glb").string();
    std::string json_path;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string key = argv[i];
        if (key == "--runs")
            runs = std::max(1, std::atoi(argv[i + 1]));
        else if (key == "--grid-quads")
            quads = std::max(1, std::atoi(argv[i + 1]));
        else if (key == "--grid")
            grid = argv[i + 1];
        else if (key == "--model")
            model = argv[i + 1];
        else if (key == "--json")
            json_path = argv[i + 1];
        else {
            std::fprintf(stderr, "usage: %s [--runs N] [--grid-quads N] [--grid PATH] [--model PATH] [--json PATH]\n",
                         argv[0]);
            return 2;
        }
    }
    const std::string self = std::filesystem::canonical("/proc/self/exe").string();
    std::printf("writing %s (%d x %d quads)...\n", grid.c_str(), quads, quads);
    write_grid(grid, quads);

    std::printf("CPU: %s\nruns per case: %d, cases interleaved (median and min time; peak RSS = max over runs)\n\n",
                lucerna::bench_env::cpu_model().c_str(), runs);
    std::printf("%-24s %-20s %10s %10s %10s %10s %12s\n", "file", "case", "triangles", "vertices", "median ms",
                "min ms", "peak RSS MB");
    const Run idle = spawn(self, "noop", grid);
    std::printf("%-24s %-20s %10s %10s %10s %10s %12.1f\n", "-", "noop (process)", "-", "-", "-", "-",
                idle.max_rss_kb / 1024.0);
    const std::vector<std::string> cases = {"tinygltf", "lucerna", "lucerna-no-tangents", "lucerna-no-images"};
    const double load_before = lucerna::bench_env::load_average();
    nlohmann::json rows = nlohmann::json::array();
    for (const std::string& file : {model, grid}) {
        if (!std::filesystem::exists(file)) {
            std::printf("%s: missing, skipped\n", file.c_str());
            continue;
        }
        std::vector<std::vector<Run>> results(cases.size());
        for (int r = 0; r < runs; ++r)
            for (std::size_t c = 0; c < cases.size(); ++c) results[c].push_back(spawn(self, cases[c], file));
        for (std::size_t c = 0; c < cases.size(); ++c) {
            std::vector<double> ms;
            long rss = 0;
            bool ok = true;
            for (const Run& r : results[c]) {
                ok &= r.ok;
                ms.push_back(r.ms);
                rss = std::max(rss, r.max_rss_kb);
            }
            std::sort(ms.begin(), ms.end());
            const Run& any = results[c][0];
            std::printf("%-24s %-20s %10zu %10zu %10.1f %10.1f %12.1f%s\n",
                        std::filesystem::path(file).filename().string().c_str(), cases[c].c_str(), any.triangles,
                        any.vertices, ms[ms.size() / 2], ms[0], rss / 1024.0, ok ? "" : "  (FAILED)");
            rows.push_back({{"file", file == grid ? "grid" : std::filesystem::path(file).stem().string()},
                            {"case", cases[c]},
                            {"ok", ok},
                            {"triangles", any.triangles},
                            {"vertices", any.vertices},
                            {"median_ms", ms[ms.size() / 2]},
                            {"min_ms", ms[0]},
                            {"peak_rss_mb", rss / 1024.0},
                            {"times_ms", ms}});
        }
    }
    if (!json_path.empty()) {
        lucerna::bench_env::write_report(json_path, "gltf_load_bench", runs, load_before, rows);
    }
    return 0;
}
