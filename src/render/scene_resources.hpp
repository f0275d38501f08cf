#pragma once
// The GPU side of a scene, owned by the renderer: one Geometry per mesh, textures for the materials' images, and
// every material packed into one buffer (bound as uniform blocks of MATERIALS_PER_PAGE materials). sync() runs once per
// frame: it uploads what is new or changed (viewer edits, re-registered images) and frees what the scene no longer
// uses.
#include <array>
#include <map>
#include <memory>
#include <vector>

#include "gl/buffer.hpp"
#include "gl/program.hpp"
#include "gl/sampler.hpp"
#include "render/geometry.hpp"
#include "render/gpu_layouts.hpp"
#include "render/gpu_textures.hpp"
#include "render/mesh_deformer.hpp"
#include "render/render_settings.hpp"
#include "scene/scene.hpp"

namespace lucerna {

// The material as the shaders read it: values, and flags for the maps that are present and switched on.
MaterialGpu pack_material(const SceneMaterial& material, const MaterialToggles& toggles);

class SceneResources {
public:
    void sync(const Scene& scene, const MaterialToggles& toggles, float anisotropy = kDefaultAnisotropy);

    // The geometry object `object` (an index into Scene::objects) draws with, as of the last sync: its mesh's, or
    // its own deformed copy when the mesh has a skin or morph targets (null: no mesh).
    const Geometry* geometry(std::size_t object) const {
        return object < object_geometries_.size() ? object_geometries_[object] : nullptr;
    }
    // Skinned and morphed objects (the deform step runs them).
    MeshDeformer& deformer() { return deformer_; }
    const MeshDeformer& deformer() const { return deformer_; }
    // Makes material `handle` current for `program`: its page of the material buffer (when it differs from the
    // page bound last), its index in the page, and its maps on their units (empty where it has no such map).
    void bind_material(const gl::Program& program, MaterialHandle handle) const;
    // glTF materials without doubleSided: their back faces are culled (OBJ materials stay two-sided).
    bool single_sided(MaterialHandle handle) const { return single_sided_[handle] != 0; }
    // The texture made for an image, or null (UI thumbnails).
    const gl::Texture* texture(const ImageAsset& image, ColorSpace space) const { return textures_.find(image, space); }
    std::size_t geometry_count() const { return geometries_.size(); }
    std::size_t texture_count() const { return textures_.size(); }
    // "ONLY_BLINN_PHONG" or "ONLY_METALLIC_ROUGHNESS" when every material of the scene uses that shading model,
    // null when they mix: the define that lets the shaders treat the model as a constant (common/surface.glsl).
    const char* shading_model_define() const;
    // Some material has a KHR_materials_clearcoat layer: the forward programs are built with CLEARCOAT.
    bool any_clearcoat() const { return any_clearcoat_; }
    // Changes whenever a geometry is made or dropped, or a material's data, maps or face culling change: what draws
    // alike from frame to frame (the shadow cache keys on it, render/shadow_cache.hpp).
    std::uint64_t version() const { return version_; }

private:
    struct GeometryEntry {
        std::weak_ptr<const MeshData> mesh;  // tells a new mesh at a freed one's address apart
        std::unique_ptr<Geometry> geometry;
        std::uint64_t used = 0;
    };
    const Geometry* sync_geometry(const std::shared_ptr<const MeshData>& mesh);
    void sync_materials(const Scene& scene, const MaterialToggles& toggles);

    std::map<const MeshData*, GeometryEntry> geometries_;
    std::vector<const Geometry*> object_geometries_;
    MeshDeformer deformer_;
    GpuTextures textures_;
    std::uint64_t frame_ = 0;
    std::vector<MaterialGpu> packed_;    // this frame's materials
    std::vector<MaterialGpu> uploaded_;  // what the buffer holds
    // Texture and sampler per unit (diffuse, normal, specular, alpha, metallic-roughness, occlusion, emissive,
    // clearcoat, its roughness and its normal) per material; sampler 0 = the texture's own parameters.
    static constexpr unsigned kMaterialUnits = 10;
    std::vector<std::array<unsigned, kMaterialUnits>> units_;
    std::vector<std::array<unsigned, kMaterialUnits>> sampler_units_;
    std::vector<char> single_sided_;
    std::vector<std::array<unsigned, kMaterialUnits>> previous_units_;  // last frame's, to see them change
    std::vector<char> previous_single_sided_;
    std::uint64_t version_ = 0;
    bool any_blinn_phong_ = false, any_metallic_roughness_ = false, any_clearcoat_ = false;
    std::vector<std::pair<std::pair<SamplerDesc, float>, gl::Sampler>> samplers_;  // few distinct ones per scene
    gl::Buffer material_buffer_;
    std::size_t material_capacity_ = 0;  // a whole number of pages
    mutable std::size_t bound_page_ = ~std::size_t(0);
};

}  // namespace lucerna
