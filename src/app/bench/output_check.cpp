#include "app/bench/output_check.hpp"

#include <filesystem>

#include "app/bench/plot_script.hpp"
#include "app/cli_checks.hpp"
#include "core/error.hpp"

namespace lucerna::bench {

namespace {

namespace fs = std::filesystem;

// Opens the file for appending (which neither truncates nor changes an existing one); a file created only for
// this test is removed again (app/cli_checks.cpp, shared with `render -o`).
void check_file(const std::string& option, const std::string& path) {
    check_file_writable(option, path);
}

void check_folder(const std::string& option, const std::string& path) {
    if (path.empty()) return;
    std::error_code ec;
    fs::create_directories(path, ec);
    if (!fs::is_directory(path))
        throw Error(path, 0, option + ": cannot create the folder" + (ec ? " (" + ec.message() + ")" : ""));
    check_file(option, (fs::path(path) / ".lucerna_bench_write_test").string());
}

}  // namespace

void check_outputs_writable(const BenchOptions& options) {
    check_file("--json", options.json);
    check_file("--csv", options.csv);
    if (!options.plot.empty()) {
        const std::string ext = fs::path(options.plot).extension().string();
        if (ext != ".png" && ext != ".svg" && ext != ".pdf")
            throw Error(options.plot, 0, "--plot: expected a .png, .svg or .pdf file name");
        check_file("--plot", options.plot);
        check_plot_available();
    }
    check_folder("--save-images", options.save_images);
}

}  // namespace lucerna::bench
