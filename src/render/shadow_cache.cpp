#include "render/shadow_cache.hpp"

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

}  // namespace lucerna
