#pragma once
// Anti-aliasing tests' reference: the same frame rendered `factor` times larger without AA and box-filtered down in
// linear light (what an ideal resolve of factor^2 samples gives), the silhouette pixels from a depth buffer, and the
// mean difference over them.
#include <vector>

#include "core/image.hpp"
#include "scene/components.hpp"

namespace lucerna::test {

// `big` (factor x the size of the result) averaged over factor x factor blocks: RGB in linear light, alpha as is.
Image box_down(const Image& big, int factor);
// The pixels on a silhouette: a 4-neighbour's view depth differs by more than 10%, or one of the two is background.
// `depth` is the window depth of a width x height frame (bottom row first), seen by `camera`.
std::vector<bool> silhouettes(const std::vector<float>& depth, int width, int height, const Camera& camera);
// The pixels a silhouette crosses, from the depth of the frame rendered `factor` x larger: the pixel's factor x factor
// block mixes background with geometry, or view depths more than 10% apart.
std::vector<bool> straddled_pixels(const std::vector<float>& big_depth, int big_width, int big_height, int factor,
                                   const Camera& camera);
// Mean absolute RGB difference (bytes) of `image` against `reference` over the pixels `mask` marks.
double masked_difference(const Image& image, const Image& reference, const std::vector<bool>& mask);

}  // namespace lucerna::test
