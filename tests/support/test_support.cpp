#include "support/test_support.hpp"

#include <unistd.h>

#include <fstream>

#include "core/paths.hpp"

namespace lucerna::test {

std::filesystem::path assets_or_empty() {
    auto dir = lucerna::assets_dir();
    std::error_code ec;
    if (std::filesystem::is_directory(dir / "nanosuit", ec)) return dir;
    return {};
}

std::filesystem::path temp_dir(const std::string& name) {
    // One folder per process: CTest runs tests in parallel (each test in its own process), and two test runs on one
    // machine must not share folders either.
    auto dir = std::filesystem::temp_directory_path() / ("lucerna_test_" + name + "_" + std::to_string(::getpid()));
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
    std::filesystem::create_directories(dir);
    return dir;
}

void write_file(const std::filesystem::path& path, const std::string& text) {
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary);
    out << text;
}

}  // namespace lucerna::test

#include <sys/wait.h>

#include <array>
#include <cstdio>

namespace lucerna::test {

CommandResult run_command(const std::string& command_line) {
    CommandResult result;
    FILE* pipe = popen((command_line + " 2>&1").c_str(), "r");
    if (!pipe) return result;
    std::array<char, 4096> buffer{};
    std::size_t n = 0;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
    const int status = pclose(pipe);
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return result;
}

std::string lucerna_exe() {
#ifdef LUCERNA_EXE
    return std::string("'") + LUCERNA_EXE + "'";
#else
    return "lucerna";
#endif
}

}  // namespace lucerna::test
