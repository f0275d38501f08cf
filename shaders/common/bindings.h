// Binding points, texture units, material flags, view ids and limits: the one list, included by C++
// (src/render/gpu_layouts.hpp) and by GLSL (common/frame.glsl, common/material.glsl, ...). Only #define'd integer
// constants live here, so both preprocessors read it the same way.
#ifndef LUCERNA_BINDINGS_H
#define LUCERNA_BINDINGS_H

// Buffer binding points (uniform and shader-storage bindings are separate namespaces; kept distinct anyway).
#define BINDING_FRAME 0         // uniform Frame (std140)
#define BINDING_POINT_LIGHTS 1  // buffer PointLights (std430)
#define BINDING_MATERIALS 2     // uniform Materials (std140), one page of MATERIALS_PER_PAGE

// Texture units.
#define UNIT_DIFFUSE 0   // sRGB
#define UNIT_NORMAL 1    // linear, tangent space
#define UNIT_SPECULAR 2  // linear
#define UNIT_ALPHA 3     // linear
#define UNIT_GBUFFER_ALBEDO 4
#define UNIT_GBUFFER_SPECULAR 5
#define UNIT_GBUFFER_NORMAL 6
#define UNIT_GBUFFER_DEPTH 7
#define UNIT_LIGHT_ACCUMULATION 8
// glTF metallic-roughness maps (kept apart from the numbers above so other passes can take 9..11).
#define UNIT_METALLIC_ROUGHNESS 12  // linear: B metal, G roughness
#define UNIT_OCCLUSION 13           // linear: R
#define UNIT_EMISSIVE 14            // sRGB
#define UNIT_HDR_COLOR 15           // the linear HDR target, read by the tone-map pass

// Tone-map operators (tonemap.frag u_tonemap).
#define TONEMAP_NONE 0
#define TONEMAP_ACES 1
#define TONEMAP_KHRONOS_NEUTRAL 2

// Material flags (MaterialGpu::flags.x).
#define MAT_DIFFUSE_MAP 1u
#define MAT_NORMAL_MAP 2u
#define MAT_SPECULAR_MAP 4u
#define MAT_ALPHA_MAP 8u
#define MAT_FLIP_GREEN 16u
#define MAT_VERTEX_TANGENTS 32u
#define MAT_METALLIC_ROUGHNESS 64u      // glTF BRDF instead of Blinn-Phong (Surface::model)
#define MAT_METALLIC_ROUGHNESS_MAP 128u
#define MAT_OCCLUSION_MAP 256u
#define MAT_EMISSIVE_MAP 512u
#define MAT_ALPHA_MASK 1024u            // glTF MASK: discard below MaterialGpu::pbr.w
#define MAT_ALPHA_BLEND 2048u           // glTF BLEND: opacity is base colour alpha (times its texture's)

// Shading models (Surface::model; the G-buffer keeps one bit for it, docs/gbuffer.md).
#define MODEL_BLINN_PHONG 0u
#define MODEL_METALLIC_ROUGHNESS 1u

// View modes (Frame::u_counts.z): what the final image shows.
#define VIEW_FINAL 0u
#define VIEW_ALBEDO 1u
#define VIEW_NORMAL 2u
#define VIEW_SPECULAR 3u
#define VIEW_DEPTH 4u
#define VIEW_POSITION 5u
#define VIEW_LIGHT_COUNT 6u
#define VIEW_BASE_COLOR 7u  // glTF base colour (Blinn-Phong: albedo)
#define VIEW_ROUGHNESS 8u   // perceptual roughness, grey (Blinn-Phong: 0)
#define VIEW_METALLIC 9u    // grey (Blinn-Phong: 0)
#define VIEW_OCCLUSION 10u  // grey (Blinn-Phong: 1)

// Limits.
#define MAX_DIRECTIONAL_LIGHTS 4
// Materials per page of the material uniform buffer (256 bytes each: 16 KiB, the smallest uniform block size GL
// promises, and a multiple of any offset alignment). Scenes with more materials bind the page of the material drawn.
#define MATERIALS_PER_PAGE 64
// Texture slots with their own UV transform in MaterialGpu::uv_rows (glTF KHR_texture_transform).
#define UV_SLOT_BASE 0
#define UV_SLOT_NORMAL 1
#define UV_SLOT_METALLIC_ROUGHNESS 2
#define UV_SLOT_OCCLUSION 3
#define UV_SLOT_EMISSIVE 4
#define UV_SLOTS 5

#endif
