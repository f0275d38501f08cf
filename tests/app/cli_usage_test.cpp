// The command line as a user meets it: exit codes (0 success, 1 a run error, 2 a usage error) with one message
// prefix, output files checked before rendering, JPEG output, size limits, auto-framing at any aspect, cameras
// looking straight down, and help texts that say what the commands take.
#include <gtest/gtest.h>

#include <fstream>
#include <tuple>

#include "assets/image_io.hpp"
#include "support/image_compare.hpp"
#include "support/test_support.hpp"

namespace lucerna::test {
namespace {

CommandResult lucerna(const std::string& args) {
    return run_command(lucerna_exe() + " " + args);
}

// There is an error message, and every line of the output that says "error:" starts with the one prefix.
void expect_one_prefix(const CommandResult& r, const std::string& what) {
    EXPECT_TRUE(r.output.rfind("lucerna: error: ", 0) == 0 || r.output.find("\nlucerna: error: ") != std::string::npos)
        << what << ": " << r.output;
    std::size_t start = 0;
    while (start < r.output.size()) {
        std::size_t end = r.output.find('\n', start);
        if (end == std::string::npos) end = r.output.size();
        const std::string line = r.output.substr(start, end - start);
        if (line.find("error:") != std::string::npos) {
            EXPECT_EQ(line.rfind("lucerna: error: ", 0), 0u) << what << ": " << line;
        }
        start = end + 1;
    }
}

TEST(CliExitCodes, UsageErrorsExit2WithOnePrefix) {
    for (const char* args : {"render --size 0x0",
                             "render --size big",
                             "render --camera 1,2:3",
                             "render --tangents sideways",
                             "render --mode both",
                             "render --view everything",
                             "render --lights -3",
                             "render --lights many",
                             "render --exposure bright",
                             "render --tonemap sepia",
                             "render --mtl-colors cmyk",
                             "render --no-such-option",
                             "render -o out.bmp",
                             "render demo extra-argument",
                             "",
                             "paint",
                             "info",
                             "bench --modes nope",
                             "bench --lights 0,x",
                             "bench --frames 0",
                             "bench --size 3x",
                             "view --mode both",
                             "view --size 0x0"}) {
        const CommandResult r = lucerna(std::string(args) + " </dev/null");
        EXPECT_EQ(r.exit_code, 2) << args << ": " << r.output;
        expect_one_prefix(r, args);
    }
}

TEST(CliExitCodes, RunErrorsExit1WithOnePrefix) {
    const auto dir = temp_dir("cli_run_failures");
    write_file(dir / "bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
    for (const std::string& args :
         {std::string("render /nonexistent/scene.obj -o '") + (dir / "x.png").string() + "'",
          "render '" + (dir / "bad.obj").string() + "' -o '" + (dir / "x.png").string() + "'",
          std::string("render --size 16x16 -o /nonexistent/dir/out.png"), std::string("info /nonexistent/model.obj"),
          "info '" + (dir / "bad.obj").string() + "'"}) {
        const CommandResult r = lucerna(args);
        EXPECT_EQ(r.exit_code, 1) << args << ": " << r.output;
        expect_one_prefix(r, args);
    }
    EXPECT_EQ(lucerna("--help").exit_code, 0);
    EXPECT_EQ(lucerna("render --help").exit_code, 0);
    EXPECT_EQ(lucerna("--version").exit_code, 0);
}

TEST(RenderCliChecks, DepthPrepassWithDeferredWarns) {
    const auto dir = temp_dir("cli_prepass");
    for (const char* mode : {"deferred", "tiled-deferred", "clustered-deferred"}) {
        const CommandResult r = lucerna(std::string("render --size 32x18 --depth-prepass --mode ") + mode + " -o '" +
                                        (dir / "x.png").string() + "'");
        EXPECT_EQ(r.exit_code, 0) << r.output;
        EXPECT_NE(r.output.find("lucerna: warning: --depth-prepass has no effect with --mode "), std::string::npos)
            << mode << ": " << r.output;
    }
    const CommandResult forward =
        lucerna("render --size 32x18 --depth-prepass --mode forward -o '" + (dir / "y.png").string() + "'");
    EXPECT_EQ(forward.exit_code, 0) << forward.output;
    EXPECT_EQ(forward.output.find("warning"), std::string::npos) << forward.output;
}

std::string file_start(const std::filesystem::path& path, std::size_t n) {
    std::ifstream in(path, std::ios::binary);
    std::string bytes(n, '\0');
    in.read(bytes.data(), std::streamsize(n));
    bytes.resize(std::size_t(in.gcount()));
    return bytes;
}

TEST(RenderCliChecks, JpegNamesGetJpegBytes) {
    const auto dir = temp_dir("cli_jpeg");
    for (const char* name : {"out.jpg", "out.JPEG"}) {
        const auto out = dir / name;
        const CommandResult r = lucerna("render --size 64x36 -q -o '" + out.string() + "'");
        ASSERT_EQ(r.exit_code, 0) << r.output;
        EXPECT_EQ(file_start(out, 3), std::string("\xFF\xD8\xFF")) << name << " is not a JPEG";
        Diagnostics diagnostics;
        const auto image = load_image(out.string(), diagnostics);
        ASSERT_TRUE(image) << out;
        EXPECT_EQ(image->width, 64);
        EXPECT_EQ(image->height, 36);
        EXPECT_FALSE(image_content(*image).blank());
    }
    const auto png = dir / "out.png";
    ASSERT_EQ(lucerna("render --size 64x36 -q -o '" + png.string() + "'").exit_code, 0);
    EXPECT_EQ(file_start(png, 4), std::string("\x89PNG"));
    // Anything else is refused before rendering, not written as PNG bytes under another name.
    const CommandResult bmp = lucerna("render --size 64x36 -q -o '" + (dir / "out.bmp").string() + "'");
    EXPECT_EQ(bmp.exit_code, 2) << bmp.output;
    EXPECT_NE(bmp.output.find(".png, .jpg or .jpeg"), std::string::npos) << bmp.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.bmp"));
}

TEST(RenderCliChecks, OutputPathIsCheckedBeforeTheSceneLoads) {
    // Before the fix the scene was loaded and rendered first, so the missing scene was what was reported.
    const CommandResult r = lucerna("render /nonexistent/scene.obj -o /nonexistent/dir/out.png");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("/nonexistent/dir/out.png"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("scene.obj"), std::string::npos) << r.output;
    const auto dir = temp_dir("cli_output_folder");
    std::filesystem::create_directories(dir / "folder.png");
    const CommandResult folder = lucerna("render -o '" + (dir / "folder.png").string() + "'");
    EXPECT_EQ(folder.exit_code, 1) << folder.output;
    EXPECT_NE(folder.output.find("is a folder"), std::string::npos) << folder.output;
}

TEST(RenderCliChecks, HugeSizesAreRefusedWithTheEstimate) {
    for (const char* size : {"8192x8192", "16384x16384", "16384x4096"}) {
        const CommandResult r = lucerna(std::string("render -o /tmp/x.png --size ") + size);
        EXPECT_EQ(r.exit_code, 2) << size << ": " << r.output;
        EXPECT_NE(r.output.find(" GB for one frame"), std::string::npos) << size << ": " << r.output;
        EXPECT_NE(r.output.find("limit"), std::string::npos) << size << ": " << r.output;
    }
    const CommandResult bench = lucerna("bench --size 8192x8192 --quick");
    EXPECT_EQ(bench.exit_code, 2) << bench.output;
    EXPECT_NE(bench.output.find(" GB for one frame"), std::string::npos) << bench.output;
}

TEST(RenderCliChecks, LargeRendersShowProgress) {
    const auto dir = temp_dir("cli_progress");
    // 2400x1200: about 138 MB of targets, above the 128 MB where stage messages start.
    const CommandResult r = lucerna("render --size 2400x1200 --mode forward -o '" + (dir / "big.png").string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("lucerna: rendering (2400x1200, about"), std::string::npos) << r.output;
    const CommandResult quiet = lucerna("render --size 64x36 -o '" + (dir / "small.png").string() + "'");
    EXPECT_EQ(quiet.output.find("lucerna: rendering"), std::string::npos) << quiet.output;
}

// A flat, square red tile facing the camera, as the Khronos mirror test: auto-framed at a portrait size, its
// left and right edges must stay inside the picture.
TEST(RenderCliChecks, AutoFramingKeepsNarrowPicturesWhole) {
    const auto dir = temp_dir("cli_framing");
    write_file(dir / "tile.obj",
               "mtllib tile.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvn 0 0 1\nusemtl red\n"
               "f 1//1 2//1 3//1 4//1\n");
    write_file(dir / "tile.mtl", "newmtl red\nKa 1 0 0\nKd 1 0 0\nKs 0 0 0\n");
    for (const char* size : {"90x160", "36x120", "360x640"}) {
        const auto out = dir / (std::string(size) + ".png");
        const CommandResult r =
            lucerna("render -q '" + (dir / "tile.obj").string() + "' --size " + size + " -o '" + out.string() + "'");
        ASSERT_EQ(r.exit_code, 0) << r.output;
        Diagnostics diagnostics;
        const auto image = load_image(out.string(), diagnostics);
        ASSERT_TRUE(image);
        auto red = [&](int x, int y) {
            const std::uint8_t* p = image->at(x, y);
            return p[0] > 40 && p[0] > 2 * p[1] + 20;
        };
        int edge_red = 0, red_pixels = 0;
        for (int y = 0; y < image->height; ++y) {
            edge_red += red(0, y) + red(image->width - 1, y);
            for (int x = 0; x < image->width; ++x) red_pixels += red(x, y);
        }
        EXPECT_EQ(edge_red, 0) << size << ": the tile is cut off at the sides";
        EXPECT_GT(red_pixels, image->width * image->height / 5) << size << ": the tile is too small";
    }
}

TEST(RenderCliChecks, CameraLookingStraightDownRenders) {
    const auto dir = temp_dir("cli_down");
    const auto out = dir / "down.png";
    const CommandResult r = lucerna("render -q --size 64x36 --camera 0,12,0:0,0,0 -o '" + out.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    Diagnostics diagnostics;
    const auto image = load_image(out.string(), diagnostics);
    ASSERT_TRUE(image);
    expect_not_blank("down", *image, 0.05);
}

TEST(RenderCliChecks, ImpossibleSceneCamerasAreRefused) {
    const auto dir = temp_dir("cli_bad_camera");
    for (const auto& [name, camera, where] :
         {std::tuple{"same", R"({"eye": [1, 1, 1], "target": [1, 1, 1]})", "camera.target"},
          std::tuple{"narrow", R"({"eye": [0, 0, 5], "fov": 0})", "camera.fov"},
          std::tuple{"wide", R"({"eye": [0, 0, 5], "fov": 200})", "camera.fov"}}) {
        const auto path = dir / (std::string(name) + ".json");
        write_file(path, std::string(R"({"objects": [{"mesh": "cube"}], "camera": )") + camera + "}");
        const CommandResult r = lucerna("render -q --size 32x18 '" + path.string() + "' -o '" +
                                        (dir / (std::string(name) + ".png")).string() + "'");
        EXPECT_EQ(r.exit_code, 1) << name << ": " << r.output;
        EXPECT_NE(r.output.find(std::string(name) + ".json: " + where), std::string::npos) << r.output;
    }
}

TEST(CliHelp, HelpTextsNameWhatTheCommandsTake) {
    const CommandResult top = lucerna("--help");
    EXPECT_NE(top.output.find("OBJ and glTF"), std::string::npos) << top.output;
    const CommandResult render = lucerna("render --help");
    EXPECT_EQ(render.exit_code, 0);
    EXPECT_EQ(render.output.find("OBJ scenes"), std::string::npos) << render.output;
    EXPECT_NE(render.output.find("an .obj, .gltf or .glb file"), std::string::npos) << render.output;
    EXPECT_NE(render.output.find(".jpg"), std::string::npos) << render.output;
    EXPECT_NE(render.output.find("tiled-forward"), std::string::npos) << render.output;
    const CommandResult bench = lucerna("bench --help");
    EXPECT_NE(bench.output.find("an .obj, .gltf or .glb file"), std::string::npos) << bench.output;
    const CommandResult view = lucerna("view --help");
    if (view.exit_code != 0) GTEST_SKIP() << "this build has no viewer";
    EXPECT_NE(view.output.find("an .obj, .gltf or .glb file"), std::string::npos) << view.output;
    for (const char* mode : {"tiled-forward", "clustered-forward", "tiled-deferred", "clustered-deferred"})
        EXPECT_NE(view.output.find(mode), std::string::npos) << mode << ": " << view.output;
}

}  // namespace
}  // namespace lucerna::test
