#pragma once
// A progress bar on stderr: redrawn in place on a terminal, a line every 10% otherwise (logs stay short).
#include <algorithm>
#include <chrono>
#include <string>

namespace lucerna::bench {

class Progress {
public:
    Progress(long total_steps, bool enabled);
    ~Progress();
    // One step done; `what` says what is running now.
    void step(const std::string& what);
    // Steps that will not run after all (a time limit cut a configuration short).
    void skip(long steps) { total_ = std::max(std::max(1L, done_), total_ - steps); }
    void finish();

private:
    void draw(const std::string& what);
    long total_ = 1, done_ = 0;
    bool enabled_ = true, tty_ = false, finished_ = false;
    int last_decile_ = -1;
    std::chrono::steady_clock::time_point start_, last_draw_;
};

// "1:05" / "12.3 s"
std::string format_duration(double seconds);

}  // namespace lucerna::bench
