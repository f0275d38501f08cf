#include "app/bench/output_check.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "app/bench/plot_script.hpp"
#include "core/error.hpp"

namespace lucerna::bench {

namespace {

namespace fs = std::filesystem;

// Opens the file for appending (which neither truncates nor changes an existing one); a file created only for
// this test is removed again.
void check_file(const std::string& option, const std::string& path) {
    if (path.empty()) return;
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw Error(path, 0, option + ": is a folder, expected a file name");
    const bool existed = fs::exists(path, ec);
    {
        std::ofstream out(path, std::ios::binary | std::ios::app);
        if (!out) {
            const fs::path parent = fs::path(path).parent_path();
            const std::string why = !parent.empty() && !fs::is_directory(parent, ec)
                                        ? "the folder " + parent.string() + " does not exist"
                                        : std::string(std::strerror(errno));
            throw Error(path, 0, option + ": cannot write (" + why + ")");
        }
    }
    if (!existed) fs::remove(path, ec);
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
