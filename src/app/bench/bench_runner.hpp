#pragma once
// The harness: one GL context, one scene, one renderer; for each light count the modes are validated against
// single-pass forward (image hash and difference) and then timed interleaved (A B C A B C ...), so drift in a
// noisy machine's speed hits every mode alike.
#include <string>

#include "app/bench/bench_results.hpp"

namespace lucerna::bench {

BenchReport run_benchmark(const BenchConfig& config, const std::string& command_line);

}  // namespace lucerna::bench
