#include <cstdio>

#include "app/bench/report_files.hpp"

namespace lucerna::bench {

namespace {

std::string number(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", v);
    return text;
}

// Quotes a field when it holds a comma, quote or line break (RFC 4180).
std::string field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return q + "\"";
}

}  // namespace

std::string to_csv(const BenchReport& report) {
    const std::vector<std::string> passes = report.pass_names();
    std::string out =
        "scene,width,height,mode,lights,light_radius,lights_per_pixel,frames,skipped,frame_median_ms,"
        "frame_min_ms,frame_max_ms,frame_over_floor_ms,gpu_median_ms,gpu_min_ms,gpu_max_ms";
    for (const std::string& p : passes) out += ",gpu_" + p + "_median_ms,gpu_" + p + "_min_ms,gpu_" + p + "_max_ms";
    out +=
        ",speedup_vs_forward,image_hash,image_max_diff,image_mean_signed_diff,image_fraction_over_2,image_matches,"
        "light_list_longest,light_list_entries,light_list_capacity,light_list_overflowed_cells_max,"
        "light_list_overflowed_frames,light_list_grown_frames,image_reference,shadows,shadow_cascades,"
        "shadow_map_bytes,shadowed_local_lights,shadow_faces,aa,msaa,memory_total_bytes,memory_target_bytes,"
        "written_bytes_per_frame,read_bytes_per_frame,msaa_edge_pixels,light_list_tested_per_pixel,"
        "culling_efficiency\n";
    for (const ModeResult& r : report.results) {
        const LightSet& set = report.light_set(r.lights);
        std::string row = field(report.scene.label) + "," + std::to_string(report.config.width) + "," +
                          std::to_string(report.config.height) + "," + field(r.label()) + "," +
                          std::to_string(r.lights) + "," + number(set.radius) + "," + number(set.lights_per_pixel) +
                          "," + std::to_string(r.frame_ms.count) + "," + (r.skipped ? "1" : "0");
        auto summary = [&](const Summary& s) {
            return r.skipped ? std::string(",,,") : "," + number(s.median) + "," + number(s.min) + "," + number(s.max);
        };
        const std::optional<double> over_floor = report.over_floor_ms(r);
        row += summary(r.frame_ms) + "," + (over_floor ? number(*over_floor) : std::string()) + summary(r.gpu_ms);
        for (const std::string& name : passes) {
            const PassTimes* found = nullptr;
            for (const PassTimes& p : r.passes)
                if (p.name == name) found = &p;
            row += found ? summary(found->ms) : std::string(",,,");
        }
        char hash[20];
        std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(r.image.hash));
        row += "," + (r.speedup ? number(*r.speedup) : std::string()) + "," + (r.skipped ? "" : hash) + "," +
               (r.skipped ? "" : std::to_string(r.image.max_diff)) + "," +
               (r.skipped ? "" : number(r.image.mean_diff)) + "," + (r.skipped ? "" : number(r.image.fraction_over_2)) +
               "," +
               (r.skipped         ? ""
                : r.image.matches ? "1"
                                  : "0");
        const LightListResult& l = r.light_lists;
        if (l.culled)
            row += "," + std::to_string(l.max_list) + "," + std::to_string(l.entries) + "," +
                   std::to_string(l.capacity) + "," + std::to_string(l.overflowed_cells) + "," +
                   std::to_string(l.overflowed_frames) + "," + std::to_string(l.grown);
        else
            row += ",,,,,,";
        row += "," + field(report.config.reference->name) + "," + (r.shadows ? "on" : "off");
        row += r.skipped ? ",,,,"
                         : "," + std::to_string(r.shadow_cascades) + "," + std::to_string(r.shadow_map_bytes) + "," +
                               std::to_string(r.shadowed_local_lights) + "," + std::to_string(r.shadow_faces);
        row += r.aa == AntiAliasing::Fxaa ? ",fxaa" : ",none";
        row += "," + std::to_string(r.msaa);
        row += r.skipped ? ",,,,,"
                         : "," + std::to_string(r.memory.total()) + "," + std::to_string(r.memory.targets()) + "," +
                               std::to_string(r.memory.written) + "," + std::to_string(r.memory.read) + "," +
                               std::to_string(r.msaa_edge_pixels);
        row += "," + (l.culled ? number(l.tested_per_pixel) : std::string());
        const std::optional<double> efficiency = report.culling_efficiency(r);
        row += "," + (efficiency ? number(*efficiency) : std::string());
        out += row + "\n";
    }
    return out;
}

}  // namespace lucerna::bench
