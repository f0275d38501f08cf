#pragma once
// Shared helpers for the test binaries.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace lucerna::test {

// The shared assets folder, or empty if it is not there.
std::filesystem::path assets_or_empty();

// A fresh, empty temporary folder for one test, private to this process.
std::filesystem::path temp_dir(const std::string& name);

// Writes text to a file, creating folders.
void write_file(const std::filesystem::path& path, const std::string& text);

}  // namespace lucerna::test

// Skips (never passes) the current test when the shared assets are missing.
#define LUCERNA_REQUIRE_ASSETS()                                                                        \
    do {                                                                                                \
        if (::lucerna::test::assets_or_empty().empty())                                                 \
            GTEST_SKIP() << "shared assets not found (set LUCERNA_ASSETS or provide ../shared/assets)"; \
    } while (0)

namespace lucerna::test {

struct CommandResult {
    int exit_code = -1;
    std::string output;  // stdout and stderr together
};
// Runs a shell command line and captures its output (for end-to-end tests of the lucerna executable).
CommandResult run_command(const std::string& command_line);
// The lucerna executable built with the tests, quoted for a shell.
std::string lucerna_exe();

}  // namespace lucerna::test
