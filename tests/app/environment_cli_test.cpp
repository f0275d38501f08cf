// `lucerna render` with environments (docs/environment.md): built-ins, .hdr files good and bad, backgrounds, the plan.
#include <gtest/gtest.h>

#include <array>
#include <fstream>
#include <vector>

#include "assets/hdr_image.hpp"
#include "assets/image_io.hpp"
#include "support/test_support.hpp"

namespace lucerna::test {
namespace {

// The written PNG as RGBA8, bottom row first (an empty image if it cannot be read).
Image read_png(const std::filesystem::path& path) {
    Diagnostics diagnostics;
    return load_image(path.string(), diagnostics).value_or(Image{});
}

CommandResult render(const std::string& args, const std::filesystem::path& out) {
    return run_command(lucerna_exe() + " render -o '" + out.string() + "' --size 96x54 " + args);
}

// A small sky-above, dark-below map, written as a real .hdr file.
std::filesystem::path write_test_hdr(const std::filesystem::path& dir) {
    FloatImage map;
    map.width = 64;
    map.height = 32;
    for (int y = 0; y < map.height; ++y)
        for (int x = 0; x < map.width; ++x)
            for (float c : y < 16 ? std::array{0.4f, 0.6f, 1.0f} : std::array{0.05f, 0.04f, 0.03f})
                map.rgb.push_back(c);
    const auto path = dir / "sky.hdr";
    write_hdr(path.string(), map);
    return path;
}

TEST(EnvironmentCli, BuiltInsAndAnHdrFileRenderWithTheirBackground) {
    const auto dir = temp_dir("cli_env");
    const auto hdr = write_test_hdr(dir);
    for (const std::string& env : std::vector<std::string>{"studio", "sky", "uniform", hdr.string()}) {
        SCOPED_TRACE(env);
        const auto out = dir / "env.png";
        // Looking away from the demo: only the background.
        const CommandResult r =
            render("--environment '" + env + "' --background environment --debug-gl --camera 0,1,40:0,1,80", out);
        ASSERT_EQ(r.exit_code, 0) << r.output;
        EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
        const Image png = read_png(out);
        ASSERT_EQ(png.width, 96);
        if (env == hdr.string()) {             // the test map's sky on top, its ground below (the camera looks level)
            EXPECT_GT(png.at(2, 53)[2], 150);  // top row
            EXPECT_LT(png.at(2, 0)[2], 100);   // bottom row
        }
    }
}

// A missing, truncated or non-HDR file: a warning naming it, the studio instead, exit 0 (as a missing texture).
TEST(EnvironmentCli, BadHdrFilesWarnAndFallBackToTheStudio) {
    const auto dir = temp_dir("cli_env_bad");
    const auto good = write_test_hdr(dir);
    std::ifstream in(good, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    write_file(dir / "truncated.hdr", bytes.substr(0, bytes.size() / 2));
    write_file(dir / "text.hdr", "this is not an image\n");
    for (const std::string name : {"missing.hdr", "truncated.hdr", "text.hdr"}) {
        SCOPED_TRACE(name);
        const auto out = dir / "fallback.png";
        const CommandResult r = render("--environment '" + (dir / name).string() + "'", out);
        ASSERT_EQ(r.exit_code, 0) << r.output;
        EXPECT_NE(r.output.find(name), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("lit by the built-in studio instead"), std::string::npos) << r.output;
        EXPECT_EQ(read_png(out).width, 96);
    }
}

TEST(EnvironmentCli, BadOptionValuesAreUsageErrors) {
    const auto out = temp_dir("cli_env_usage") / "x.png";
    for (const std::string args :
         {"--background purple", "--background 2,0,0", "--background-blur 3", "--environment-intensity -1",
          "--energy-compensation maybe", "--ambient -1", "--ambient 0,1", "--ambient grey"}) {
        const CommandResult r = render(args, out);
        EXPECT_NE(r.exit_code, 0) << args;
        // The message names the option that was wrong.
        const std::string option = args.substr(0, args.find(' '));
        EXPECT_NE(r.output.find(option), std::string::npos) << args << ": " << r.output;
    }
}

// --ambient replaces the scene's flat ambient term (what lights a frame without an environment besides its lights):
// more of it brightens every surface pixel and never darkens one; the background stays as it is.
TEST(EnvironmentCli, AmbientOptionReplacesTheScenesFlatTerm) {
    const auto dir = temp_dir("cli_env_ambient");
    const auto none = dir / "none.png", some = dir / "some.png";
    ASSERT_EQ(render("--environment none --ambient 0 --background transparent", none).exit_code, 0);
    ASSERT_EQ(render("--environment none --ambient 0.3,0.3,0.3 --background transparent", some).exit_code, 0);
    const Image a = read_png(none), b = read_png(some);
    ASSERT_EQ(a.width, 96);
    ASSERT_EQ(b.width, 96);
    long surface = 0, brighter = 0, darker = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            if (a.at(x, y)[3] == 0) continue;
            ++surface;
            const int da = a.at(x, y)[0] + a.at(x, y)[1] + a.at(x, y)[2];
            const int db = b.at(x, y)[0] + b.at(x, y)[1] + b.at(x, y)[2];
            brighter += db > da + 3;
            darker += db < da;
        }
    EXPECT_GT(surface, 1000);  // not blank
    EXPECT_EQ(darker, 0);
    EXPECT_GT(brighter, surface * 9 / 10);
}

// Transparent: alpha 0 exactly where nothing is drawn (the corners of the demo sit on its floor, so a sphere from far
// away leaves them empty), 255 on opaque surfaces.
TEST(EnvironmentCli, TransparentBackgroundGivesAlpha) {
    const auto dir = temp_dir("cli_env_alpha");
    const auto out = dir / "alpha.png";
    const CommandResult r = render("--background transparent --camera 0,1,40:0,1,0", out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Image png = read_png(out);
    ASSERT_EQ(png.width, 96);
    int zero = 0, opaque = 0;
    for (int y = 0; y < png.height; ++y)
        for (int x = 0; x < png.width; ++x) {
            const int a = png.at(x, y)[3];
            zero += a == 0;
            opaque += a == 255;
        }
    EXPECT_EQ(png.at(0, png.height - 1)[3], 0);  // the top-left corner
    EXPECT_GT(zero, 100);
    EXPECT_GT(opaque, 20);
    EXPECT_EQ(zero + opaque, png.width * png.height);  // the demo has no transparent material
}

// The plan names the environment and the background step; the default background is mid grey.
TEST(EnvironmentCli, PlanShowsTheEnvironmentAndTheDefaultIsGrey) {
    const CommandResult plan =
        run_command(lucerna_exe() + " render --print-plan --size 64x36 --environment sky --background environment");
    ASSERT_EQ(plan.exit_code, 0) << plan.output;
    EXPECT_NE(plan.output.find("environment: image-based lighting"), std::string::npos) << plan.output;
    EXPECT_NE(plan.output.find("background: fullscreen.vert + background.frag"), std::string::npos) << plan.output;
    const auto out = temp_dir("cli_env_grey") / "grey.png";
    ASSERT_EQ(render("--camera 0,1,40:0,1,0", out).exit_code, 0);
    const Image png = read_png(out);
    ASSERT_EQ(png.width, 96);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(png.at(0, png.height - 1)[c], 128, 1);  // top-left
}

}  // namespace
}  // namespace lucerna::test
