#pragma once
// Machine-readable results: JSON (everything, samples included) and CSV (one row per mode and light count).
#include <string>

#include "app/bench/bench_results.hpp"

namespace lucerna::bench {

std::string to_json(const BenchReport& report);  // pretty-printed
std::string to_csv(const BenchReport& report);

// Reads back what to_json wrote (for --replot: a new plot, table or CSV without running again). Throws
// lucerna::Error naming the file when it is not such a JSON.
BenchReport report_from_json(const std::string& path);

// Writes text to a file, throwing lucerna::Error naming the path on failure.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace lucerna::bench
