#pragma once
// The harness: one GL context, one scene, one renderer; for each light count the modes are validated against the
// reference mode (single-pass forward unless --reference; image hash and difference) and then timed interleaved
// (A B C A B C ...), so drift in a noisy machine's speed hits every mode alike.
#include <functional>
#include <string>

#include "app/bench/bench_results.hpp"

namespace lucerna::bench {

// `on_light_count` (if any) is called after each light count with the report so far: every finished light count,
// `complete` set after the last (the command writes its JSON and CSV there, so a stopped run keeps what finished).
BenchReport run_benchmark(const BenchConfig& config, const std::string& command_line,
                          const std::function<void(const BenchReport&)>& on_light_count = {});

}  // namespace lucerna::bench
