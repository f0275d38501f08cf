#pragma once
// A material ready to draw: its description plus the textures it samples.
#include "assets/material.hpp"
#include "core/diagnostics.hpp"
#include "gl/program.hpp"
#include "render/texture_cache.hpp"

namespace lucerna {

enum class TangentMode { Derivative, Vertex };

struct GpuMaterial {
    Material desc;
    const CachedTexture* diffuse = nullptr;
    const CachedTexture* normal = nullptr;  // null when absent or when the bump slot holds a height map
    const CachedTexture* specular = nullptr;
    const CachedTexture* alpha = nullptr;
    TangentMode tangents = TangentMode::Derivative;  // per material; a render option may override it
    // Per-material switches (the viewer's material panel); the global MaterialToggles apply on top.
    bool use_diffuse_map = true;
    bool use_normal_map = true;
    bool use_specular_map = true;

    bool transparent() const { return desc.opacity < 1.0f || alpha != nullptr; }
};

// Looks up the material's maps in the cache. A bump map that turns out to be a height map is reported and not used
// as a normal map.
GpuMaterial make_gpu_material(const Material& material, TextureCache& cache, Diagnostics& diagnostics);

// Global switches (command line, viewer) applied on top of each material.
struct MaterialToggles {
    bool diffuse_maps = true;
    bool normal_maps = true;
    bool specular_maps = true;
    bool override_tangents = false;
    TangentMode tangents = TangentMode::Derivative;
};

std::uint32_t material_flags(const GpuMaterial& material, const MaterialToggles& toggles);
// Sets the material's uniforms and binds its textures (once per draw whose material differs from the last).
void apply_material(const gl::Program& program, const GpuMaterial& material, const MaterialToggles& toggles);

}  // namespace lucerna
