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
#define BINDING_TILE_DEPTH 7          // buffer TileDepth (std430 vec2[tile count]: view-distance min/max)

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

// Material flags (MaterialGpu::flags.x).
#define MAT_DIFFUSE_MAP 1u
#define MAT_NORMAL_MAP 2u
#define MAT_SPECULAR_MAP 4u
#define MAT_ALPHA_MAP 8u
#define MAT_FLIP_GREEN 16u
#define MAT_VERTEX_TANGENTS 32u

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

// Limits.
#define LIGHT_GRID_TILE_SIZE 16  // pixels; a culling work group of 16x16 covers one tile
#define LIGHT_GRID_SLICES 24     // exponential depth slices of a cluster grid (Doom 2016 uses 24)
// A cell whose list did not fit the index buffer gets this offset: its pixels loop over every light (correct,
// slower), and the pass counts it. No light is ever dropped.
#define LIGHT_GRID_ALL_LIGHTS 0xFFFFFFFFu
#define MAX_DIRECTIONAL_LIGHTS 4
// Materials per page of the material uniform buffer (80 bytes each: 20 KiB, a multiple of any offset alignment).
// Scenes with more materials bind the page of the material being drawn.
#define MATERIALS_PER_PAGE 256

#endif
