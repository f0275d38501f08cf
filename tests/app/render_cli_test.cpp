// The lucerna executable end to end: `render` writes a PNG, bad input gives a clear error and a non-zero exit.
#include <gtest/gtest.h>
#include <stb_image.h>

#include <map>

#include "assets/image_io.hpp"
#include "render/render_modes.hpp"
#include "support/image_compare.hpp"
#include "support/test_support.hpp"

namespace lucerna::test {
namespace {

struct PngInfo {
    int width = 0, height = 0, channels = 0;
};
PngInfo png_info(const std::filesystem::path& path) {
    PngInfo info;
    if (!stbi_info(path.string().c_str(), &info.width, &info.height, &info.channels)) info.width = -1;
    return info;
}

TEST(RenderCli, DemoSceneRendersToPng) {
    const auto dir = temp_dir("cli_demo");
    const auto out = dir / "demo.png";
    const CommandResult r = run_command(lucerna_exe() + " render -o '" + out.string() + "' --size 160x90 --debug-gl");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const PngInfo info = png_info(out);
    EXPECT_EQ(info.width, 160);
    EXPECT_EQ(info.height, 90);
    EXPECT_NE(r.output.find("160x90"), std::string::npos) << r.output;
}

// Every mode and view renders a picture (not blank), each view of a mode shows something different from the others,
// and the same view agrees between forward and deferred.
TEST(RenderCli, EveryModeAndViewRuns) {
    const auto dir = temp_dir("cli_modes");
    const std::vector<std::string> views = {"final", "albedo", "normal", "specular", "depth", "position", "lightcount"};
    std::map<std::string, Image> images;
    for (const char* mode : {"forward", "deferred", "scene"})
        for (const std::string& view : views) {
            const auto out = dir / (std::string(mode) + "_" + view + ".png");
            const CommandResult r =
                run_command(lucerna_exe() + " render -q --size 64x36 --lights 8 --debug-gl --mode " + mode +
                            " --view " + view + " -o '" + out.string() + "'");
            ASSERT_EQ(r.exit_code, 0) << mode << " " << view << ": " << r.output;
            Diagnostics diagnostics;
            const auto image = load_image(out.string(), diagnostics);
            ASSERT_TRUE(image) << out;
            EXPECT_EQ(image->width, 64);
            const ImageContent content = image_content(*image);
            EXPECT_FALSE(content.blank()) << mode << " " << view << ": " << content.covered * 100 << "% covered, "
                                          << content.distinct << " colours";
            images[std::string(mode) + " " + view] = *image;
        }
    for (const char* mode : {"forward", "deferred", "scene"})
        for (std::size_t a = 0; a < views.size(); ++a)
            for (std::size_t b = a + 1; b < views.size(); ++b)
                EXPECT_GT(compare_images(images[std::string(mode) + " " + views[a]],
                                         images[std::string(mode) + " " + views[b]], 8)
                              .fraction_over,
                          0.05)
                    << mode << ": " << views[a] << " and " << views[b] << " look the same";
    for (const std::string& view : views)
        EXPECT_IMAGES_CLOSE("cli_" + view, images["forward " + view], images["deferred " + view], 2, 0.01);
}

TEST(RenderCli, ObjFileWithOptionsRenders) {
    const auto dir = temp_dir("cli_obj");
    write_file(dir / "quad.obj",
               "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
               "usemtl red\nf 1/1 2/2 3/3 4/4\n");
    write_file(dir / "quad.mtl", "newmtl red\nKd 1 0 0\nKs 0.5 0.5 0.5\nNs 32\n");
    const auto out = dir / "quad.png";
    const CommandResult r =
        run_command(lucerna_exe() + " render '" + (dir / "quad.obj").string() + "' -o '" + out.string() +
                    "' --size 48x48 --camera 0,0,4:0,0,0 --tangents vertex --no-normal-maps --no-specular-maps "
                    "--lights 3 --seed 9");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(png_info(out).width, 48);
}

TEST(RenderCli, MissingSceneFileIsAnErrorNamingIt) {
    const CommandResult r = run_command(lucerna_exe() + " render /nonexistent/scene.obj -o /tmp/x.png");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("/nonexistent/scene.obj"), std::string::npos) << r.output;
}

TEST(RenderCli, MalformedObjIsAnErrorNamingFileAndLine) {
    const auto dir = temp_dir("cli_bad_obj");
    write_file(dir / "bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
    const CommandResult r = run_command(lucerna_exe() + " render '" + (dir / "bad.obj").string() + "' -o /tmp/x.png");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("bad.obj:4"), std::string::npos) << r.output;
}

TEST(RenderCli, BadOptionValuesAreErrors) {
    for (const char* args :
         {"--size 0x0", "--size big", "--camera 1,2:3", "--tangents sideways", "--mode both", "--view everything",
          "--lights -3", "--aa msaa", "--shadow-lights 33", "--shadow-light-resolution 8"}) {
        const CommandResult r = run_command(lucerna_exe() + " render -o /tmp/x.png " + args);
        EXPECT_NE(r.exit_code, 0) << args;
        EXPECT_FALSE(r.output.empty()) << args;
    }
}

// --print-plan names every mode of the table and its passes, renders nothing, and the culled modes show their
// light-cull step (the demo has point lights).
TEST(RenderCli, PrintPlanForEveryMode) {
    const auto out = temp_dir("cli_plan") / "never.png";
    for (const RenderModeInfo& mode : render_modes()) {
        const CommandResult r = run_command(lucerna_exe() + " render --print-plan --size 64x36 --mode " + mode.name +
                                            " -o '" + out.string() + "'");
        ASSERT_EQ(r.exit_code, 0) << mode.name << ": " << r.output;
        EXPECT_NE(r.output.find("mode " + mode.name + "\n"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("frame plan: 64x36"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("1. "), std::string::npos) << r.output;
        const bool gpu_culled = mode.culling == LightCulling::Tiled || mode.culling == LightCulling::Clustered;
        EXPECT_EQ(r.output.find("light-cull") != std::string::npos, gpu_culled) << mode.name << ": " << r.output;
        EXPECT_EQ(r.output.find("oracle-lists") != std::string::npos, mode.culling == LightCulling::Oracle)
            << mode.name << ": " << r.output;
        EXPECT_EQ(r.output.find("gbuffer") != std::string::npos, mode.meshes == ModeOverride::AllDeferred)
            << mode.name << ": " << r.output;  // the demo's own meshes are forward
    }
    EXPECT_FALSE(std::filesystem::exists(out));
    // The demo's point lights get shadow faces in the atlas; --shadow-lights 0 leaves only the sun's cascades.
    const CommandResult lit =
        run_command(lucerna_exe() + " render --print-plan --size 64x36 -o '" + out.string() + "'");
    EXPECT_NE(lit.output.find("point and spot lights in the atlas"), std::string::npos) << lit.output;
    const CommandResult none =
        run_command(lucerna_exe() + " render --print-plan --size 64x36 --shadow-lights 0 -o '" + out.string() + "'");
    EXPECT_EQ(none.output.find("in the atlas"), std::string::npos) << none.output;
    EXPECT_NE(none.output.find("4 cascades"), std::string::npos) << none.output;
}

// The light-grid views where there is no grid to show are refused (they used to give a black or flat picture).
TEST(RenderCli, GridViewsNeedTheirModes) {
    for (const char* args : {"--mode forward --view gridlights", "--mode deferred --view gridslices",
                             "--mode tiled-forward --view gridslices", "--mode scene --view gridlights"}) {
        const CommandResult r = run_command(lucerna_exe() + " render -q --size 32x18 -o /tmp/lucerna_grid.png " + args);
        EXPECT_NE(r.exit_code, 0) << args << ": " << r.output;
        EXPECT_NE(r.output.find("needs a"), std::string::npos) << args << ": " << r.output;
    }
    for (const char* args : {"--mode tiled-forward --view gridlights", "--mode clustered-deferred --view gridslices"}) {
        const CommandResult r = run_command(lucerna_exe() + " render -q --size 32x18 -o /tmp/lucerna_grid.png " + args);
        EXPECT_EQ(r.exit_code, 0) << args << ": " << r.output;
    }
}

TEST(RenderCli, SceneJsonErrorsNameFileAndPlace) {
    const auto dir = temp_dir("cli_bad_json");
    write_file(dir / "typo.json", "{\"objects\": [{\"mesh\": \"cube\", \"scael\": 2}]}");
    CommandResult r = run_command(lucerna_exe() + " render '" + (dir / "typo.json").string() + "' -o /tmp/x.png");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("typo.json"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("objects[0].scael"), std::string::npos) << r.output;
    write_file(dir / "broken.json", "{\n\"objects\": [\n{\"mesh\": \"cube\",,}\n]}");
    r = run_command(lucerna_exe() + " render '" + (dir / "broken.json").string() + "' -o /tmp/x.png");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("broken.json:3"), std::string::npos) << r.output;
}

TEST(RenderCli, UnwritableOutputIsAnError) {
    const CommandResult r = run_command(lucerna_exe() + " render --size 16x16 -o /nonexistent/dir/out.png");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("/nonexistent/dir/out.png"), std::string::npos) << r.output;
}

TEST(InfoCli, JsonListsSetsOfAGeneratedObj) {
    const auto dir = temp_dir("cli_info");
    write_file(dir / "two.obj",
               "mtllib two.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nusemtl a\nf 1 2 3\nusemtl b\nf 2 4 3\n"
               "usemtl a\nf 1 3 2\n");
    write_file(dir / "two.mtl", "newmtl a\nKd 1 0 0\nnewmtl b\nKd 0 1 0\n");
    const CommandResult r = run_command(lucerna_exe() + " info --json '" + (dir / "two.obj").string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("\"material_sets\""), std::string::npos) << r.output;
}

}  // namespace
}  // namespace lucerna::test

namespace lucerna::test {
namespace {

// `render --timings` prints each phase of the first picture, with the number of image files decoded, on stderr.
TEST(RenderCli, TimingsPrintEachPhase) {
    const auto dir = temp_dir("cli_timings");
    Image image(8, 8, 4);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = std::uint8_t(i * 13);
    write_png((dir / "a.png").string(), image);
    write_png((dir / "b.png").string(), image);
    write_file(dir / "m.mtl", "newmtl A\nKd 1 1 1\nmap_Kd a.png\nmap_Ks b.png\nnewmtl B\nmap_Kd missing.png\n");
    write_file(dir / "quad.obj",
               "mtllib m.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
               "usemtl A\nf 1/1 2/2 3/3\nusemtl B\nf 1/1 3/3 4/4\n");
    const std::string command = lucerna_exe() + " render -q --timings --size 64x36 --debug-gl '" +
                                (dir / "quad.obj").string() + "' -o '" + (dir / "out.png").string() + "'";
    const CommandResult r = run_command(command);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* phase : {"GL context", "load geometry", "decode images", "shaders, targets", "GPU upload",
                              "first frame", "read back", "write file", "total"})
        EXPECT_NE(r.output.find(std::string("\n  ") + phase + " "), std::string::npos) << phase << "\n" << r.output;
    EXPECT_NE(r.output.find("(3 files, "), std::string::npos) << r.output;
    const std::string warning = "missing.png: warning: texture not found";
    const std::size_t at = r.output.find(warning);
    EXPECT_NE(at, std::string::npos) << r.output;
    EXPECT_EQ(r.output.find(warning, at + 1), std::string::npos) << "the warning printed twice:\n" << r.output;
    const CommandResult stdout_only = run_command("{ " + command + " 2>/dev/null; }");
    EXPECT_EQ(stdout_only.exit_code, 0);
    EXPECT_EQ(stdout_only.output, "") << "timings and warnings go to stderr";
    const CommandResult without =
        run_command(lucerna_exe() + " render -q --size 64x36 '" + (dir / "quad.obj").string() + "' -o '" +
                    (dir / "out2.png").string() + "'");
    EXPECT_EQ(without.output.find("lucerna: timings"), std::string::npos) << without.output;
}

// --msaa: 1, 2, 4 or 8 (else a usage error naming them), and never more than the driver offers (a usage error
// naming what it offers); a multisampled render says how many deferred pixels it shaded per sample.
TEST(RenderCli, MsaaCountsAreCheckedAndReported) {
    const auto dir = temp_dir("cli_msaa");
    const std::string out = (dir / "m.png").string();
    const CommandResult three = run_command(lucerna_exe() + " render --msaa 3 -o '" + out + "'");
    EXPECT_EQ(three.exit_code, 2) << three.output;
    EXPECT_NE(three.output.find("{1,2,4,8}"), std::string::npos) << three.output;
    const CommandResult r =
        run_command(lucerna_exe() + " render --mode deferred --msaa 4 --size 160x90 --debug-gl -o '" + out + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("msaa: 4 samples"), std::string::npos) << r.output;
    // llvmpipe offers 1 and 4: 8 is refused naming those (a driver with 8 renders it).
    const CommandResult eight = run_command(lucerna_exe() + " render --msaa 8 --size 64x36 -o '" + out + "'");
    if (eight.exit_code != 0) {
        EXPECT_EQ(eight.exit_code, 2) << eight.output;
        EXPECT_NE(eight.output.find("--msaa 8: this driver offers 1"), std::string::npos) << eight.output;
    }
}

// The oracle renders (and reports its exact lists), single-sampled only; the viewer does not offer it.
TEST(RenderCli, OracleRendersSingleSampledAndIsNotAViewerMode) {
    const auto dir = temp_dir("cli_oracle");
    const std::string out = (dir / "o.png").string();
    const CommandResult r = run_command(lucerna_exe() + " render --mode oracle --size 160x90 -o '" + out + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("light lists:"), std::string::npos) << r.output;
    EXPECT_TRUE(std::filesystem::exists(out));
    const CommandResult msaa = run_command(lucerna_exe() + " render --mode oracle --msaa 4 -o '" + out + "'");
    EXPECT_EQ(msaa.exit_code, 2) << msaa.output;
    EXPECT_NE(msaa.output.find("single-sampled"), std::string::npos) << msaa.output;
    const CommandResult view = run_command(lucerna_exe() + " view --mode oracle --frames 1");
    EXPECT_EQ(view.exit_code, 2) << view.output;
    EXPECT_NE(view.output.find("not offered by the viewer"), std::string::npos) << view.output;
}

}  // namespace
}  // namespace lucerna::test
