// `lucerna bench`: forward, multi-pass forward and deferred shading timed side by side over a range of light counts.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "app/bench/bench_options.hpp"
#include "app/bench/bench_runner.hpp"
#include "app/bench/output_check.hpp"
#include "app/bench/plot_script.hpp"
#include "app/bench/report_files.hpp"
#include "app/bench/report_table.hpp"
#include "app/cli_checks.hpp"
#include "app/command.hpp"
#include "core/diagnostics.hpp"

namespace lucerna {

namespace {

// The command line as typed (from /proc/self/cmdline), with the program shown as `lucerna`.
std::string command_line() {
    std::ifstream in("/proc/self/cmdline", std::ios::binary);
    std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::string out;
    std::size_t start = 0;
    bool first = true;
    while (start < all.size()) {
        std::size_t end = all.find('\0', start);
        if (end == std::string::npos) end = all.size();
        std::string arg = all.substr(start, end - start);
        if (first) arg = "lucerna";
        if (arg.empty() || arg.find_first_of(" \t'\"$\\") != std::string::npos) {
            std::string quoted = "'";
            for (char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
            arg = quoted + "'";
        }
        out += (first ? "" : " ") + arg;
        first = false;
        start = end + 1;
    }
    return out.empty() ? "lucerna bench" : out;
}

// --json and --csv, each complete (written after every light count and at the end; atomically, so a run stopped
// at any moment leaves the files of the light counts that finished).
void write_files(const bench::BenchReport& report, const bench::BenchOptions& options) {
    if (!options.json.empty()) bench::write_text_file(options.json, bench::to_json(report));
    if (!options.csv.empty()) bench::write_text_file(options.csv, bench::to_csv(report));
}

void write_outputs(const bench::BenchReport& report, const bench::BenchOptions& options) {
    std::fputs(bench::format_report(report).c_str(), stdout);
    std::fflush(stdout);
    write_files(report, options);
    if (options.plot.empty()) return;
    // The plot script reads the JSON: the one just written, else a temporary copy.
    std::string json = options.json;
    if (json.empty()) {
        json =
            (std::filesystem::temp_directory_path() / ("lucerna_bench_" + std::to_string(getpid()) + ".json")).string();
        bench::write_text_file(json, bench::to_json(report));
    }
    try {
        bench::run_plot_script(json, options.plot);
    } catch (...) {
        if (options.json.empty()) std::filesystem::remove(json);
        throw;
    }
    if (options.json.empty()) std::filesystem::remove(json);
}

int run_bench(CLI::App& cmd, bench::BenchOptions options) {
    if (!options.replot.empty()) {
        bench::check_outputs_writable(options);
        write_outputs(bench::report_from_json(options.replot), options);
        return 0;
    }
    if (options.quick) {
        if (!cmd.count("--size")) options.size = bench::QuickDefaults::size;
        if (!cmd.count("--lights")) options.lights = bench::QuickDefaults::lights;
        if (!cmd.count("--frames")) options.frames = bench::QuickDefaults::frames;
        if (!cmd.count("--warmup")) options.warmup = bench::QuickDefaults::warmup;
    }
    const bench::BenchConfig config = as_usage_error([&] { return bench::make_config(options); });
    bench::check_outputs_writable(options);  // before the run, so a long run never loses its results at the end
    write_outputs(bench::run_benchmark(config, command_line(),
                                       [&](const bench::BenchReport& so_far) { write_files(so_far, options); }),
                  options);
    return 0;
}

}  // namespace

Command add_bench_command(CLI::App& app) {
    auto options = std::make_shared<bench::BenchOptions>();
    auto* cmd = app.add_subcommand("bench", "time forward, multi-pass forward and deferred shading side by side");
    cmd->add_option("scene", options->scene,
                    "an .obj, .gltf or .glb file, a scene .json, or a built-in scene: demo (default) or hall");
    cmd->add_option("--lights", options->lights,
                    "point light counts, comma-separated (they replace the scene's; 0: the floor, no point lights)")
        ->delimiter(',')
        ->capture_default_str();
    cmd->add_option("--modes", options->modes, "modes, comma-separated: " + bench::mode_names())
        ->delimiter(',')
        ->capture_default_str();
    cmd->add_option("--reference", options->reference,
                    "check every image against this mode's (one of " + bench::mode_names() +
                        "); each mode keeps its own tolerance, forward takes the reference's")
        ->capture_default_str();
    cmd->add_option("--size", options->size, "WIDTHxHEIGHT")
        ->capture_default_str()
        ->check(checked_by("--size", [](const std::string& v) {
            const auto [w, h] = parse_size(v);
            check_render_memory("--size", w, h);
        }));
    cmd->add_option("--frames", options->frames, "timed frames per mode and light count")->capture_default_str();
    cmd->add_option("--warmup", options->warmup, "untimed frames first, per mode and light count")
        ->capture_default_str();
    cmd->add_option("--max-seconds", options->max_seconds,
                    "per light count, stop timing after this many seconds once --min-frames are measured (0: off)");
    cmd->add_option("--min-frames", options->min_frames, "frames measured per mode at least, with --max-seconds")
        ->capture_default_str();
    cmd->add_option("--seed", options->seed, "seed for the light positions and colours")->capture_default_str();
    cmd->add_option("--camera", options->camera, "auto (frame the bounds) or EYE:TARGET as x,y,z:x,y,z")
        ->check(checked_by("--camera", [](const std::string& v) { parse_camera(v, Bounds{}); }));
    add_display_options(cmd, options->display, &options->shadows, &options->aa, &options->msaa);
    cmd->add_option("--light-radius", options->light_radius,
                    "every light's radius as a multiple of the scene's bounding-sphere radius")
        ->capture_default_str();
    cmd->add_option("--lights-per-pixel", options->lights_per_pixel,
                    "instead: choose the radius per light count for this average number of lights per covered pixel");
    cmd->add_option("--max-lights-multipass", options->max_lights_multipass,
                    "skip forward-multipass above this many lights (default 1024; 0: no limit)");
    cmd->add_option("--json", options->json, "write every result, samples included, as JSON");
    cmd->add_option("--csv", options->csv, "write one row per mode and light count as CSV");
    cmd->add_option(
        "--plot", options->plot,
        "draw frame time against light count (log-log) as .png/.svg/.pdf, with scripts/plot_bench.py (matplotlib)");
    cmd->add_option("--save-images", options->save_images, "write each mode's checked image to this folder");
    cmd->add_option("--replot", options->replot,
                    "read a previous run's --json and print its table, writing --plot/--csv/--json again, without "
                    "rendering");
    cmd->add_flag("--quick", options->quick,
                  "a small run for CI: 320x180, lights 0,1,16,64, 3 frames after 1 warm-up (explicit options win)");
    cmd->add_flag("--no-progress", options->no_progress, "no progress bar on stderr");
    add_obj_options(cmd, options->obj);
    return {cmd, [cmd, options] {
                Diagnostics::set_echo(true);
                return run_bench(*cmd, *options);
            }};
}

}  // namespace lucerna
