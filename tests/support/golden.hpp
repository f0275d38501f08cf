#pragma once
// Golden images (tests/golden): regression guards for whole pictures. Each case is a `lucerna render` command line
// from tests/golden/cases.txt; the test renders it and compares with the stored PNG within the stated tolerance.
#include <filesystem>
#include <string>
#include <vector>

namespace lucerna::test {

struct GoldenCase {
    std::string name;
    // "nanosuit" stands for the shared Nanosuit OBJ, "assets:PATH" for PATH in the shared assets folder.
    std::vector<std::string> arguments;
    bool needs_assets() const;
};

// 2/255 per channel (llvmpipe is deterministic; the slack absorbs Mesa versions), at most 0.1% of pixels over.
constexpr int kGoldenTolerance = 2;
constexpr double kGoldenFraction = 0.001;

std::vector<GoldenCase> golden_cases();
std::filesystem::path golden_dir();
// Renders `c` with the lucerna executable and compares with its golden PNG (gtest expectations).
void check_golden(const GoldenCase& c);

}  // namespace lucerna::test
