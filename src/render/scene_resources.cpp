#include "render/scene_resources.hpp"

#include <algorithm>
#include <bit>

namespace lucerna {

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
    return MaterialGpu{.diffuse_opacity = glm::vec4(d.diffuse, d.opacity),
                       .specular_shininess = glm::vec4(d.specular, std::max(d.shininess, 1.0f)),
                       .emission_normal_factor = glm::vec4(d.emission, d.normal_factor),
                       .uv_scale_offset = glm::vec4(d.uv_scale, d.uv_offset),
                       .flags = glm::uvec4(flags, 0u, 0u, 0u)};
}

void SceneResources::sync(const Scene& scene, const MaterialToggles& toggles) {
    ++frame_;
    for (const SceneObject& object : scene.objects)
        if (object.mesh.data) sync_geometry(object.mesh.data);
    std::erase_if(geometries_, [this](const auto& item) { return item.second.used != frame_; });
    sync_materials(scene, toggles);
}

void SceneResources::sync_geometry(const std::shared_ptr<const MeshData>& mesh) {
    GeometryEntry& entry = geometries_[mesh.get()];
    const bool same_mesh = !entry.mesh.owner_before(mesh) && !mesh.owner_before(entry.mesh);
    if (!entry.geometry || !same_mesh || entry.mesh.expired()) {
        entry.geometry = std::make_unique<Geometry>(*mesh, mesh->source.empty() ? "geometry" : mesh->source);
        entry.mesh = mesh;
    }
    entry.used = frame_;
}

void SceneResources::sync_materials(const Scene& scene, const MaterialToggles& toggles) {
    textures_.begin_frame();
    packed_.clear();
    units_.clear();
    auto unit = [this](const std::shared_ptr<const ImageAsset>& image, ColorSpace space) {
        return image ? textures_.get(image, space).id() : 0u;
    };
    for (const SceneMaterial& m : scene.materials) {
        packed_.push_back(pack_material(m, toggles));
        units_.push_back({unit(m.maps.diffuse, ColorSpace::Srgb), unit(m.maps.normal, ColorSpace::Linear),
                          unit(m.maps.specular, ColorSpace::Linear), unit(m.maps.alpha, ColorSpace::Linear)});
    }
    textures_.end_frame();
    bound_page_ = ~std::size_t(0);                         // bind again at the first draw of the frame
    if (packed_ == uploaded_ && material_buffer_) return;  // nothing edited: no upload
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

const Geometry* SceneResources::geometry(const MeshData& mesh) const {
    auto it = geometries_.find(&mesh);
    return it == geometries_.end() ? nullptr : it->second.geometry.get();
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
    static_assert(UNIT_NORMAL == UNIT_DIFFUSE + 1 && UNIT_SPECULAR == UNIT_DIFFUSE + 2 &&
                  UNIT_ALPHA == UNIT_DIFFUSE + 3);
    for (unsigned i = 0; i < 4; ++i) glBindTextureUnit(UNIT_DIFFUSE + i, units[i]);
}

}  // namespace lucerna
