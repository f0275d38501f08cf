#include "support/golden.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "assets/image_io.hpp"
#include "support/image_compare.hpp"
#include "support/test_support.hpp"

namespace lucerna::test {

bool GoldenCase::needs_assets() const {
    return !arguments.empty() && (arguments[0] == "nanosuit" || arguments[0].starts_with("assets:"));
}

std::filesystem::path golden_dir() {
    return std::filesystem::path(LUCERNA_SOURCE_DIR) / "tests" / "golden";
}

std::vector<GoldenCase> golden_cases() {
    std::vector<GoldenCase> cases;
    std::ifstream in(golden_dir() / "cases.txt");
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream words(line);
        GoldenCase c;
        words >> c.name;
        for (std::string w; words >> w;) c.arguments.push_back(w);
        cases.push_back(std::move(c));
    }
    return cases;
}

void check_golden(const GoldenCase& c) {
    const auto out = temp_dir("golden_" + c.name) / (c.name + ".png");
    std::string command = lucerna_exe() + " render -q -o '" + out.string() + "'";
    for (const std::string& a : c.arguments)
        command += " '" +
                   (a == "nanosuit"            ? (assets_or_empty() / "nanosuit/nanosuit.obj").string()
                    : a.starts_with("assets:") ? (assets_or_empty() / a.substr(7)).string()
                                               : a) +
                   "'";
    const CommandResult r = run_command(command);
    ASSERT_EQ(r.exit_code, 0) << command << "\n" << r.output;
    Diagnostics diagnostics;
    const auto golden = load_image((golden_dir() / (c.name + ".png")).string(), diagnostics);
    ASSERT_TRUE(golden) << "no golden image for " << c.name << " (scripts/update_golden.sh makes them)";
    const auto actual = load_image(out.string(), diagnostics);
    ASSERT_TRUE(actual) << out;
    ASSERT_EQ(actual->width, golden->width);
    ASSERT_EQ(actual->height, golden->height);
    EXPECT_IMAGES_CLOSE("golden_" + c.name, *actual, *golden, kGoldenTolerance, kGoldenFraction);
}

}  // namespace lucerna::test
