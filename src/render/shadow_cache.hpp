#pragma once
// What the shadow map's layers hold from earlier frames (docs/shadows.md): a cascade or a point or spot light's face
// is drawn again only when its projection (for a face: its tile too) or the casters changed. A still camera draws no
// cascade; a moving one redraws those whose texel-snapped projection moved (the far cascades, with larger texels, move
// less often); any change to a caster (an object, its transform, material or pose) redraws them all.
#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "render/draw_list.hpp"
#include "render/shadow_atlas.hpp"
#include "render/shadow_cascades.hpp"

namespace lucerna {

// One number for everything that decides what the casters draw into a map: each opaque draw (geometry, material set,
// material, model matrix, alpha test) in list order, and `resources_version` (geometries made or dropped, material
// data or maps changed: SceneResources::version()).
std::uint64_t shadow_casters_key(const DrawLists& lists, std::uint64_t resources_version);

class ShadowCache {
public:
    // The cascades to draw this frame (bit i: cascade i): those whose projection differs from what their layer holds,
    // all of them when the casters, the map's size or the cascade count changed. Changes nothing: planning a frame
    // that is not drawn (`lucerna render --print-plan`) must not count as drawing it.
    unsigned redraw(std::span<const ShadowCascade> cascades, int resolution, std::uint64_t casters) const;
    // After the shadow step drew what redraw() asked (or more): every layer now holds these cascades.
    void keep(std::span<const ShadowCascade> cascades, int resolution, std::uint64_t casters);
    // The atlas: `redraw[i]` 1 for each visible face that no tile holds as it is now (a face out of view is not
    // drawn: nothing in view reads it). keep_faces: the visible faces are in their tiles now.
    void redraw_faces(std::span<const ShadowFace> faces, std::span<const std::uint8_t> visible, std::uint64_t casters,
                      std::vector<std::uint8_t>& redraw) const;
    void keep_faces(std::span<const ShadowFace> faces, std::span<const std::uint8_t> visible, std::uint64_t casters);

private:
    std::vector<ShadowFace> faces_;  // what the atlas's tiles hold
    std::uint64_t face_casters_ = 0;
    std::uint64_t casters_ = 0;
    int resolution_ = 0, count_ = 0;
    std::array<glm::mat4, MAX_SHADOW_CASCADES> view_proj_{};
};

}  // namespace lucerna
