#pragma once
// A progress bar on stderr: redrawn in place on a terminal, a line every 10% otherwise (logs stay short).
#include <algorithm>
#include <chrono>
#include <string>

#include "app/bench/run_estimate.hpp"

namespace lucerna::bench {

// Each step is one frame: a mode's checked frame or one of its warm-up or timed frames at a light count; the time
// left comes from the time each step took (RunEstimate), not from the fraction of steps done.
class Progress {
public:
    Progress(RunPlan plan, bool enabled);
    ~Progress();
    // One step done (`mode`: its index in the plan); `what` says what it was.
    void checked(int lights, std::size_t mode, const std::string& what);
    void framed(int lights, std::size_t mode, const std::string& what);
    // Steps that will not run after all (a time limit cut this light count's rounds short).
    void skip(int lights, long steps);
    void finish();

private:
    double step_seconds();
    void step(const std::string& what);
    void draw(const std::string& what);
    RunEstimate estimate_;
    long total_ = 1, done_ = 0;
    bool enabled_ = true, tty_ = false, finished_ = false;
    int last_decile_ = -1;
    std::chrono::steady_clock::time_point start_, last_draw_, last_step_;
};

// "1:05" / "12.3 s"
std::string format_duration(double seconds);

}  // namespace lucerna::bench
