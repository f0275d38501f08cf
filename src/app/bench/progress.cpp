#include "app/bench/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <optional>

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

namespace {
long steps_of(const RunPlan& plan) {
    long steps = 0;
    for (const RunPlan::Count& count : plan.counts) steps += long(count.modes.size()) * (1 + plan.rounds);
    return steps;
}
}  // namespace

Progress::Progress(RunPlan plan, bool enabled)
    : estimate_(plan),
      total_(std::max(1L, steps_of(plan))),
      enabled_(enabled),
      tty_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_),
      last_step_(start_) {}

double Progress::step_seconds() {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - last_step_).count();
    last_step_ = now;
    return seconds;
}

void Progress::checked(int lights, std::size_t mode, const std::string& what) {
    estimate_.checked(lights, mode, step_seconds());
    step(what);
}

void Progress::framed(int lights, std::size_t mode, const std::string& what) {
    estimate_.framed(lights, mode, step_seconds());
    step(what);
}

void Progress::skip(int lights, long steps) {
    estimate_.cut(lights);
    total_ = std::max(std::max(1L, done_), total_ - steps);
}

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
    const std::optional<double> left = estimate_.seconds_left();
    const std::string eta = left && done_ < total_ ? ", " + format_duration(*left) + " left" : "";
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
