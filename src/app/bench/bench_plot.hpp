#pragma once
// The benchmark's plot: median frame time against light count, log-log, one line per mode.
#include "app/bench/bench_results.hpp"
#include "core/image.hpp"

namespace lucerna::bench {

Image plot_frame_times(const BenchReport& report);

}  // namespace lucerna::bench
