#pragma once
// GPU time per named pass with GL_TIME_ELAPSED queries, read back a few frames later so timing never stalls the
// pipeline. Passes may not nest (one GL_TIME_ELAPSED query can be active at a time).
// Beside it, the CPU wall time of each pass of the current frame (steady clock from begin to end). By default that
// is only the time to issue the pass's commands; with sync on, begin and end each wait for the GPU (glFinish), so a
// pass's wall time includes its execution — the measure on drivers whose timer queries miss work they defer
// (llvmpipe rasterises when the target is flushed), at the price of stalling the pipeline twice per pass.
#include <array>
#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "gl/query.hpp"

namespace lucerna {

class GpuTimer {
public:
    static constexpr int kLatency = 4;  // frames in flight before a result is read

    void begin_frame();
    void begin(const std::string& pass);
    void end();
    // Latest available milliseconds per pass (from some frames ago), in the order passes first appeared.
    const std::vector<std::pair<std::string, double>>& results() const { return results_; }
    // Blocks until every query issued so far is done and returns the current frame's times (for benchmarks): only
    // the passes this frame timed, none when it timed none.
    std::vector<std::pair<std::string, double>> resolve_now();
    // CPU wall milliseconds per pass of the frame begun last (available as soon as each pass ends).
    const std::vector<std::pair<std::string, double>>& cpu_results() const { return cpu_results_; }
    void set_sync(bool sync) { sync_ = sync; }
    bool sync() const { return sync_; }

private:
    struct Slot {
        std::vector<std::pair<std::string, gl::Query>> queries;
        int used = 0;
        bool pending = false;
    };
    void collect(Slot& slot, bool wait);
    std::array<Slot, kLatency> slots_;
    int frame_ = -1;
    std::vector<std::pair<std::string, double>> results_;
    std::vector<std::pair<std::string, double>> cpu_results_;
    std::chrono::steady_clock::time_point cpu_start_;
    bool sync_ = false;
};

}  // namespace lucerna
