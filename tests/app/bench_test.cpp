// `lucerna bench` end to end: --quick writes valid JSON, CSV and a PNG plot, deferred's image equals forward's within
// its tolerance, light limits skip rows, and bad options fail clearly. Timing values are never asserted (only
// their structure: counts, min <= median <= max); they depend on the machine.
#include <gtest/gtest.h>

#include <fstream>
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
    EXPECT_EQ(config.at("lights"), json::array({1, 16, 64}));
    EXPECT_EQ(config.at("scene"), "demo");

    // Same seed, same radius: each light set extends the previous one, so coverage never shrinks.
    const json& sets = j.at("light_sets");
    ASSERT_EQ(sets.size(), 3u);
    double previous = -1;
    for (const json& s : sets) {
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
    ASSERT_EQ(results.size(), 9u);  // 3 modes x 3 light counts
    std::set<std::string> modes;
    for (const json& r : results) {
        const std::string what = r.at("mode").get<std::string>() + " @ " + std::to_string(r.at("lights").get<int>());
        modes.insert(r.at("mode").get<std::string>());
        ASSERT_FALSE(r.at("skipped").get<bool>()) << what;
        expect_summary(r.at("frame_ms"), 3, what + " frame");
        EXPECT_EQ(r.at("frame_ms").at("samples").size(), 3u) << what;
        expect_summary(r.at("gpu_ms"), 3, what + " gpu");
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
    for (const json& m : config.at("modes")) EXPECT_TRUE(m.at("tolerance").contains("channel")) << m.dump();
}

void check_csv(const fs::path& path) {
    const std::vector<std::string> lines = split(read_text(path), '\n');
    ASSERT_EQ(lines.size(), 1u + 9u + 1u) << "header, 9 rows, final newline";
    EXPECT_TRUE(lines.back().empty());
    const std::vector<std::string> header = split(lines[0], ',');
    for (const char* column :
         {"scene", "mode", "lights", "lights_per_pixel", "frame_median_ms", "gpu_median_ms", "gpu_gbuffer_median_ms",
          "speedup_vs_forward", "image_hash", "image_max_diff", "image_matches"})
        EXPECT_NE(std::find(header.begin(), header.end(), column), header.end()) << column;
    const auto col = [&](const char* name) {
        return std::size_t(std::find(header.begin(), header.end(), name) - header.begin());
    };
    for (std::size_t i = 1; i + 1 < lines.size(); ++i) {
        const std::vector<std::string> fields = split(lines[i], ',');
        ASSERT_EQ(fields.size(), header.size()) << lines[i];
        EXPECT_EQ(fields[col("scene")], "demo");
        EXPECT_FALSE(fields[col("frame_median_ms")].empty()) << lines[i];
        if (fields[col("mode")] == "deferred") {
            EXPECT_EQ(fields[col("image_matches")], "1") << lines[i];
        }
        if (fields[col("mode")] == "forward") {
            EXPECT_EQ(fields[col("image_max_diff")], "0") << lines[i];
        }
    }
}

void check_plot(const fs::path& path) {
    Diagnostics diagnostics;
    const std::optional<Image> plot = load_image(path.string(), diagnostics);
    ASSERT_TRUE(plot.has_value()) << "the plot is not a readable PNG";
    EXPECT_EQ(plot->width, 960);
    EXPECT_EQ(plot->height, 600);
    // The modes' colours (src/app/bench/bench_modes.cpp) appear exactly at line and marker centres.
    for (std::uint32_t colour : {0x1f77b4u, 0xff7f0eu, 0x2ca02cu}) {
        std::size_t count = 0;
        for (int y = 0; y < plot->height; ++y)
            for (int x = 0; x < plot->width; ++x) {
                const std::uint8_t* p = plot->at(x, y);
                count += p[0] == (colour >> 16) && p[1] == ((colour >> 8) & 0xff) && p[2] == (colour & 0xff);
            }
        EXPECT_GT(count, 50u) << std::hex << colour;
    }
}

// The CI smoke run: one --quick run (seconds on llvmpipe), every output checked.
TEST(BenchCli, QuickRunWritesTableJsonCsvAndPlot) {
    const auto dir = temp_dir("bench_quick");
    const CommandResult r =
        run_command(lucerna_exe() + " bench --quick --no-progress --json '" + (dir / "out.json").string() +
                    "' --csv '" + (dir / "out.csv").string() + "' --plot '" + (dir / "out.png").string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    {
        SCOPED_TRACE("table");
        check_table(r.output);
    }
    {
        SCOPED_TRACE("json");
        check_json(dir / "out.json");
    }
    {
        SCOPED_TRACE("csv");
        check_csv(dir / "out.csv");
    }
    {
        SCOPED_TRACE("plot");
        check_plot(dir / "out.png");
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

// --replot reads a run's JSON back: the same table, and the JSON it writes again equals the original.
TEST(BenchCli, ReplotReproducesTheRun) {
    const auto dir = temp_dir("bench_replot");
    const CommandResult run =
        run_command(lucerna_exe() + " bench --quick --no-progress --size 64x36 --lights 1,4 --json '" +
                    (dir / "a.json").string() + "'");
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const CommandResult replot = run_command(lucerna_exe() + " bench --replot '" + (dir / "a.json").string() +
                                             "' --json '" + (dir / "b.json").string() + "' --csv '" +
                                             (dir / "b.csv").string() + "' --plot '" + (dir / "b.png").string() + "'");
    ASSERT_EQ(replot.exit_code, 0) << replot.output;
    EXPECT_EQ(json::parse(read_text(dir / "a.json")), json::parse(read_text(dir / "b.json")));
    // The tables (everything from the column header on) are the same text.
    const auto table = [](const std::string& out) { return out.substr(std::min(out.find("\nlights "), out.size())); };
    EXPECT_EQ(table(run.output), table(replot.output));
    EXPECT_TRUE(fs::exists(dir / "b.csv"));
    EXPECT_TRUE(fs::exists(dir / "b.png"));

    const CommandResult bad = run_command(lucerna_exe() + " bench --replot '" + (dir / "b.csv").string() + "'");
    EXPECT_NE(bad.exit_code, 0);
    EXPECT_NE(bad.output.find("not a lucerna bench JSON"), std::string::npos) << bad.output;
}

TEST(BenchCli, BadOptionsFailWithAMessage) {
    struct Case {
        const char* args;
        const char* message;
    };
    for (const Case& c :
         {Case{"--modes forward,tiledx", "unknown mode 'tiledx'"}, Case{"--lights 0,16", "out of range"},
          Case{"--size 12", "--size"}, Case{"--frames 0", "--frames"}}) {
        const CommandResult r = run_command(lucerna_exe() + " bench --quick --no-progress " + c.args);
        EXPECT_NE(r.exit_code, 0) << c.args;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << ":\n" << r.output;
    }
}

}  // namespace
}  // namespace lucerna::test
