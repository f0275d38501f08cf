#pragma once
#include <string>

#include "app/scene_setup.hpp"

namespace lucerna {

struct RenderCommandOptions {
    SceneOptions scene;
    DisplayOptions display;
    std::string output = "lucerna.png";
    std::string size = "1280x720";
    bool no_normal_maps = false;
    bool no_specular_maps = false;
    std::string tangents;  // "" = per material
    std::string mode = "scene";
    std::string view = "final";
    bool debug_gl = false;
    bool depth_prepass = false;
    bool quiet = false;
    bool print_plan = false;
    bool timings = false;  // print the time of each phase of the first picture on stderr
};

// `lucerna render`: renders one frame headless (EGL) and writes a PNG. Returns the exit code.
int run_render(const RenderCommandOptions& options);

}  // namespace lucerna
