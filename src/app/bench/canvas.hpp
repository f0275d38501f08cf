#pragma once
// A small anti-aliased raster canvas for plots: coverage from signed distances (lines as capsules, round and
// polygonal markers), alpha blending in display space, bitmap text. Pixel centres are at +0.5; y grows downwards.
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/image.hpp"

namespace lucerna::bench {

struct Colour {
    float r = 0, g = 0, b = 0;
    static Colour hex(std::uint32_t rgb) {
        return {float((rgb >> 16) & 0xff) / 255.0f, float((rgb >> 8) & 0xff) / 255.0f, float(rgb & 0xff) / 255.0f};
    }
};

enum class Marker { Circle, Square, Diamond, TriangleUp, TriangleDown };

class Canvas {
public:
    Canvas(int width, int height, Colour background);
    int width() const { return width_; }
    int height() const { return height_; }

    void blend(int x, int y, Colour c, float alpha);
    // Pixel-aligned rectangle [x0, x1) x [y0, y1).
    void fill_rect(int x0, int y0, int x1, int y1, Colour c, float alpha = 1.0f);
    // 1-pixel crisp lines on pixel rows/columns (axes, ticks, grid).
    void hline(int x0, int x1, int y, Colour c, float alpha = 1.0f);
    void vline(int x, int y0, int y1, Colour c, float alpha = 1.0f);
    void rect_outline(int x0, int y0, int x1, int y1, Colour c);
    // Anti-aliased segment of `width` pixels with round caps.
    void line(float x0, float y0, float x1, float y1, float width, Colour c, float alpha = 1.0f);
    // A marker of about `size` pixels across centred at (x, y); hollow markers are an outline of `outline` pixels.
    void marker(float x, float y, Marker shape, float size, Colour fill, bool hollow, float outline, Colour background);

    // Text with its top-left corner at (x, y); `vertical` reads bottom to top (rotated 90 degrees anticlockwise),
    // with (x, y) its bottom-left corner.
    void text(int x, int y, std::string_view s, int scale, Colour c, bool vertical = false);

    // RGBA, rows bottom-up (core/image.hpp's convention, for write_png).
    Image to_image() const;

private:
    // Calls blend over the bounding box with coverage = clamp(0.5 - distance, 0, 1), distance from `sdf` (< 0 inside).
    template <class Sdf>
    void fill_sdf(float x0, float y0, float x1, float y1, Colour c, float alpha, Sdf sdf);

    int width_, height_;
    std::vector<float> rgb_;
};

}  // namespace lucerna::bench
