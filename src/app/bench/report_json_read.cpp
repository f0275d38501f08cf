#include <fstream>
#include <nlohmann/json.hpp>

#include "app/bench/report_files.hpp"
#include "core/error.hpp"

namespace lucerna::bench {

namespace {

Summary summary_from(const nlohmann::json& s) {
    Summary out;
    out.count = s.at("count").get<int>();
    out.median = s.at("median").get<double>();
    out.min = s.at("min").get<double>();
    out.max = s.at("max").get<double>();
    out.mean = s.value("mean", out.median);
    return out;
}

}  // namespace

BenchReport report_from_json(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path, 0, "cannot open the benchmark JSON");
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(in);
        BenchReport report;
        const auto& e = j.at("environment");
        report.environment.gl_renderer = e.at("gl_renderer").get<std::string>();
        report.environment.gl_version = e.at("gl_version").get<std::string>();
        report.environment.gl_platform = e.value("gl_platform", "");
        report.environment.cpu = e.value("cpu", "");
        report.environment.cpu_threads = e.value("cpu_threads", 0u);
        report.environment.lp_num_threads = e.value("lp_num_threads", "");
        report.environment.commit = e.value("commit", "unknown");
        report.environment.tree_modified = e.value("tree_modified", false);
        report.environment.date_utc = e.value("date_utc", "");
        report.command_line = j.value("command", "");
        report.seconds = j.value("seconds", 0.0);
        report.complete = j.value("complete", true);

        const auto& c = j.at("config");
        BenchConfig& config = report.config;
        config.scene = c.value("scene_path", "");
        config.scene_label = report.scene.label = c.at("scene").get<std::string>();
        report.scene.path = config.scene;
        report.scene.objects = c.value("objects", std::size_t(0));
        report.scene.triangles = c.value("triangles", std::size_t(0));
        report.scene.depth_complexity = c.value("depth_complexity", 0.0);
        report.scene.bounds_radius = c.value("bounds_radius", 0.0f);
        config.width = c.at("width").get<int>();
        config.height = c.at("height").get<int>();
        config.frames = c.at("frames").get<int>();
        config.warmup = c.at("warmup").get<int>();
        config.seed = c.value("seed", 1u);
        config.lights = c.at("lights").get<std::vector<int>>();
        if (c.contains("light_radius_scale") && c.at("light_radius_scale").is_number())
            config.light_radius = c.at("light_radius_scale").get<float>();
        if (c.contains("target_lights_per_pixel") && c.at("target_lights_per_pixel").is_number())
            config.lights_per_pixel = c.at("target_lights_per_pixel").get<double>();
        config.shadows.clear();
        for (const std::string& value : c.value("shadows", std::vector<std::string>{"on"}))
            config.shadows.push_back(value == "on");
        config.aa.clear();
        for (const std::string& value : c.value("aa", std::vector<std::string>{"none"}))
            config.aa.push_back(value == "fxaa" ? AntiAliasing::Fxaa : AntiAliasing::None);
        config.msaa = c.value("msaa", std::vector<int>{1});
        config.reference = find_mode(c.value("reference", reference_mode().name));
        if (!config.reference) throw Error(path, 0, "unknown reference mode '" + c.at("reference").dump() + "'");
        for (const auto& m : c.at("modes")) {
            const ModeSpec* spec = find_mode(m.at("name").get<std::string>());
            if (!spec) throw Error(path, 0, "unknown mode '" + m.at("name").get<std::string>() + "'");
            config.modes.push_back({spec, m.value("max_lights", 0)});
        }

        for (const auto& s : j.at("light_sets"))
            report.light_sets.push_back({s.at("lights").get<int>(), s.at("radius").get<float>(),
                                         s.at("lights_per_pixel").get<double>(), s.value("max_lights_per_pixel", 0),
                                         s.value("covered_fraction", 0.0)});
        for (const auto& r : j.at("results")) {
            ModeResult result;
            result.mode = find_mode(r.at("mode").get<std::string>());
            if (!result.mode) throw Error(path, 0, "unknown mode '" + r.at("mode").get<std::string>() + "'");
            result.lights = r.at("lights").get<int>();
            result.skipped = r.at("skipped").get<bool>();
            result.environment = r.value("environment", std::string());
            result.shadows = r.value("shadows", true);
            result.shadows_axis = config.shadows.size() > 1;
            result.aa = r.value("aa", std::string("none")) == "fxaa" ? AntiAliasing::Fxaa : AntiAliasing::None;
            result.aa_axis = config.aa.size() > 1;
            result.msaa = r.value("msaa", 1);
            result.msaa_axis = config.msaa.size() > 1;
            if (!result.skipped) {
                result.shadow_cascades = r.value("shadow_cascades", 0);
                result.shadow_map_bytes = r.value("shadow_map_bytes", std::size_t(0));
                result.shadowed_local_lights = r.value("shadowed_local_lights", 0);
                result.shadow_faces = r.value("shadow_faces", 0);
                result.msaa_edge_pixels = r.value("msaa_edge_pixels", std::size_t(0));
                if (r.contains("memory")) {
                    const auto& m = r.at("memory");
                    auto bytes = [&](const char* key) { return m.value(key, std::size_t(0)); };
                    result.memory = {.color = bytes("color_bytes"),
                                     .depth = bytes("depth_bytes"),
                                     .post = bytes("post_bytes"),
                                     .gbuffer = bytes("gbuffer_bytes"),
                                     .light_accumulation = bytes("light_accumulation_bytes"),
                                     .light_lists = bytes("light_list_bytes"),
                                     .shadow_maps = bytes("shadow_map_bytes"),
                                     .written = bytes("written_bytes_per_frame"),
                                     .read = bytes("read_bytes_per_frame")};
                }
                result.frame_ms = summary_from(r.at("frame_ms"));
                result.frame_samples_ms = r.at("frame_ms").value("samples", std::vector<double>{});
                result.gpu_ms = summary_from(r.at("gpu_ms"));
                const auto& passes = r.at("gpu_ms").at("passes");
                std::vector<std::string> order = r.at("gpu_ms").value("pass_order", std::vector<std::string>{});
                if (order.empty())
                    for (const auto& item : passes.items()) order.push_back(item.key());
                for (const std::string& name : order) {
                    const auto& p = passes.at(name);
                    result.passes.push_back({name, p.value("samples", std::vector<double>{}), summary_from(p)});
                }
                if (r.at("speedup_vs_forward").is_number()) result.speedup = r.at("speedup_vs_forward").get<double>();
                if (r.at("speedup_unchecked").is_number())
                    result.speedup_unchecked = r.at("speedup_unchecked").get<double>();
                const auto& image = r.at("image");
                result.image.hash = std::stoull(image.at("hash_fnv1a64").get<std::string>(), nullptr, 16);
                result.image.reference = image.at("reference").get<bool>();
                result.image.max_diff = image.at("max_diff").get<int>();
                result.image.mean_diff = image.value("mean_signed_diff", 0.0);
                result.image.fraction_over_2 = image.at("fraction_over_2").get<double>();
                result.image.fraction_over_tol = image.value("fraction_over_tolerance", 0.0);
                result.image.matches = image.at("matches").get<bool>();
                if (r.contains("light_lists")) {
                    const auto& l = r.at("light_lists");
                    result.light_lists = {.culled = true,
                                          .max_list = l.value("longest", std::size_t(0)),
                                          .entries = l.value("entries", std::size_t(0)),
                                          .capacity = l.value("capacity", std::size_t(0)),
                                          .overflowed_cells = l.value("overflowed_cells_max", std::size_t(0)),
                                          .overflowed_frames = l.value("overflowed_frames", 0),
                                          .grown = l.value("grown_frames", 0),
                                          .tested_per_pixel = l.value("tested_per_pixel", 0.0)};
                }
            }
            report.results.push_back(std::move(result));
        }
        return report;
    } catch (const nlohmann::json::exception& e) {
        throw Error(path, 0, std::string("not a lucerna bench JSON: ") + e.what());
    }
}

}  // namespace lucerna::bench
