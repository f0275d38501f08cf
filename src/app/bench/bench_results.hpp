#pragma once
// Everything one `lucerna bench` run measured: the input to the table, JSON, CSV and plot writers.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/bench/bench_options.hpp"
#include "app/bench/environment.hpp"
#include "app/bench/image_check.hpp"
#include "app/bench/statistics.hpp"
#include "render/frame_memory.hpp"

namespace lucerna::bench {

// The seeded lights of one light count and how many of them reach a visible pixel on average.
struct LightSet {
    int lights = 0;
    float radius = 0;             // world units, every light
    double lights_per_pixel = 0;  // average over covered pixels
    int max_lights_per_pixel = 0;
    double covered_fraction = 0;  // covered pixels / all pixels
};

struct PassTimes {
    std::string name;
    std::vector<double> samples_ms;
    Summary ms;
};

// The light lists of a culled mode over its frames at one light count (render/passes/light_cull_pass.hpp): the
// cells that overflowed loop over every light that frame (the picture stays right) and the lists grow for the next.
struct LightListResult {
    bool culled = false;               // the mode ran the light-cull pass
    std::size_t max_list = 0;          // the longest cell list seen
    std::size_t entries = 0;           // list entries of the last frame
    std::size_t capacity = 0;          // index capacity of the last frame
    std::size_t overflowed_cells = 0;  // the most cells that fell back to every light in one frame
    int overflowed_frames = 0;         // frames (checked and timed) with any such cell
    int grown = 0;                     // frames that started by growing the lists
    // Lights a covered pixel loops over in the checked frame: its cell's list length, averaged over the covered
    // pixels (against the light set's exact lights_per_pixel: the surplus culling leaves).
    double tested_per_pixel = 0;
};

struct ModeResult {
    const ModeSpec* mode = nullptr;
    int lights = 0;
    std::string environment;    // "" = none (the flat ambient term); else the run's environment lights the frame
    bool shadows = true;        // shadows: the directional light's and the local lights' (--shadows)
    bool shadows_axis = false;  // the run compared shadows on and off (--shadows on,off): the label says which
    AntiAliasing aa = AntiAliasing::None;  // --aa
    bool aa_axis = false;                  // the run compared anti-aliasing choices (--aa none,fxaa)
    int msaa = 1;                          // --msaa: samples per pixel
    bool msaa_axis = false;                // the run compared sample counts (--msaa 1,4)
    FrameMemory memory;                    // of the checked frame: targets, lists, shadow maps, traffic estimate
    std::size_t msaa_edge_pixels = 0;      // deferred MSAA: pixels shaded per sample in the checked frame
    // "forward", "forward +studio", "forward +shadows", "forward +studio -shadows": what tables, CSV and the plot
    // call the row.
    std::string label() const;
    // Rendered alike but for the mode: the same environment and shadows (rows compared with each other).
    bool same_variant(const ModeResult& o) const {
        return environment == o.environment && shadows == o.shadows && aa == o.aa && msaa == o.msaa;
    }
    bool skipped = false;  // above the mode's light limit
    std::vector<double> frame_samples_ms;
    Summary frame_ms;               // wall time of render() + gl::finish()
    Summary gpu_ms;                 // sum of the passes' GL_TIME_ELAPSED
    std::vector<PassTimes> passes;  // in the order the renderer issues them
    ImageCheck image;
    LightListResult light_lists;
    int shadow_cascades = 0;           // of the checked frame (0: it drew no shadows)
    std::size_t shadow_map_bytes = 0;  // the shadow maps' memory then
    int shadowed_local_lights = 0;     // point and spot lights with shadows in the checked frame (--shadow-lights)
    int shadow_faces = 0;              // their faces in the atlas
    std::optional<double> speedup;     // reference median / this median, only where the image matches
    double speedup_unchecked = 0;      // the same ratio regardless of the image (JSON only)
};

struct SceneInfo {
    std::string label;  // "demo" or the file name
    std::string path;   // as given, "" for the demo
    std::size_t objects = 0;
    std::size_t triangles = 0;
    float bounds_radius = 0;
    double depth_complexity = 0;  // fragments of every mesh (no depth test) per covered pixel
};

struct BenchReport {
    BenchConfig config;
    Environment environment;
    SceneInfo scene;
    std::string command_line;
    std::vector<LightSet> light_sets;  // one per light count, ascending
    std::vector<ModeResult> results;   // light count major, then environment, then registry order
    double seconds = 0;                // whole run (so far, while it runs)
    bool complete = true;              // every light count ran (false in the files written during the run)

    const LightSet& light_set(int lights) const;
    const ModeResult* find(const std::string& mode, int lights) const;
    // `r`'s twin with the other shadows setting, in a run with --shadows on,off (else nullptr).
    const ModeResult* other_shadows(const ModeResult& r) const;
    // What the lights cost: this row's median frame time minus its mode's 0-light floor row (nullopt without one,
    // for the floor itself and for skipped rows).
    std::optional<double> over_floor_ms(const ModeResult& r) const;
    // The oracle row (perfect culling) of r's light count and variant, or nullptr.
    const ModeResult* oracle_for(const ModeResult& r) const;
    // Culling efficiency (docs/light-culling.md): what the lights cost with perfect culling over what they cost in
    // r's mode, (oracle - its floor) / (r - its floor); nullopt without an oracle row, floors or light cost.
    std::optional<double> culling_efficiency(const ModeResult& r) const;
    // Names of every pass any result timed, in first-seen order.
    std::vector<std::string> pass_names() const;
};

}  // namespace lucerna::bench
