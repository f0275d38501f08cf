// The layers hold: core, assets and scene are CPU-only (no gl/ or render/ include, no GL call), and raw GL calls
// live only in src/gl and src/render. The build enforces the includes too (each layer sees only its allowed
// folders); this test also catches GL calls through a system header and says which file and line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>

namespace {

const std::filesystem::path kSource = std::filesystem::path(LUCERNA_SOURCE_DIR) / "src";

// Calls every line of every C++ file under src/`folder` with (file, line number, text).
template <typename F>
void for_each_line(const std::string& folder, F&& f) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(kSource / folder)) {
        const auto ext = entry.path().extension();
        if (!entry.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
        std::ifstream in(entry.path());
        std::string line;
        for (int n = 1; std::getline(in, line); ++n) f(entry.path(), n, line);
    }
}

TEST(Layering, CpuLayersIncludeNoGlOrRenderHeader) {
    const std::regex upward(R"(#\s*include\s*[<"](gl/|render/|epoxy/|EGL/|GLFW/))");
    for (const char* folder : {"core", "assets", "scene"})
        for_each_line(folder, [&](const auto& file, int n, const std::string& line) {
            EXPECT_FALSE(std::regex_search(line, upward)) << file.string() << ":" << n << ": " << line;
        });
}

TEST(Layering, RawGlCallsOnlyInGlAndRender) {
    const std::regex call(R"(\bgl[A-Z][A-Za-z0-9]+\s*\()");
    for (const char* folder : {"core", "assets", "scene", "app"})
        for_each_line(folder, [&](const auto& file, int n, const std::string& line) {
            EXPECT_FALSE(std::regex_search(line, call)) << file.string() << ":" << n << ": " << line;
        });
}

// A relative include ("../gl/...", "./x.hpp") would reach any folder whatever the layer's include roots: every include
// of ours names its layer folder from the source root, and none climbs out of it.
TEST(Layering, IncludesNameTheirLayerAndNeverEscapeIt) {
    const std::regex relative(R"(#\s*include\s*"(\.\.?/|[^"]*/\.\./))");
    const std::regex ours(R"(#\s*include\s*"([^"/]+)/)");
    const std::set<std::string> roots{"core", "assets", "scene", "gl", "render", "app", "common"};
    int includes = 0;
    for (const char* folder : {"core", "assets", "scene", "gl", "render", "app"})
        for_each_line(folder, [&](const auto& file, int n, const std::string& line) {
            EXPECT_FALSE(std::regex_search(line, relative)) << file.string() << ":" << n << ": " << line;
            std::smatch m;
            if (std::regex_search(line, m, ours)) {
                ++includes;
                EXPECT_TRUE(roots.count(m[1].str())) << file.string() << ":" << n << ": " << line;
            }
        });
    EXPECT_GT(includes, 100);  // the scan saw the project's includes
}

}  // namespace
