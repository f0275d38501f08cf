#include "app/viewer/frame_history.hpp"

namespace lucerna::viewer {

void FrameHistory::add(double frame_ms, double cpu_ms) {
    frame_ms_[next_] = float(frame_ms);
    next_ = (next_ + 1) % kSize;
    if (count_ < kSize) ++count_;
    ++frames_;
    // Means over windows of about half a second, so the numbers can be read while it runs; the first frame (which
    // compiles the shaders) closes a window of its own, so it never weighs on the numbers that follow.
    window_ms_ += frame_ms;
    window_cpu_ms_ += cpu_ms;
    ++window_frames_;
    if (window_ms_ >= 500.0 || frames_ <= 2) {
        mean_frame_ms_ = window_ms_ / window_frames_;
        mean_cpu_ms_ = window_cpu_ms_ / window_frames_;
        window_ms_ = window_cpu_ms_ = 0.0;
        window_frames_ = 0;
    }
}

}  // namespace lucerna::viewer
