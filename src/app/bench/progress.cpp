#include "app/bench/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace lucerna::bench {

std::string format_duration(double seconds) {
    char text[32];
    if (seconds < 60) {
        std::snprintf(text, sizeof text, "%.0f s", seconds);
    } else {
        const long s = long(seconds + 0.5);
        if (s >= 3600)
            std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
        else
            std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
    }
    return text;
}

Progress::Progress(long total_steps, bool enabled)
    : total_(std::max(1L, total_steps)),
      enabled_(enabled),
      tty_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

Progress::~Progress() {
    finish();
}

void Progress::step(const std::string& what) {
    ++done_;
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    const int decile = int(done_ * 10 / total_);
    if (tty_) {
        if (done_ == total_ || now - last_draw_ > std::chrono::milliseconds(100)) draw(what);
    } else if (decile != last_decile_) {
        draw(what);
    }
    last_decile_ = decile;
}

void Progress::draw(const std::string& what) {
    last_draw_ = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(last_draw_ - start_).count();
    const double fraction = double(done_) / double(total_);
    constexpr int kWidth = 30;
    const int filled = int(fraction * kWidth + 0.5);
    std::string bar(std::size_t(filled), '#');
    bar.resize(kWidth, '-');
    const std::string eta =
        done_ > 0 && done_ < total_ ? ", " + format_duration(elapsed / fraction - elapsed) + " left" : "";
    std::fprintf(stderr, "%s[%s] %3d%% %ld/%ld, %s%s  %s%s", tty_ ? "\r" : "", bar.c_str(), int(fraction * 100.0),
                 done_, total_, format_duration(elapsed).c_str(), eta.c_str(), what.c_str(), tty_ ? "\033[K" : "\n");
    std::fflush(stderr);
}

void Progress::finish() {
    if (finished_) return;
    finished_ = true;
    if (enabled_ && tty_) std::fputc('\n', stderr);
}

}  // namespace lucerna::bench
