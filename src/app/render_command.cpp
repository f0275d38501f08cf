#include "app/render_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "app/cli_checks.hpp"
#include "app/command.hpp"
#include "core/diagnostics.hpp"
#include "core/error.hpp"
#include "core/image.hpp"
#include "core/paths.hpp"
#include "gl/debug.hpp"
#include "gl/finish.hpp"
#include "gl/headless_context.hpp"
#include "render/renderer.hpp"

namespace lucerna {

namespace {

// --depth-prepass only changes forward meshes: say so when there are none.
void warn_ignored_depth_prepass(const RenderCommandOptions& options, const RenderSettings& settings,
                                const Scene& scene) {
    if (!options.depth_prepass) return;
    const bool any_forward = settings.mode == ModeOverride::AllForward ||
                             (settings.mode == ModeOverride::Scene &&
                              std::any_of(scene.objects.begin(), scene.objects.end(), [](const SceneObject& o) {
                                  return o.mesh.render_mode == RenderMode::Forward;
                              }));
    if (!any_forward)
        std::fprintf(stderr,
                     "lucerna: warning: --depth-prepass has no effect with --mode %s (it applies to forward meshes; "
                     "deferred ones have their G-buffer pass)\n",
                     options.mode.c_str());
}

// Long renders (large sizes on a CPU rasterizer take minutes) say what stage they are in.
struct Progress {
    bool on = false;
    std::string size;
    void stage(const char* what) const {
        if (on) std::fprintf(stderr, "lucerna: %s (%s)\n", what, size.c_str());
    }
};

// `--timings`: the wall time (steady_clock) of each phase up to the written file, printed on stderr. GL work is
// finished (glFinish) at the end of each GL phase so that its time is not counted in the next one.
class PhaseTimer {
public:
    explicit PhaseTimer(bool on) : on_(on), start_(Clock::now()), last_(start_) {}
    // Ends the phase that started at the previous call (or at construction).
    void end(std::string name, std::string note = {}, bool gl_work = false) {
        if (!on_) return;
        if (gl_work) gl::finish();
        const auto now = Clock::now();
        phases_.push_back({std::move(name), std::chrono::duration<double>(now - last_).count(), std::move(note)});
        last_ = now;
    }
    // Splits the last phase: `seconds` of it become a phase of their own, put after it.
    void split_last(std::string name, double seconds, std::string note) {
        if (!on_ || phases_.empty()) return;
        seconds = std::min(seconds, phases_.back().seconds);
        phases_.back().seconds -= seconds;
        phases_.push_back({std::move(name), seconds, std::move(note)});
    }
    void print() const {
        if (!on_) return;
        std::fprintf(stderr, "lucerna: timings (first picture, wall clock):\n");
        for (const Phase& p : phases_)
            std::fprintf(stderr, "  %-16s %8.3f s%s%s\n", p.name.c_str(), p.seconds, p.note.empty() ? "" : "  ",
                         p.note.c_str());
        std::fprintf(stderr, "  %-16s %8.3f s\n", "total", std::chrono::duration<double>(last_ - start_).count());
    }

private:
    using Clock = std::chrono::steady_clock;
    struct Phase {
        std::string name;
        double seconds;
        std::string note;
    };
    bool on_;
    Clock::time_point start_, last_;
    std::vector<Phase> phases_;
};

}  // namespace

int run_render(const RenderCommandOptions& options) {
    // The command line first, all of it, before anything slow: bad values are usage errors.
    RenderSettings settings;
    const auto [width, height] = as_usage_error([&] {
        const auto size = parse_size(options.size);
        check_render_memory("--size", size.first, size.second, options.display.msaa);
        settings.toggles.normal_maps = !options.no_normal_maps;
        settings.toggles.specular_maps = !options.no_specular_maps;
        if (!options.tangents.empty()) {
            settings.toggles.override_tangents = true;
            settings.toggles.tangents = parse_tangents(options.tangents);
        }
        apply_mode(render_mode(options.mode), settings);  // an unknown mode fails before anything loads
        if (settings.culling == LightCulling::Oracle && options.display.msaa > 1)
            throw Error(
                "--mode oracle: its light lists are per pixel, so it renders single-sampled only (--msaa 1, "
                "not " +
                std::to_string(options.display.msaa) + ")");
        settings.depth_prepass = options.depth_prepass;
        settings.view = parse_view(options.view);
        return size;
    });
    const ImageFileType file_type = image_file_type("-o", options.output);
    check_file_writable("-o", options.output);  // before the render, which can take long
    const std::uint64_t memory = render_memory_estimate(width, height, options.display.msaa);
    const Progress progress{
        .on = !options.quiet && memory > kProgressRenderBytes,
        .size = std::to_string(width) + "x" + std::to_string(height) + ", about " + format_bytes(memory)};

    const auto start = std::chrono::steady_clock::now();
    PhaseTimer timer(options.timings);
#ifdef NDEBUG
    const bool debug = options.debug_gl;
#else
    const bool debug = true;  // debug builds always report GL errors
#endif
    gl::HeadlessContext context({.debug = debug, .echo_debug = debug});
    check_render_size_against_driver("--size", width, height, gl::target_limits());
    timer.end("GL context");
    progress.stage("loading the scene");
    AssetCache assets;
    if (options.tangents == "mikktspace") assets.obj_options.tangent_method = VertexTangents::MikkTSpace;
    Scene scene = load_scene_or_demo(options.scene, assets);
    apply_mode(mode_for(options.mode, scene), settings);
    if (const std::string why = view_unavailable(settings); !why.empty())
        throw UsageError("--view " + options.view + " with --mode " + mode_for(options.mode, scene).name + ": " + why);
    warn_ignored_depth_prepass(options, settings, scene);
    const Camera camera = choose_camera(scene, options.scene.camera, float(width) / float(height));
    timer.end("load geometry", "(scene, OBJ/MTL or glTF, materials)");
    const ImageLibrary::Stats& decoded = assets.images.stats();
    timer.split_last("decode images", decoded.seconds,
                     "(" + std::to_string(decoded.files) + " files, " + std::to_string(decoded.max_threads) +
                         (decoded.max_threads == 1 ? " thread)" : " threads)"));
    apply_environment(options.display, scene);
    if (!options.display.environment.empty())
        timer.end("load environment", "(--environment: a built-in made, or the .hdr decoded)");
    apply_display(options.display, scene, settings);  // after the environment: a background may show it
    as_usage_error([&] { check_msaa_against_driver("--msaa", settings.msaa, gl::msaa_sample_counts()); });

    progress.stage("rendering");
    Renderer renderer(shader_dir());
    renderer.resize(width, height);
    if (options.print_plan) {
        std::printf("mode %s\n%s", mode_for(options.mode, scene).name.c_str(),
                    describe_plan(renderer.plan(scene, camera, settings)).c_str());
        return 0;
    }
    timer.end("shaders, targets", {}, true);
    renderer.upload(scene, settings);
    timer.end("GPU upload", "(geometry, textures and their mipmaps)", true);
    renderer.render(scene, camera, settings);
    timer.end("first frame", "(render, incl. shader variants built on first use)", true);
    if (scene.environment.on())
        timer.split_last("environment maps", renderer.environment().last_build_ms() / 1000.0,
                         "(GPU pre-computation: cube, GGX pre-filter, irradiance, DFG; once per map)");
    Image image = renderer.read_color();
    if (settings.background == Background::Transparent) unpremultiply_srgb(image);
    timer.end("read back");
    progress.stage(("writing " + options.output).c_str());
    if (file_type == ImageFileType::Jpeg)
        write_jpg(options.output, image);
    else
        write_png(options.output, image);
    timer.end("write file");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!options.quiet) {
        const auto& stats = renderer.stats();
        std::printf("%s: %dx%d, %zu objects, %zu point lights, %d draws, %zu triangles, %.2f s (%s)\n",
                    options.output.c_str(), width, height, scene.objects.size(),
                    std::size_t(renderer.last_plan().facts.point_lights), stats.draw_calls, stats.triangles, seconds,
                    context.description().c_str());
        if (settings.culling != LightCulling::None)
            std::printf(
                "light lists: %zu entries of %zu, longest %zu, %zu cells overflowed (all lights), grown %d times\n",
                stats.light_list_entries, stats.light_list_capacity, stats.light_list_max,
                stats.light_list_overflowed_cells, stats.light_list_grown);
        if (stats.msaa_edges_counted)
            std::printf("msaa: %d samples, %zu deferred pixels shaded per sample (%.2f%% of the picture)\n",
                        settings.msaa, stats.msaa_edge_pixels,
                        100.0 * double(stats.msaa_edge_pixels) / double(std::max(width * height, 1)));
    }
    timer.print();
    if (debug && gl::debug_error_count() > 0) {
        std::fprintf(stderr, "lucerna: error: %d GL errors (last: %s)\n", gl::debug_error_count(),
                     gl::last_debug_error().c_str());
        return 1;
    }
    return 0;
}

void add_scene_options(CLI::App* command, SceneOptions& scene) {
    command->add_option("scene", scene.scene,
                        "an .obj, .gltf or .glb file, a scene .json, or a built-in scene: demo (default) or hall");
    command->add_option("--lights", scene.lights, "add N point lights placed from the seed inside the scene bounds")
        ->check(CLI::Range(0, 1 << 20));
    command->add_option("--seed", scene.seed, "seed for --lights");
    command->add_option("--camera", scene.camera, "auto (frame the bounds) or EYE:TARGET as x,y,z:x,y,z")
        ->check(checked_by("--camera", [](const std::string& v) { parse_camera(v, Bounds{}); }));
    command->add_option("--animation", scene.animation,
                        "animated glTF files: the clip to pose, by index or name (default the first; none: the rest "
                        "pose); `lucerna info` lists them");
    command
        ->add_option("--time", scene.time, "animated glTF files: the time in seconds to pose the clip at (default 0)")
        ->check(CLI::Range(0.0f, 1e7f));
    add_obj_options(command, scene.obj);
}

void add_obj_options(CLI::App* command, ObjLoadOptions& obj) {
    command->add_flag("--strict", obj.strict, "refuse OBJ/MTL files with any warning (the warning is the error)");
    command
        ->add_option_function<std::string>(
            "--mtl-colors", [&obj](const std::string& v) { obj.mtl_colors = parse_mtl_colors(v); },
            "read MTL Ka/Kd/Ks as linear (default, as Blender) or srgb (as three.js)")
        ->check(CLI::IsMember({"linear", "srgb"}));
}

Command add_render_command(CLI::App& app) {
    auto options = std::make_shared<RenderCommandOptions>();
    auto* cmd = app.add_subcommand("render", "render one frame headless to a PNG or JPEG");
    add_scene_options(cmd, options->scene);
    add_display_options(cmd, options->display);
    cmd->add_option("-o,--output", options->output, "output image: .png, or .jpg/.jpeg (JPEG, quality 95)")
        ->capture_default_str()
        ->check(checked_by("-o", [](const std::string& v) { image_file_type("-o", v); }));
    cmd->add_option("--size", options->size,
                    "WIDTHxHEIGHT, within the driver's limits and about " + format_bytes(kMaxRenderBytes) + " (" +
                        std::to_string(kRenderBytesPerPixel) + " B per pixel)")
        ->capture_default_str()
        ->check(checked_by("--size", [](const std::string& v) {
            const auto [w, h] = parse_size(v);
            check_render_memory("--size", w, h);
        }));
    cmd->add_flag("--no-normal-maps", options->no_normal_maps, "ignore normal maps");
    cmd->add_flag("--no-specular-maps", options->no_specular_maps, "ignore specular maps");
    cmd->add_option("--tangents", options->tangents,
                    "derivative (frame from screen-space derivatives), vertex (per-vertex tangents: the file's, else "
                    "Lengyel's for OBJ and MikkTSpace for glTF) or mikktspace (vertex tangents, OBJ ones generated by "
                    "MikkTSpace); default per material")
        ->check(checked_by("--tangents", [](const std::string& v) { parse_tangents(v); }));
    cmd->add_option("--mode", options->mode, mode_help())
        ->capture_default_str()
        ->check(checked_by("--mode", [](const std::string& v) { render_mode(v); }));
    cmd->add_option("--view", options->view, kViewNames)
        ->capture_default_str()
        ->check(checked_by("--view", [](const std::string& v) { parse_view(v); }));
    cmd->add_flag("--depth-prepass", options->depth_prepass,
                  "forward meshes: depth pre-pass, then shade each pixel once (tiled modes always have one; no "
                  "effect on deferred meshes, with a warning)");
    cmd->add_flag("--print-plan", options->print_plan,
                  "print the frame plan (passes, shader variants, resources) for the scene and mode; render nothing");
    cmd->add_flag("--timings", options->timings,
                  "print on stderr how long each phase of the picture took (GL context, load geometry, decode "
                  "images, shaders, GPU upload, first frame, read back, write file)");
    cmd->add_flag("--debug-gl", options->debug_gl, "GL debug context; fail on any GL error");
    cmd->add_flag("-q,--quiet", options->quiet, "print nothing on success");
    return {cmd, [options] {
                Diagnostics::set_echo(true);
                return run_render(*options);
            }};
}

}  // namespace lucerna
