#include "render/scene_resources.hpp"

#include <algorithm>
#include <bit>
#include <glm/gtc/packing.hpp>

namespace lucerna {

namespace {

// The rows of a texture map's UV transform (identity when the slot is empty).
void pack_uv(MaterialGpu& g, int slot, const std::optional<TextureMap>& map) {
    const glm::mat3 m = map ? map->uv_matrix() : glm::mat3(1.0f);
    g.uv_rows[2 * slot] = glm::vec4(m[0][0], m[1][0], m[2][0], 0.0f);
    g.uv_rows[2 * slot + 1] = glm::vec4(m[0][1], m[1][1], m[2][1], 0.0f);
}

MaterialGpu pack_metallic_roughness(const SceneMaterial& m, const MaterialToggles& toggles, std::uint32_t flags) {
    const Material& d = m.desc;
    flags |= MAT_METALLIC_ROUGHNESS;
    if (m.maps.metallic_roughness) flags |= MAT_METALLIC_ROUGHNESS_MAP;
    if (m.maps.occlusion) flags |= MAT_OCCLUSION_MAP;
    if (m.maps.emissive) flags |= MAT_EMISSIVE_MAP;
    if (d.alpha_mode == AlphaMode::Mask) flags |= MAT_ALPHA_MASK;
    if (d.alpha_mode == AlphaMode::Blend) flags |= MAT_ALPHA_BLEND;
    if (d.unlit) flags |= MAT_UNLIT;
    if (m.maps.specular_color && m.use_specular_map && toggles.specular_maps) flags |= MAT_KHR_SPECULAR_COLOR_MAP;
    if (m.maps.specular_weight && m.use_specular_map && toggles.specular_maps) flags |= MAT_KHR_SPECULAR_MAP;
    if (d.has_clearcoat()) {
        flags |= MAT_CLEARCOAT;
        if (m.maps.clearcoat) flags |= MAT_CLEARCOAT_MAP;
        if (m.maps.clearcoat_roughness) flags |= MAT_CLEARCOAT_ROUGHNESS_MAP;
        if (m.maps.clearcoat_normal && m.use_normal_map && toggles.normal_maps) flags |= MAT_CLEARCOAT_NORMAL_MAP;
    }
    // flags.y: the slots that read TEXCOORD_1 (common/material.glsl slot_uv).
    std::uint32_t texcoord1 = 0;
    const std::optional<TextureMap>* slots[UV_SLOTS] = {&d.diffuse_map, &d.normal_map, &d.metallic_roughness_map,
                                                        &d.occlusion_map, &d.emissive_map};
    for (int slot = 0; slot < UV_SLOTS; ++slot)
        if (*slots[slot] && (*slots[slot])->texcoord == 1) texcoord1 |= 1u << slot;
    if (d.specular_color_map && d.specular_color_map->texcoord == 1) texcoord1 |= 1u << UV_SLOT_SPECULAR_COLOR;
    if (d.specular_weight_map && d.specular_weight_map->texcoord == 1) texcoord1 |= 1u << UV_SLOT_SPECULAR;
    if (d.clearcoat_map && d.clearcoat_map->texcoord == 1) texcoord1 |= 1u << UV_SLOT_CLEARCOAT;
    if (d.clearcoat_roughness_map && d.clearcoat_roughness_map->texcoord == 1)
        texcoord1 |= 1u << UV_SLOT_CLEARCOAT_ROUGHNESS;
    if (d.clearcoat_normal_map && d.clearcoat_normal_map->texcoord == 1) texcoord1 |= 1u << UV_SLOT_CLEARCOAT_NORMAL;
    MaterialGpu g{.diffuse_opacity = d.base_color,
                  // The dielectric F0 (KHR_materials_ior x specularColorFactor) and the specular weight.
                  .specular_shininess = glm::vec4(d.dielectric_f0, d.specular_weight),
                  .emission_normal_factor = glm::vec4(d.emission * d.emissive_strength, d.normal_factor),
                  .uv_scale_offset = glm::vec4(1.0f, 1.0f, 0.0f, 0.0f),
                  // z, w: KHR_materials_clearcoat's factor and roughness (halves), its normal scale (float bits).
                  .flags = glm::uvec4(flags, texcoord1, glm::packHalf2x16({d.clearcoat, d.clearcoat_roughness}),
                                      std::bit_cast<std::uint32_t>(d.clearcoat_normal_scale)),
                  .pbr = glm::vec4(d.metallic, d.roughness, d.occlusion_strength, d.alpha_cutoff),
                  .uv_rows = {}};
    pack_uv(g, UV_SLOT_BASE, d.diffuse_map);
    pack_uv(g, UV_SLOT_NORMAL, d.normal_map);
    pack_uv(g, UV_SLOT_METALLIC_ROUGHNESS, d.metallic_roughness_map);
    pack_uv(g, UV_SLOT_OCCLUSION, d.occlusion_map);
    pack_uv(g, UV_SLOT_EMISSIVE, d.emissive_map);
    return g;
}

gl::SamplerDesc gl_sampler(const SamplerDesc& s, float anisotropy) {
    auto wrap = [](WrapMode w) {
        return w == WrapMode::ClampToEdge      ? GLenum(GL_CLAMP_TO_EDGE)
               : w == WrapMode::MirroredRepeat ? GLenum(GL_MIRRORED_REPEAT)
                                               : GLenum(GL_REPEAT);
    };
    const bool linear = s.min_filter == TextureFilter::Linear;
    GLenum min = linear ? GL_LINEAR : GL_NEAREST;
    if (s.mipmap_filter == MipmapFilter::Nearest) min = linear ? GL_LINEAR_MIPMAP_NEAREST : GL_NEAREST_MIPMAP_NEAREST;
    if (s.mipmap_filter == MipmapFilter::Linear) min = linear ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_LINEAR;
    return {.min_filter = min,
            .mag_filter = s.mag_filter == TextureFilter::Linear ? GLenum(GL_LINEAR) : GLenum(GL_NEAREST),
            .wrap_s = wrap(s.wrap_s),
            .wrap_t = wrap(s.wrap_t),
            // A file's NEAREST filters are kept: anisotropic filtering would blend texels they keep apart.
            .anisotropy = s.mipmaps() && linear && s.mag_filter == TextureFilter::Linear ? anisotropy : 1.0f};
}

}  // namespace

MaterialGpu pack_material(const SceneMaterial& m, const MaterialToggles& toggles) {
    std::uint32_t flags = 0;
    if (m.maps.diffuse && m.use_diffuse_map && toggles.diffuse_maps) flags |= MAT_DIFFUSE_MAP;
    if (m.maps.normal && m.use_normal_map && toggles.normal_maps) flags |= MAT_NORMAL_MAP;
    if (m.maps.specular && m.use_specular_map && toggles.specular_maps) flags |= MAT_SPECULAR_MAP;
    if (m.maps.alpha) flags |= MAT_ALPHA_MAP;
    if (m.desc.flip_green) flags |= MAT_FLIP_GREEN;
    const TangentMode tangents = toggles.override_tangents ? toggles.tangents : m.tangents;
    if (tangents == TangentMode::Vertex) flags |= MAT_VERTEX_TANGENTS;
    const Material& d = m.desc;
    if (d.shading == ShadingModel::MetallicRoughness) return pack_metallic_roughness(m, toggles, flags);
    return MaterialGpu{.diffuse_opacity = glm::vec4(d.diffuse, d.opacity),
                       .specular_shininess = glm::vec4(d.specular, std::max(d.shininess, 1.0f)),
                       .emission_normal_factor = glm::vec4(d.emission, d.normal_factor),
                       .uv_scale_offset = glm::vec4(d.uv_scale, d.uv_offset),
                       .flags = glm::uvec4(flags, 0u, 0u, 0u),
                       .pbr = glm::vec4(0.0f),
                       .uv_rows = {}};
}

void SceneResources::sync(const Scene& scene, const MaterialToggles& toggles, float anisotropy) {
    ++frame_;
    textures_.set_anisotropy(anisotropy);
    object_geometries_.assign(scene.objects.size(), nullptr);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& object = scene.objects[i];
        if (!object.mesh.data) continue;
        object_geometries_[i] =
            object.deformed() ? deformer_.sync(i, object.mesh.data, object.pose) : sync_geometry(object.mesh.data);
    }
    deformer_.end_sync();
    if (std::erase_if(geometries_, [this](const auto& item) { return item.second.used != frame_; }) > 0) ++version_;
    sync_materials(scene, toggles);
}

const char* SceneResources::shading_model_define() const {
    if (any_blinn_phong_ && any_metallic_roughness_) return nullptr;
    return any_metallic_roughness_ ? "ONLY_METALLIC_ROUGHNESS" : "ONLY_BLINN_PHONG";
}

const Geometry* SceneResources::sync_geometry(const std::shared_ptr<const MeshData>& mesh) {
    GeometryEntry& entry = geometries_[mesh.get()];
    const bool same_mesh = !entry.mesh.owner_before(mesh) && !mesh.owner_before(entry.mesh);
    if (!entry.geometry || !same_mesh || entry.mesh.expired()) {
        entry.geometry = std::make_unique<Geometry>(*mesh, mesh->source.empty() ? "geometry" : mesh->source);
        entry.mesh = mesh;
        ++version_;
    }
    entry.used = frame_;
    return entry.geometry.get();
}

void SceneResources::sync_materials(const Scene& scene, const MaterialToggles& toggles) {
    textures_.begin_frame();
    packed_.clear();
    units_.clear();
    sampler_units_.clear();
    single_sided_.clear();
    any_blinn_phong_ = any_metallic_roughness_ = any_clearcoat_ = false;
    auto unit = [this](const std::shared_ptr<const ImageAsset>& image, ColorSpace space) {
        return image ? textures_.get(image, space).id() : 0u;
    };
    // glTF maps are sampled with their file's sampler; OBJ maps with the texture's own parameters (sampler 0).
    auto sampler = [this](const std::optional<TextureMap>& map, bool gltf) -> unsigned {
        if (!gltf || !map) return 0u;
        auto key = std::make_pair(map->sampler, textures_.anisotropy());
        for (auto& [k, s] : samplers_)
            if (k == key) return s.id();
        samplers_.emplace_back(key, gl::Sampler(gl_sampler(map->sampler, textures_.anisotropy())));
        return samplers_.back().second.id();
    };
    for (const SceneMaterial& m : scene.materials) {
        packed_.push_back(pack_material(m, toggles));
        const bool pbr = m.desc.shading == ShadingModel::MetallicRoughness;  // its specular maps on units 2 and 3
        units_.push_back(
            {unit(m.maps.diffuse, ColorSpace::Srgb), unit(m.maps.normal, ColorSpace::Linear),
             pbr ? unit(m.maps.specular_color, ColorSpace::Srgb) : unit(m.maps.specular, ColorSpace::Linear),
             pbr ? unit(m.maps.specular_weight, ColorSpace::Linear) : unit(m.maps.alpha, ColorSpace::Linear),
             unit(m.maps.metallic_roughness, ColorSpace::Linear), unit(m.maps.occlusion, ColorSpace::Linear),
             unit(m.maps.emissive, ColorSpace::Srgb), unit(m.maps.clearcoat, ColorSpace::Linear),
             unit(m.maps.clearcoat_roughness, ColorSpace::Linear), unit(m.maps.clearcoat_normal, ColorSpace::Linear)});
        const bool gltf = m.desc.shading == ShadingModel::MetallicRoughness;
        single_sided_.push_back(gltf && !m.desc.double_sided);
        (gltf ? any_metallic_roughness_ : any_blinn_phong_) = true;
        any_clearcoat_ |= gltf && m.desc.has_clearcoat();
        const Material& d = m.desc;
        sampler_units_.push_back({sampler(d.diffuse_map, gltf), sampler(d.normal_map, gltf),
                                  sampler(d.specular_color_map, gltf), sampler(d.specular_weight_map, gltf),
                                  sampler(d.metallic_roughness_map, gltf), sampler(d.occlusion_map, gltf),
                                  sampler(d.emissive_map, gltf), sampler(d.clearcoat_map, gltf),
                                  sampler(d.clearcoat_roughness_map, gltf), sampler(d.clearcoat_normal_map, gltf)});
    }
    textures_.end_frame();
    bound_page_ = ~std::size_t(0);  // bind again at the first draw of the frame
    if (units_ != previous_units_ || single_sided_ != previous_single_sided_) {
        ++version_;
        previous_units_ = units_;
        previous_single_sided_ = single_sided_;
    }
    if (packed_ == uploaded_ && material_buffer_) return;  // nothing edited: no upload
    ++version_;
    if (packed_.size() > material_capacity_ || !material_buffer_) {
        // Whole pages, so every page bound as a uniform block is fully backed by the buffer.
        const std::size_t pages =
            std::max<std::size_t>(1, (packed_.size() + MATERIALS_PER_PAGE - 1) / MATERIALS_PER_PAGE);
        material_capacity_ = pages * MATERIALS_PER_PAGE;
        material_buffer_ =
            gl::Buffer(material_capacity_ * sizeof(MaterialGpu), nullptr, GL_DYNAMIC_STORAGE_BIT, "materials");
    }
    material_buffer_.update(0, packed_.size() * sizeof(MaterialGpu), packed_.data());
    uploaded_ = packed_;
}

void SceneResources::bind_material(const gl::Program& program, MaterialHandle handle) const {
    const std::size_t page = handle / MATERIALS_PER_PAGE;
    if (page != bound_page_) {
        constexpr std::size_t kPageBytes = MATERIALS_PER_PAGE * sizeof(MaterialGpu);
        glBindBufferRange(GL_UNIFORM_BUFFER, BINDING_MATERIALS, material_buffer_.id(), GLintptr(page * kPageBytes),
                          GLsizeiptr(kPageBytes));
        bound_page_ = page;
    }
    program.set("u_material", unsigned(handle % MATERIALS_PER_PAGE));
    const auto& units = units_[handle];
    const auto& samplers = sampler_units_[handle];
    static_assert(UNIT_NORMAL == UNIT_DIFFUSE + 1 && UNIT_SPECULAR == UNIT_DIFFUSE + 2 &&
                  UNIT_ALPHA == UNIT_DIFFUSE + 3);
    static_assert(UNIT_OCCLUSION == UNIT_METALLIC_ROUGHNESS + 1 && UNIT_EMISSIVE == UNIT_METALLIC_ROUGHNESS + 2);
    static_assert(UNIT_CLEARCOAT_ROUGHNESS == UNIT_CLEARCOAT + 1 && UNIT_CLEARCOAT_NORMAL == UNIT_CLEARCOAT + 2);
    // The clearcoat units are the G-buffer's: emptied here for materials without a coat, and never bound while a
    // step samples the G-buffer (those steps draw no materials).
    for (unsigned i = 0; i < kMaterialUnits; ++i) {
        const unsigned u = i < 4   ? UNIT_DIFFUSE + i
                           : i < 7 ? UNIT_METALLIC_ROUGHNESS + (i - 4)
                                   : UNIT_CLEARCOAT + (i - 7);
        glBindTextureUnit(u, units[i]);
        glBindSampler(u, samplers[i]);
    }
}

}  // namespace lucerna
