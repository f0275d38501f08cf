#pragma once
// Comparing rendered images: the largest channel difference and how many pixels exceed a tolerance. On failure the
// images are written to $LUCERNA_TEST_OUTPUT (default: test-output/ in the working directory) for a person to see.
#include <string>

#include "core/image.hpp"

namespace lucerna::test {

struct ImageDiff {
    int max_difference = 0;      // largest |a - b| over all pixels and RGB channels (0..255)
    double fraction_over = 0.0;  // fraction of pixels with a channel difference above the tolerance
    std::size_t pixels_over = 0;
};

ImageDiff compare_images(const Image& a, const Image& b, int tolerance);

// What an image holds beyond its most common colour (the background, usually): two blank images compare equal,
// so every image comparison also checks that there is a picture.
struct ImageContent {
    double covered = 0.0;      // fraction of pixels that differ from the most common colour
    std::size_t distinct = 0;  // distinct RGB values (capped at 4096)
    bool blank() const { return covered < 0.01 || distinct < 3; }
};
ImageContent image_content(const Image& image);

// Expects a picture: at least `min_covered` of the pixels not black and more than 16 distinct colours (for renders on
// the black clear colour, stricter than image_content's check inside EXPECT_IMAGES_CLOSE).
void expect_not_blank(const std::string& name, const Image& image, double min_covered = 0.2);

// Writes a.png, b.png and diff.png (difference x 16) under the output folder, prefixed by `name`; returns the folder.
std::string save_for_inspection(const std::string& name, const Image& a, const Image& b);

// Linear <-> sRGB byte, as the GPU's sRGB target does it.
double srgb_encode(double linear);
int to_srgb_byte(double linear);
double srgb_byte_to_linear(int byte);

// Mean of RGB over a rectangle of pixels (x0, y0 inclusive, bottom-up rows).
struct Rgb {
    double r = 0, g = 0, b = 0;
};
Rgb mean_rgb(const Image& image, int x0, int y0, int x1, int y1);

}  // namespace lucerna::test

// Expects images equal within `tol` per channel on all but `fraction` of the pixels, and the first one not blank
// (at least 1% of its pixels away from the most common colour, at least 3 distinct colours).
#define EXPECT_IMAGES_CLOSE(name, a, b, tol, fraction)                                                            \
    do {                                                                                                          \
        const auto content_ = ::lucerna::test::image_content(a);                                                  \
        EXPECT_FALSE(content_.blank()) << (name) << ": the image is blank (" << content_.covered * 100.0          \
                                       << "% covered, " << content_.distinct << " colours)";                      \
        auto diff_ = ::lucerna::test::compare_images((a), (b), (tol));                                            \
        EXPECT_LE(diff_.fraction_over, (fraction))                                                                \
            << (name) << ": " << diff_.pixels_over << " pixels differ by more than " << (tol) << "/255 (max "     \
            << diff_.max_difference << "); images in " << ::lucerna::test::save_for_inspection((name), (a), (b)); \
    } while (0)
