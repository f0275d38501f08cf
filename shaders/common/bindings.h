// Binding points, texture units, material flags, view ids and limits: the one list, included by C++
// (src/render/gpu_layouts.hpp) and by GLSL (common/frame.glsl, common/material.glsl, ...). Only #define'd integer
// constants live here, so both preprocessors read it the same way.
#ifndef LUCERNA_BINDINGS_H
#define LUCERNA_BINDINGS_H

// Buffer binding points (uniform and shader-storage bindings are separate namespaces; kept distinct anyway).
#define BINDING_FRAME 0         // uniform Frame (std140)
#define BINDING_POINT_LIGHTS 1  // buffer PointLights (std430)
#define BINDING_MATERIALS 2     // uniform Materials (std140), one page of MATERIALS_PER_PAGE
// The light grid (src/render/light_grid.hpp, common/light_grid.glsl, docs/light-culling.md).
#define BINDING_LIGHT_GRID 3          // uniform LightGrid (std140 LightGridUniforms)
#define BINDING_LIGHT_GRID_CELLS 4    // buffer LightGridCells (std430 LightGridCell[cell count])
#define BINDING_LIGHT_GRID_INDICES 5  // buffer LightGridIndices (std430 uint[index capacity])
#define BINDING_LIGHT_GRID_COUNTERS 6 // buffer LightGridCounters (std430)
#define BINDING_LIGHT_GRID_BINS 9     // buffer LightGridBins (std430 uint[]: coarse screen bins, render/light_bins.hpp)
#define BINDING_LIGHT_GRID_SPHERES 8  // buffer LightGridSpheres (std430 vec4[point lights]: view-space centre, radius)
// buffer LightGridCones (std430 vec4[2 x point lights]: view-space apex and radius, axis and cos(outer half angle);
// cos -2 for a point light), read when LightGridUniforms::counts.z is 1 (the frame has spots)
#define BINDING_LIGHT_GRID_CONES 7
// Directional shadows (src/render/shadow_map.hpp, common/shadows.glsl, docs/shadows.md).
#define BINDING_SHADOWS 16  // uniform Shadows (std140 ShadowUniforms)
// Point and spot light shadows: each shadowed light's faces in the atlas (src/render/shadow_atlas.hpp).
#define BINDING_LOCAL_SHADOWS 17  // uniform LocalShadows (std140 LocalShadowUniforms)
// Skins and morph targets (deform.comp, src/render/mesh_deformer.hpp): std430 arrays of 32-bit words.
#define BINDING_DEFORM_REST 11        // float[12 per vertex]: the rest vertices (the Vertex layout)
#define BINDING_DEFORM_OUT 12         // float[12 per vertex]: the object's own vertex buffer, written
#define BINDING_DEFORM_INFLUENCES 13  // uint[2 x influences per vertex]: joint, weight (float bits)
#define BINDING_DEFORM_DELTAS 14      // float[targets][attributes][vertices][3]: position, normal, tangent deltas
// Deferred MSAA: the pixels whose samples differ, appended by msaa_edges.frag: a DrawArraysIndirectCommand (its count
// the number of pixels) then one uint per pixel (x | y << 16), drawn as points by msaa_edge_points.vert.
#define BINDING_MSAA_EDGES 18
#define BINDING_PICTURE_DIFF 19  // the viewer's split view: max and sum of |A - B| (picture_diff.comp)
#define BINDING_DEFORM_POSE 15        // float[]: per joint its matrix (16, column-major) and normal matrix (9), then the morph weights
#define DEFORM_JOINT_FLOATS 25
#define DEFORM_GROUP_SIZE 64
#define DEFORM_NORMAL_DELTAS 1u       // u_delta_attributes bits
#define DEFORM_TANGENT_DELTAS 2u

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
// glTF KHR_materials_clearcoat maps: forward-only materials, so the G-buffer's units are free when they are drawn.
#define UNIT_CLEARCOAT UNIT_GBUFFER_ALBEDO             // linear: R
#define UNIT_CLEARCOAT_ROUGHNESS UNIT_GBUFFER_SPECULAR  // linear: G
#define UNIT_CLEARCOAT_NORMAL UNIT_GBUFFER_NORMAL       // linear, tangent space
// glTF metallic-roughness maps (kept apart from the numbers above so other passes can take 9..11).
#define UNIT_METALLIC_ROUGHNESS 12  // linear: B metal, G roughness
#define UNIT_OCCLUSION 13           // linear: R
#define UNIT_EMISSIVE 14            // sRGB
#define UNIT_HDR_COLOR 15           // the linear HDR target, read by the tone-map pass
// The cascaded shadow map (sampler2DArrayShadow, one layer per cascade), sampled by the shading steps; it shares the
// HDR colour's unit, which only the tone-map step samples (and no step samples both: the shading steps draw into it).
#define UNIT_SHADOW_MAP UNIT_HDR_COLOR
// The finished sRGB picture, read by the anti-aliasing step (fxaa.frag), which shades nothing and reads no HDR colour.
#define UNIT_PICTURE UNIT_HDR_COLOR
#define UNIT_FXAA_LUMA UNIT_EMISSIVE  // the picture's luma (R8), made by the anti-aliasing step, which draws no materials
// The environment (image-based lighting and the background).
#define UNIT_ENV_PREFILTERED 9  // samplerCube RGBA16F: radiance pre-filtered for GGX, one roughness per mip
#define UNIT_ENV_DFG 10         // sampler2D RG32F: the split-sum DFG terms by (N.V, roughness)
#define UNIT_ENV_EQUIRECT 11    // sampler2D RGBA32F: the source map, sharp (the background without blur)
// samplerCube RGBA16F: irradiance / pi (env_irradiance.comp). A unit past 15 is a binding point (any below GL's 80
// combined units); what GL's minimum of 16 limits is the samplers one stage uses, and forward.frag uses 15.
#define UNIT_ENV_IRRADIANCE 16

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
#define MAT_UNLIT 4096u                 // the base colour as it is, no lighting (always drawn forward)
// Metallic-roughness materials use Blinn-Phong's specular and alpha bits and units for KHR_materials_specular's maps.
#define MAT_KHR_SPECULAR_COLOR_MAP MAT_SPECULAR_MAP  // specularColorTexture on UNIT_SPECULAR (sRGB)
#define MAT_KHR_SPECULAR_MAP MAT_ALPHA_MAP           // specularTexture (A) on UNIT_ALPHA
// KHR_materials_clearcoat (MaterialGpu::flags.z: packHalf2x16(clearcoatFactor, clearcoatRoughnessFactor), flags.w:
// the clearcoat normal texture's scale as float bits). Its maps are on the G-buffer's units (below): clearcoat
// materials are drawn forward only, and no step that draws materials samples the G-buffer (tests/gl/frame_plan_test).
#define MAT_CLEARCOAT 8192u                 // the layer is on (clearcoatFactor > 0); programs built with CLEARCOAT
#define MAT_CLEARCOAT_MAP 16384u            // clearcoatTexture (R) on UNIT_CLEARCOAT
#define MAT_CLEARCOAT_ROUGHNESS_MAP 32768u  // clearcoatRoughnessTexture (G) on UNIT_CLEARCOAT_ROUGHNESS
#define MAT_CLEARCOAT_NORMAL_MAP 65536u     // clearcoatNormalTexture on UNIT_CLEARCOAT_NORMAL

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
#define VIEW_LIGHT_COUNT 6u  // lights that actually reach the pixel
// Views of the light grid (tiled and clustered modes only; other modes show black).
#define VIEW_GRID_LIGHTS 7u   // lights listed in the pixel's tile/cluster, as a heat map with a legend
#define VIEW_GRID_SLICES 8u   // the pixel's cluster depth slice, alternating colours
#define VIEW_BASE_COLOR 9u  // glTF base colour (Blinn-Phong: albedo)
#define VIEW_ROUGHNESS 10u  // perceptual roughness, grey (Blinn-Phong: 0)
#define VIEW_METALLIC 11u   // grey (Blinn-Phong: 0)
#define VIEW_OCCLUSION 12u  // grey (Blinn-Phong: 1)
#define VIEW_IRRADIANCE 13u  // the environment's SH irradiance / pi at the pixel's normal (linear; black without one)
#define VIEW_REFLECTION 14u  // the pre-filtered environment in the reflected direction at the surface's roughness
#define VIEW_MSAA_EDGES 16u  // the final picture in grey, magenta where deferred MSAA shaded per sample
#define VIEW_CASCADES 15u    // the shadow cascade each pixel reads, one colour per cascade, darker where shadowed

// Environment flags (Frame::u_counts.w).
#define ENV_ON 1u                   // image-based lighting replaces the flat ambient term
#define ENV_ENERGY_COMPENSATION 2u  // multiple-scattering compensation of the GGX specular (Fdez-Aguera 2019)

// Limits.
#define LIGHT_GRID_TILE_SIZE 16  // pixels; a culling work group of 16x16 covers one tile
#define LIGHT_GRID_BIN_TILES 8   // coarse culling bins: 8x8 tiles (render/light_bins.hpp)
#define LIGHT_GRID_SLICES 24     // exponential depth slices of a cluster grid (Doom 2016 uses 24)
// A cell whose list did not fit the index buffer gets this offset: its pixels loop over every light (correct,
// slower), and the pass counts it. No light is ever dropped.
#define LIGHT_GRID_ALL_LIGHTS 0xFFFFFFFFu
#define MAX_DIRECTIONAL_LIGHTS 4
#define MAX_SHADOW_CASCADES 4
// Point and spot lights with shadows in one frame (--shadow-lights), and their faces: 6 for a point light (a cube),
// 1 for a spot. Sized so that LocalShadowUniforms fits the 16 KiB uniform block GL promises.
#define MAX_SHADOW_LIGHTS 32
#define MAX_SHADOW_FACES 192
// How a point light falls off with distance d (PointLight.color.w with its shadow slot, common/light_shape.h; scene
// Light::Falloff; docs/scene-format.md):
// WINDOW, the lecture's radius lights: (1 - (d/r)^2)^2, no 1/d^2 (OBJ and built-in scenes, the bench);
// INVERSE_SQUARE, physical lights (glTF KHR_lights_punctual, intensity in candela): max(min(1 - (d/r)^4, 1), 0) / d^2,
// the extension's recommended range window, as the Khronos Sample Viewer draws it.
#define LIGHT_FALLOFF_WINDOW 0
#define LIGHT_FALLOFF_INVERSE_SQUARE 1
// Materials per page of the material uniform buffer (256 bytes each: 16 KiB, the smallest uniform block size GL
// promises, and a multiple of any offset alignment). Scenes with more materials bind the page of the material drawn.
#define MATERIALS_PER_PAGE 64
// Texture slots with their own UV transform in MaterialGpu::uv_rows (glTF KHR_texture_transform).
// MaterialGpu::flags.y: bit UV_SLOT_x set = that map reads TEXCOORD_1 (glTF texCoord 1), else TEXCOORD_0.
#define UV_SLOT_BASE 0
#define UV_SLOT_NORMAL 1
#define UV_SLOT_METALLIC_ROUGHNESS 2
#define UV_SLOT_OCCLUSION 3
#define UV_SLOT_EMISSIVE 4
#define UV_SLOTS 5
#define UV_SLOT_SPECULAR_COLOR 5  // flags.y bits only: these maps have no UV transform
#define UV_SLOT_SPECULAR 6
#define UV_SLOT_CLEARCOAT 7
#define UV_SLOT_CLEARCOAT_ROUGHNESS 8
#define UV_SLOT_CLEARCOAT_NORMAL 9

#endif
