// The set-up scripts build what they promise: scripts/run.sh builds only the `lucerna` executable (its picture
// comes minutes sooner on a fresh machine), scripts/test.sh everything the tests run.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

// The script's `cmake --build` lines, comments left out.
std::vector<std::string> build_lines(const std::string& script) {
    std::ifstream in(std::filesystem::path(LUCERNA_SOURCE_DIR) / "scripts" / script);
    EXPECT_TRUE(in) << script;
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) {
        const std::size_t start = line.find_first_not_of(" \t");
        if (start == std::string::npos || line[start] == '#') continue;
        if (line.find("cmake --build") != std::string::npos) lines.push_back(line);
    }
    return lines;
}

TEST(Scripts, RunShBuildsOnlyTheLucernaTarget) {
    const std::vector<std::string> lines = build_lines("run.sh");
    ASSERT_EQ(lines.size(), 1u);
    const std::string& line = lines.front();
    const std::size_t target = line.find("--target ");
    ASSERT_NE(target, std::string::npos) << "run.sh builds every target: " << line;
    // Exactly one target, `lucerna`, and nothing after it.
    const std::string rest = line.substr(target + 9);
    EXPECT_EQ(rest.substr(0, rest.find_last_not_of(" \t") + 1), "lucerna") << line;
}

// docs/performance.md's generated tables say what docs/data holds (scripts/perf_tables.py --check).
TEST(Scripts, PerfTablesMatchTheSavedData) {
    const std::string command =
        "python3 '" + (std::filesystem::path(LUCERNA_SOURCE_DIR) / "scripts" / "perf_tables.py").string() + "' --check";
    EXPECT_EQ(std::system(command.c_str()), 0) << command << ": run scripts/perf_tables.py and commit the tables";
}

TEST(Scripts, TestShBuildsEveryTarget) {
    for (const std::string& line : build_lines("test.sh"))
        EXPECT_EQ(line.find("--target"), std::string::npos) << "test.sh must build the tests too: " << line;
}

}  // namespace
