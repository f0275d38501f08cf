#pragma once
// How long a `lucerna bench` run has left, from what it measured: the seconds each step took (a mode's checked
// frame, and each warm-up or timed frame) per mode and light count. Frames at light counts still to come are
// extrapolated linearly in the light count from the mode's last two measured counts, never below the last one (the
// counts grow, and a frame's cost with them, so the old "elapsed / fraction done" ran short: 81% done, 3 s said,
// 16 s left); a checked frame costs such a frame plus the excess its check had at the last count measured. A
// --max-seconds limit caps each light count's rounds as the runner does.
#include <cstddef>
#include <map>
#include <optional>
#include <vector>

namespace lucerna::bench {

struct RunPlan {
    struct Count {
        int lights = 0;
        std::vector<std::size_t> modes;  // the modes that run at this count (indices, any numbering)
    };
    std::vector<Count> counts;  // in the order they run
    int rounds = 0;             // warm-up + timed rounds per light count (each round: one frame per mode)
    int min_rounds = 0;         // with max_seconds: rounds run at least (warm-up + --min-frames)
    double max_seconds = 0;     // > 0: rounds stop once a light count has run this long
};

class RunEstimate {
public:
    explicit RunEstimate(RunPlan plan);
    // A mode's checked frame at `lights` took `seconds` (with whatever the count did before it: lights, coverage).
    void checked(int lights, std::size_t mode, double seconds);
    // One warm-up or timed frame.
    void framed(int lights, std::size_t mode, double seconds);
    // The time limit stopped this light count's rounds here.
    void cut(int lights);
    // nullopt until something is measured for every mode still to run (or extrapolated from another mode).
    std::optional<double> seconds_left() const;

private:
    struct Mean {
        double sum = 0;
        long n = 0;
    };
    using Samples = std::map<int, Mean>;  // by light count
    std::optional<double> estimate(const std::map<std::size_t, Samples>& samples, std::size_t mode, int lights) const;
    std::optional<double> check_estimate(std::size_t mode, int lights) const;
    std::size_t index(int lights) const;
    RunPlan plan_;
    std::map<std::size_t, Samples> checks_, frames_;
    struct Done {
        std::size_t checks = 0;
        long frames = 0;
        bool cut = false;
    };
    std::vector<Done> done_;
};

}  // namespace lucerna::bench
