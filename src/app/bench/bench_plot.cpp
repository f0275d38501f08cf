#include "app/bench/bench_plot.hpp"

#include <algorithm>
#include <cstdio>

#include "app/bench/plot.hpp"

namespace lucerna::bench {

namespace {

// The driver's name without the version noise: "llvmpipe (LLVM 15.0.6, 256 bits)" stays, a long GPU string is cut.
std::string short_renderer(const std::string& renderer) {
    return renderer.size() <= 48 ? renderer : renderer.substr(0, 45) + "...";
}

}  // namespace

Image plot_frame_times(const BenchReport& report) {
    const BenchConfig& c = report.config;
    PlotSpec spec;
    char line[256];
    std::snprintf(line, sizeof line, "Frame time vs point lights: %s, %dx%d", report.scene.label.c_str(), c.width,
                  c.height);
    spec.title = line;
    const Environment& e = report.environment;
    const std::string threads = e.lp_num_threads.empty() ? std::to_string(e.cpu_threads) + " CPU threads"
                                                         : "LP_NUM_THREADS=" + e.lp_num_threads;
    int fewest = 1 << 30, most = 0;
    for (const ModeResult& r : report.results)
        if (!r.skipped) {
            fewest = std::min(fewest, r.frame_ms.count);
            most = std::max(most, r.frame_ms.count);
        }
    const std::string frames =
        fewest >= most ? std::to_string(most) : std::to_string(fewest) + "-" + std::to_string(most);
    char lights[96];
    if (c.lights_per_pixel > 0)
        std::snprintf(lights, sizeof lights, "radius for %.3g lights/pixel", c.lights_per_pixel);
    else
        std::snprintf(lights, sizeof lights, "radius %.3g x scene radius", double(c.light_radius));
    std::snprintf(line, sizeof line, "%s, %s, commit %s\nmedian of %s frame%s (whiskers: min-max); %s",
                  short_renderer(e.gl_renderer).c_str(), threads.c_str(), e.commit.c_str(), frames.c_str(),
                  most == 1 ? "" : "s", lights);
    spec.subtitle = line;
    spec.x_label = "point lights";
    spec.y_label = "frame time (ms)";
    spec.hollow_note = "hollow: differs from forward";
    static const Marker markers[] = {Marker::Circle, Marker::Square, Marker::Diamond, Marker::TriangleUp,
                                     Marker::TriangleDown};
    for (const ModeRun& m : c.modes) {
        PlotSeries series;
        series.label = m.spec->name;  // as in the table
        series.colour = Colour::hex(m.spec->colour);
        series.marker = markers[(m.spec - &all_modes().front()) % 5];
        for (const ModeResult& r : report.results) {
            if (r.mode != m.spec || r.skipped) continue;
            series.points.push_back(
                {double(r.lights), r.frame_ms.median, r.frame_ms.min, r.frame_ms.max, !r.image.matches});
        }
        spec.series.push_back(std::move(series));
    }
    return render_log_log_plot(spec);
}

}  // namespace lucerna::bench
