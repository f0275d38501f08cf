#pragma once
// What the commands check before they work: usage errors (bad option values: exit 2) apart from run errors
// (exit 1), output files tried before a long run, and render sizes against memory and the driver's limits.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "gl/limits.hpp"

namespace lucerna {

inline constexpr int kExitRunError = 1;    // a file, the GPU or the system failed
inline constexpr int kExitUsageError = 2;  // the command line is wrong (as CLI11's parse errors)

// A bad command line: main() prints it like any lucerna::Error and exits kExitUsageError.
class UsageError : public Error {
public:
    using Error::Error;
};

// Runs `f`, turning a lucerna::Error it throws into a UsageError (for parsing option values after CLI11 has run).
template <class F>
decltype(auto) as_usage_error(F&& f) {
    try {
        return std::forward<F>(f)();
    } catch (const UsageError&) {
        throw;
    } catch (const Error& e) {
        throw UsageError(e.what());
    }
}

// A CLI11 check that runs `parse` on the value (throwing lucerna::Error on a bad one), so a bad value is a parse
// error before anything runs. `option` is stripped from the front of the message (CLI11 names the option itself).
CLI::Validator checked_by(const std::string& option, std::function<void(const std::string&)> parse);

// Throws Error naming `option` and `path` when the file cannot be written (a folder, a missing folder, no
// permission). Leaves an existing file untouched; a file created to test is removed again.
void check_file_writable(const std::string& option, const std::string& path);

// The image formats `render -o` writes, by extension (case-insensitive): ".png" or ".jpg"/".jpeg". Throws
// UsageError for anything else.
enum class ImageFileType { Png, Jpeg };
ImageFileType image_file_type(const std::string& option, const std::string& path);

// Memory for one frame at width x height: the final colour (4 B/px) and depth (4), the G-buffer (12 besides the
// shared depth) and its light accumulation (16), the HDR target of tone-mapped scenes (8), the read-back image (4).
inline constexpr std::uint64_t kRenderBytesPerPixel = 48;
// With MSAA, per sample: the multisampled colour (8, RGBA16F with HDR) and depth-stencil (8), the G-buffer (12) and
// the light accumulation (16).
inline constexpr std::uint64_t kMsaaBytesPerSample = 44;
inline constexpr std::uint64_t kMaxRenderBytes = 2'000'000'000;
// Above this estimate `render` says on stderr what stage it is in.
inline constexpr std::uint64_t kProgressRenderBytes = std::uint64_t(128) << 20;
std::uint64_t render_memory_estimate(int width, int height, int samples = 1);
std::string format_bytes(std::uint64_t bytes);  // "1.6 GB", "310 MB"
// Throws UsageError when the estimate is above kMaxRenderBytes (the message gives the estimate and the limit).
void check_render_memory(const std::string& option, int width, int height, int samples = 1);
// Throws UsageError when a side is beyond the driver's texture, renderbuffer, viewport or framebuffer limits
// (gl::target_limits() of the current context).
void check_render_size_against_driver(const std::string& option, int width, int height, const gl::TargetLimits& limits);
// Throws UsageError when `samples` is not among the counts the driver offers for every target of a multisampled
// frame (gl::msaa_sample_counts()), naming those.
void check_msaa_against_driver(const std::string& option, int samples, const std::vector<int>& offered);

}  // namespace lucerna
