#include "app/bench/canvas.hpp"

#include <algorithm>
#include <cmath>

#include "app/bench/bitmap_font.hpp"

namespace lucerna::bench {

namespace {

float segment_distance(float px, float py, float ax, float ay, float bx, float by) {
    const float dx = bx - ax, dy = by - ay;
    const float len2 = dx * dx + dy * dy;
    const float t = len2 > 0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / len2, 0.0f, 1.0f) : 0.0f;
    const float ex = px - (ax + t * dx), ey = py - (ay + t * dy);
    return std::sqrt(ex * ex + ey * ey);
}

// Signed distance to a convex polygon (vertices anticlockwise in y-down coordinates or clockwise: either works,
// the sign comes from the edge normals' majority).
float polygon_distance(float px, float py, const float (*v)[2], int n) {
    float d = 1e30f;
    bool inside = true;
    for (int i = 0; i < n; ++i) {
        const float* a = v[i];
        const float* b = v[(i + 1) % n];
        d = std::min(d, segment_distance(px, py, a[0], a[1], b[0], b[1]));
        const float cross = (b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0]);
        if (cross < 0) inside = false;
    }
    return inside ? -d : d;
}

}  // namespace

Canvas::Canvas(int width, int height, Colour background)
    : width_(width), height_(height), rgb_(std::size_t(width) * std::size_t(height) * 3) {
    for (std::size_t i = 0; i < rgb_.size(); i += 3) {
        rgb_[i] = background.r;
        rgb_[i + 1] = background.g;
        rgb_[i + 2] = background.b;
    }
}

void Canvas::blend(int x, int y, Colour c, float alpha) {
    if (x < 0 || y < 0 || x >= width_ || y >= height_ || alpha <= 0) return;
    alpha = std::min(alpha, 1.0f);
    float* p = &rgb_[(std::size_t(y) * std::size_t(width_) + std::size_t(x)) * 3];
    p[0] += (c.r - p[0]) * alpha;
    p[1] += (c.g - p[1]) * alpha;
    p[2] += (c.b - p[2]) * alpha;
}

void Canvas::fill_rect(int x0, int y0, int x1, int y1, Colour c, float alpha) {
    for (int y = std::max(0, y0); y < std::min(height_, y1); ++y)
        for (int x = std::max(0, x0); x < std::min(width_, x1); ++x) blend(x, y, c, alpha);
}

void Canvas::hline(int x0, int x1, int y, Colour c, float alpha) {
    fill_rect(std::min(x0, x1), y, std::max(x0, x1) + 1, y + 1, c, alpha);
}
void Canvas::vline(int x, int y0, int y1, Colour c, float alpha) {
    fill_rect(x, std::min(y0, y1), x + 1, std::max(y0, y1) + 1, c, alpha);
}

void Canvas::rect_outline(int x0, int y0, int x1, int y1, Colour c) {
    hline(x0, x1, y0, c);
    hline(x0, x1, y1, c);
    vline(x0, y0, y1, c);
    vline(x1, y0, y1, c);
}

template <class Sdf>
void Canvas::fill_sdf(float x0, float y0, float x1, float y1, Colour c, float alpha, Sdf sdf) {
    const int xa = std::max(0, int(std::floor(x0 - 1))), xb = std::min(width_ - 1, int(std::ceil(x1 + 1)));
    const int ya = std::max(0, int(std::floor(y0 - 1))), yb = std::min(height_ - 1, int(std::ceil(y1 + 1)));
    for (int y = ya; y <= yb; ++y)
        for (int x = xa; x <= xb; ++x) {
            const float coverage = std::clamp(0.5f - sdf(float(x) + 0.5f, float(y) + 0.5f), 0.0f, 1.0f);
            if (coverage > 0) blend(x, y, c, coverage * alpha);
        }
}

void Canvas::line(float x0, float y0, float x1, float y1, float width, Colour c, float alpha) {
    const float r = 0.5f * width;
    fill_sdf(std::min(x0, x1) - r, std::min(y0, y1) - r, std::max(x0, x1) + r, std::max(y0, y1) + r, c, alpha,
             [&](float px, float py) { return segment_distance(px, py, x0, y0, x1, y1) - r; });
}

void Canvas::marker(float x, float y, Marker shape, float size, Colour fill, bool hollow, float outline,
                    Colour background) {
    const float r = 0.5f * size;
    auto sdf = [&](float px, float py) -> float {
        const float dx = px - x, dy = py - y;
        switch (shape) {
            case Marker::Circle:
                return std::sqrt(dx * dx + dy * dy) - r;
            case Marker::Square:
                return std::max(std::abs(dx), std::abs(dy)) - r * 0.85f;
            case Marker::Diamond:
                return (std::abs(dx) + std::abs(dy)) * 0.70710678f - r * 0.8f;
            case Marker::TriangleUp:
            case Marker::TriangleDown: {
                const float s = shape == Marker::TriangleUp ? 1.0f : -1.0f;
                const float k = r * 1.15f;
                const float v[3][2] = {
                    {x, y - s * k}, {x + 0.866f * k, y + s * 0.5f * k}, {x - 0.866f * k, y + s * 0.5f * k}};
                const float d = polygon_distance(px, py, v, 3);
                // The winding flips with s; polygon_distance's inside test needs one orientation.
                if (s > 0) return d;
                const float w[3][2] = {{v[0][0], v[0][1]}, {v[2][0], v[2][1]}, {v[1][0], v[1][1]}};
                return polygon_distance(px, py, w, 3);
            }
        }
        return 1e30f;
    };
    const float extent = r * 1.3f + outline;
    fill_sdf(x - extent, y - extent, x + extent, y + extent, fill, 1.0f, sdf);
    if (hollow)
        fill_sdf(x - extent, y - extent, x + extent, y + extent, background, 1.0f,
                 [&](float px, float py) { return sdf(px, py) + outline; });
}

void Canvas::text(int x, int y, std::string_view s, int scale, Colour c, bool vertical) {
    int pen = 0;
    for (char ch : s) {
        const Glyph& g = glyph(ch);
        for (int row = 0; row < kGlyphRows; ++row)
            for (int col = 0; col < kGlyphWidth; ++col) {
                if (!glyph_ink(g, col, row)) continue;
                if (!vertical) {
                    fill_rect(x + (pen + col) * scale, y + row * scale, x + (pen + col + 1) * scale,
                              y + (row + 1) * scale, c);
                } else {
                    // Rotated anticlockwise: glyph columns run up the page, rows run right.
                    const int px = x + row * scale, py = y - (pen + col + 1) * scale;
                    fill_rect(px, py, px + scale, py + scale, c);
                }
            }
        pen += kGlyphAdvance;
    }
}

Image Canvas::to_image() const {
    Image image(width_, height_, 4);
    for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x) {
            const float* p = &rgb_[(std::size_t(y) * std::size_t(width_) + std::size_t(x)) * 3];
            std::uint8_t* q = image.at(x, height_ - 1 - y);
            for (int i = 0; i < 3; ++i) q[i] = std::uint8_t(std::lround(std::clamp(p[i], 0.0f, 1.0f) * 255.0f));
            q[3] = 255;
        }
    return image;
}

}  // namespace lucerna::bench
