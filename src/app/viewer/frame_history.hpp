#pragma once
// Frame timing for the Stats panel: the last few hundred frame times (for the graph), and over the same window of
// about half a second the mean frame time, the FPS it gives, and the mean CPU time the viewer spent on each frame
// (its work from polling events to the swap, which on llvmpipe includes the rasterisation).
#include <array>
#include <chrono>
#include <cstddef>

namespace lucerna::viewer {

class FrameHistory {
public:
    static constexpr std::size_t kSize = 240;

    // Called once per frame, after the frame's CPU work (cpu_ms) was measured.
    void add(double frame_ms, double cpu_ms);

    double fps() const { return mean_frame_ms_ > 0.0 ? 1000.0 / mean_frame_ms_ : 0.0; }
    double mean_frame_ms() const { return mean_frame_ms_; }  // over the last window: fps() is 1000 / this
    double cpu_ms() const { return mean_cpu_ms_; }           // over the same window
    double frame_ms() const { return frame_ms_[newest()]; }  // the newest frame alone
    // Frame times, oldest first from offset() (ImGui::PlotLines takes a ring buffer and an offset).
    const float* frame_ms_data() const { return frame_ms_.data(); }
    int offset() const { return int(next_); }
    std::size_t count() const { return count_; }
    std::size_t frames() const { return frames_; }

private:
    std::size_t newest() const { return (next_ + kSize - 1) % kSize; }
    std::array<float, kSize> frame_ms_{};
    std::size_t next_ = 0, count_ = 0, frames_ = 0;
    double mean_cpu_ms_ = 0.0, mean_frame_ms_ = 0.0;
    double window_ms_ = 0.0, window_cpu_ms_ = 0.0;
    int window_frames_ = 0;
};

// Milliseconds on a steady clock.
class Stopwatch {
public:
    Stopwatch() : start_(std::chrono::steady_clock::now()) {}
    double ms() const {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
    }
    // Milliseconds since the last restart (or construction), restarting the watch.
    double lap() {
        const auto now = std::chrono::steady_clock::now();
        const double t = std::chrono::duration<double, std::milli>(now - start_).count();
        start_ = now;
        return t;
    }

private:
    std::chrono::steady_clock::time_point start_;
};

}  // namespace lucerna::viewer
