#include "app/bench/report_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace lucerna::bench {

namespace {

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* fmt, ...) {
    char buffer[1024];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(buffer, sizeof buffer, fmt, args);
    va_end(args);
    return buffer;
}

// Milliseconds with three significant digits or more: 0.123, 12.3, 1234.
std::string ms(double v) {
    if (v < 1) return format("%.3f", v);
    if (v < 10) return format("%.2f", v);
    if (v < 100) return format("%.1f", v);
    return format("%.0f", v);
}

std::string median_range(const Summary& s) {
    return ms(s.median) + " [" + ms(s.min) + "-" + ms(s.max) + "]";
}

std::string pad(const std::string& s, std::size_t width, bool right = true) {
    if (s.size() >= width) return s;
    return right ? std::string(width - s.size(), ' ') + s : s + std::string(width - s.size(), ' ');
}

// Columns sized to their widest cell.
class Table {
public:
    explicit Table(std::vector<std::string> header, std::vector<bool> left = {})
        : rows_{std::move(header)}, left_(std::move(left)) {}
    void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
    std::string str() const {
        std::vector<std::size_t> widths;
        for (const auto& row : rows_)
            for (std::size_t c = 0; c < row.size(); ++c) {
                if (widths.size() <= c) widths.push_back(0);
                widths[c] = std::max(widths[c], row[c].size());
            }
        std::string out;
        for (std::size_t r = 0; r < rows_.size(); ++r) {
            std::string line;
            for (std::size_t c = 0; c < rows_[r].size(); ++c) {
                const bool left = c < left_.size() && left_[c];
                line += (c ? "  " : "") + pad(rows_[r][c], widths[c], !left);
            }
            while (!line.empty() && line.back() == ' ') line.pop_back();
            out += line + "\n";
            if (r == 0) {
                std::size_t total = 0;
                for (std::size_t c = 0; c < widths.size(); ++c) total += widths[c] + (c ? 2 : 0);
                out += std::string(total, '-') + "\n";
            }
        }
        return out;
    }

private:
    std::vector<std::vector<std::string>> rows_;
    std::vector<bool> left_;
};

std::string image_cell(const ModeResult& r) {
    if (r.image.reference) return "reference";
    return format("max %d/255, %.3f%% >2", r.image.max_diff, 100.0 * r.image.fraction_over_2) +
           (r.image.matches ? ", ok" : ", DIFFERS");
}

std::string per_pixel(double v) {
    return v == 0 ? "0" : v < 100 ? format("%.2f", v) : format("%.1f", v);
}

int max_lights(const BenchReport& report, const ModeSpec& mode) {
    for (const ModeRun& m : report.config.modes)
        if (m.spec == &mode) return m.max_lights;
    return 0;
}

}  // namespace

std::string format_header(const BenchReport& report) {
    const BenchConfig& c = report.config;
    const Environment& e = report.environment;
    std::string out;
    const std::string frames =
        c.max_seconds > 0 ? format("%d-%d frames (until %.0f s per light count)", c.min_frames, c.frames, c.max_seconds)
                          : format("%d frame%s", c.frames, c.frames == 1 ? "" : "s");
    out += format(
        "lucerna bench: %s (%zu objects, %zu triangles), %dx%d, %s per mode and light count after %d "
        "warm-up and 1 checked frame, modes interleaved\n",
        report.scene.label.c_str(), report.scene.objects, report.scene.triangles, c.width, c.height, frames.c_str(),
        c.warmup);
    out += format("GL: %s | %s (EGL %s)\n", e.gl_renderer.c_str(), e.gl_version.c_str(), e.gl_platform.c_str());
    out += format("CPU: %s, %u threads | LP_NUM_THREADS=%s | commit %s%s | %s\n", e.cpu.c_str(), e.cpu_threads,
                  e.lp_num_threads.empty() ? "(unset)" : e.lp_num_threads.c_str(), e.commit.c_str(),
                  e.tree_modified ? " (+ uncommitted changes)" : "", e.date_utc.c_str());
    if (c.lights_per_pixel > 0)
        out += format("Lights: seed %u, radius chosen per light count for %.3g lights per covered pixel\n", c.seed,
                      c.lights_per_pixel);
    else
        out += format("Lights: seed %u, radius %.3g x the scene's bounding radius = %.4g world units\n", c.seed,
                      double(c.light_radius), double(c.light_radius * report.scene.bounds_radius));
    if (!report.light_sets.empty())
        out += format("Covered pixels: %.1f%% (lights per pixel are averaged over them)\n",
                      100.0 * report.light_sets.front().covered_fraction);
    if (report.scene.depth_complexity > 0)
        out += format("Depth complexity: %.2f fragments per covered pixel (every mesh, no depth test)\n",
                      report.scene.depth_complexity);
    const ModeResult* shadowed = nullptr;
    for (const ModeResult& r : report.results)
        if (!shadowed && r.shadow_map_bytes > 0) shadowed = &r;
    std::string map = "none drawn: no light casts them";
    if (shadowed) {
        map = shadowed->shadow_cascades > 0 ? format("the sun's %d cascades", shadowed->shadow_cascades) : "";
        if (shadowed->shadowed_local_lights > 0)
            map += format("%s%d point and spot lights (%d faces in the atlas)", map.empty() ? "" : " and ",
                          shadowed->shadowed_local_lights, shadowed->shadow_faces);
        map += format(", %.1f MiB", double(shadowed->shadow_map_bytes) / (1024.0 * 1024.0));
    }
    if (c.shadows.size() > 1)
        out += "Shadows: every mode with and without (--shadows on,off), interleaved; map: " + map + "\n";
    else
        out += c.shadows.front() ? "Shadows: on (" + map + ")\n" : std::string("Shadows: off\n");
    const std::string& ref = c.reference->name;
    if (c.reference == &reference_mode())
        out += "Reference: " + ref + " (every image is checked against single-pass forward's)\n";
    else
        out +=
            "Reference: " + ref + " (--reference: every image is checked against " + ref +
            "'s, with the checked mode's own tolerance" +
            (std::any_of(c.modes.begin(), c.modes.end(), [](const ModeRun& m) { return m.spec == &reference_mode(); })
                 ? "; forward's with " + ref + "'s"
                 : std::string()) +
            ")\n";
    if (!report.complete) out += "Incomplete: the run was stopped after the light counts below.\n";
    out += "Command: " + report.command_line + "\n";
    return out;
}

std::string format_table(const BenchReport& report) {
    Table table({"lights", "per px", "mode", "n", "frame ms median [min-max]", "ms over 0 lights",
                 "GPU ms median [min-max]", "speed-up", "image vs " + report.config.reference->name},
                {false, false, true, false, false, false, false, false, true});
    for (const ModeResult& r : report.results) {
        const LightSet& set = report.light_set(r.lights);
        std::vector<std::string> row{std::to_string(r.lights), per_pixel(set.lights_per_pixel), r.label()};
        if (r.skipped) {
            const std::string why = r.mode->culling == LightCulling::Oracle && r.msaa > 1
                                        ? std::string("(single-sampled only)")
                                        : format("(above %d lights)", max_lights(report, *r.mode));
            row.insert(row.end(), {"-", "skipped", "", "", "", why});
        } else {
            row.push_back(std::to_string(r.frame_ms.count));
            row.push_back(median_range(r.frame_ms));
            const std::optional<double> over_floor = report.over_floor_ms(r);
            row.push_back(r.lights == 0 ? "floor"
                          : over_floor  ? (*over_floor < 0 ? "-" : "+") + ms(std::abs(*over_floor))
                                        : "");
            row.push_back(median_range(r.gpu_ms));
            row.push_back(r.speedup ? format("%.2fx", *r.speedup) : r.speedup_unchecked > 0 ? "n/a (image)" : "-");
            row.push_back(image_cell(r));
        }
        table.add(std::move(row));
    }
    return table.str();
}

std::string format_pass_table(const BenchReport& report) {
    const std::vector<std::string> passes = report.pass_names();
    std::vector<std::string> header{"lights", "mode"};
    for (const std::string& p : passes) header.push_back(p);
    Table table(header, {false, true});
    for (const ModeResult& r : report.results) {
        if (r.skipped) continue;
        std::vector<std::string> row{std::to_string(r.lights), r.label()};
        for (const std::string& name : passes) {
            auto it =
                std::find_if(r.passes.begin(), r.passes.end(), [&](const PassTimes& p) { return p.name == name; });
            row.push_back(it == r.passes.end() ? "-" : median_range(it->ms));
        }
        table.add(std::move(row));
    }
    return table.str();
}

// Culled modes only: how long the lists got and whether any cell overflowed (fell back to every light).
std::string format_light_list_table(const BenchReport& report) {
    Table table({"lights", "mode", "longest list", "entries / capacity", "overflowed cells (max/frame)",
                 "frames overflowed", "frames grown"},
                {false, true, false, false, false, false, false});
    bool any = false;
    for (const ModeResult& r : report.results) {
        if (r.skipped || !r.light_lists.culled) continue;
        any = true;
        const LightListResult& l = r.light_lists;
        table.add({std::to_string(r.lights), r.label(), std::to_string(l.max_list),
                   std::to_string(l.entries) + " / " + std::to_string(l.capacity), std::to_string(l.overflowed_cells),
                   std::to_string(l.overflowed_frames), std::to_string(l.grown)});
    }
    return any ? table.str() : std::string();
}

// Culled modes against perfect culling: what the lights cost each mode over the floor against what they cost the
// oracle (exact per-pixel lists), and how many lights a visible pixel loops over against how many reach it.
std::string format_culling_table(const BenchReport& report) {
    Table table(
        {"lights", "mode", "ms over 0 lights", "oracle over 0", "efficiency", "tested/px", "exact/px", "surplus"},
        {false, true, false, false, false, false, false, false});
    bool any = false;
    for (const ModeResult& r : report.results) {
        if (r.skipped || !r.light_lists.culled || r.lights == 0) continue;
        any = true;
        const double exact = report.light_set(r.lights).lights_per_pixel;
        const std::optional<double> over = report.over_floor_ms(r);
        const ModeResult* oracle = report.oracle_for(r);
        const std::optional<double> ideal = oracle ? report.over_floor_ms(*oracle) : std::nullopt;
        const std::optional<double> efficiency = report.culling_efficiency(r);
        const double tested = r.light_lists.tested_per_pixel;
        table.add({std::to_string(r.lights), r.label(), over ? ms(*over) : "-", ideal ? ms(*ideal) : "-",
                   efficiency ? format("%.2f", *efficiency) : "-", format("%.2f", tested), format("%.2f", exact),
                   exact > 0 ? format("%.2fx", tested / exact) : "-"});
    }
    return any ? table.str() : std::string();
}

std::string mib(std::size_t bytes) {
    return format("%.1f MiB", double(bytes) / (1024.0 * 1024.0));
}

// What shadows cost each mode: with --shadows on,off, each "+shadows" row against its "-shadows" twin (same mode,
// lights and environment, timed in the same interleaved rounds).
std::string format_shadow_table(const BenchReport& report) {
    Table table({"lights", "mode", "shadows off ms", "shadows on ms", "added", "shadows pass ms", "cascades",
                 "shadowed lights", "map"},
                {false, true, false, false, false, false, false, false, false});
    bool any = false;
    for (const ModeResult& on : report.results) {
        if (on.skipped || !on.shadows) continue;
        const ModeResult* off = report.other_shadows(on);
        if (!off || off->skipped) continue;
        any = true;
        const auto pass =
            std::find_if(on.passes.begin(), on.passes.end(), [](const PassTimes& p) { return p.name == "shadows"; });
        const double added = off->frame_ms.median > 0 ? on.frame_ms.median / off->frame_ms.median - 1.0 : 0.0;
        std::string name = on.mode->name + (on.environment.empty() ? "" : " +" + on.environment);
        table.add({std::to_string(on.lights), name, ms(off->frame_ms.median), ms(on.frame_ms.median),
                   format("%+.0f%%", 100.0 * added), pass == on.passes.end() ? "-" : median_range(pass->ms),
                   std::to_string(on.shadow_cascades), std::to_string(on.shadowed_local_lights),
                   on.shadow_map_bytes ? mib(on.shadow_map_bytes) : "-"});
    }
    return any ? table.str() : std::string();
}

// The memory each mode keeps (targets x samples, light lists, shadow maps) and the traffic its plan implies
// (render/frame_memory.hpp says how it is estimated), at the run's largest light count; with --msaa 1,4, each row's
// frame time against its mode's MSAA-1 twin and, for deferred, the share of pixels shaded per sample.
std::string format_memory_table(const BenchReport& report) {
    if (report.results.empty()) return {};
    const int lights = report.config.lights.back();
    const double pixels = double(report.config.width) * double(report.config.height);
    Table table({"lights", "mode", "msaa", "targets", "light lists", "shadow maps", "total", "written/frame",
                 "read/frame", "per-sample px", "ms", "x msaa 1"},
                {false, true, false, false, false, false, false, false, false, false, false, false});
    bool any = false;
    for (const ModeResult& r : report.results) {
        if (r.skipped || r.lights != lights) continue;
        any = true;
        const ModeResult* single = nullptr;
        for (const ModeResult& o : report.results)
            if (o.mode == r.mode && o.lights == r.lights && o.environment == r.environment && o.shadows == r.shadows &&
                o.aa == r.aa && o.msaa == 1 && !o.skipped)
                single = &o;
        const bool deferred = r.memory.gbuffer > 0;
        table.add({std::to_string(r.lights), r.label(), std::to_string(r.msaa), mib(r.memory.targets()),
                   r.memory.light_lists ? mib(r.memory.light_lists) : "-",
                   r.memory.shadow_maps ? mib(r.memory.shadow_maps) : "-", mib(r.memory.total()), mib(r.memory.written),
                   mib(r.memory.read),
                   deferred && r.msaa > 1 ? format("%.2f%%", 100.0 * double(r.msaa_edge_pixels) / pixels) : "-",
                   ms(r.frame_ms.median),
                   single && r.msaa > 1 && single->frame_ms.median > 0
                       ? format("%.2fx", r.frame_ms.median / single->frame_ms.median)
                       : "-"});
    }
    return any ? table.str() : std::string();
}

std::string format_report(const BenchReport& report) {
    std::string out = format_header(report) + "\n" + format_table(report) +
                      "\nGPU time per pass (GL_TIME_ELAPSED), ms "
                      "median [min-max]\n" +
                      format_pass_table(report) + "\n";
    const std::string lists = format_light_list_table(report);
    if (!lists.empty())
        out +=
            "Light lists (checked and timed frames; an overflowed cell loops over every light that frame, the "
            "lists grow for the next)\n" +
            lists + "\n";
    const std::string culling = format_culling_table(report);
    const bool oracle = std::any_of(report.results.begin(), report.results.end(),
                                    [](const ModeResult& r) { return r.mode->culling == LightCulling::Oracle; });
    if (!culling.empty())
        out += std::string("Culling against the oracle (efficiency: the oracle's ms over 0 lights / the mode's") +
               (oracle ? "" : ", with oracle in --modes") +
               "; tested/px: the lights a covered pixel loops over, exact/px: those that reach it)\n" + culling + "\n";
    const std::string shadows = format_shadow_table(report);
    if (!shadows.empty())
        out +=
            "Shadows (--shadows on,off: the same mode timed with and without in the same rounds; medians; the map is "
            "the shadow map's memory, depth 32F, every cascade)\n" +
            shadows + "\n";
    const std::string memory = format_memory_table(report);
    if (!memory.empty())
        out +=
            "Memory (targets x samples, light lists, shadow maps) and traffic per frame (estimated from the plan: "
            "every step writes what it draws into and reads what it samples, once, in full)\n" +
            memory + "\n";
    out += "Speed-up: forward's median frame time / the mode's, shown only where the image matches " +
           report.config.reference->name + "'s.\n";
    if (!report.light_sets.empty() && report.light_sets.front().lights == 0)
        out +=
            "Over 0 lights: the median frame time minus the same mode's floor (0 point lights: geometry, "
            "materials, ambient and directional light), i.e. what the point lights cost.\n";
    out += "Image tolerances (a pixel differs when a channel is off by more than the threshold):\n";
    const ModeSpec& reference = *report.config.reference;
    for (const ModeRun& m : report.config.modes)
        if (m.spec != &reference)
            out += format("  %-18s %s\n", m.spec->name.c_str(), check_tolerance(*m.spec, reference).why.c_str());
    if (std::find(report.config.aa.begin(), report.config.aa.end(), AntiAliasing::Fxaa) != report.config.aa.end())
        out += format(
            "  +fxaa rows: at least %.1f%% of pixels may differ (FXAA's edge thresholds turn a 1/255 "
            "difference into another edge decision)\n",
            100.0 * kFxaaFraction);
    if (report.config.msaa.back() > 1)
        out += format(
            "  msaa rows: at least %.1f%% of pixels may differ (deferred shades per sample where a pixel's samples "
            "differ, forward once per pixel and triangle)\n",
            100.0 * kMsaaFraction);
    for (const ModeRun& m : report.config.modes)
        if (m.max_lights > 0 && report.config.lights.back() > m.max_lights)
            out +=
                format("%s is skipped above %d lights (--max-lights-multipass).\n", m.spec->name.c_str(), m.max_lights);
    // A driver whose timer queries miss work: pass times far below the frame time.
    std::string short_modes;
    for (const ModeRun& m : report.config.modes)
        for (const ModeResult& r : report.results)
            if (r.mode == m.spec && !r.skipped && r.frame_ms.median > 5 && r.gpu_ms.median < 0.5 * r.frame_ms.median) {
                short_modes += (short_modes.empty() ? "" : ", ") + m.spec->name;
                break;
            }
    if (!short_modes.empty())
        out += "Note: the GPU pass times of " + short_modes +
               " add up to under half the frame time somewhere: this "
               "driver's GL_TIME_ELAPSED queries miss part of the work" +
               (report.environment.gl_renderer.find("llvmpipe") != std::string::npos
                    ? std::string(" (llvmpipe rasterises binned draws when the target is flushed, which may be "
                                  "after the pass's query has ended)")
                    : std::string()) +
               ", so compare frame times across modes.\n";
    out += format("Total run time %.0f s.\n", report.seconds);
    return out;
}

}  // namespace lucerna::bench
