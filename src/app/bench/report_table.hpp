#pragma once
// The human-readable report: what ran where, then one table of frame times, speed-ups and image checks and one
// of GPU time per pass. Plain text, fixed-width columns (it reads the same in a terminal and in Markdown code).
#include <string>

#include "app/bench/bench_results.hpp"

namespace lucerna::bench {

std::string format_header(const BenchReport& report);
std::string format_table(const BenchReport& report);
std::string format_pass_table(const BenchReport& report);
// The three above, with notes on tolerances and skipped rows.
std::string format_report(const BenchReport& report);

}  // namespace lucerna::bench
