// End-to-end tests of `lucerna view`: the viewer opens a real window (GLFW/GLX) under Xvfb, draws scripted frames
// and saves the last one; its pictures must match `lucerna render` of the same scene, size and camera.
//
// Tolerance: a channel difference of at most 2/255 on all but 0.5% of the pixels. Both programs run the same
// Renderer with the same settings on the same driver (llvmpipe: Xvfb has no GPU, and the reference render is
// pointed at Mesa's surfaceless EGL platform), so the images are expected to be identical (measured: max difference
// 0 on llvmpipe). The allowance covers what may legitimately differ between a GLX window context and an EGL
// context of one driver: a one-step rounding difference if a driver's blit decodes and re-encodes sRGB, and
// derivative-based work (mip selection, screen-space tangent frames) at silhouettes and texel edges if the two
// contexts rasterise with different tile or thread layouts. A real error (wrong camera, toggle ignored, double sRGB
// encoding, a flipped image) changes far more than 0.5% of the pixels by far more than 2.
#include <dlfcn.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "assets/image_io.hpp"
#include "support/gltf_writer.hpp"
#include "support/image_compare.hpp"
#include "support/test_support.hpp"

namespace lucerna::test {
namespace {

namespace fs = std::filesystem;

constexpr int kTolerance = 2;
constexpr double kFraction = 0.005;

bool on_path(const std::string& program) {
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "/usr/bin:/bin");
    for (std::string dir; std::getline(dirs, dir, ':');)
        if (!dir.empty() && ::access((fs::path(dir) / program).c_str(), X_OK) == 0) return true;
    return false;
}

// A private Xvfb for this test process (started on first use, stopped at exit). With -displayfd the server picks a
// free display number itself, so parallel test processes never collide. Without Xvfb, an existing DISPLAY is used.
class Display {
public:
    static Display& get() {
        static Display display;
        return display;
    }
    bool available() const { return !name_.empty(); }
    bool own_server() const { return pid_ > 0; }
    const std::string& name() const { return name_; }
    const std::string& why_not() const { return why_not_; }

    ~Display() {
        if (pid_ > 0) {
            ::kill(pid_, SIGTERM);
            ::waitpid(pid_, nullptr, 0);
        }
    }

private:
    Display() {
        if (on_path("Xvfb")) start_xvfb();
        if (name_.empty()) {
            const char* existing = std::getenv("DISPLAY");
            if (existing && *existing) name_ = existing;
        }
        if (name_.empty()) {
            why_not_ = "no X display: DISPLAY is unset and Xvfb is not installed (apt-get install xvfb)";
            return;
        }
        ::setenv("DISPLAY", name_.c_str(), 1);
    }

    void start_xvfb() {
        int fds[2];
        if (::pipe(fds) != 0) return;
        pid_ = ::fork();
        if (pid_ == 0) {
            ::close(fds[0]);
            const int devnull = ::open("/dev/null", O_WRONLY);
            if (devnull >= 0) ::dup2(devnull, STDERR_FILENO);  // Xvfb chatters about fonts and keymaps
            const std::string fd = std::to_string(fds[1]);
            ::execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1920x1080x24", "-nolisten", "tcp",
                     static_cast<char*>(nullptr));
            ::_exit(127);
        }
        ::close(fds[1]);
        std::string number;
        pollfd p{fds[0], POLLIN, 0};
        char c = 0;
        // The server writes its display number and a newline once it accepts connections.
        while (::poll(&p, 1, 15000) > 0 && ::read(fds[0], &c, 1) == 1 && c != '\n') number += c;
        ::close(fds[0]);
        if (pid_ > 0 && !number.empty()) {
            name_ = ":" + number;
        } else if (pid_ > 0) {  // it did not come up: do not leave it behind
            ::kill(pid_, SIGTERM);
            ::waitpid(pid_, nullptr, 0);
            pid_ = -1;
        }
    }

    pid_t pid_ = -1;
    std::string name_;
    std::string why_not_;
};

std::string read_text(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

struct RunResult {
    int code = -1;
    std::string output;
};

// Runs the lucerna executable with `args` (shell words), capturing stdout and stderr.
RunResult lucerna(const std::string& args, const fs::path& dir) {
    const fs::path log = dir / "output.txt";
    std::string env;
    // The reference render uses the same driver as the Xvfb window (llvmpipe), not a GPU the machine may have.
    if (Display::get().own_server() && args.rfind("render", 0) == 0) env = "LUCERNA_EGL=surfaceless ";
    const std::string command = env + "'" + std::string(LUCERNA_EXE) + "' " + args + " > '" + log.string() + "' 2>&1";
    RunResult run;
    const int status = std::system(command.c_str());
    run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.output = read_text(log);
    return run;
}

// Builds without the viewer (LUCERNA_BUILD_VIEWER=OFF, e.g. the asan preset) have no `view` command.
bool viewer_built() {
    static const bool built = lucerna("view --help", temp_dir("viewer_help")).code == 0;
    return built;
}

#define REQUIRE_VIEWER()                                                                            \
    do {                                                                                            \
        if (!viewer_built()) GTEST_SKIP() << "this build has no viewer (LUCERNA_BUILD_VIEWER=OFF)"; \
    } while (0)

// Skips unless the viewer is built and there is an X display to open its window on.
#define REQUIRE_DISPLAY()                                                          \
    do {                                                                           \
        REQUIRE_VIEWER();                                                          \
        if (!Display::get().available()) GTEST_SKIP() << Display::get().why_not(); \
    } while (0)

Image load_png(const fs::path& path) {
    Diagnostics diagnostics;
    auto image = load_image(path.string(), diagnostics);
    EXPECT_TRUE(image.has_value()) << path;
    return image ? *image : Image{};
}

// Renders `scene_args` with the viewer (scripted) and with `lucerna render`, returning {viewer, window, render}.
struct Pictures {
    Image viewer;  // the viewer's --screenshot (its offscreen target)
    Image window;  // the viewer's window back buffer after the blit
    Image render;  // lucerna render
};

Pictures render_both(const std::string& name, const std::string& scene_args, const std::string& view_args,
                     const std::string& render_args) {
    const fs::path dir = temp_dir("viewer_" + name);
    Pictures p;
    const RunResult view =
        lucerna("view " + scene_args + " --frames 3 --debug-gl " + view_args + " --screenshot '" +
                    (dir / "view.png").string() + "' --window-screenshot '" + (dir / "window.png").string() + "'",
                dir);
    EXPECT_EQ(view.code, 0) << view.output;
    const RunResult render =
        lucerna("render " + scene_args + " -q " + render_args + " -o '" + (dir / "render.png").string() + "'", dir);
    EXPECT_EQ(render.code, 0) << render.output;
    if (view.code != 0 || render.code != 0) return p;
    p.viewer = load_png(dir / "view.png");
    p.window = load_png(dir / "window.png");
    p.render = load_png(dir / "render.png");
    ::testing::Test::RecordProperty(name + "_max_difference",
                                    compare_images(p.viewer, p.render, kTolerance).max_difference);
    ::testing::Test::RecordProperty(name + "_window_max_difference",
                                    compare_images(p.window, p.render, kTolerance).max_difference);
    return p;
}

void expect_matches(const std::string& name, const Pictures& p) {
    ASSERT_FALSE(p.render.empty());
    EXPECT_IMAGES_CLOSE(name + " viewer vs render", p.viewer, p.render, kTolerance, kFraction);
    EXPECT_IMAGES_CLOSE(name + " window vs render", p.window, p.render, kTolerance, kFraction);
}

// Fraction of pixels that a switch changed by more than the tolerance: it must be clearly more than noise.
void expect_changed(const std::string& name, const Image& a, const Image& b, double at_least) {
    const auto diff = compare_images(a, b, 8);
    EXPECT_GE(diff.fraction_over, at_least)
        << name << ": the switch hardly changed the picture (max difference " << diff.max_difference << ")";
}

const std::string kSize = "--size 400x240";

TEST(Viewer, DemoSceneMatchesRender) {
    REQUIRE_DISPLAY();
    const Pictures p = render_both("demo", kSize, "", "");
    expect_matches("demo", p);
}

// The environment options reach the viewer as they reach render: lighting, rotation and the blurred background.
TEST(Viewer, EnvironmentMatchesRender) {
    REQUIRE_DISPLAY();
    const std::string scene =
        kSize + " --environment sky --environment-rotation 40 --background environment --background-blur 0.3";
    const Pictures p = render_both("environment", scene, "", "");
    expect_matches("environment", p);
    const Pictures plain = render_both("environment_none", kSize, "", "");
    if (!plain.render.empty()) expect_changed("environment", plain.render, p.render, 0.5);
}

// Animated files: a scripted run stays at --time unless told to play, and then steps 1/30 s per frame (the first
// frame shows --time itself), so its third frame is `render --time T + 2/30`.
TEST(Viewer, AnimationPlaysInFixedStepsAndPausesAtTime) {
    REQUIRE_DISPLAY();
    const fs::path dir = temp_dir("viewer_animation_file");
    write_file(dir / "cylinder.gltf", skinned_cylinder().gltf_embedded());
    const std::string scene = "'" + (dir / "cylinder.gltf").string() + "' " + kSize + " --camera 0,1.2,5:-0.3,1,0";
    const Pictures paused = render_both("animation_paused", scene + " --time 0.3", "", "");
    expect_matches("animation paused", paused);
    const Pictures playing = render_both("animation_playing", scene, "--time 0.3 --set play=on",
                                         "--time " + std::to_string(0.3 + 2.0 / 30.0));
    expect_matches("animation playing", playing);
    if (!paused.render.empty() && !playing.render.empty())
        expect_changed("animation", paused.render, playing.render, 0.002);
}

TEST(Viewer, SharedSceneOptionsMatchRender) {
    REQUIRE_DISPLAY();
    const std::string scene = kSize + " --lights 12 --seed 7 --camera 2,3,7:0,0.5,0";
    const Pictures p = render_both("options", scene, "", "");
    expect_matches("options", p);
}

TEST(Viewer, NormalMapToggleMatchesRender) {
    REQUIRE_DISPLAY();
    const Pictures on = render_both("normals_on", kSize, "--set normal_maps=on", "");
    const Pictures off = render_both("normals_off", kSize, "--set normal_maps=off", "--no-normal-maps");
    expect_matches("normal maps on", on);
    expect_matches("normal maps off", off);
    // The switch has to do something visible (the demo's brick wall has a normal map), in both programs alike.
    expect_changed("viewer", on.viewer, off.viewer, 0.02);
    expect_changed("render", on.render, off.render, 0.02);
}

TEST(Viewer, ModeAndDebugViewMatchRender) {
    REQUIRE_DISPLAY();
    const Pictures p =
        render_both("deferred_normal", kSize, "--mode deferred --set view=normal", "--mode deferred --view normal");
    expect_matches("deferred normal view", p);
    const Pictures t =
        render_both("specular_tangents", kSize, "--view specular --set tangents=vertex --set specular_maps=off",
                    "--view specular --tangents vertex --no-specular-maps");
    expect_matches("specular view", t);
}

// The split view: the window shows forward (A) left of the divider and deferred MSAA 4 (B) right of it, each half
// what `lucerna render` draws in that mode; the difference image of forward against deferred (no MSAA) is near black
// and says so in the exit line (max and mean |A - B|), while MSAA 4 against none differs at the edges.
TEST(Viewer, SplitViewShowsTwoModesAndTheirDifference) {
    REQUIRE_DISPLAY();
    const fs::path dir = temp_dir("viewer_split");
    const RunResult split =
        lucerna("view " + kSize + " --frames 3 --debug-gl --mode forward --set split=on --set split_mode=deferred " +
                    "--set split_msaa=4 --window-screenshot '" + (dir / "split.png").string() + "'",
                dir);
    ASSERT_EQ(split.code, 0) << split.output;
    const RunResult a = lucerna("render " + kSize + " -q --mode forward -o '" + (dir / "a.png").string() + "'", dir);
    const RunResult b =
        lucerna("render " + kSize + " -q --mode deferred --msaa 4 -o '" + (dir / "b.png").string() + "'", dir);
    ASSERT_EQ(a.code, 0) << a.output;
    ASSERT_EQ(b.code, 0) << b.output;
    const Image window = load_png(dir / "split.png"), left = load_png(dir / "a.png"), right = load_png(dir / "b.png");
    ASSERT_EQ(window.width, 400);
    // Each half against its mode's picture (the 3 columns about the divider are the line).
    auto half = [](const Image& image, int x0, int x1) {
        Image out(x1 - x0, image.height, 4);
        for (int y = 0; y < image.height; ++y)
            for (int x = x0; x < x1; ++x)
                for (int c = 0; c < 4; ++c) out.at(x - x0, y)[c] = c == 3 ? 255 : image.at(x, y)[c];
        return out;
    };
    EXPECT_IMAGES_CLOSE("split left = forward", half(window, 0, 198), half(left, 0, 198), kTolerance, kFraction);
    EXPECT_IMAGES_CLOSE("split right = deferred msaa 4", half(window, 202, 400), half(right, 202, 400), kTolerance,
                        kFraction);
    EXPECT_NE(split.output.find("split view: forward | deferred msaa 4"), std::string::npos) << split.output;

    // The difference image: forward against deferred is within a few bytes everywhere.
    const RunResult same = lucerna("view " + kSize + " --frames 2 --set split=on --set split_difference=on " +
                                       "--window-screenshot '" + (dir / "diff.png").string() + "'",
                                   dir);
    ASSERT_EQ(same.code, 0) << same.output;
    const Image diff = load_png(dir / "diff.png");
    int bright = 0;
    for (int y = 0; y < diff.height; ++y)
        for (int x = 0; x < diff.width; ++x) bright += diff.at(x, y)[0] > 128 || diff.at(x, y)[1] > 128 ? 1 : 0;
    EXPECT_LT(bright, diff.width * diff.height / 200) << "forward and deferred differ on many pixels";
    const auto at = same.output.find("max |A-B| ");
    ASSERT_NE(at, std::string::npos) << same.output;
    EXPECT_LE(std::stoi(same.output.substr(at + 10)), 60) << same.output;
    // MSAA 4 against none: the edges differ.
    const RunResult msaa =
        lucerna("view " + kSize + " --frames 2 --set split=on --set split_mode=forward " + "--set split_msaa=4", dir);
    ASSERT_EQ(msaa.code, 0) << msaa.output;
    const auto m = msaa.output.find("max |A-B| ");
    ASSERT_NE(m, std::string::npos) << msaa.output;
    EXPECT_GT(std::stoi(msaa.output.substr(m + 10)), 30) << msaa.output;
}

TEST(Viewer, UiDrawsWithoutGlErrors) {
    REQUIRE_DISPLAY();
    const fs::path dir = temp_dir("viewer_ui");
    const RunResult run = lucerna("view " + kSize + " --frames 4 --debug-gl --show-ui --set markers=on --screenshot '" +
                                      (dir / "ui.png").string() + "'",
                                  dir);
    ASSERT_EQ(run.code, 0) << run.output;
    const RunResult bare = lucerna("render " + kSize + " -q -o '" + (dir / "bare.png").string() + "'", dir);
    ASSERT_EQ(bare.code, 0) << bare.output;
    // With the UI shown the screenshot is the window, panels included: it must differ from the bare scene.
    expect_changed("ui", load_png(dir / "ui.png"), load_png(dir / "bare.png"), 0.05);
}

TEST(Viewer, MissingSceneFailsAScriptedRun) {
    REQUIRE_DISPLAY();
    const fs::path dir = temp_dir("viewer_missing");
    const RunResult run = lucerna("view '" + (dir / "nope.obj").string() + "' --frames 1", dir);
    EXPECT_NE(run.code, 0);
    EXPECT_NE(run.output.find("nope.obj"), std::string::npos) << run.output;
}

TEST(Viewer, RejectsUnknownSetting) {
    // Options are checked before any window opens, so this needs no display.
    REQUIRE_VIEWER();
    const fs::path dir = temp_dir("viewer_bad_set");
    const RunResult run = lucerna("view --frames 1 --set sparkle=on", dir);
    EXPECT_NE(run.code, 0);
    EXPECT_NE(run.output.find("sparkle"), std::string::npos) << run.output;
    const RunResult bad_value = lucerna("view --frames 1 --set normal_maps=maybe", dir);
    EXPECT_NE(bad_value.code, 0);
    EXPECT_NE(bad_value.output.find("on or off"), std::string::npos) << bad_value.output;
}

// The scripted run's summary: the mean frame time and the FPS come from the same numbers (FPS = 1000 / ms, to the
// printed rounding), the CPU time per frame is labelled as such and is part of the frame time, and the CPU and GPU
// time per pass name the same passes. (The summary used to print a smoothed CPU time that still carried the first
// frame's shader compilation: "9.4 FPS after the first (895.78 ms CPU per frame)".)
struct Summary {
    int frames = 0;
    double frame_ms = 0, fps = 0, cpu_ms = 0;
    std::string timing;
    std::vector<std::pair<std::string, double>> cpu_passes, gpu_passes;
};

std::vector<std::pair<std::string, double>> pass_list(const std::string& text) {
    std::vector<std::pair<std::string, double>> passes;
    std::stringstream words(text);
    std::string name;
    double ms = 0;
    while (words >> name >> ms) passes.emplace_back(name, ms);
    return passes;
}

Summary parse_summary(const std::string& output) {
    Summary s;
    std::smatch m;
    const std::regex head(
        R"(view: (\d+) frames at \d+x\d+, after the first: ([0-9.]+) ms per frame \(([0-9.]+) FPS\), )"
        R"(CPU time ([0-9.]+) ms per frame, )");
    EXPECT_TRUE(std::regex_search(output, m, head)) << output;
    if (m.empty()) return s;
    s.frames = std::stoi(m[1]);
    s.frame_ms = std::stod(m[2]);
    s.fps = std::stod(m[3]);
    s.cpu_ms = std::stod(m[4]);
    const std::regex cpu(R"(view: CPU time per pass \(ms per frame, timing (sync|async)\):([^\n]*))");
    EXPECT_TRUE(std::regex_search(output, m, cpu)) << output;
    if (!m.empty()) {
        s.timing = m[1];
        s.cpu_passes = pass_list(m[2]);
    }
    const std::regex gpu(R"(view: GPU time per pass \(ms, the last query read back\):([^\n]*))");
    EXPECT_TRUE(std::regex_search(output, m, gpu)) << output;
    if (!m.empty()) s.gpu_passes = pass_list(m[1]);
    return s;
}

void expect_consistent(const Summary& s, int frames, const std::string& output) {
    EXPECT_EQ(s.frames, frames) << output;
    ASSERT_GT(s.frame_ms, 0.0) << output;
    // 1000 / ms against the FPS printed to 0.1, with ms itself printed to 0.01.
    EXPECT_NEAR(s.fps, 1000.0 / s.frame_ms, 0.05 + 1000.0 / (s.frame_ms * s.frame_ms) * 0.005 + 1e-9) << output;
    EXPECT_LE(s.cpu_ms, s.frame_ms + 0.01) << "the CPU time is part of each frame's time\n" << output;
    ASSERT_FALSE(s.cpu_passes.empty()) << output;
    double pass_sum = 0;
    for (const auto& [pass, ms] : s.cpu_passes) pass_sum += ms;
    EXPECT_LE(pass_sum, s.cpu_ms + 0.01 * double(s.cpu_passes.size()) + 0.01)
        << "the passes run inside the frame's CPU time\n"
        << output;
    ASSERT_EQ(s.cpu_passes.size(), s.gpu_passes.size()) << output;
    for (std::size_t i = 0; i < s.cpu_passes.size(); ++i) EXPECT_EQ(s.cpu_passes[i].first, s.gpu_passes[i].first);
}

TEST(Viewer, ExitSummaryIsConsistent) {
    REQUIRE_DISPLAY();
    const fs::path dir = temp_dir("viewer_summary");
    const RunResult run = lucerna("view " + kSize + " --frames 6 --set vsync=off", dir);
    ASSERT_EQ(run.code, 0) << run.output;
    const Summary s = parse_summary(run.output);
    expect_consistent(s, 6, run.output);
    EXPECT_EQ(s.timing, "async");
}

// --set timing=sync (the Stats panel's "timing: sync"): glFinish around each pass, so its CPU time includes its
// execution. On llvmpipe, whose timer queries miss the rasterisation it defers to the flush, the passes then hold
// most of the frame's CPU time (without sync they hold almost none of it: the work lands in whichever later call
// flushes).
TEST(Viewer, SyncTimingMeasuresEachPass) {
    REQUIRE_DISPLAY();
    const fs::path dir = temp_dir("viewer_sync_timing");
    const RunResult run = lucerna("view " + kSize + " --frames 6 --set vsync=off --set timing=sync", dir);
    ASSERT_EQ(run.code, 0) << run.output;
    const Summary s = parse_summary(run.output);
    expect_consistent(s, 6, run.output);
    EXPECT_EQ(s.timing, "sync");
    if (run.output.find("llvmpipe") != std::string::npos) {
        double pass_sum = 0;
        for (const auto& [pass, ms] : s.cpu_passes) pass_sum += ms;
        EXPECT_GE(pass_sum, 0.5 * s.cpu_ms) << run.output;
    }
    EXPECT_NE(lucerna("view --frames 1 --set timing=sometimes", dir).output.find("sync or async"), std::string::npos);
}

// At the default 1280x720 the panels cover at most 35% of the window and no item reaches past a panel's right edge
// (labels used to be cut: "occlusion streng"; the panels covered 54%). The viewer reports its panels' rectangles
// ("ui:" line); the screenshot against the bare scene checks the share independently (a lower bound: panel pixels
// over a background of the panel's own colour do not differ).
// No two panels cover each other either, also with the Stats panel's split-view section open (`extra`), which
// makes it tall: it then stops above the Materials panel and scrolls.
void expect_panels_fit(const std::string& name, const std::string& scene, const std::string& extra = "",
                       double max_share = 35.0) {
    const fs::path dir = temp_dir("viewer_panels_" + name);
    const RunResult run = lucerna("view " + scene + " --frames 4 --show-ui --set vsync=off " + extra +
                                      " --screenshot '" + (dir / "ui.png").string() + "'",
                                  dir);
    ASSERT_EQ(run.code, 0) << run.output;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(
        run.output, m, std::regex(R"(ui: panels cover ([0-9.]+)% of 1280x720 .*; cut off: (.*); overlaps: (.*))")))
        << run.output;
    EXPECT_LE(std::stod(m[1]), max_share) << run.output;
    EXPECT_EQ(m[2].str(), "none") << run.output;
    EXPECT_EQ(m[3].str(), "none") << run.output;
    if (!extra.empty()) return;  // the bare render below has no split view
    const RunResult bare = lucerna("render " + scene + " -q -o '" + (dir / "bare.png").string() + "'", dir);
    ASSERT_EQ(bare.code, 0) << bare.output;
    const auto diff = compare_images(load_png(dir / "ui.png"), load_png(dir / "bare.png"), 8);
    ::testing::Test::RecordProperty(name + "_panel_pixels", std::to_string(diff.fraction_over));
    EXPECT_GE(diff.fraction_over, 0.15) << "the panels are drawn";
    EXPECT_LE(diff.fraction_over, 0.36) << "the screenshot agrees with the panel rectangles";
}

TEST(Viewer, PanelsLeaveMostOfTheWindowFree) {
    REQUIRE_DISPLAY();
    expect_panels_fit("demo", "");
}

TEST(Viewer, PanelsStayApartWithTheSplitViewSectionOpen) {
    REQUIRE_DISPLAY();
    expect_panels_fit("split", "", "--set split=on --set split_difference=on", 45.0);
}

TEST(Viewer, GltfMaterialPanelFitsAt1280x720) {
    LUCERNA_REQUIRE_ASSETS();
    REQUIRE_DISPLAY();
    // A metallic-roughness material shows the longest labels (occlusion strength, emissive strength).
    expect_panels_fit("gltf", "'" + (assets_or_empty() / "gltf" / "NormalTangentTest.glb").string() + "'");
}

// Waits until the file (the viewer's stdout/stderr) contains `needle` after its first `after` characters, or
// `seconds` pass.
bool wait_for_text(const fs::path& log, const std::string& needle, double seconds, std::size_t after = 0) {
    for (int i = 0; i < int(seconds * 20); ++i) {
        const std::string text = read_text(log);
        if (text.size() > after && text.find(needle, after) != std::string::npos) return true;
        ::usleep(50000);
    }
    return false;
}

TEST(Viewer, ShaderHotReloadReportsErrorsAndKeepsRunning) {
    REQUIRE_DISPLAY();
    const fs::path dir = temp_dir("viewer_reload");
    const fs::path shaders = dir / "shaders";
    fs::copy(fs::path(LUCERNA_SOURCE_DIR) / "shaders", shaders, fs::copy_options::recursive);
    const fs::path frag = shaders / "forward.frag";
    const std::string original = read_text(frag);
    const fs::path log = dir / "log.txt";

    const pid_t viewer = ::fork();
    if (viewer == 0) {  // an interactive viewer (no --frames), as a person would run it while editing shaders
        ::setenv("LUCERNA_SHADER_DIR", shaders.c_str(), 1);
        const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(out, STDOUT_FILENO);
        ::dup2(out, STDERR_FILENO);
        ::execl(LUCERNA_EXE, LUCERNA_EXE, "view", "--size", "96x64", "--set", "ui=off", static_cast<char*>(nullptr));
        ::_exit(127);
    }
    ASSERT_GT(viewer, 0);
    const bool started = wait_for_text(log, "lucerna view:", 60);
    bool broke = false, recovered = false, alive = false;
    if (started) {
        write_file(frag, original + "\nthis does not compile\n");
        broke = wait_for_text(log, "shader reload failed", 30);
        alive = ::waitpid(viewer, nullptr, WNOHANG) == 0;
        const std::size_t seen = read_text(log).size();  // only a reload after the fix counts
        write_file(frag, original + "\n// edited\n");
        recovered = wait_for_text(log, "shaders reloaded", 30, seen);
    }
    ::kill(viewer, SIGTERM);
    ::waitpid(viewer, nullptr, 0);
    const std::string output = read_text(log);
    ASSERT_TRUE(started) << output;
    EXPECT_TRUE(broke) << output;
    EXPECT_NE(output.find("forward.frag"), std::string::npos) << "the error names the file:\n" << output;
    EXPECT_TRUE(alive) << "a broken shader must not end the viewer:\n" << output;
    EXPECT_TRUE(recovered) << output;
}

// Synthetic pointer and key input through XTest, with libX11 and libXtst opened at run time (their headers are not
// needed; without the libraries the test that uses this is skipped).
class FakeInput {
public:
    FakeInput() {
        x11_ = ::dlopen("libX11.so.6", RTLD_NOW);
        xtst_ = ::dlopen("libXtst.so.6", RTLD_NOW);
        if (!x11_ || !xtst_) return;
        open_ = reinterpret_cast<void* (*)(const char*)>(::dlsym(x11_, "XOpenDisplay"));
        close_ = reinterpret_cast<int (*)(void*)>(::dlsym(x11_, "XCloseDisplay"));
        flush_ = reinterpret_cast<int (*)(void*)>(::dlsym(x11_, "XFlush"));
        keysym_ = reinterpret_cast<unsigned long (*)(const char*)>(::dlsym(x11_, "XStringToKeysym"));
        keycode_ = reinterpret_cast<unsigned char (*)(void*, unsigned long)>(::dlsym(x11_, "XKeysymToKeycode"));
        motion_ =
            reinterpret_cast<int (*)(void*, int, int, int, unsigned long)>(::dlsym(xtst_, "XTestFakeMotionEvent"));
        button_ =
            reinterpret_cast<int (*)(void*, unsigned, int, unsigned long)>(::dlsym(xtst_, "XTestFakeButtonEvent"));
        key_ = reinterpret_cast<int (*)(void*, unsigned, int, unsigned long)>(::dlsym(xtst_, "XTestFakeKeyEvent"));
        if (open_ && close_ && flush_ && keysym_ && keycode_ && motion_ && button_ && key_) display_ = open_(nullptr);
    }
    ~FakeInput() {
        if (display_) close_(display_);
        if (xtst_) ::dlclose(xtst_);
        if (x11_) ::dlclose(x11_);
    }
    bool available() const { return display_ != nullptr; }
    void click(int x, int y) {
        motion_(display_, -1, x, y, 0);
        flush_(display_);
        ::usleep(300000);
        button_(display_, 1, 1, 0);
        flush_(display_);
        ::usleep(300000);
        button_(display_, 1, 0, 0);
        flush_(display_);
        ::usleep(500000);
    }
    // A keysym name ("t", "period", "Return") pressed and released `hold_ms` later.
    void tap(const char* name, int hold_ms = 0) {
        const unsigned code = keycode_(display_, keysym_(name));
        key_(display_, code, 1, 0);
        flush_(display_);
        if (hold_ms > 0) ::usleep(useconds_t(hold_ms) * 1000);
        key_(display_, code, 0, 0);
        flush_(display_);
        ::usleep(50000);
    }

private:
    void *x11_ = nullptr, *xtst_ = nullptr, *display_ = nullptr;
    void* (*open_)(const char*) = nullptr;
    int (*close_)(void*) = nullptr;
    int (*flush_)(void*) = nullptr;
    unsigned long (*keysym_)(const char*) = nullptr;
    unsigned char (*keycode_)(void*, unsigned long) = nullptr;
    int (*motion_)(void*, int, int, int, unsigned long) = nullptr;
    int (*button_)(void*, unsigned, int, unsigned long) = nullptr;
    int (*key_)(void*, unsigned, int, unsigned long) = nullptr;
};

// Enter in the Scene panel's path field opens the file — with a normal 50 ms tap, shorter than one llvmpipe frame:
// ImGui 1.86's GLFW backend only keeps whether a key is down, so a key pressed and released within one frame used
// to be lost and the file stayed closed. Drives an interactive viewer with XTest on the test's own Xvfb (never on
// someone's desktop).
TEST(Viewer, EnterInThePathFieldOpensTheFile) {
    REQUIRE_DISPLAY();
    if (!Display::get().own_server()) GTEST_SKIP() << "synthetic input only on a private Xvfb";
    FakeInput input;
    if (!input.available()) GTEST_SKIP() << "no libX11/libXtst for synthetic input";
    const fs::path dir = temp_dir("viewer_enter");
    write_file(dir / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const fs::path log = dir / "log.txt";
    const pid_t viewer = ::fork();
    if (viewer == 0) {
        if (::chdir(dir.c_str()) != 0) ::_exit(126);  // the path typed is relative: no shifted characters needed
        const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(out, STDOUT_FILENO);
        ::dup2(out, STDERR_FILENO);
        ::execl(LUCERNA_EXE, LUCERNA_EXE, "view", "--size", "1280x720", "--set", "vsync=off",
                static_cast<char*>(nullptr));
        ::_exit(127);
    }
    ASSERT_GT(viewer, 0);
    bool opened = false;
    const bool started = wait_for_text(log, "lucerna view:", 60);
    if (started) {
        ::usleep(500000);
        // The path field: the Lucerna panel's fourth row (panel at 10,10; title bar, Scene header, source, counts),
        // with ImGui's default font; the window sits at the screen's origin (Xvfb has no window manager).
        input.click(100, 103);
        for (const char* key : {"t", "r", "i", "period", "o", "b", "j"}) input.tap(key);
        input.tap("Return", 50);
        opened = wait_for_text(log, "opened tri.obj", 30);
    }
    ::kill(viewer, SIGTERM);
    ::waitpid(viewer, nullptr, 0);
    const std::string output = read_text(log);
    ASSERT_TRUE(started) << output;
    EXPECT_TRUE(opened) << output;
}

TEST(Viewer, NanosuitMatchesRender) {
    LUCERNA_REQUIRE_ASSETS();
    REQUIRE_DISPLAY();
    const std::string scene = "'" + (assets_or_empty() / "nanosuit" / "nanosuit.obj").string() + "' " + kSize;
    const Pictures on = render_both("nanosuit_on", scene, "", "");
    const Pictures off = render_both("nanosuit_off", scene, "--set normal_maps=off", "--no-normal-maps");
    expect_matches("nanosuit", on);
    expect_matches("nanosuit without normal maps", off);
    expect_changed("nanosuit viewer", on.viewer, off.viewer, 0.01);
}

}  // namespace
}  // namespace lucerna::test
