#pragma once
// What `lucerna bench` was asked to do (BenchOptions, straight from the command line) and the validated plan it
// runs (BenchConfig: sizes parsed, modes resolved against the registry, per-mode light limits applied).
#include <string>
#include <vector>

#include "app/bench/bench_modes.hpp"
#include "app/scene_setup.hpp"
#include "assets/obj_loader.hpp"

namespace lucerna::bench {

struct BenchOptions {
    std::string scene;       // .obj / .json; empty = the built-in demo scene
    std::string camera;      // as `lucerna render --camera`
    DisplayOptions display;  // --exposure / --tonemap (else the scene's)
    unsigned seed = 1;
    std::vector<int> lights{0, 1, 16, 64, 256, 1024, 4096};  // 0: the floor (no point lights)
    std::vector<std::string> modes{"forward", "forward-multipass", "deferred"};
    std::vector<std::string> shadows{"on"};  // --shadows on,off: an axis like --environment none,studio
    std::vector<std::string> aa{"none"};     // --aa none,fxaa: an axis too
    std::vector<int> msaa{1};                // --msaa 1,4: an axis too
    std::string reference = "forward";       // the mode every image is checked against
    std::string size = "1280x720";
    int frames = 60;
    int warmup = 10;
    double max_seconds = 0;  // > 0: per light count, stop timing after this long (once min_frames are in)
    int min_frames = 3;
    float light_radius = 0.5f;      // x the scene's bounding-sphere radius (add_random_point_lights' default)
    double lights_per_pixel = 0;    // > 0: choose the radius per light count for this average instead
    int max_lights_multipass = -1;  // -1: the mode's default; 0: no limit
    bool quick = false;
    bool no_progress = false;
    std::string json, csv, plot, save_images;  // checked writable before the run starts
    std::string replot;                        // a previous run's JSON: print and write its results instead of running
    ObjLoadOptions obj;                        // --strict, --mtl-colors
};

// --quick: a configuration that runs in seconds (CI, smoke tests). Applied to every value not given explicitly.
struct QuickDefaults {
    static constexpr const char* size = "320x180";
    static inline const std::vector<int> lights{0, 1, 16, 64};
    static constexpr int frames = 3;
    static constexpr int warmup = 1;
};

struct ModeRun {
    const ModeSpec* spec = nullptr;
    int max_lights = 0;  // 0: no limit
    bool runs_at(int lights) const { return max_lights == 0 || lights <= max_lights; }
};

struct BenchConfig {
    std::string scene;  // as given ("" = demo)
    std::string scene_label;
    std::string camera;
    DisplayOptions display;
    // --environment as a list ("none,studio"): every mode runs under each, interleaved, in one run; "" = none. At
    // most one map per run (several names but one map: the lists differ only in whether it lights the frame).
    std::vector<std::string> environments;
    // --shadows as a list: every mode runs with each (on first), interleaved; one entry is not an axis.
    std::vector<bool> shadows{true};
    // --aa as a list: every mode runs with each (none first), interleaved; one entry is not an axis.
    std::vector<AntiAliasing> aa{AntiAliasing::None};
    // --msaa as a list: every mode runs at each sample count (ascending), interleaved; one entry is not an axis.
    std::vector<int> msaa{1};
    unsigned seed = 1;
    std::vector<int> lights;  // ascending, unique
    std::vector<ModeRun> modes;
    // The mode every image is checked against (rendered once per light count, timed only when it is in `modes`).
    const ModeSpec* reference = &reference_mode();
    int width = 0, height = 0;
    int frames = 0, warmup = 0;
    double max_seconds = 0;
    int min_frames = 3;
    float light_radius = 0.5f;
    double lights_per_pixel = 0;
    bool progress = true;
    std::string json, csv, plot, save_images;
    ObjLoadOptions obj;
};

// Throws lucerna::Error with a message naming the option on anything invalid.
BenchConfig make_config(const BenchOptions& options);

}  // namespace lucerna::bench
