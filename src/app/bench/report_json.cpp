#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/bench/report_files.hpp"
#include "core/error.hpp"

namespace lucerna::bench {

namespace {

using nlohmann::json;

json summary_json(const Summary& s) {
    return {{"median", s.median}, {"min", s.min}, {"max", s.max}, {"mean", s.mean}, {"count", s.count}};
}

std::string colour_hex(std::uint32_t rgb) {
    char text[8];
    std::snprintf(text, sizeof text, "#%06x", unsigned(rgb & 0xffffff));
    return text;
}

std::string hex64(std::uint64_t v) {
    char text[20];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
    return text;
}

}  // namespace

std::string to_json(const BenchReport& report) {
    const BenchConfig& c = report.config;
    const Environment& e = report.environment;
    json root;
    root["tool"] = "lucerna bench";
    root["format_version"] = 1;
    root["command"] = report.command_line;
    root["complete"] = report.complete;  // false in the files written after each light count during the run
    root["environment"] = {{"gl_renderer", e.gl_renderer}, {"gl_version", e.gl_version},
                           {"gl_platform", e.gl_platform}, {"cpu", e.cpu},
                           {"cpu_threads", e.cpu_threads}, {"lp_num_threads", e.lp_num_threads},
                           {"commit", e.commit},           {"tree_modified", e.tree_modified},
                           {"date_utc", e.date_utc}};
    json modes = json::array();
    for (const ModeRun& m : c.modes)
        modes.push_back({{"name", m.spec->name},
                         {"description", m.spec->description},
                         {"max_lights", m.max_lights},
                         {"plot_colour", colour_hex(m.spec->colour)},
                         {"tolerance",
                          {{"channel", m.spec->tolerance.channel},
                           {"fraction", m.spec->tolerance.fraction},
                           {"why", m.spec->tolerance.why}}}});
    json shadows = json::array();  // the --shadows axis, on first
    for (bool on : c.shadows) shadows.push_back(on ? "on" : "off");
    json aa = json::array();  // the --aa axis, none first
    for (AntiAliasing a : c.aa) aa.push_back(a == AntiAliasing::Fxaa ? "fxaa" : "none");
    root["config"] = {{"scene", report.scene.label},
                      {"scene_path", report.scene.path},
                      {"objects", report.scene.objects},
                      {"triangles", report.scene.triangles},
                      {"depth_complexity", report.scene.depth_complexity},
                      {"bounds_radius", report.scene.bounds_radius},
                      {"width", c.width},
                      {"height", c.height},
                      {"frames", c.frames},
                      {"warmup", c.warmup},
                      {"seed", c.seed},
                      {"camera", c.camera.empty() ? "scene" : c.camera},
                      {"light_radius_scale", c.lights_per_pixel > 0 ? json(nullptr) : json(c.light_radius)},
                      {"target_lights_per_pixel", c.lights_per_pixel > 0 ? json(c.lights_per_pixel) : json(nullptr)},
                      {"lights", c.lights},
                      {"reference", c.reference->name},
                      {"shadows", shadows},
                      {"aa", aa},
                      {"msaa", c.msaa},
                      {"modes", modes}};
    json sets = json::array();
    for (const LightSet& s : report.light_sets)
        sets.push_back({{"lights", s.lights},
                        {"radius", s.radius},
                        {"lights_per_pixel", s.lights_per_pixel},
                        {"max_lights_per_pixel", s.max_lights_per_pixel},
                        {"covered_fraction", s.covered_fraction}});
    root["light_sets"] = sets;

    json results = json::array();
    for (const ModeResult& r : report.results) {
        json row{{"mode", r.mode->name}, {"lights", r.lights}, {"skipped", r.skipped}};
        if (!r.environment.empty()) row["environment"] = r.environment;
        row["shadows"] = r.shadows;
        row["aa"] = r.aa == AntiAliasing::Fxaa ? "fxaa" : "none";
        row["msaa"] = r.msaa;
        row["label"] = r.label();  // the row's name in tables and plots (mode, environment, shadows, aa)
        if (!r.skipped) {
            row["shadow_cascades"] = r.shadow_cascades;
            row["shadow_map_bytes"] = r.shadow_map_bytes;
            row["shadowed_local_lights"] = r.shadowed_local_lights;
            row["shadow_faces"] = r.shadow_faces;
            const FrameMemory& m = r.memory;
            row["memory"] = {{"color_bytes", m.color},
                             {"depth_bytes", m.depth},
                             {"post_bytes", m.post},
                             {"gbuffer_bytes", m.gbuffer},
                             {"light_accumulation_bytes", m.light_accumulation},
                             {"light_list_bytes", m.light_lists},
                             {"shadow_map_bytes", m.shadow_maps},
                             {"total_bytes", m.total()},
                             {"written_bytes_per_frame", m.written},
                             {"read_bytes_per_frame", m.read}};
            row["msaa_edge_pixels"] = r.msaa_edge_pixels;
            row["frame_ms"] = summary_json(r.frame_ms);
            row["frame_ms"]["samples"] = r.frame_samples_ms;
            const std::optional<double> over_floor = report.over_floor_ms(r);
            row["frame_ms"]["over_floor"] = over_floor ? json(*over_floor) : json(nullptr);
            row["gpu_ms"] = summary_json(r.gpu_ms);
            json passes = json::object(), order = json::array();
            for (const PassTimes& p : r.passes) {
                passes[p.name] = summary_json(p.ms);
                passes[p.name]["samples"] = p.samples_ms;
                order.push_back(p.name);
            }
            row["gpu_ms"]["passes"] = passes;
            row["gpu_ms"]["pass_order"] = order;  // the renderer's order (JSON objects have none)
            row["speedup_vs_forward"] = r.speedup ? json(*r.speedup) : json(nullptr);
            row["speedup_unchecked"] = r.speedup_unchecked > 0 ? json(r.speedup_unchecked) : json(nullptr);
            row["image"] = {{"hash_fnv1a64", hex64(r.image.hash)},
                            {"reference", r.image.reference},
                            {"max_diff", r.image.max_diff},
                            {"mean_signed_diff", r.image.mean_diff},
                            {"fraction_over_2", r.image.fraction_over_2},
                            {"fraction_over_tolerance", r.image.fraction_over_tol},
                            {"matches", r.image.matches}};
            if (r.light_lists.culled) {
                const LightListResult& l = r.light_lists;
                row["light_lists"] = {{"longest", l.max_list},
                                      {"entries", l.entries},
                                      {"capacity", l.capacity},
                                      {"overflowed_cells_max", l.overflowed_cells},
                                      {"overflowed_frames", l.overflowed_frames},
                                      {"grown_frames", l.grown},
                                      {"tested_per_pixel", l.tested_per_pixel}};
            }
            const std::optional<double> efficiency = report.culling_efficiency(r);
            row["culling_efficiency"] = efficiency ? json(*efficiency) : json(nullptr);
        }
        results.push_back(std::move(row));
    }
    root["results"] = results;
    root["seconds"] = report.seconds;
    return root.dump(2) + "\n";
}

void write_text_file(const std::string& path, const std::string& text) {
    // A temporary file in the same folder, renamed over the old one: a reader (or a run stopped now) sees the old
    // file or the new one, never half of one.
    const std::string temporary = path + ".tmp" + std::to_string(::getpid());
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    out.close();
    std::error_code ec;
    if (out) std::filesystem::rename(temporary, path, ec);
    if (!out || ec) {
        std::filesystem::remove(temporary, ec);
        throw Error(path, 0, "cannot write (is the folder there and writable?)");
    }
}

}  // namespace lucerna::bench
