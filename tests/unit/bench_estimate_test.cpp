// The bench's time-left estimate (src/app/bench/run_estimate.hpp): per mode and light count, from what each step
// took, extrapolated in the light count. The light counts of a run grow and a frame's cost with them, so the old
// "elapsed / fraction done" underestimated (81% done: 3 s said, 16 s left); these runs are simulated exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "app/bench/run_estimate.hpp"

namespace lucerna::bench {
namespace {

// Frame cost linear in the light count, as forward and deferred roughly are; mode 1 is dearer per light.
double frame_seconds(std::size_t mode, int lights) {
    return 0.01 + (mode == 0 ? 1e-4 : 3e-4) * lights;
}
double check_seconds(std::size_t mode, int lights) {
    return frame_seconds(mode, lights) + 0.05;  // a frame, then the image read back and compared
}

RunPlan plan(std::vector<int> counts, int rounds) {
    RunPlan p;
    for (int n : counts) p.counts.push_back({n, {0, 1}});
    p.rounds = p.min_rounds = rounds;
    return p;
}

// Runs light count `lights` of the simulated run into `estimate` (every check and every round); returns its time.
double run_count(RunEstimate& estimate, int lights, int rounds) {
    double seconds = 0;
    for (std::size_t m = 0; m < 2; ++m) {
        estimate.checked(lights, m, check_seconds(m, lights));
        seconds += check_seconds(m, lights);
    }
    for (int r = 0; r < rounds; ++r)
        for (std::size_t m = 0; m < 2; ++m) {
            estimate.framed(lights, m, frame_seconds(m, lights));
            seconds += frame_seconds(m, lights);
        }
    return seconds;
}

double count_seconds(int lights, int rounds) {
    double seconds = 0;
    for (std::size_t m = 0; m < 2; ++m) seconds += check_seconds(m, lights) + rounds * frame_seconds(m, lights);
    return seconds;
}

TEST(BenchEstimate, NothingToSayBeforeAnyStep) {
    const RunEstimate estimate(plan({0, 16}, 3));
    EXPECT_FALSE(estimate.seconds_left().has_value());
}

TEST(BenchEstimate, GrowingLightCountsAreExtrapolatedNotAveraged) {
    const std::vector<int> counts{0, 16, 256, 1024, 4096};
    const int rounds = 10;
    RunEstimate estimate(plan(counts, rounds));
    const double elapsed = run_count(estimate, 0, rounds) + run_count(estimate, 16, rounds);
    double truth = 0;
    for (int n : {256, 1024, 4096}) truth += count_seconds(n, rounds);
    const std::optional<double> left = estimate.seconds_left();
    ASSERT_TRUE(left.has_value());
    EXPECT_NEAR(*left, truth, 1e-6 * truth);

    // What the old estimate said here: 2 of 5 light counts' steps done, so 1.5 x the elapsed time.
    const double old = elapsed / (2.0 / 5.0) - elapsed;
    EXPECT_LT(old, 0.1 * truth) << "the scenario should show the old estimate's error";

    // Part of the next light count: what it has left plus the rest.
    estimate.checked(256, 0, check_seconds(0, 256));
    estimate.checked(256, 1, check_seconds(1, 256));
    for (int r = 0; r < 4; ++r)
        for (std::size_t m = 0; m < 2; ++m) estimate.framed(256, m, frame_seconds(m, 256));
    const double rest = (rounds - 4) * (frame_seconds(0, 256) + frame_seconds(1, 256)) + count_seconds(1024, rounds) +
                        count_seconds(4096, rounds);
    ASSERT_TRUE(estimate.seconds_left().has_value());
    EXPECT_NEAR(*estimate.seconds_left(), rest, 1e-6 * rest);
}

TEST(BenchEstimate, DoneWhenEverythingRan) {
    RunEstimate estimate(plan({0, 16}, 3));
    run_count(estimate, 0, 3);
    run_count(estimate, 16, 3);
    ASSERT_TRUE(estimate.seconds_left().has_value());
    EXPECT_NEAR(*estimate.seconds_left(), 0.0, 1e-12);
}

TEST(BenchEstimate, AModeNotYetMeasuredBorrowsTheOthers) {
    RunEstimate estimate(plan({0, 16}, 2));
    estimate.checked(0, 0, 1.0);
    estimate.framed(0, 0, 0.5);
    // Mode 1 at 0 lights is taken to cost what mode 0 does: its check, 2 rounds of both, then the next count alike.
    ASSERT_TRUE(estimate.seconds_left().has_value());
    EXPECT_NEAR(*estimate.seconds_left(), 1.0 + (2 * 1.0 - 0.5) + (2 * 1.0 + 2 * 2 * 0.5), 1e-12);
}

TEST(BenchEstimate, TimeLimitCapsEachLightCount) {
    RunPlan p = plan({0, 16, 256}, 100);
    p.min_rounds = 2;
    p.max_seconds = 1.0;
    RunEstimate estimate(p);
    run_count(estimate, 0, 10);
    estimate.cut(0);
    run_count(estimate, 16, 10);
    estimate.cut(16);
    // At 256 lights (extrapolated): the checks, then rounds start until 1 s has passed (6 of them, not 100).
    const double round = frame_seconds(0, 256) + frame_seconds(1, 256);
    const double checks = check_seconds(0, 256) + check_seconds(1, 256);
    const double expected = checks + std::ceil((1.0 - checks) / round) * round;
    ASSERT_TRUE(estimate.seconds_left().has_value());
    EXPECT_NEAR(*estimate.seconds_left(), expected, 1e-9);
}

}  // namespace
}  // namespace lucerna::bench
