#include "app/bench/bench_results.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace lucerna::bench {

const LightSet& BenchReport::light_set(int lights) const {
    for (const LightSet& set : light_sets)
        if (set.lights == lights) return set;
    throw Error("bench: no light set for " + std::to_string(lights) + " lights");
}

std::string ModeResult::label() const {
    std::string text = mode->name;
    if (!environment.empty()) text += " +" + environment;
    if (shadows_axis) text += shadows ? " +shadows" : " -shadows";
    if (aa_axis) text += aa == AntiAliasing::Fxaa ? " +fxaa" : " -fxaa";
    if (msaa_axis) text += " msaa" + std::to_string(msaa);
    return text;
}

const ModeResult* BenchReport::other_shadows(const ModeResult& r) const {
    if (!r.shadows_axis) return nullptr;
    for (const ModeResult& o : results)
        if (o.mode == r.mode && o.lights == r.lights && o.environment == r.environment && o.aa == r.aa &&
            o.msaa == r.msaa && o.shadows != r.shadows)
            return &o;
    return nullptr;
}

const ModeResult* BenchReport::find(const std::string& mode, int lights) const {
    for (const ModeResult& r : results)
        if (r.label() == mode && r.lights == lights) return &r;
    return nullptr;
}

std::optional<double> BenchReport::over_floor_ms(const ModeResult& r) const {
    if (r.skipped || r.lights == 0) return std::nullopt;
    for (const ModeResult& floor : results)
        if (floor.mode == r.mode && floor.same_variant(r) && floor.lights == 0 && !floor.skipped)
            return r.frame_ms.median - floor.frame_ms.median;
    return std::nullopt;
}

const ModeResult* BenchReport::oracle_for(const ModeResult& r) const {
    for (const ModeResult& o : results)
        if (o.mode->culling == LightCulling::Oracle && o.lights == r.lights && o.same_variant(r) && !o.skipped)
            return &o;
    return nullptr;
}

std::optional<double> BenchReport::culling_efficiency(const ModeResult& r) const {
    const ModeResult* oracle = oracle_for(r);
    if (!oracle) return std::nullopt;
    const std::optional<double> ideal = over_floor_ms(*oracle), actual = over_floor_ms(r);
    if (!ideal || !actual || *actual <= 0.0) return std::nullopt;
    return std::max(*ideal, 0.0) / *actual;
}

std::vector<std::string> BenchReport::pass_names() const {
    // Merged so every result's own order is kept: a new name goes before the next of its passes already listed.
    std::vector<std::string> names;
    for (const ModeResult& r : results)
        for (std::size_t i = 0; i < r.passes.size(); ++i) {
            if (std::find(names.begin(), names.end(), r.passes[i].name) != names.end()) continue;
            auto at = names.end();
            for (std::size_t j = i + 1; j < r.passes.size() && at == names.end(); ++j)
                at = std::find(names.begin(), names.end(), r.passes[j].name);
            names.insert(at, r.passes[i].name);
        }
    return names;
}

}  // namespace lucerna::bench
