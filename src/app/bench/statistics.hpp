#pragma once
// Summaries of timing samples: the median (robust to the odd slow frame) with the full spread.
#include <vector>

namespace lucerna::bench {

struct Summary {
    int count = 0;
    double median = 0, min = 0, max = 0, mean = 0;
    // (max - min) / median: the relative spread, 0 for a single sample.
    double spread() const { return median > 0 ? (max - min) / median : 0.0; }
};

// Of an empty vector: all zero, count 0.
Summary summarize(std::vector<double> samples);

}  // namespace lucerna::bench
