#include "app/bench/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/bench/bitmap_font.hpp"

namespace lucerna::bench {

namespace {

const Colour kInk = Colour::hex(0x222222);
const Colour kMuted = Colour::hex(0x666666);
const Colour kAxis = Colour::hex(0x444444);
const Colour kMajorGrid = Colour::hex(0xd4d4d4);
const Colour kMinorGrid = Colour::hex(0xeeeeee);
const Colour kWhite{1, 1, 1};

constexpr int kScale = 2;  // text scale for labels
constexpr int kTextHeight = kGlyphAscent * kScale;

// log10 range of an axis, padded by `pad` (a factor) each side.
struct LogAxis {
    double lo = 0, hi = 1;  // log10
    double to_unit(double v) const { return (std::log10(v) - lo) / (hi - lo); }
};

LogAxis make_axis(double min_value, double max_value, double pad) {
    LogAxis axis;
    if (!(min_value > 0)) min_value = 1;
    if (!(max_value >= min_value)) max_value = min_value;
    axis.lo = std::log10(min_value / pad);
    axis.hi = std::log10(max_value * pad);
    if (axis.hi - axis.lo < 0.5) {  // a single value or a narrow band: show at least half a decade
        const double mid = 0.5 * (axis.lo + axis.hi);
        axis.lo = mid - 0.25;
        axis.hi = mid + 0.25;
    }
    return axis;
}

struct Tick {
    double value;
    bool major;  // a power of ten
    bool labelled;
};

// Powers of ten are major; 2..9 x 10^k minor. With fewer than two powers of ten in range, 2 and 5 are labelled too.
std::vector<Tick> log_ticks(const LogAxis& axis) {
    std::vector<Tick> ticks;
    const int k0 = int(std::floor(axis.lo)), k1 = int(std::ceil(axis.hi));
    int decades = 0;
    for (int k = k0; k <= k1; ++k) decades += (k >= axis.lo - 1e-9 && k <= axis.hi + 1e-9);
    for (int k = k0; k <= k1; ++k)
        for (int m = 1; m <= 9; ++m) {
            const double v = m * std::pow(10.0, k);
            const double l = std::log10(v);
            if (l < axis.lo - 1e-9 || l > axis.hi + 1e-9) continue;
            const bool major = m == 1;
            ticks.push_back({v, major, major || (decades < 2 && (m == 2 || m == 5))});
        }
    return ticks;
}

}  // namespace

std::string tick_label(double value) {
    char text[32];
    if (value >= 1)
        std::snprintf(text, sizeof text, "%.0f", value);
    else
        std::snprintf(text, sizeof text, "%.*f", std::max(1, int(std::ceil(-std::log10(value) - 1e-9))), value);
    return text;
}

Image render_log_log_plot(const PlotSpec& spec) {
    Canvas canvas(spec.width, spec.height, kWhite);

    double x_min = 1e300, x_max = 0, y_min = 1e300, y_max = 0;
    bool any_hollow = false;
    for (const PlotSeries& s : spec.series)
        for (const PlotPoint& p : s.points) {
            if (!(p.x > 0) || !(p.y > 0)) continue;
            x_min = std::min(x_min, p.x);
            x_max = std::max(x_max, p.x);
            y_min = std::min(y_min, p.y_low > 0 ? std::min(p.y, p.y_low) : p.y);
            y_max = std::max(y_max, std::max(p.y, p.y_high));
            any_hollow = any_hollow || p.hollow;
        }
    if (x_max == 0) x_min = x_max = y_min = y_max = 1;
    const LogAxis ax = make_axis(x_min, x_max, 1.6);
    LogAxis ay = make_axis(y_min, y_max, 1.35);

    // Layout: title and subtitle lines on top, y label and tick labels left, x tick labels and label below.
    std::vector<std::string> subtitle;
    for (std::size_t start = 0; start <= spec.subtitle.size();) {
        const std::size_t end = std::min(spec.subtitle.find('\n', start), spec.subtitle.size());
        if (end > start) subtitle.push_back(spec.subtitle.substr(start, end - start));
        start = end + 1;
    }
    const int line_step = kTextHeight + 10;
    const int left = 118, right = spec.width - 28, bottom = spec.height - 72;
    const int top = 18 + line_step * int(1 + subtitle.size()) + 8;
    auto px = [&](double x) { return float(left) + float(ax.to_unit(x)) * float(right - left); };
    auto py = [&](double y) { return float(bottom) - float(ay.to_unit(y)) * float(bottom - top); };

    // Legend: in the inside corner that covers the fewest drawn points (sampled along the polylines and whiskers);
    // while every corner covers some, the y axis gets headroom (up to 1.5 decades) until the top corners are free.
    std::vector<std::string> notes;
    if (any_hollow && !spec.hollow_note.empty()) notes.push_back(spec.hollow_note);
    int legend_width = 0;
    for (const PlotSeries& s : spec.series) legend_width = std::max(legend_width, 44 + text_width(s.label, kScale));
    for (const std::string& n : notes) legend_width = std::max(legend_width, text_width(n, kScale));
    const int line_height = kTextHeight + 12;
    const int lw = legend_width + 24, lh = int(spec.series.size() + notes.size()) * line_height + 12;
    auto drawn_points = [&] {
        std::vector<std::pair<float, float>> drawn;
        for (const PlotSeries& s : spec.series) {
            const PlotPoint* previous = nullptr;
            for (const PlotPoint& p : s.points) {
                if (!(p.x > 0) || !(p.y > 0)) continue;
                drawn.emplace_back(px(p.x), py(p.y));
                if (p.y_low > 0 && p.y_high > p.y_low)
                    for (int i = 0; i <= 16; ++i)
                        drawn.emplace_back(px(p.x), py(p.y_low) + (py(p.y_high) - py(p.y_low)) * float(i) / 16.0f);
                if (previous)
                    for (int i = 1; i < 64; ++i) {
                        const float t = float(i) / 64.0f;
                        drawn.emplace_back(px(previous->x) + (px(p.x) - px(previous->x)) * t,
                                           py(previous->y) + (py(p.y) - py(previous->y)) * t);
                    }
                previous = &p;
            }
        }
        return drawn;
    };
    const int margin = 14;
    const std::pair<int, int> corners[] = {{left + margin, top + margin},
                                           {right - margin - lw, top + margin},
                                           {right - margin - lw, bottom - margin - lh},
                                           {left + margin, bottom - margin - lh}};
    int lx = corners[0].first, ly = corners[0].second;
    const double data_top = ay.hi;
    for (double headroom = 0; headroom <= 1.5 + 1e-9; headroom += 0.1) {
        ay.hi = data_top + headroom;
        const auto drawn = drawn_points();
        std::size_t best = ~std::size_t(0);
        for (const auto& [cx, cy] : corners) {
            std::size_t covered = 0;
            for (const auto& [dx, dy] : drawn)
                covered +=
                    dx >= float(cx - 8) && dx <= float(cx + lw + 8) && dy >= float(cy - 8) && dy <= float(cy + lh + 8);
            if (covered < best) {
                best = covered;
                lx = cx;
                ly = cy;
            }
        }
        if (best == 0) break;
    }

    // The title in a heavier weight: drawn twice, one pixel apart.
    canvas.text(left, 18, spec.title, kScale, kInk);
    canvas.text(left + 1, 18, spec.title, kScale, kInk);
    for (std::size_t i = 0; i < subtitle.size(); ++i)
        canvas.text(left, 18 + line_step * int(i + 1), subtitle[i], kScale, kMuted);

    // Grid and ticks.
    const std::vector<Tick> xt = log_ticks(ax), yt = log_ticks(ay);
    for (const Tick& t : xt) {
        const int x = int(std::lround(px(t.value)));
        canvas.vline(x, top, bottom, t.major ? kMajorGrid : kMinorGrid);
    }
    for (const Tick& t : yt) {
        const int y = int(std::lround(py(t.value)));
        canvas.hline(left, right, y, t.major ? kMajorGrid : kMinorGrid);
    }
    canvas.rect_outline(left, top, right, bottom, kAxis);
    for (const Tick& t : xt) {
        const int x = int(std::lround(px(t.value)));
        canvas.vline(x, bottom - (t.major ? 7 : 4), bottom, kAxis);
        if (t.labelled) {
            const std::string label = tick_label(t.value);
            canvas.text(x - text_width(label, kScale) / 2, bottom + 9, label, kScale, kInk);
        }
    }
    for (const Tick& t : yt) {
        const int y = int(std::lround(py(t.value)));
        canvas.hline(left, left + (t.major ? 7 : 4), y, kAxis);
        if (t.labelled) {
            const std::string label = tick_label(t.value);
            canvas.text(left - 9 - text_width(label, kScale), y - kTextHeight / 2, label, kScale, kInk);
        }
    }
    canvas.text((left + right) / 2 - text_width(spec.x_label, kScale) / 2, bottom + 9 + kTextHeight + 16, spec.x_label,
                kScale, kInk);
    canvas.text(20, (top + bottom) / 2 + text_width(spec.y_label, kScale) / 2, spec.y_label, kScale, kInk, true);

    // Series: whiskers, then the polyline, then markers on top.
    for (const PlotSeries& s : spec.series) {
        for (const PlotPoint& p : s.points) {
            if (!(p.x > 0) || !(p.y > 0) || !(p.y_low > 0) || p.y_high <= p.y_low) continue;
            const float x = px(p.x), y0 = py(p.y_low), y1 = py(p.y_high);
            if (y0 - y1 < 2) continue;
            canvas.line(x, y0, x, y1, 1.5f, s.colour, 0.7f);
            canvas.line(x - 4, y0, x + 4, y0, 1.5f, s.colour, 0.7f);
            canvas.line(x - 4, y1, x + 4, y1, 1.5f, s.colour, 0.7f);
        }
        const PlotPoint* previous = nullptr;
        for (const PlotPoint& p : s.points) {
            if (!(p.x > 0) || !(p.y > 0)) continue;
            if (previous) canvas.line(px(previous->x), py(previous->y), px(p.x), py(p.y), 2.5f, s.colour);
            previous = &p;
        }
        for (const PlotPoint& p : s.points)
            if (p.x > 0 && p.y > 0) canvas.marker(px(p.x), py(p.y), s.marker, 10.0f, s.colour, p.hollow, 2.0f, kWhite);
    }

    canvas.fill_rect(lx, ly, lx + lw, ly + lh, kWhite, 0.92f);
    canvas.rect_outline(lx, ly, lx + lw, ly + lh, Colour::hex(0xbbbbbb));
    int row_y = ly + 12;
    for (const PlotSeries& s : spec.series) {
        const float cy = float(row_y) + float(kTextHeight) / 2.0f;
        canvas.line(float(lx + 12), cy, float(lx + 44), cy, 2.5f, s.colour);
        canvas.marker(float(lx + 28), cy, s.marker, 10.0f, s.colour, false, 2.0f, kWhite);
        canvas.text(lx + 56, row_y, s.label, kScale, kInk);
        row_y += line_height;
    }
    for (const std::string& n : notes) {
        canvas.text(lx + 12, row_y, n, kScale, kMuted);
        row_y += line_height;
    }
    return canvas.to_image();
}

}  // namespace lucerna::bench
