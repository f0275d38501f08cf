#include "app/bench/run_estimate.hpp"

#include <algorithm>
#include <cmath>

namespace lucerna::bench {

RunEstimate::RunEstimate(RunPlan plan) : plan_(std::move(plan)), done_(plan_.counts.size()) {}

std::size_t RunEstimate::index(int lights) const {
    for (std::size_t i = 0; i < plan_.counts.size(); ++i)
        if (plan_.counts[i].lights == lights) return i;
    return plan_.counts.size();
}

void RunEstimate::checked(int lights, std::size_t mode, double seconds) {
    Mean& m = checks_[mode][lights];
    m.sum += seconds;
    ++m.n;
    if (const std::size_t i = index(lights); i < done_.size()) ++done_[i].checks;
}

void RunEstimate::framed(int lights, std::size_t mode, double seconds) {
    Mean& m = frames_[mode][lights];
    m.sum += seconds;
    ++m.n;
    if (const std::size_t i = index(lights); i < done_.size()) ++done_[i].frames;
}

void RunEstimate::cut(int lights) {
    if (const std::size_t i = index(lights); i < done_.size()) done_[i].cut = true;
}

std::optional<double> RunEstimate::estimate(const std::map<std::size_t, Samples>& samples, std::size_t mode,
                                            int lights) const {
    const auto it = samples.find(mode);
    if (it != samples.end() && !it->second.empty()) {
        const Samples& s = it->second;
        if (const auto at = s.find(lights); at != s.end()) return at->second.sum / double(at->second.n);
        // The last two measured counts below this one: a straight line through them, never falling.
        const auto above = s.lower_bound(lights);
        if (above == s.begin()) return above->second.sum / double(above->second.n);  // only larger counts: the nearest
        const auto last = std::prev(above);
        const double t2 = last->second.sum / double(last->second.n);
        if (last == s.begin()) return t2;
        const auto before = std::prev(last);
        const double t1 = before->second.sum / double(before->second.n);
        const double slope = std::max(0.0, (t2 - t1) / double(last->first - before->first));
        return t2 + slope * double(lights - last->first);
    }
    // A mode not measured yet (the first light count): the mean of the other modes there.
    double sum = 0;
    int n = 0;
    for (const auto& [other, s] : samples)
        if (other != mode)
            if (const std::optional<double> t = estimate(samples, other, lights)) {
                sum += *t;
                ++n;
            }
    if (n == 0) return std::nullopt;
    return sum / n;
}

std::optional<double> RunEstimate::check_estimate(std::size_t mode, int lights) const {
    // A checked frame is a frame plus what comes with it (the light set, coverage, read-back, comparison; on the
    // first frame of a new shader variant, its compilation): that excess is carried over from the last light count
    // measured, the frame part follows the frames. Extrapolating the checks' own slope would scale a one-off
    // shader compilation with the light count.
    const auto it = checks_.find(mode);
    if (it == checks_.end() || it->second.empty()) return estimate(checks_, mode, lights);
    const Samples& s = it->second;
    if (const auto at = s.find(lights); at != s.end()) return at->second.sum / double(at->second.n);
    auto last = s.lower_bound(lights);
    if (last != s.begin()) --last;
    const std::optional<double> frame_then = estimate(frames_, mode, last->first);
    const std::optional<double> frame_now = estimate(frames_, mode, lights);
    const double check_then = last->second.sum / double(last->second.n);
    if (!frame_then || !frame_now) return check_then;
    return std::max(0.0, check_then - *frame_then) + *frame_now;
}

std::optional<double> RunEstimate::seconds_left() const {
    double left = 0;
    for (std::size_t i = 0; i < plan_.counts.size(); ++i) {
        const RunPlan::Count& count = plan_.counts[i];
        const Done& done = done_[i];
        if (count.modes.empty()) continue;
        double checks = 0, round = 0;
        for (std::size_t k = 0; k < count.modes.size(); ++k) {
            const std::optional<double> c = check_estimate(count.modes[k], count.lights);
            const std::optional<double> f = estimate(frames_, count.modes[k], count.lights);
            if (!c || !f) return std::nullopt;
            checks += *c;
            if (k >= done.checks) left += *c;
            round += *f;
        }
        if (done.cut) continue;
        // Rounds this count will run: all of them, or with a time limit those that start before it is reached.
        double rounds = plan_.rounds;
        if (plan_.max_seconds > 0 && round > 0)
            rounds = std::clamp(std::ceil((plan_.max_seconds - checks) / round), double(plan_.min_rounds),
                                double(plan_.rounds));
        const double rounds_done = double(done.frames) / double(count.modes.size());
        left += std::max(0.0, rounds - rounds_done) * round;
    }
    return left;
}

}  // namespace lucerna::bench
