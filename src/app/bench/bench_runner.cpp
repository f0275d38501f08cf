#include "app/bench/bench_runner.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>

#include "app/bench/bench_coverage.hpp"
#include "app/bench/progress.hpp"
#include "app/cli_checks.hpp"
#include "app/scene_setup.hpp"
#include "core/paths.hpp"
#include "gl/finish.hpp"
#include "gl/headless_context.hpp"
#include "gl/limits.hpp"
#include "render/light_coverage.hpp"
#include "render/renderer.hpp"
#include "scene/scene_environment.hpp"

namespace lucerna::bench {

namespace {

using Clock = std::chrono::steady_clock;

// Exposure and tone map of the run (the options, else the scene's), the same for every mode.
RenderSettings g_display;

// What a row varies besides the mode: with an environment axis (--environment none,studio), whether the run's
// environment lights the frame ("" = none); with a shadows axis (--shadows on,off), whether the sun casts shadows.
struct Variant {
    std::string environment;
    bool shadows = true;
    AntiAliasing aa = AntiAliasing::None;
    int msaa = 1;
};

RenderSettings settings_for(const ModeSpec& mode, bool environment = true, bool shadows = true,
                            AntiAliasing aa = AntiAliasing::None, int msaa = 1) {
    RenderSettings settings;
    settings.environment_lighting = environment;
    settings.exposure = g_display.exposure;
    settings.tonemap = g_display.tonemap;
    settings.anisotropy = g_display.anisotropy;
    settings.background = g_display.background;
    settings.background_blur = g_display.background_blur;
    settings.clear_color = g_display.clear_color;
    settings.energy_compensation = g_display.energy_compensation;
    settings.aa = aa;
    settings.msaa = msaa;
    settings.shadows = g_display.shadows;
    settings.shadows.enabled = shadows;
    settings.shadows.cache = false;  // the cost of drawing them every frame, as for a moving camera
    apply_mode(mode, settings);
    return settings;
}

// Whether a mode runs at this light count and variant: under its light limit, and the oracle single-sampled only
// (its lists are per pixel).
bool runs(const ModeRun& m, int lights, const Variant& variant) {
    return m.runs_at(lights) && !(m.spec->culling == LightCulling::Oracle && variant.msaa > 1);
}

// One frame as the benchmark times it: render() and gl::finish(), then that frame's GPU pass times (the queries are
// done once the finish returns, so resolving them now does not stall anything that is timed).
struct Frame {
    double wall_ms = 0;
    std::vector<std::pair<std::string, double>> passes;
};

Frame timed_frame(Renderer& renderer, const Scene& scene, const Camera& camera, const RenderSettings& settings) {
    const auto start = Clock::now();
    renderer.render(scene, camera, settings);
    gl::finish();
    Frame frame;
    frame.wall_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    // Only the passes this frame's plan ran get a time: a pass that did not run is "-" in the table and absent from
    // the JSON and CSV, never a number from another frame or pass.
    // (Plain variables, not structured bindings: clang 14, the sanitizer build's compiler, cannot capture those.)
    for (auto& timed : renderer.timer().resolve_now()) {
        const std::string& name = timed.first;
        const auto& steps = renderer.last_plan().steps;
        if (std::any_of(steps.begin(), steps.end(), [&](const PlannedPass& step) { return name == step.name(); }))
            frame.passes.emplace_back(std::move(timed.first), timed.second);
    }
    return frame;
}

// After the frame has finished (reading the culling counters then waits for nothing).
void note_light_lists(LightListResult& l, const FrameStats& s) {
    if (!s.light_culled) return;
    l.culled = true;
    l.max_list = std::max(l.max_list, s.light_list_max);
    l.entries = s.light_list_entries;
    l.capacity = s.light_list_capacity;
    l.overflowed_cells = std::max(l.overflowed_cells, s.light_list_overflowed_cells);
    l.overflowed_frames += s.light_list_overflowed_cells > 0;
    l.grown += s.light_list_grown;
}

void record(ModeResult& result, const Frame& frame) {
    result.frame_samples_ms.push_back(frame.wall_ms);
    for (const auto& timed : frame.passes) {
        const std::string& name = timed.first;
        auto it = std::find_if(result.passes.begin(), result.passes.end(),
                               [&](const PassTimes& p) { return p.name == name; });
        if (it == result.passes.end()) it = result.passes.insert(result.passes.end(), PassTimes{name, {}, {}});
        it->samples_ms.push_back(timed.second);
    }
}

void summarize(ModeResult& result) {
    result.frame_ms = bench::summarize(result.frame_samples_ms);
    std::vector<double> totals(result.frame_samples_ms.size(), 0.0);
    for (PassTimes& pass : result.passes) {
        pass.ms = bench::summarize(pass.samples_ms);
        for (std::size_t i = 0; i < pass.samples_ms.size() && i < totals.size(); ++i) totals[i] += pass.samples_ms[i];
    }
    result.gpu_ms = bench::summarize(totals);
}

std::string image_name(const std::string& dir, const BenchConfig& config, const ModeSpec& mode, int lights,
                       const Variant& variant) {
    const std::string env =
        variant.environment.empty() ? "" : "_" + std::filesystem::path(variant.environment).stem().string();
    const std::string shadows = config.shadows.size() < 2 ? "" : variant.shadows ? "_shadows" : "_noshadows";
    const std::string aa = config.aa.size() < 2 ? "" : variant.aa == AntiAliasing::Fxaa ? "_fxaa" : "_noaa";
    const std::string msaa = config.msaa.size() < 2 ? "" : "_msaa" + std::to_string(variant.msaa);
    return (std::filesystem::path(dir) /
            (config.scene_label + "_" + std::to_string(lights) + "_" + mode.name + env + shadows + aa + msaa + ".png"))
        .string();
}

}  // namespace

BenchReport run_benchmark(const BenchConfig& config, const std::string& command_line,
                          const std::function<void(const BenchReport&)>& on_light_count) {
    const auto run_start = Clock::now();
    BenchReport report;
    report.config = config;
    report.command_line = command_line;

    gl::HeadlessContext context;
    report.environment = capture_environment(context.platform());
    for (int n : config.msaa) check_msaa_against_driver("--msaa", n, gl::msaa_sample_counts());

    AssetCache assets;
    SceneOptions scene_options;
    scene_options.scene = config.scene;
    scene_options.seed = config.seed;
    scene_options.obj = config.obj;
    Scene scene = load_scene_or_demo(scene_options, assets);
    // The environment axis: each mode runs once per listed environment ("" = none, the flat ambient), interleaved.
    DisplayOptions display = config.display;
    std::vector<std::string> environments = config.environments;
    for (const std::string& e : environments)
        if (!e.empty()) display.environment = e;
    if (environments.size() == 1 && environments[0].empty()) display.environment = "none";
    apply_environment(display, scene);
    if (environments.empty()) environments = {scene.environment.on() ? scene.environment.name : ""};
    for (std::string& e : environments)  // rows are labelled by a built-in's name or the file's stem
        if (!is_builtin_environment(e)) e = std::filesystem::path(e).stem().string();
    // The axes: environment major, then shadows (on first), then anti-aliasing (none first), then MSAA (ascending).
    std::vector<Variant> variants;
    for (const std::string& e : environments)
        for (bool shadows : config.shadows)
            for (AntiAliasing aa : config.aa)
                for (int msaa : config.msaa) variants.push_back({e, shadows, aa, msaa});
    // The benchmark's lights replace the scene's point lights, so "N lights" is exactly N; directional lights stay.
    std::erase_if(scene.lights, [](const Light& l) { return l.local(); });
    const std::vector<Light> base_lights = scene.lights;
    const Camera camera = choose_camera(scene, config.camera, float(config.width) / float(config.height));
    apply_display(display, scene, g_display);
    const Bounds bounds = scene.bounds();

    report.scene.label = config.scene_label;
    report.scene.path = config.scene;
    report.scene.objects = scene.objects.size();
    report.scene.bounds_radius = bounds.radius();

    Renderer renderer(shader_dir());
    renderer.resize(config.width, config.height);
    if (!config.save_images.empty()) std::filesystem::create_directories(config.save_images);

    // Depth does not depend on the lights: rebuild the visible surface once.
    const ModeSpec& reference = *config.reference;
    renderer.render(scene, camera, settings_for(reference, true, config.shadows.front(), config.aa.front()));
    gl::finish();
    report.scene.triangles = renderer.stats().triangles;
    const float aspect = float(config.width) / float(config.height);
    const glm::mat4 inv_view_proj = glm::inverse(camera.projection(aspect) * camera.view());
    // Kept: the light lists' tested-per-pixel figure looks each covered pixel's cell up from it.
    const DepthImage depth{config.width, config.height, renderer.target().read_depth()};
    const std::vector<glm::vec3> positions = surface_from_depth(depth, inv_view_proj).covered_positions();
    if (!positions.empty())
        report.scene.depth_complexity = double(renderer.count_fragments(scene, camera)) / double(positions.size());

    RunPlan plan{.counts = {},
                 .rounds = config.warmup + config.frames,
                 .min_rounds = config.warmup + config.min_frames,
                 .max_seconds = config.max_seconds};
    for (int n : config.lights) {
        plan.counts.push_back({n, {}});
        for (std::size_t v = 0; v < variants.size(); ++v)
            for (std::size_t i = 0; i < config.modes.size(); ++i)
                if (runs(config.modes[i], n, variants[v])) plan.counts.back().modes.push_back(i);
    }
    Progress progress(plan, config.progress);
    const auto mode_index = [&](const ModeSpec* spec) {
        std::size_t i = 0;
        while (i < config.modes.size() && config.modes[i].spec != spec) ++i;
        return i;
    };

    for (int n : config.lights) {
        const auto count_start = Clock::now();
        // Seeded lights; every light gets the same radius, from the scene's size or for the asked average. With
        // n = 0 this is the floor: geometry, materials, ambient and directional lights only.
        scene.lights = base_lights;
        add_random_point_lights(scene, n, config.seed);
        std::vector<glm::vec3> light_positions;
        for (std::size_t i = base_lights.size(); i < scene.lights.size(); ++i)
            light_positions.push_back(scene.lights[i].position);
        float radius = config.light_radius * bounds.radius();
        if (n == 0)
            radius = 0;
        else if (config.lights_per_pixel > 0)
            radius = radius_for_average(positions, light_positions, config.lights_per_pixel, 2.0f * bounds.radius());
        for (std::size_t i = base_lights.size(); i < scene.lights.size(); ++i) scene.lights[i].radius = radius;

        std::vector<LightSphere> spheres;
        for (const glm::vec3& p : light_positions) spheres.push_back({p, radius});
        const CoverageStats coverage = count_lights(positions, spheres);
        LightSet set;
        set.lights = n;
        set.radius = radius;
        set.lights_per_pixel = coverage.average;
        set.max_lights_per_pixel = coverage.max;
        set.covered_fraction = double(positions.size()) / (double(config.width) * double(config.height));
        report.light_sets.push_back(set);

        // Validation: one untimed frame per mode (it also compiles the mode's shaders), compared with the
        // reference mode's (single-pass forward unless --reference says otherwise).
        std::vector<ModeResult> results;
        for (const Variant& variant : variants) {
            const bool lit = !variant.environment.empty();
            renderer.render(scene, camera, settings_for(reference, lit, variant.shadows, variant.aa, variant.msaa));
            const Image reference_image = renderer.read_color();
            const FrameStats reference_stats = renderer.stats();
            const double reference_tested = renderer.lights_tested_per_pixel(depth);
            const FrameMemory reference_memory = renderer.memory();
            if (!config.save_images.empty())
                write_png(image_name(config.save_images, config, reference, n, variant), reference_image);
            for (const ModeRun& m : config.modes) {
                ModeResult result;
                result.mode = m.spec;
                result.lights = n;
                result.environment = variant.environment;
                result.shadows = variant.shadows;
                result.shadows_axis = config.shadows.size() > 1;
                result.aa = variant.aa;
                result.aa_axis = config.aa.size() > 1;
                result.msaa = variant.msaa;
                result.msaa_axis = config.msaa.size() > 1;
                if (!runs(m, n, variant)) {
                    result.skipped = true;
                    results.push_back(std::move(result));
                    continue;
                }
                const std::string what = std::to_string(n) + " lights, " + result.label();
                Image image = reference_image;
                FrameStats stats = reference_stats;
                FrameMemory memory = reference_memory;
                double tested = reference_tested;
                if (m.spec != &reference) {
                    renderer.render(scene, camera,
                                    settings_for(*m.spec, lit, variant.shadows, variant.aa, variant.msaa));
                    image = renderer.read_color();
                    stats = renderer.stats();
                    memory = renderer.memory();
                    tested = renderer.lights_tested_per_pixel(depth);
                }
                result.memory = memory;
                result.msaa_edge_pixels = stats.msaa_edge_pixels;
                note_light_lists(result.light_lists, stats);
                result.light_lists.tested_per_pixel = tested;
                result.shadow_cascades = stats.shadow_cascades;
                result.shadow_map_bytes = stats.shadow_map_bytes;
                result.shadowed_local_lights = stats.shadowed_local_lights;
                result.shadow_faces = stats.shadow_faces;
                ImageTolerance tolerance = check_tolerance(*m.spec, reference);
                if (variant.aa == AntiAliasing::Fxaa) tolerance.fraction = std::max(tolerance.fraction, kFxaaFraction);
                if (variant.msaa > 1) tolerance.fraction = std::max(tolerance.fraction, kMsaaFraction);
                result.image = check_image(image, reference_image, tolerance);
                result.image.reference = m.spec == &reference;
                if (!config.save_images.empty() && m.spec != &reference)
                    write_png(image_name(config.save_images, config, *m.spec, n, variant), image);
                progress.checked(n, mode_index(m.spec), what + " (check)");
                results.push_back(std::move(result));
            }
        }

        // Timing, interleaved: warm-up rounds first, then the measured ones; with --max-seconds whole rounds stop
        // once this light count has run that long and every mode has --min-frames samples.
        const long modes_here =
            long(std::count_if(results.begin(), results.end(), [](const ModeResult& r) { return !r.skipped; }));
        for (int round = 0; round < config.warmup + config.frames; ++round) {
            const int measured = round - config.warmup;
            if (config.max_seconds > 0 && measured >= config.min_frames &&
                std::chrono::duration<double>(Clock::now() - count_start).count() > config.max_seconds) {
                progress.skip(n, long(config.warmup + config.frames - round) * modes_here);
                break;
            }
            for (ModeResult& result : results) {
                if (result.skipped) continue;
                const Frame frame = timed_frame(
                    renderer, scene, camera,
                    settings_for(*result.mode, !result.environment.empty(), result.shadows, result.aa, result.msaa));
                if (round >= config.warmup) record(result, frame);
                note_light_lists(result.light_lists, renderer.stats());
                progress.framed(
                    n, mode_index(result.mode),
                    std::to_string(n) + " lights, " + result.label() + (round < config.warmup ? " (warm-up)" : ""));
            }
        }

        // Speed-ups are against single-pass forward (under the same environment and shadows) whichever mode the
        // images are checked against.
        for (ModeResult& result : results) summarize(result);
        for (ModeResult& result : results) {
            const ModeResult* forward = nullptr;
            for (const ModeResult& f : results)
                if (f.mode == &forward_mode() && !f.skipped && f.same_variant(result)) forward = &f;
            if (result.skipped || !forward || result.frame_ms.median <= 0) continue;
            result.speedup_unchecked = forward->frame_ms.median / result.frame_ms.median;
            if (result.image.matches) result.speedup = result.speedup_unchecked;
        }
        for (ModeResult& result : results) report.results.push_back(std::move(result));
        report.seconds = std::chrono::duration<double>(Clock::now() - run_start).count();
        report.complete = n == config.lights.back();
        if (on_light_count) on_light_count(report);
    }
    progress.finish();
    report.seconds = std::chrono::duration<double>(Clock::now() - run_start).count();
    report.complete = true;
    return report;
}

}  // namespace lucerna::bench
