#include "render/gpu_material.hpp"

#include <algorithm>

#include "render/gpu_layouts.hpp"

namespace lucerna {

GpuMaterial make_gpu_material(const Material& material, TextureCache& cache, Diagnostics& diagnostics) {
    GpuMaterial m;
    m.desc = material;
    if (material.diffuse_map) m.diffuse = &cache.get(material.diffuse_map->path, ColorSpace::Srgb, diagnostics);
    if (material.specular_map) m.specular = &cache.get(material.specular_map->path, ColorSpace::Linear, diagnostics);
    if (material.alpha_map) m.alpha = &cache.get(material.alpha_map->path, ColorSpace::Linear, diagnostics);
    if (material.normal_map) {
        const CachedTexture& t = cache.get(material.normal_map->path, ColorSpace::Linear, diagnostics);
        m.desc.bump_kind = t.bump_kind;
        if (t.loaded && t.bump_kind == BumpKind::HeightMap) {
            diagnostics.warn(material.file, material.normal_map->line,
                             "material '" + material.name + "': '" + material.normal_map->name +
                                 "' looks like a height map, not a tangent-space normal map; not used for shading");
        } else {
            m.normal = &t;
        }
    }
    return m;
}

std::uint32_t material_flags(const GpuMaterial& m, const MaterialToggles& toggles) {
    std::uint32_t flags = 0;
    if (m.diffuse && m.use_diffuse_map && toggles.diffuse_maps) flags |= kMatDiffuseMap;
    if (m.normal && m.use_normal_map && toggles.normal_maps) flags |= kMatNormalMap;
    if (m.specular && m.use_specular_map && toggles.specular_maps) flags |= kMatSpecularMap;
    if (m.alpha) flags |= kMatAlphaMap;
    if (m.desc.flip_green) flags |= kMatFlipGreen;
    TangentMode tangents = toggles.override_tangents ? toggles.tangents : m.tangents;
    if (tangents == TangentMode::Vertex) flags |= kMatVertexTangents;
    return flags;
}

void apply_material(const gl::Program& program, const GpuMaterial& m, const MaterialToggles& toggles) {
    const Material& d = m.desc;
    program.set("u_diffuse", d.diffuse);
    program.set("u_specular", d.specular);
    program.set("u_emission", d.emission);
    program.set("u_shininess", std::max(d.shininess, 1.0f));
    program.set("u_opacity", d.opacity);
    program.set("u_uv_scale", d.uv_scale);
    program.set("u_uv_offset", d.uv_offset);
    program.set("u_normal_factor", d.normal_factor);
    program.set("u_material_flags", material_flags(m, toggles));
    auto bind = [](unsigned unit, const CachedTexture* t) { glBindTextureUnit(unit, t ? t->texture.id() : 0); };
    bind(kDiffuseUnit, m.diffuse);
    bind(kNormalUnit, m.normal);
    bind(kSpecularUnit, m.specular);
    bind(kAlphaUnit, m.alpha);
}

}  // namespace lucerna
