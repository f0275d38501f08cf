#pragma once
// Machine-readable results: JSON (everything, samples included) and CSV (one row per mode and light count).
#include <string>

#include "app/bench/bench_results.hpp"

namespace lucerna::bench {

std::string to_json(const BenchReport& report);  // pretty-printed
std::string to_csv(const BenchReport& report);

// Writes text to a file, throwing lucerna::Error naming the path on failure.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace lucerna::bench
