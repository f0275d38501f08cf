#pragma once
// GPU time per named pass with GL_TIME_ELAPSED queries, read back a few frames later so timing never stalls the
// pipeline. Passes may not nest (one GL_TIME_ELAPSED query can be active at a time).
#include <array>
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
};

}  // namespace lucerna
