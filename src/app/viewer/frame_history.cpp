#include "app/viewer/frame_history.hpp"

namespace lucerna::viewer {

void FrameHistory::add(double frame_ms, double cpu_ms) {
    frame_ms_[next_] = float(frame_ms);
    next_ = (next_ + 1) % kSize;
    if (count_ < kSize) ++count_;
    ++frames_;
    // Smoothed, so the number can be read while it runs.
    cpu_ms_ = frames_ == 1 ? cpu_ms : cpu_ms_ * 0.9 + cpu_ms * 0.1;
    window_ms_ += frame_ms;
    ++window_frames_;
    if (window_ms_ >= 500.0 || fps_ == 0.0) {
        fps_ = window_ms_ > 0.0 ? 1000.0 * window_frames_ / window_ms_ : 0.0;
        window_ms_ = 0.0;
        window_frames_ = 0;
    }
}

}  // namespace lucerna::viewer
