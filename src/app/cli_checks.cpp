#include "app/cli_checks.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace lucerna {

namespace fs = std::filesystem;

CLI::Validator checked_by(const std::string& option, std::function<void(const std::string&)> parse) {
    return CLI::Validator(
        [option, parse = std::move(parse)](std::string& value) -> std::string {
            try {
                parse(value);
                return {};
            } catch (const Error& e) {
                std::string message = e.what();
                if (message.rfind(option + " ", 0) == 0) message.erase(0, option.size() + 1);
                return message;
            }
        },
        "");
}

void check_file_writable(const std::string& option, const std::string& path) {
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

ImageFileType image_file_type(const std::string& option, const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".png") return ImageFileType::Png;
    if (ext == ".jpg" || ext == ".jpeg") return ImageFileType::Jpeg;
    throw UsageError(option + " '" + path + "': expected a .png, .jpg or .jpeg file name");
}

std::uint64_t render_memory_estimate(int width, int height, int samples) {
    const std::uint64_t per_pixel =
        kRenderBytesPerPixel + (samples > 1 ? std::uint64_t(samples) * kMsaaBytesPerSample : 0);
    return std::uint64_t(std::max(width, 0)) * std::uint64_t(std::max(height, 0)) * per_pixel;
}

void check_msaa_against_driver(const std::string& option, int samples, const std::vector<int>& offered) {
    if (std::find(offered.begin(), offered.end(), samples) != offered.end()) return;
    std::string list;
    for (int n : offered) list += (list.empty() ? "" : ", ") + std::to_string(n);
    throw UsageError(option + " " + std::to_string(samples) + ": this driver offers " + list +
                     " samples per pixel for every target of a multisampled frame");
}

std::string format_bytes(std::uint64_t bytes) {
    char text[32];
    if (bytes >= 1000000000ull)
        std::snprintf(text, sizeof text, "%.1f GB", double(bytes) / 1e9);
    else
        std::snprintf(text, sizeof text, "%.0f MB", std::ceil(double(bytes) / 1e6));
    return text;
}

void check_render_memory(const std::string& option, int width, int height, int samples) {
    const std::uint64_t bytes = render_memory_estimate(width, height, samples);
    if (bytes <= kMaxRenderBytes) return;
    const std::uint64_t per_pixel = render_memory_estimate(1, 1, samples);
    const int side = int(std::sqrt(double(kMaxRenderBytes / per_pixel)));
    throw UsageError(option + " " + std::to_string(width) + "x" + std::to_string(height) + ": about " +
                     format_bytes(bytes) + " for one frame (" + std::to_string(per_pixel) +
                     " B per pixel: targets, G-buffer, read-back" +
                     (samples > 1 ? ", " + std::to_string(samples) + " samples" : std::string()) +
                     "), more than the limit of " + format_bytes(kMaxRenderBytes) + " (e.g. at most " +
                     std::to_string(side) + "x" + std::to_string(side) + ", or 7680x4320)");
}

void check_render_size_against_driver(const std::string& option, int width, int height,
                                      const gl::TargetLimits& limits) {
    if ((limits.max_width > 0 && width > limits.max_width) || (limits.max_height > 0 && height > limits.max_height))
        throw UsageError(option + " " + std::to_string(width) + "x" + std::to_string(height) +
                         ": beyond this driver's limits of " + std::to_string(limits.max_width) + "x" +
                         std::to_string(limits.max_height) + " (GL_MAX_TEXTURE_SIZE " +
                         std::to_string(limits.texture_size) + ", GL_MAX_RENDERBUFFER_SIZE " +
                         std::to_string(limits.renderbuffer_size) + ")");
}

}  // namespace lucerna
