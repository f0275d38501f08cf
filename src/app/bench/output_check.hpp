#pragma once
// Fail fast: every file and folder a bench run will write is tried before the run starts, so a run of minutes
// never ends by losing its results to a typo in a path.
#include "app/bench/bench_options.hpp"

namespace lucerna::bench {

// Throws lucerna::Error naming the option and the path that cannot be written (and, for --plot, what is missing
// to draw it). Leaves existing files untouched; files it had to create to test are removed again.
void check_outputs_writable(const BenchOptions& options);

}  // namespace lucerna::bench
