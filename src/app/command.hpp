#pragma once
// A subcommand of the `lucerna` executable: each command file registers its own options and returns how to run it.
#include <CLI/CLI.hpp>
#include <functional>

namespace lucerna {

struct Command {
    CLI::App* cli = nullptr;
    std::function<int()> run;
};

Command add_render_command(CLI::App& app);
Command add_info_command(CLI::App& app);
Command add_bench_command(CLI::App& app);  // src/app/bench/
Command add_view_command(CLI::App& app);   // src/app/viewer/ (only when built with the viewer)

// --lights, --seed, --camera and the positional scene, shared by render, bench and view.
struct SceneOptions;
struct ObjLoadOptions;
void add_scene_options(CLI::App* command, SceneOptions& scene);
// --strict and --mtl-colors (part of add_scene_options; `info` and `bench` add them on their own).
void add_obj_options(CLI::App* command, ObjLoadOptions& obj);

}  // namespace lucerna
