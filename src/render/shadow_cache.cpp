#include "render/shadow_cache.hpp"

#include <algorithm>

#include "core/fnv1a.hpp"

namespace lucerna {

std::uint64_t shadow_casters_key(const DrawLists& lists, std::uint64_t resources_version) {
    Fnv1a hash;
    hash.add(resources_version);
    for (const auto* list : {&lists.forward_opaque, &lists.deferred_opaque}) {
        hash.add(list->size());
        for (const DrawItem& item : *list) {
            hash.add(item.geometry);
            hash.add(item.set);
            hash.add(item.material);
            hash.add(item.model);
            hash.add(item.alpha_tested);
        }
    }
    return hash.value;
}

unsigned ShadowCache::redraw(std::span<const ShadowCascade> cascades, int resolution, std::uint64_t casters) const {
    const int count = int(cascades.size());
    const bool all = casters != casters_ || resolution != resolution_ || count != count_;
    unsigned redraw = 0;
    for (int i = 0; i < count; ++i)
        if (all || cascades[std::size_t(i)].view_proj != view_proj_[std::size_t(i)]) redraw |= 1u << i;
    return redraw;
}

void ShadowCache::keep(std::span<const ShadowCascade> cascades, int resolution, std::uint64_t casters) {
    for (std::size_t i = 0; i < cascades.size() && i < view_proj_.size(); ++i) view_proj_[i] = cascades[i].view_proj;
    casters_ = casters;
    resolution_ = resolution;
    count_ = int(cascades.size());
}

namespace {
bool same_face(const ShadowFace& a, const ShadowFace& b) {
    return a.layer == b.layer && a.origin == b.origin && a.size == b.size && a.view_proj == b.view_proj;
}
}  // namespace

void ShadowCache::redraw_faces(std::span<const ShadowFace> faces, std::span<const std::uint8_t> visible,
                               std::uint64_t casters, std::vector<std::uint8_t>& redraw) const {
    redraw.assign(faces.size(), 0);
    for (std::size_t i = 0; i < faces.size(); ++i) {
        if (!visible[i]) continue;
        bool held = casters == face_casters_;
        if (held)
            held =
                std::any_of(faces_.begin(), faces_.end(), [&](const ShadowFace& f) { return same_face(f, faces[i]); });
        redraw[i] = held ? 0 : 1;
    }
}

void ShadowCache::keep_faces(std::span<const ShadowFace> faces, std::span<const std::uint8_t> visible,
                             std::uint64_t casters) {
    faces_.clear();
    for (std::size_t i = 0; i < faces.size(); ++i)
        if (visible[i]) faces_.push_back(faces[i]);
    face_casters_ = casters;
}

}  // namespace lucerna
