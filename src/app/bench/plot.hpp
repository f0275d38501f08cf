#pragma once
// A log-log line plot: decade grid with minor ticks, one coloured polyline with markers and min-max whiskers per
// series, a legend, a title and axis labels in the built-in bitmap font.
#include <string>
#include <vector>

#include "app/bench/canvas.hpp"
#include "core/image.hpp"

namespace lucerna::bench {

struct PlotPoint {
    double x = 0, y = 0;
    double y_low = 0, y_high = 0;  // whisker; equal to y for none
    bool hollow = false;           // flagged point (drawn as an outline)
};

struct PlotSeries {
    std::string label;
    Colour colour;
    Marker marker = Marker::Circle;
    std::vector<PlotPoint> points;  // ascending x
};

struct PlotSpec {
    std::string title, subtitle, x_label, y_label;
    std::string hollow_note;  // legend line explaining hollow markers, shown when any point is hollow
    std::vector<PlotSeries> series;
    int width = 960, height = 600;
};

// Points with x or y <= 0 are left out (a log axis has no place for them).
Image render_log_log_plot(const PlotSpec& spec);

// Tick label text: "1", "20", "1000", "0.5", "0.01".
std::string tick_label(double value);

}  // namespace lucerna::bench
