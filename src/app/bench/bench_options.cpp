#include "app/bench/bench_options.hpp"

#include <algorithm>
#include <filesystem>

#include "app/scene_setup.hpp"
#include "core/error.hpp"

namespace lucerna::bench {

BenchConfig make_config(const BenchOptions& options) {
    BenchConfig config;
    config.scene = options.scene;
    config.scene_label = options.scene.empty() ? "demo" : std::filesystem::path(options.scene).filename().string();
    config.camera = options.camera;
    config.display = options.display;
    if (!options.display.environment.empty()) {
        std::string list = options.display.environment;
        std::string map;
        for (std::size_t start = 0; start <= list.size();) {
            const std::size_t comma = std::min(list.find(',', start), list.size());
            const std::string name = list.substr(start, comma - start);
            if (name.empty()) throw Error("--environment '" + list + "': an empty name in the list");
            const std::string entry = name == "none" ? "" : name;
            if (!entry.empty() && !map.empty() && entry != map)
                throw Error("--environment '" + list + "': at most one environment besides none per run");
            if (!entry.empty()) map = entry;
            if (std::find(config.environments.begin(), config.environments.end(), entry) == config.environments.end())
                config.environments.push_back(entry);
            start = comma + 1;
        }
        config.display.environment.clear();
    }
    if (options.shadows.empty()) throw Error("--shadows: give on, off or on,off");
    config.shadows.clear();
    for (const bool on : {true, false})
        if (std::find(options.shadows.begin(), options.shadows.end(), on ? "on" : "off") != options.shadows.end())
            config.shadows.push_back(on);
    for (const std::string& value : options.shadows)
        if (value != "on" && value != "off") throw Error("--shadows: '" + value + "' is not on or off");
    if (options.aa.empty()) throw Error("--aa: give none, fxaa or none,fxaa");
    config.aa.clear();
    for (const auto& [name, value] : {std::pair{"none", AntiAliasing::None}, std::pair{"fxaa", AntiAliasing::Fxaa}})
        if (std::find(options.aa.begin(), options.aa.end(), name) != options.aa.end()) config.aa.push_back(value);
    for (const std::string& value : options.aa)
        if (value != "none" && value != "fxaa") throw Error("--aa: '" + value + "' is not none or fxaa");
    if (options.msaa.empty()) throw Error("--msaa: give sample counts, e.g. 1,4");
    for (int n : options.msaa)
        if (n != 1 && n != 2 && n != 4 && n != 8) throw Error("--msaa: " + std::to_string(n) + " is not 1, 2, 4 or 8");
    config.msaa = options.msaa;
    std::sort(config.msaa.begin(), config.msaa.end());
    config.msaa.erase(std::unique(config.msaa.begin(), config.msaa.end()), config.msaa.end());
    config.seed = options.seed;
    config.obj = options.obj;
    std::tie(config.width, config.height) = parse_size(options.size);

    if (options.frames < 1) throw Error("--frames must be at least 1");
    if (options.warmup < 0) throw Error("--warmup must not be negative");
    config.frames = options.frames;
    config.warmup = options.warmup;
    if (options.max_seconds < 0) throw Error("--max-seconds must not be negative");
    if (options.min_frames < 1) throw Error("--min-frames must be at least 1");
    config.max_seconds = options.max_seconds;
    config.min_frames = std::min(options.min_frames, options.frames);

    if (options.lights.empty()) throw Error("--lights: give at least one light count, e.g. 0,1,16,64");
    for (int n : options.lights)
        if (n < 0 || n > (1 << 16))
            throw Error("--lights: " + std::to_string(n) + " is out of range (0 to 65536; 0 is the no-light floor)");
    config.lights = options.lights;
    std::sort(config.lights.begin(), config.lights.end());
    config.lights.erase(std::unique(config.lights.begin(), config.lights.end()), config.lights.end());

    if (options.modes.empty()) throw Error("--modes: give at least one of " + mode_names());
    for (const std::string& name : options.modes) {
        const ModeSpec* spec = find_mode(name);
        if (!spec) throw Error("--modes: unknown mode '" + name + "' (expected " + mode_names() + ")");
        if (std::any_of(config.modes.begin(), config.modes.end(), [&](const ModeRun& m) { return m.spec == spec; }))
            continue;
        ModeRun run{spec, spec->default_max_lights};
        if (spec->name == "forward-multipass" && options.max_lights_multipass >= 0)
            run.max_lights = options.max_lights_multipass;
        config.modes.push_back(run);
    }
    // Registry order, so tables and plots list modes alike whatever order they were given in.
    std::sort(config.modes.begin(), config.modes.end(),
              [](const ModeRun& a, const ModeRun& b) { return a.spec < b.spec; });

    config.reference = find_mode(options.reference);
    if (!config.reference)
        throw Error("--reference: unknown mode '" + options.reference + "' (expected " + mode_names() + ")");
    // The reference renders at every light count, so a light limit would leave the counts above it unchecked.
    int reference_limit = config.reference->default_max_lights;
    for (const ModeRun& m : config.modes)
        if (m.spec == config.reference) reference_limit = m.max_lights;
    if (config.reference->name == "forward-multipass" && options.max_lights_multipass >= 0)
        reference_limit = options.max_lights_multipass;
    if (reference_limit > 0 && config.lights.back() > reference_limit)
        throw Error("--reference " + config.reference->name + ": it runs only up to " +
                    std::to_string(reference_limit) + " lights (--max-lights-multipass), below " +
                    std::to_string(config.lights.back()));

    if (!(options.light_radius > 0.0f) || options.light_radius > 100.0f)
        throw Error("--light-radius must be in (0, 100] (a multiple of the scene's bounding-sphere radius)");
    if (options.lights_per_pixel < 0) throw Error("--lights-per-pixel must not be negative");
    config.light_radius = options.light_radius;
    config.lights_per_pixel = options.lights_per_pixel;
    config.progress = !options.no_progress;
    config.json = options.json;
    config.csv = options.csv;
    config.plot = options.plot;
    config.save_images = options.save_images;
    return config;
}

}  // namespace lucerna::bench
