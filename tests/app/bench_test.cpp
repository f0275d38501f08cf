// `lucerna bench` end to end: --quick writes valid JSON and CSV with a 0-light floor row, deferred's image equals
// forward's within its tolerance, light limits skip rows, bad options and unwritable outputs fail before the run,
// and scripts/plot_bench.py draws runs (skipped when matplotlib is missing). Timing values are never asserted (only
// their structure: counts, min <= median <= max); they depend on the machine.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "assets/image_io.hpp"
#include "support/test_support.hpp"

namespace lucerna::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string read_text(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::stringstream s(text);
    for (std::string part; std::getline(s, part, separator);) parts.push_back(part);
    if (!text.empty() && text.back() == separator) parts.emplace_back();
    return parts;
}

void expect_summary(const json& s, int count, const std::string& what) {
    ASSERT_TRUE(s.is_object()) << what;
    EXPECT_EQ(s.at("count").get<int>(), count) << what;
    EXPECT_LE(s.at("min").get<double>(), s.at("median").get<double>()) << what;
    EXPECT_LE(s.at("median").get<double>(), s.at("max").get<double>()) << what;
    EXPECT_GE(s.at("min").get<double>(), 0.0) << what;
}

void check_table(const std::string& out) {
    for (const char* text : {"GL: ", "CPU: ", "LP_NUM_THREADS", "commit ", "320x180", "speed-up", "image vs forward",
                             "reference", "GPU time per pass", "gbuffer", "Image tolerances", "Command: lucerna bench"})
        EXPECT_NE(out.find(text), std::string::npos) << "missing '" << text << "' in:\n" << out;
}

void check_json(const fs::path& path) {
    const json j = json::parse(read_text(path));  // throws (fails the test) if invalid

    EXPECT_EQ(j.at("tool"), "lucerna bench");
    EXPECT_FALSE(j.at("environment").at("gl_renderer").get<std::string>().empty());
    EXPECT_FALSE(j.at("environment").at("gl_version").get<std::string>().empty());
    EXPECT_FALSE(j.at("environment").at("cpu").get<std::string>().empty());
    EXPECT_FALSE(j.at("environment").at("commit").get<std::string>().empty());
    const json& config = j.at("config");
    EXPECT_EQ(config.at("width"), 320);
    EXPECT_EQ(config.at("height"), 180);
    EXPECT_EQ(config.at("frames"), 3);
    EXPECT_EQ(config.at("warmup"), 1);
    EXPECT_EQ(config.at("lights"), json::array({0, 1, 16, 64}));
    EXPECT_EQ(config.at("scene"), "demo");

    // Same seed, same radius: each light set extends the previous one, so coverage never shrinks.
    const json& sets = j.at("light_sets");
    ASSERT_EQ(sets.size(), 4u);
    // The floor: no point lights, so none reaches any pixel.
    EXPECT_EQ(sets[0].at("lights"), 0);
    EXPECT_EQ(sets[0].at("lights_per_pixel"), 0.0);
    EXPECT_EQ(sets[0].at("max_lights_per_pixel"), 0);
    EXPECT_GT(sets[0].at("covered_fraction").get<double>(), 0.1);
    double previous = -1;
    for (const json& s : sets) {
        if (s.at("lights") == 0) continue;
        const double per_pixel = s.at("lights_per_pixel").get<double>();
        EXPECT_GE(per_pixel, previous);
        EXPECT_LE(per_pixel, s.at("lights").get<double>());
        EXPECT_LE(s.at("max_lights_per_pixel").get<int>(), s.at("lights").get<int>());
        EXPECT_GT(s.at("covered_fraction").get<double>(), 0.1);  // the demo fills most of the frame
        EXPECT_GT(s.at("radius").get<double>(), 0.0);
        previous = per_pixel;
    }
    EXPECT_GT(sets.back().at("lights_per_pixel").get<double>(), 1.0);

    const json& results = j.at("results");
    ASSERT_EQ(results.size(), 12u);  // 3 modes x 4 light counts
    std::set<std::string> modes;
    std::map<std::string, double> floor;
    for (const json& r : results)
        if (r.at("lights") == 0) floor[r.at("mode").get<std::string>()] = r.at("frame_ms").at("median").get<double>();
    EXPECT_EQ(floor.size(), 3u) << "every mode has a floor row";
    for (const json& r : results) {
        const std::string what = r.at("mode").get<std::string>() + " @ " + std::to_string(r.at("lights").get<int>());
        modes.insert(r.at("mode").get<std::string>());
        ASSERT_FALSE(r.at("skipped").get<bool>()) << what;
        expect_summary(r.at("frame_ms"), 3, what + " frame");
        EXPECT_EQ(r.at("frame_ms").at("samples").size(), 3u) << what;
        expect_summary(r.at("gpu_ms"), 3, what + " gpu");
        // "Over the floor": this row's median minus its mode's 0-light median; null on the floor row itself.
        const json& over = r.at("frame_ms").at("over_floor");
        if (r.at("lights") == 0) {
            EXPECT_TRUE(over.is_null()) << what;
        } else {
            ASSERT_TRUE(over.is_number()) << what;
            EXPECT_NEAR(over.get<double>(),
                        r.at("frame_ms").at("median").get<double>() - floor.at(r.at("mode").get<std::string>()), 1e-9)
                << what;
        }
        EXPECT_FALSE(r.at("gpu_ms").at("passes").empty()) << what;
        const json& image = r.at("image");
        EXPECT_EQ(image.at("hash_fnv1a64").get<std::string>().size(), 16u) << what;
        if (r.at("mode") == "forward") {
            EXPECT_TRUE(image.at("reference").get<bool>()) << what;
            EXPECT_EQ(image.at("max_diff"), 0) << what;
            EXPECT_EQ(r.at("speedup_vs_forward"), 1.0) << what;
        }
        if (r.at("mode") == "deferred") {
            // The image-equality column: deferred must give forward's picture (tests/gl/deferred_parity_test.cpp's
            // tolerance, stated per mode in the JSON) for the speed-up to count.
            EXPECT_TRUE(image.at("matches").get<bool>()) << what << ": " << image.dump();
            EXPECT_LE(image.at("fraction_over_tolerance").get<double>(), 0.001) << what;
            EXPECT_LE(image.at("fraction_over_2").get<double>(), 0.001) << what;
            EXPECT_TRUE(r.at("speedup_vs_forward").is_number()) << what;
            for (const char* pass : {"gbuffer", "lights", "compose"})
                EXPECT_TRUE(r.at("gpu_ms").at("passes").contains(pass)) << what << " lacks pass " << pass;
        }
    }
    EXPECT_EQ(modes, (std::set<std::string>{"forward", "forward-multipass", "deferred"}));
    for (const json& m : config.at("modes")) {
        EXPECT_TRUE(m.at("tolerance").contains("channel")) << m.dump();
        EXPECT_EQ(m.at("plot_colour").get<std::string>().size(), 7u) << m.dump();  // "#rrggbb"
    }
}

void check_csv(const fs::path& path) {
    const std::vector<std::string> lines = split(read_text(path), '\n');
    ASSERT_EQ(lines.size(), 1u + 12u + 1u) << "header, 12 rows, final newline";
    EXPECT_TRUE(lines.back().empty());
    const std::vector<std::string> header = split(lines[0], ',');
    for (const char* column :
         {"scene", "mode", "lights", "lights_per_pixel", "frame_median_ms", "frame_over_floor_ms", "gpu_median_ms",
          "gpu_gbuffer_median_ms", "speedup_vs_forward", "image_hash", "image_max_diff", "image_matches"})
        EXPECT_NE(std::find(header.begin(), header.end(), column), header.end()) << column;
    const auto col = [&](const char* name) {
        return std::size_t(std::find(header.begin(), header.end(), name) - header.begin());
    };
    for (std::size_t i = 1; i + 1 < lines.size(); ++i) {
        const std::vector<std::string> fields = split(lines[i], ',');
        ASSERT_EQ(fields.size(), header.size()) << lines[i];
        EXPECT_EQ(fields[col("scene")], "demo");
        EXPECT_FALSE(fields[col("frame_median_ms")].empty()) << lines[i];
        EXPECT_EQ(fields[col("frame_over_floor_ms")].empty(), fields[col("lights")] == "0") << lines[i];
        if (fields[col("mode")] == "deferred") {
            EXPECT_EQ(fields[col("image_matches")], "1") << lines[i];
        }
        if (fields[col("mode")] == "forward") {
            EXPECT_EQ(fields[col("image_max_diff")], "0") << lines[i];
        }
    }
}

// The python that `lucerna bench --plot` uses (src/app/bench/plot_script.cpp), and whether it has matplotlib.
std::string python() {
    return fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}
std::string plot_script() {
    return std::string("'") + LUCERNA_SOURCE_DIR + "/scripts/plot_bench.py'";
}
bool have_matplotlib() {
    return run_command(python() + " " + plot_script() + " --check").exit_code == 0;
}
// Skips (never passes) the test when the plot script cannot run.
#define REQUIRE_MATPLOTLIB()                                                                                           \
    do {                                                                                                               \
        if (!have_matplotlib()) GTEST_SKIP() << python() << " has no matplotlib (apt-get install python3-matplotlib)"; \
    } while (0)

// A matplotlib PNG of the runs: readable, not blank, and the modes' colours (src/app/bench/bench_modes.cpp, passed
// through the JSON) drawn in quantity. Anti-aliasing blends edges, so colours match within a few steps.
void check_plot_png(const fs::path& path) {
    Diagnostics diagnostics;
    const std::optional<Image> plot = load_image(path.string(), diagnostics);
    ASSERT_TRUE(plot.has_value()) << "the plot is not a readable PNG";
    EXPECT_GE(plot->width, 600);
    EXPECT_GE(plot->height, 400);
    for (std::uint32_t colour : {0x1f77b4u, 0xff7f0eu, 0x2ca02cu}) {
        std::size_t count = 0;
        for (int y = 0; y < plot->height; ++y)
            for (int x = 0; x < plot->width; ++x) {
                const std::uint8_t* p = plot->at(x, y);
                count += std::abs(p[0] - int(colour >> 16)) <= 6 && std::abs(p[1] - int((colour >> 8) & 0xff)) <= 6 &&
                         std::abs(p[2] - int(colour & 0xff)) <= 6;
            }
        EXPECT_GT(count, 200u) << std::hex << colour;
    }
}

// The CI smoke run: one --quick run (seconds on llvmpipe), every output checked.
TEST(BenchCli, QuickRunWritesTableJsonAndCsvWithAFloorRow) {
    const auto dir = temp_dir("bench_quick");
    const CommandResult r = run_command(lucerna_exe() + " bench --quick --no-progress --json '" +
                                        (dir / "out.json").string() + "' --csv '" + (dir / "out.csv").string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    {
        SCOPED_TRACE("table");
        check_table(r.output);
        EXPECT_NE(r.output.find("ms over 0 lights"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("floor"), std::string::npos) << r.output;
    }
    {
        SCOPED_TRACE("json");
        check_json(dir / "out.json");
    }
    {
        SCOPED_TRACE("csv");
        check_csv(dir / "out.csv");
    }
}

TEST(BenchCli, LightLimitSkipsMultipassAndModesKeepRegistryOrder) {
    const auto dir = temp_dir("bench_limit");
    const CommandResult r = run_command(lucerna_exe() + " bench --quick --no-progress --size 64x36 --lights 4,1 " +
                                        "--modes forward-multipass,forward --max-lights-multipass 1 --json '" +
                                        (dir / "out.json").string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("skipped"), std::string::npos) << r.output;
    const json j = json::parse(read_text(dir / "out.json"));
    EXPECT_EQ(j.at("config").at("lights"), json::array({1, 4}));
    const json& results = j.at("results");
    ASSERT_EQ(results.size(), 4u);
    EXPECT_EQ(results[0].at("mode"), "forward");
    EXPECT_EQ(results[1].at("mode"), "forward-multipass");
    EXPECT_FALSE(results[1].at("skipped").get<bool>());
    EXPECT_EQ(results[3].at("mode"), "forward-multipass");
    EXPECT_EQ(results[3].at("lights"), 4);
    EXPECT_TRUE(results[3].at("skipped").get<bool>());
}

TEST(BenchCli, LightsPerPixelChoosesTheRadius) {
    const auto dir = temp_dir("bench_per_pixel");
    const CommandResult r =
        run_command(lucerna_exe() + " bench --quick --no-progress --size 160x90 --lights 16,64 " +
                    "--modes forward,deferred --lights-per-pixel 2 --json '" + (dir / "out.json").string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const json j = json::parse(read_text(dir / "out.json"));
    const json& sets = j.at("light_sets");
    ASSERT_EQ(sets.size(), 2u);
    for (const json& s : sets) EXPECT_NEAR(s.at("lights_per_pixel").get<double>(), 2.0, 0.25) << s.dump();
    EXPECT_LT(sets[1].at("radius").get<double>(), sets[0].at("radius").get<double>());
}

// Culled modes report their light lists per row (table, JSON, CSV); a 0-light row runs no culling.
TEST(BenchCli, CulledModesReportTheirLightLists) {
    const auto dir = temp_dir("bench_light_lists");
    const CommandResult r = run_command(lucerna_exe() + " bench --quick --no-progress --size 160x90 --lights 0,64 " +
                                        "--modes forward,tiled-forward,clustered-deferred --json '" +
                                        (dir / "out.json").string() + "' --csv '" + (dir / "out.csv").string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("Light lists"), std::string::npos) << r.output;
    const json j = json::parse(read_text(dir / "out.json"));
    int culled_rows = 0;
    for (const json& row : j.at("results")) {
        const bool culled = row.at("mode") != "forward" && row.at("lights").get<int>() > 0;
        EXPECT_EQ(row.contains("light_lists"), culled) << row.dump();
        if (!culled) continue;
        ++culled_rows;
        const json& l = row.at("light_lists");
        EXPECT_GT(l.at("longest").get<int>(), 0) << l.dump();
        EXPECT_LE(l.at("entries").get<long>(), l.at("capacity").get<long>()) << l.dump();
        EXPECT_GE(l.at("overflowed_cells_max").get<long>(), 0);
    }
    EXPECT_EQ(culled_rows, 2);
    const std::vector<std::string> lines = split(read_text(dir / "out.csv"), '\n');
    ASSERT_FALSE(lines.empty());
    EXPECT_NE(lines[0].find("light_list_overflowed_cells_max"), std::string::npos) << lines[0];
}

// --replot reads a run's JSON back: the same table, and the JSON it writes again equals the original.
TEST(BenchCli, ReplotReproducesTheRun) {
    const auto dir = temp_dir("bench_replot");
    const CommandResult run =
        run_command(lucerna_exe() + " bench --quick --no-progress --size 64x36 --lights 1,4 --json '" +
                    (dir / "a.json").string() + "'");
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const CommandResult replot =
        run_command(lucerna_exe() + " bench --replot '" + (dir / "a.json").string() + "' --json '" +
                    (dir / "b.json").string() + "' --csv '" + (dir / "b.csv").string() + "'");
    ASSERT_EQ(replot.exit_code, 0) << replot.output;
    EXPECT_EQ(json::parse(read_text(dir / "a.json")), json::parse(read_text(dir / "b.json")));
    // The tables (everything from the column header on) are the same text.
    const auto table = [](const std::string& out) { return out.substr(std::min(out.find("\nlights "), out.size())); };
    EXPECT_EQ(table(run.output), table(replot.output));
    EXPECT_TRUE(fs::exists(dir / "b.csv"));

    const CommandResult bad = run_command(lucerna_exe() + " bench --replot '" + (dir / "b.csv").string() + "'");
    EXPECT_NE(bad.exit_code, 0);
    EXPECT_NE(bad.output.find("not a lucerna bench JSON"), std::string::npos) << bad.output;
}

// GPU time per pass only for the passes a row's frames ran (the frame plan's steps): deferred-type rows of the demo
// (no transparent or emissive material) run no forward or transparent pass and show "-" there, in the table; the
// JSON lists exactly the passes that ran (the issue: "identical forward and transparent columns" in every
// deferred-type row, from empty passes that were timed anyway).
TEST(BenchCli, PassTimesOnlyForPassesThatRan) {
    const auto dir = temp_dir("bench_passes");
    const CommandResult r = run_command(lucerna_exe() + " bench --quick --no-progress --size 96x54 --lights 0,16 " +
                                        "--modes forward,deferred,tiled-deferred,clustered-forward --json '" +
                                        (dir / "out.json").string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // The demo's moon casts shadows: every row draws the shadow map first.
    const std::map<std::pair<std::string, int>, std::vector<std::string>> expected{
        {{"forward", 0}, {"shadows", "forward"}},
        {{"forward", 16}, {"shadows", "forward"}},
        {{"deferred", 0}, {"shadows", "gbuffer", "lights", "compose"}},
        {{"deferred", 16}, {"shadows", "gbuffer", "lights", "compose"}},
        // Without point lights a culled mode runs as its plain form (no culling).
        {{"tiled-deferred", 0}, {"shadows", "gbuffer", "lights", "compose"}},
        {{"tiled-deferred", 16}, {"shadows", "gbuffer", "light-cull", "compose"}},
        {{"clustered-forward", 0}, {"shadows", "forward"}},
        // Tight clusters (no transparent meshes) are bounded by the pre-pass's depth.
        {{"clustered-forward", 16}, {"shadows", "depth-prepass", "light-cull", "forward"}},
    };
    const json j = json::parse(read_text(dir / "out.json"));
    ASSERT_EQ(j.at("results").size(), expected.size());
    for (const json& row : j.at("results")) {
        const auto key = std::make_pair(row.at("mode").get<std::string>(), row.at("lights").get<int>());
        const json& gpu = row.at("gpu_ms");
        EXPECT_EQ(gpu.at("pass_order").get<std::vector<std::string>>(), expected.at(key)) << row.dump();
        EXPECT_EQ(gpu.at("passes").size(), expected.at(key).size()) << gpu.at("passes").dump();
    }
    // The table: the pass columns after "lights  mode", one row per mode and light count.
    const std::size_t start = r.output.find("GPU time per pass");
    ASSERT_NE(start, std::string::npos) << r.output;
    std::vector<std::string> lines = split(r.output.substr(start), '\n');
    ASSERT_GT(lines.size(), 3u + expected.size());
    std::vector<std::string> header;
    std::stringstream words(lines[1]);
    for (std::string word; words >> word;) header.push_back(word);
    for (std::size_t i = 3; i < 3 + expected.size(); ++i) {
        // Cells are "-" or "median [min-max]": split on two or more spaces.
        std::vector<std::string> cells;
        std::string cell;
        const std::string& line = lines[i];
        for (std::size_t c = 0; c < line.size(); ++c) {
            if (line[c] == ' ' && (c + 1 < line.size() && line[c + 1] == ' ')) {
                if (!cell.empty()) cells.push_back(cell);
                cell.clear();
                while (c + 1 < line.size() && line[c + 1] == ' ') ++c;
            } else {
                cell += line[c];
            }
        }
        if (!cell.empty()) cells.push_back(cell);
        ASSERT_EQ(cells.size(), header.size()) << line;
        const std::vector<std::string>& ran = expected.at({cells[1], std::stoi(cells[0])});
        for (std::size_t c = 2; c < header.size(); ++c) {
            const bool did = std::find(ran.begin(), ran.end(), header[c]) != ran.end();
            EXPECT_EQ(cells[c] == "-", !did) << header[c] << " in: " << line;
        }
    }
}

// --reference MODE: images are checked against that mode's, and forward is not rendered at all when it is not
// one of --modes (at 16,384 lights the forward reference frame was most of a run). The mode compared with itself
// is the reference row; the others keep their own tolerance; the header, JSON and CSV name the reference.
TEST(BenchCli, ReferenceModeReplacesForwardInTheImageCheck) {
    const auto dir = temp_dir("bench_reference");
    const CommandResult r =
        run_command(lucerna_exe() + " bench --quick --no-progress --size 96x54 --lights 0,16 " +
                    "--modes tiled-deferred,deferred --reference deferred --save-images '" + (dir / "img").string() +
                    "' --json '" + (dir / "out.json").string() + "' --csv '" + (dir / "out.csv").string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("Reference: deferred"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("image vs deferred"), std::string::npos) << r.output;
    const json j = json::parse(read_text(dir / "out.json"));
    EXPECT_EQ(j.at("config").at("reference"), "deferred");
    ASSERT_EQ(j.at("results").size(), 4u);
    for (const json& row : j.at("results")) {
        const bool reference = row.at("mode") == "deferred";
        EXPECT_EQ(row.at("image").at("reference").get<bool>(), reference) << row.dump();
        EXPECT_TRUE(row.at("image").at("matches").get<bool>()) << row.at("image").dump();
        if (reference) {
            EXPECT_EQ(row.at("image").at("max_diff"), 0);
        }
    }
    // Only the modes asked for were rendered: no forward image at any light count.
    for (const auto& entry : fs::directory_iterator(dir / "img"))
        EXPECT_EQ(entry.path().filename().string().find("forward"), std::string::npos) << entry.path();
    EXPECT_TRUE(fs::exists(dir / "img" / "demo_16_deferred.png"));
    EXPECT_TRUE(fs::exists(dir / "img" / "demo_16_tiled-deferred.png"));
    const std::vector<std::string> lines = split(read_text(dir / "out.csv"), '\n');
    ASSERT_GE(lines.size(), 2u);
    const std::vector<std::string> header = split(lines[0], ','), first = split(lines[1], ',');
    const auto column = std::find(header.begin(), header.end(), "image_reference");
    ASSERT_NE(column, header.end()) << lines[0];
    ASSERT_EQ(first.size(), header.size()) << lines[1];
    EXPECT_EQ(first[std::size_t(column - header.begin())], "deferred") << lines[1];
    // The saved run reads back with its reference.
    const CommandResult replot = run_command(lucerna_exe() + " bench --replot '" + (dir / "out.json").string() + "'");
    ASSERT_EQ(replot.exit_code, 0) << replot.output;
    EXPECT_NE(replot.output.find("image vs deferred"), std::string::npos) << replot.output;

    // Forward checked against another mode takes that mode's tolerance (its own is "identical").
    const CommandResult with_forward =
        run_command(lucerna_exe() + " bench --quick --no-progress --size 96x54 --lights 16 " +
                    "--modes forward,deferred --reference deferred --json '" + (dir / "fwd.json").string() + "'");
    ASSERT_EQ(with_forward.exit_code, 0) << with_forward.output;
    for (const json& row : json::parse(read_text(dir / "fwd.json")).at("results"))
        EXPECT_TRUE(row.at("image").at("matches").get<bool>()) << row.dump();

    const CommandResult bad = run_command(lucerna_exe() + " bench --quick --no-progress --reference nosuch");
    EXPECT_EQ(bad.exit_code, 2) << bad.output;
    EXPECT_NE(bad.output.find("--reference: unknown mode 'nosuch'"), std::string::npos) << bad.output;
    const CommandResult limited = run_command(lucerna_exe() +
                                              " bench --quick --no-progress --lights 1,2048 --reference "
                                              "forward-multipass");
    EXPECT_EQ(limited.exit_code, 2) << limited.output;
    EXPECT_NE(limited.output.find("runs only up to 1024 lights"), std::string::npos) << limited.output;
}

// The JSON and CSV are written (complete, atomically) after each light count: a run stopped during its second,
// slow light count leaves valid files with the first, which --replot reads. (Before, nothing was written.)
TEST(BenchCli, StoppedRunKeepsTheLightCountsThatFinished) {
    const auto dir = temp_dir("bench_stopped");
    const fs::path out = dir / "out.json", csv = dir / "out.csv";
    // 65,536 lights at 320x180 in forward takes many seconds per frame on llvmpipe: the run is stopped there.
    const std::string bench = lucerna_exe() +
                              " bench --no-progress --size 320x180 --lights 1,65536 --modes forward,deferred "
                              "--frames 20 --warmup 0 --json '" +
                              out.string() + "' --csv '" + csv.string() + "'";
    const CommandResult r =
        run_command("(" + bench + " >/dev/null 2>&1 & pid=$!; i=0; while [ ! -s '" + out.string() +
                    "' ] && [ $i -lt 600 ]; do sleep 0.1; i=$((i+1)); done; " + "kill $pid; wait $pid; echo killed)");
    ASSERT_NE(r.output.find("killed"), std::string::npos) << r.output;
    ASSERT_TRUE(fs::exists(out)) << "no JSON after the first light count";
    const json j = json::parse(read_text(out));
    EXPECT_FALSE(j.at("complete").get<bool>());
    EXPECT_EQ(j.at("config").at("lights"), json::array({1, 65536}));
    ASSERT_EQ(j.at("light_sets").size(), 1u);
    ASSERT_EQ(j.at("results").size(), 2u);
    for (const json& row : j.at("results")) {
        EXPECT_EQ(row.at("lights"), 1);
        expect_summary(row.at("frame_ms"), 20, row.at("mode").get<std::string>());
    }
    const std::vector<std::string> lines = split(read_text(csv), '\n');
    EXPECT_EQ(lines.size(), 1u + 2u + 1u) << "header, 2 rows, final newline";
    for (const auto& entry : fs::directory_iterator(dir))
        EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
    const CommandResult replot = run_command(lucerna_exe() + " bench --replot '" + out.string() + "'");
    ASSERT_EQ(replot.exit_code, 0) << replot.output;
    EXPECT_NE(replot.output.find("Incomplete"), std::string::npos) << replot.output;
}

// --shadows on,off and --environment none,studio are axes: every mode runs under each combination, interleaved,
// each row named by its label, compared with its own variant's floor and forward, and the shadow table pairs each
// "+shadows" row with its "-shadows" twin. The shadows must change the picture (the demo's sun casts them).
TEST(BenchCli, ShadowsAndEnvironmentAreAxes) {
    const auto dir = temp_dir("bench_axes");
    const CommandResult r = run_command(lucerna_exe() + " bench --quick --no-progress --size 160x90 --lights 0,4 " +
                                        "--modes forward,deferred --shadows off,on --environment none,studio --json '" +
                                        (dir / "out.json").string() + "' --csv '" + (dir / "out.csv").string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* text : {"Shadows: every mode with and without", "Shadows (--shadows on,off", "forward +shadows",
                             "deferred -shadows", "forward +studio +shadows", "deferred +studio -shadows"})
        EXPECT_NE(r.output.find(text), std::string::npos) << "missing '" << text << "' in:\n" << r.output;
    const json j = json::parse(read_text(dir / "out.json"));
    EXPECT_EQ(j.at("config").at("shadows"), json::array({"on", "off"}));  // on first, whatever the order given
    const json& results = j.at("results");
    ASSERT_EQ(results.size(), 16u);  // 2 light counts x 2 environments x 2 shadows x 2 modes
    std::map<std::string, const json*> by_label;
    for (const json& row : results) {
        const std::string label =
            row.at("label").get<std::string>() + " " + std::to_string(row.at("lights").get<int>());
        EXPECT_TRUE(by_label.emplace(label, &row).second) << "two rows named " << label;
        const bool on = row.at("shadows").get<bool>();
        EXPECT_EQ(row.at("shadow_map_bytes").get<std::size_t>() > 0, on) << label;
        EXPECT_EQ(row.at("gpu_ms").at("passes").contains("shadows"), on) << label;
        EXPECT_TRUE(row.at("image").at("matches").get<bool>()) << label;  // against forward of the same variant
        if (row.at("lights").get<int>() > 0) {
            EXPECT_TRUE(row.at("frame_ms").at("over_floor").is_number()) << label;
        }
    }
    for (const char* label : {"forward", "forward +studio"}) {
        const std::string base = label;
        ASSERT_TRUE(by_label.count(base + " +shadows 4") && by_label.count(base + " -shadows 4")) << base;
        EXPECT_NE(by_label[base + " +shadows 4"]->at("image").at("hash_fnv1a64"),
                  by_label[base + " -shadows 4"]->at("image").at("hash_fnv1a64"))
            << base << ": shadows on and off rendered the same picture";
    }
    const std::vector<std::string> lines = split(read_text(dir / "out.csv"), '\n');
    ASSERT_GE(lines.size(), 17u);
    EXPECT_NE(lines[0].find(",shadows,shadow_cascades,shadow_map_bytes"), std::string::npos) << lines[0];
}

// --aa none,fxaa is an axis too: every mode with and without FXAA, interleaved; the fxaa step is timed only in the
// "+fxaa" rows, their pictures differ from the unfiltered ones, and each is checked against forward's of its kind.
TEST(BenchCli, AntiAliasingIsAnAxis) {
    const auto dir = temp_dir("bench_aa");
    const CommandResult r = run_command(lucerna_exe() + " bench --quick --no-progress --size 160x90 --lights 0 " +
                                        "--modes forward,deferred --aa fxaa,none --json '" +
                                        (dir / "out.json").string() + "' --csv '" + (dir / "out.csv").string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* text : {"forward +fxaa", "deferred -fxaa", "+fxaa rows: at least 0.5%"})
        EXPECT_NE(r.output.find(text), std::string::npos) << "missing '" << text << "' in:\n" << r.output;
    const json j = json::parse(read_text(dir / "out.json"));
    EXPECT_EQ(j.at("config").at("aa"), json::array({"none", "fxaa"}));  // none first, whatever the order given
    const json& results = j.at("results");
    ASSERT_EQ(results.size(), 4u);
    std::map<std::string, std::string> hashes;
    for (const json& row : results) {
        const std::string label = row.at("label").get<std::string>();
        const bool fxaa = row.at("aa") == "fxaa";
        EXPECT_EQ(label.find(fxaa ? "+fxaa" : "-fxaa") != std::string::npos, true) << label;
        EXPECT_EQ(row.at("gpu_ms").at("passes").contains("fxaa"), fxaa) << label;
        EXPECT_TRUE(row.at("image").at("matches").get<bool>()) << label;
        hashes[label] = row.at("image").at("hash_fnv1a64").dump();
    }
    EXPECT_NE(hashes["forward +fxaa"], hashes["forward -fxaa"]) << "FXAA changed nothing";
    const std::vector<std::string> lines = split(read_text(dir / "out.csv"), '\n');
    ASSERT_GE(lines.size(), 5u);
    EXPECT_NE(lines[0].find(",aa"), std::string::npos) << lines[0];
}

// --msaa 1,4 is an axis: every mode at each sample count, interleaved, checked against forward's picture at the same
// count; each row carries its memory (the multisampled targets are 4x larger; deferred's G-buffer counts, forward's
// has none) and deferred MSAA rows the pixels shaded per sample; the Memory table compares each row with its
// MSAA-1 twin.
TEST(BenchCli, MsaaIsAnAxisWithAMemoryReport) {
    const auto dir = temp_dir("bench_msaa");
    const CommandResult r = run_command(lucerna_exe() + " bench --quick --no-progress --size 160x90 --lights 16 " +
                                        "--modes forward,deferred --msaa 4,1 --json '" + (dir / "out.json").string() +
                                        "' --csv '" + (dir / "out.csv").string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* text : {"forward msaa4", "deferred msaa1", "Memory (targets", "x msaa 1", "msaa rows: at least"})
        EXPECT_NE(r.output.find(text), std::string::npos) << "missing '" << text << "' in:\n" << r.output;
    const json j = json::parse(read_text(dir / "out.json"));
    EXPECT_EQ(j.at("config").at("msaa"), json::array({1, 4}));  // ascending, whatever the order given
    std::map<std::string, json> rows;
    for (const json& row : j.at("results")) {
        rows[row.at("label").get<std::string>()] = row;
        EXPECT_TRUE(row.at("image").at("matches").get<bool>()) << row.at("label");
    }
    ASSERT_EQ(rows.size(), 4u);
    const auto bytes = [&](const char* label, const char* key) {
        return rows[label].at("memory").at(key).get<std::size_t>();
    };
    // 160x90: the forward MSAA-4 target adds 4 samples of sRGB8 colour (4 B) and depth-stencil (8 B) per pixel.
    EXPECT_EQ(bytes("forward msaa4", "color_bytes") - bytes("forward msaa1", "color_bytes"), 160u * 90u * 4u * 4u);
    EXPECT_EQ(bytes("forward msaa1", "gbuffer_bytes"), 0u);
    EXPECT_EQ(bytes("deferred msaa4", "gbuffer_bytes"), 4u * bytes("deferred msaa1", "gbuffer_bytes"));
    EXPECT_GT(bytes("deferred msaa1", "gbuffer_bytes"), 0u);
    EXPECT_GT(bytes("deferred msaa4", "written_bytes_per_frame"), bytes("deferred msaa1", "written_bytes_per_frame"));
    EXPECT_GT(rows["deferred msaa4"].at("msaa_edge_pixels").get<std::size_t>(), 0u);
    EXPECT_EQ(rows["deferred msaa1"].at("msaa_edge_pixels").get<std::size_t>(), 0u);
    EXPECT_TRUE(rows["deferred msaa4"].at("gpu_ms").at("passes").contains("compose-edges"));
    const std::vector<std::string> lines = split(read_text(dir / "out.csv"), '\n');
    ASSERT_GE(lines.size(), 5u);
    EXPECT_NE(lines[0].find(",msaa,memory_total_bytes"), std::string::npos) << lines[0];
    // A count the driver does not offer is a usage error naming what it offers (llvmpipe: 1 and 4).
    const CommandResult eight =
        run_command(lucerna_exe() + " bench --quick --no-progress --size 64x36 --lights 0 --modes forward --msaa 8");
    if (eight.exit_code != 0) {
        EXPECT_NE(eight.output.find("this driver offers"), std::string::npos) << eight.output;
    }
}

// The oracle (exact per-pixel lists): its picture matches, its lists are the exact lights per pixel, every culled
// mode's lists hold at least those, each culled row gets its efficiency against it, and it skips MSAA rows.
TEST(BenchCli, OracleGivesCulledModesTheirEfficiency) {
    const auto dir = temp_dir("bench_oracle");
    const CommandResult r =
        run_command(lucerna_exe() + " bench --quick --no-progress --size 160x90 --lights 0,64 " +
                    "--lights-per-pixel 4 --modes tiled-forward,clustered-deferred,oracle " + "--msaa 1,4 --json '" +
                    (dir / "out.json").string() + "' --csv '" + (dir / "out.csv").string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* text : {"Culling against the oracle", "efficiency", "tested/px", "(single-sampled only)"})
        EXPECT_NE(r.output.find(text), std::string::npos) << "missing '" << text << "' in:\n" << r.output;
    const json j = json::parse(read_text(dir / "out.json"));
    double exact = 0;
    for (const json& set : j.at("light_sets"))
        if (set.at("lights") == 64) exact = set.at("lights_per_pixel").get<double>();
    ASSERT_GT(exact, 2.0);
    std::map<std::string, json> rows;
    for (const json& row : j.at("results"))
        if (row.at("lights") == 64) rows[row.at("label").get<std::string>()] = row;
    ASSERT_TRUE(rows.count("oracle msaa4"));
    EXPECT_TRUE(rows["oracle msaa4"].at("skipped").get<bool>());
    const json& oracle = rows["oracle msaa1"];
    ASSERT_FALSE(oracle.at("skipped").get<bool>());
    EXPECT_TRUE(oracle.at("image").at("matches").get<bool>());
    const double oracle_tested = oracle.at("light_lists").at("tested_per_pixel").get<double>();
    EXPECT_NEAR(oracle_tested, exact, 0.01 * exact);
    if (oracle.at("culling_efficiency").is_number()) {
        EXPECT_DOUBLE_EQ(oracle.at("culling_efficiency").get<double>(), 1.0);
    }
    for (const char* label : {"tiled-forward msaa1", "clustered-deferred msaa1"}) {
        const json& row = rows.at(label);
        EXPECT_TRUE(row.at("image").at("matches").get<bool>()) << label;
        EXPECT_GE(row.at("light_lists").at("tested_per_pixel").get<double>(), 0.99 * oracle_tested) << label;
        // The oracle's added ms over this row's, where both added time (a --quick run's floor may not be slower).
        const json& over = row.at("frame_ms").at("over_floor");
        const json& ideal = oracle.at("frame_ms").at("over_floor");
        if (over.is_number() && ideal.is_number() && over.get<double>() > 0.0 && ideal.get<double>() > 0.0) {
            EXPECT_NEAR(row.at("culling_efficiency").get<double>(), ideal.get<double>() / over.get<double>(), 1e-9)
                << label;
        } else {
            EXPECT_TRUE(row.contains("culling_efficiency")) << label;
        }
    }
    EXPECT_TRUE(rows["tiled-forward msaa4"].at("culling_efficiency").is_null());  // no oracle row at MSAA 4
    const std::vector<std::string> lines = split(read_text(dir / "out.csv"), '\n');
    ASSERT_FALSE(lines.empty());
    EXPECT_NE(lines[0].find("light_list_tested_per_pixel,culling_efficiency"), std::string::npos) << lines[0];
}

TEST(BenchCli, BadOptionsFailWithAMessage) {
    struct Case {
        const char* args;
        const char* message;
    };
    for (const Case& c :
         {Case{"--modes forward,tiledx", "unknown mode 'tiledx'"}, Case{"--lights -1,16", "out of range"},
          Case{"--size 12", "--size"}, Case{"--frames 0", "--frames"}, Case{"--shadows on,maybe", "--shadows"},
          Case{"--aa none,msaa", "--aa"}}) {
        const CommandResult r = run_command(lucerna_exe() + " bench --quick --no-progress " + c.args);
        EXPECT_NE(r.exit_code, 0) << c.args;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << ":\n" << r.output;
    }
}

// Every output is tried before anything renders: a bad path fails in well under a second, naming the option and
// the path, and no run header (GL: ...) is printed. Existing files are left as they were.
TEST(BenchCli, UnwritableOutputsFailBeforeTheRun) {
    const auto dir = temp_dir("bench_fail_fast");
    write_file(dir / "keep.json", "keep");
    write_file(dir / "a_file", "x");
    const std::string missing = (dir / "no_such_folder" / "out").string();
    struct Case {
        std::string args, message;
    };
    const std::string keep = " --json '" + (dir / "keep.json").string() + "'";
    for (const Case& c :
         {Case{"--json '" + missing + ".json'", missing + ".json: --json: cannot write"},
          Case{keep + " --csv '" + missing + ".csv'", "--csv: cannot write (the folder"},
          Case{"--csv '" + dir.string() + "'", "--csv: is a folder"},
          Case{"--plot '" + missing + ".png'", "--plot: cannot write"},
          Case{"--plot '" + (dir / "plot.txt").string() + "'", "expected a .png, .svg or .pdf"},
          Case{"--save-images '" + (dir / "a_file").string() + "'", "--save-images: cannot create"},
          Case{"--replot '" + (dir / "keep.json").string() + "' --csv '" + missing + ".csv'", "--csv: cannot write"}}) {
        const auto start = std::chrono::steady_clock::now();
        const CommandResult r = run_command(lucerna_exe() + " bench --quick --no-progress " + c.args);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        EXPECT_NE(r.exit_code, 0) << c.args;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << ":\n" << r.output;
        EXPECT_EQ(r.output.find("GL: "), std::string::npos) << "the run started: " << c.args << "\n" << r.output;
        EXPECT_LT(seconds, 5.0) << c.args;
    }
    EXPECT_EQ(read_text(dir / "keep.json"), "keep");
    EXPECT_FALSE(fs::exists(dir / "plot.txt"));

    const CommandResult no_script =
        run_command("LUCERNA_PLOT_SCRIPT=/nonexistent/plot_bench.py " + lucerna_exe() +
                    " bench --quick --no-progress --plot '" + (dir / "p.png").string() + "'");
    EXPECT_NE(no_script.exit_code, 0);
    EXPECT_NE(no_script.output.find("/nonexistent/plot_bench.py: the plot script is missing"), std::string::npos)
        << no_script.output;
    EXPECT_FALSE(fs::exists(dir / "p.png"));
}

// --x msaa: frame time against samples per pixel, one line per mode and light count (a run with --msaa 1,4); a run
// without the axis is refused with a message.
TEST(BenchPlot, MsaaAxisPlotsFrameTimeAgainstSamples) {
    REQUIRE_MATPLOTLIB();
    const auto dir = temp_dir("bench_plot_msaa");
    const std::string run = "'" + (dir / "msaa.json").string() + "'";
    ASSERT_EQ(run_command(lucerna_exe() + " bench --quick --no-progress --size 96x54 --lights 0,4 --modes forward," +
                          "deferred --msaa 1,4 --json " + run)
                  .exit_code,
              0);
    const CommandResult svg =
        run_command(python() + " " + plot_script() + " " + run + " --x msaa -o '" + (dir / "m.svg").string() + "'");
    ASSERT_EQ(svg.exit_code, 0) << svg.output;
    const std::string text = read_text(dir / "m.svg");
    for (const char* want : {"MSAA samples per pixel", "forward, 4 lights", "deferred, 0 lights", "at 4)"})
        EXPECT_NE(text.find(want), std::string::npos) << "the plot lacks '" << want << "'";
    ASSERT_EQ(run_command(lucerna_exe() + " bench --quick --no-progress --size 64x36 --lights 0 --json '" +
                          (dir / "plain.json").string() + "'")
                  .exit_code,
              0);
    const CommandResult plain = run_command(python() + " " + plot_script() + " '" + (dir / "plain.json").string() +
                                            "' --x msaa -o '" + (dir / "p.png").string() + "'");
    EXPECT_EQ(plain.exit_code, 1);
    EXPECT_NE(plain.output.find("--msaa 1,4"), std::string::npos) << plain.output;
}

// scripts/plot_bench.py on --quick runs: one run gives a PNG with every mode; two runs overlay (their labels come
// from what differs, here the size), SVG included; `lucerna bench --replot --plot` runs the same script.
TEST(BenchPlot, ScriptDrawsOneRunAndOverlaysTwo) {
    REQUIRE_MATPLOTLIB();
    const auto dir = temp_dir("bench_plot");
    for (const char* size : {"96x54", "64x36"}) {
        const CommandResult r = run_command(lucerna_exe() + " bench --quick --no-progress --size " + size +
                                            " --lights 0,1,4 --json '" + (dir / size).string() + ".json'");
        ASSERT_EQ(r.exit_code, 0) << r.output;
    }
    const std::string a = "'" + (dir / "96x54.json").string() + "'", b = "'" + (dir / "64x36.json").string() + "'";

    const CommandResult one =
        run_command(python() + " " + plot_script() + " " + a + " -o '" + (dir / "one.png").string() + "'");
    ASSERT_EQ(one.exit_code, 0) << one.output;
    ASSERT_GT(fs::file_size(dir / "one.png"), 10000u);
    {
        SCOPED_TRACE("one run");
        check_plot_png(dir / "one.png");
    }

    const CommandResult two =
        run_command(python() + " " + plot_script() + " " + a + " " + b + " -o '" + (dir / "two.svg").string() + "'");
    ASSERT_EQ(two.exit_code, 0) << two.output;
    const std::string svg = read_text(dir / "two.svg");
    for (const char* text : {"96x54: forward", "64x36: deferred", "64x36: forward-multipass", "0 lights (floor)",
                             "point lights", "frame time (ms)"})
        EXPECT_NE(svg.find(text), std::string::npos) << "the overlay lacks '" << text << "'";

    const CommandResult labelled = run_command(python() + " " + plot_script() + " " + a + " " + b +
                                               " --label before --label after -o '" + (dir / "two.png").string() + "'");
    ASSERT_EQ(labelled.exit_code, 0) << labelled.output;
    {
        SCOPED_TRACE("two runs");
        check_plot_png(dir / "two.png");
    }

    const CommandResult bad = run_command(python() + " " + plot_script() + " '" + (dir / "two.svg").string() +
                                          "' -o '" + (dir / "bad.png").string() + "'");
    EXPECT_NE(bad.exit_code, 0);
    EXPECT_NE(bad.output.find("not valid JSON"), std::string::npos) << bad.output;

    const CommandResult replot =
        run_command(lucerna_exe() + " bench --replot " + a + " --plot '" + (dir / "replot.png").string() + "'");
    ASSERT_EQ(replot.exit_code, 0) << replot.output;
    check_plot_png(dir / "replot.png");
}

// --plot during a run: the JSON is written first and the plot drawn from it.
TEST(BenchPlot, BenchPlotOptionDrawsTheRun) {
    REQUIRE_MATPLOTLIB();
    const auto dir = temp_dir("bench_plot_option");
    const CommandResult r = run_command(lucerna_exe() + " bench --quick --no-progress --size 64x36 --lights 0,1,4 " +
                                        "--plot '" + (dir / "run.png").string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    check_plot_png(dir / "run.png");
}

}  // namespace
}  // namespace lucerna::test
