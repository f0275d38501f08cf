// The CPU work that light culling does per frame before its dispatch (issue 21: "no per-frame CPU work proportional
// to the light count beyond the upload, or shown to cost < 1 ms at 65,536 lights"): the lights' bounding spheres into
// view space (LightCullPass::upload_shapes) and the coarse screen bins (bin_lights: the sort by view distance, the
// tile rectangles, the counts and the packed lists). The hall or the demo with the bench's seeded lights at the
// radius that gives 4 lights per covered pixel (docs/data/oracle_*.json), seen by the scene's camera at 1280x720.
//
//   light_bins_bench [--scene hall|demo] [--lights 1024,16384,65536] [--runs 31] [--size 1280x720]
//
// Prints, per light count, the median and the fastest of --runs runs of each part in milliseconds (the sort by view
// distance, bin_lights' first step, also alone), and the bins' list entries (one per light and coarse bin it
// overlaps).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "bench_environment.hpp"
#include "core/paths.hpp"
#include "render/light_bins.hpp"
#include "render/light_grid.hpp"
#include "scene/asset_cache.hpp"
#include "scene/demo_scene.hpp"
#include "scene/hall_setup.hpp"
#include "scene/scene.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// The radius `lucerna bench --lights-per-pixel 4` chose for each count at 1280x720 (docs/data/oracle_*.json).
float radius_for(const std::string& scene, int lights) {
    struct Row {
        int lights;
        float hall, demo;
    };
    static const Row rows[] = {{1024, 2.3095f, 0.7723f}, {16384, 0.8650f, 0.2981f}, {65536, 0.5383f, 0.1878f}};
    for (const Row& r : rows)
        if (r.lights == lights) return scene == "hall" ? r.hall : r.demo;
    // Other counts: keep the lights' total volume of the nearest row (radius ~ lights^(-1/3)).
    const Row& r = rows[2];
    return (scene == "hall" ? r.hall : r.demo) * std::cbrt(float(r.lights) / float(lights));
}

struct Timing {
    double median = 0, best = 0;
};

Timing summarize(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return {v[v.size() / 2], v.front()};
}

}  // namespace

int main(int argc, char** argv) {
    std::string scene_name = "hall";
    std::vector<int> counts{1024, 16384, 65536};
    int runs = 31, width = 1280, height = 720;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const bool has_value = i + 1 < argc;
        if (a == "--scene" && has_value) {
            scene_name = argv[++i];
        } else if (a == "--lights" && has_value) {
            counts.clear();
            std::stringstream list(argv[++i]);
            for (std::string item; std::getline(list, item, ',');) counts.push_back(std::atoi(item.c_str()));
        } else if (a == "--runs" && has_value) {
            runs = std::max(1, std::atoi(argv[++i]));
        } else if (a == "--size" && has_value) {
            if (std::sscanf(argv[++i], "%dx%d", &width, &height) != 2) return std::fprintf(stderr, "--size WxH\n"), 2;
        } else {
            std::fprintf(stderr,
                         "usage: light_bins_bench [--scene hall|demo] [--lights N,...] [--runs N] [--size WxH]\n");
            return 2;
        }
    }
    if ((scene_name != "hall" && scene_name != "demo") || counts.empty() ||
        std::any_of(counts.begin(), counts.end(), [](int n) { return n <= 0; }))
        return std::fprintf(stderr, "light_bins_bench: --scene hall|demo and positive --lights\n"), 2;

    lucerna::AssetCache assets;
    std::printf("light_bins_bench: %s, %dx%d, %d runs, %s, commit %s\n", scene_name.c_str(), width, height, runs,
                lucerna::bench_env::cpu_model().c_str(), lucerna::bench_env::source_commit().c_str());
    std::printf("%8s %8s | %-22s | %-22s | %-22s | %10s\n", "lights", "radius", "spheres to view: median/best ms",
                "bin_lights: median/best ms", "of which the sort", "bin entries");
    for (const int n : counts) {
        lucerna::Scene scene =
            scene_name == "hall" ? lucerna::make_hall(assets, lucerna::assets_dir()) : lucerna::make_demo_scene(assets);
        scene.lights.clear();
        lucerna::add_random_point_lights(scene, n, 1);  // the bench's seed
        const float radius = radius_for(scene_name, n);
        for (lucerna::Light& l : scene.lights) l.radius = radius;
        const glm::mat4 view = scene.camera.view();
        const glm::mat4 proj = scene.camera.projection(float(width) / float(height));
        const int tile = lucerna::light_grid::kDefaultTileSize;
        const int tiles_x = (width + tile - 1) / tile, tiles_y = (height + tile - 1) / tile;

        std::vector<glm::vec4> spheres;
        lucerna::LightBins bins;
        std::vector<double> transform_ms, bin_ms, sort_ms;
        for (int r = 0; r < runs; ++r) {
            Clock::time_point t0 = Clock::now();
            spheres.clear();
            spheres.reserve(scene.lights.size());
            for (const lucerna::Light& l : scene.lights)
                spheres.emplace_back(glm::vec3(view * glm::vec4(l.position, 1.0f)), l.radius);
            transform_ms.push_back(ms_since(t0));
            t0 = Clock::now();
            lucerna::bin_lights(spheres, proj, scene.camera.near_plane, tiles_x, tiles_y, tile, width, height, bins);
            bin_ms.push_back(ms_since(t0));
            t0 = Clock::now();
            const std::vector<std::uint32_t> order = lucerna::sort_by_view_distance(spheres);  // bin_lights' first step
            if (order.size() != spheres.size()) return 1;
            sort_ms.push_back(ms_since(t0));
        }
        const Timing t = summarize(transform_ms), b = summarize(bin_ms), o = summarize(sort_ms);
        const std::uint32_t entries = bins.end(bins.bins_x * bins.bins_y - 1);
        std::printf("%8d %8.4f | %10.3f / %-9.3f | %10.3f / %-9.3f | %10.3f / %-9.3f | %10u\n", n, radius, t.median,
                    t.best, b.median, b.best, o.median, o.best, entries);
    }
    return 0;
}
