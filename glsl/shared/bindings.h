// Every binding point shared by C++ and GLSL. C++ never writes a literal binding number.
#pragma once

// Uniform blocks
#define LUCENT_UBO_FRAME 0
#define LUCENT_UBO_VOXEL 1
#define LUCENT_UBO_LIGHT_GRID 2

// Shader storage blocks
#define LUCENT_SSBO_DRAWS 0
#define LUCENT_SSBO_MATERIALS 1
#define LUCENT_SSBO_LIGHTS 2
#define LUCENT_SSBO_SHADOW_VIEWS 3
#define LUCENT_SSBO_VOXEL_STATS 4
#define LUCENT_SSBO_LIGHT_CULL_STATS 5
#define LUCENT_SSBO_TILE_LISTS 6  // tests only: every tile's light list ([count, index...] per tile)
#define LUCENT_SSBO_LAYOUT_TEST 7
#define LUCENT_SSBO_GRID_CELLS 8          // LightGridCell per tile/cluster
#define LUCENT_SSBO_GRID_HEADERS 9        // uvec4 per cell: list offset, light count, fill cursor, occupancy mark
#define LUCENT_SSBO_GRID_LIST 10          // the lists: light indices
#define LUCENT_SSBO_GRID_BLOCKS 11        // the prefix sum's per-block totals (1024 cells a block)
#define LUCENT_SSBO_GRID_LARGE_LIGHTS 12  // binned assignment: the indirect dispatch, count and indices of large lights
#define LUCENT_SSBO_SCENE_VERTICES 13     // compute voxelizer: the scene's vertex buffer (Vertex, 12 floats)
#define LUCENT_SSBO_SCENE_INDICES 14      // compute voxelizer: the scene's index buffer
#define LUCENT_SSBO_VOXEL_LARGE_TRIANGLES 15  // compute voxelizer: dispatch, count and indices of large triangles
#define LUCENT_SSBO_MATERIAL_BINS 16     // visibility G-buffer: per material, its pixels' count, offset and dispatch
#define LUCENT_SSBO_MATERIAL_TILES 17    // visibility G-buffer: per material, the 8x8 tiles that show it
#define LUCENT_SSBO_RASTER_COUNTERS 18   // compute rasterizer: RasterCounters per batch and pass
#define LUCENT_SSBO_RASTER_TRIANGLES 19  // compute rasterizer: RasterTriangle of each listed (large) triangle
#define LUCENT_SSBO_RASTER_TILES 20      // compute rasterizer: (listed triangle, tile) pairs
#define LUCENT_SSBO_RASTER_PIXELS 21     // compute rasterizer: each pixel's nearest depth and id, won by atomics
#define LUCENT_SSBO_RASTER_CLIPPED 22    // compute rasterizer: triangles to clip (draw, first index, base vertex, id)
// voxel bounce: convergence statistics (float bits, LUCENT_BOUNCE_STAT_SLOTS pairs)
#define LUCENT_SSBO_BOUNCE_STATS 23
// the scene's vertex colours (Scene::colors: RGBA8 per vertex, or one white where it has none), for compute passes
#define LUCENT_SSBO_SCENE_COLORS 24
// voxel.storage = bricks: per pool place, the volume brick it holds (packed like a page, or LUCENT_BRICK_UNUSED)
#define LUCENT_SSBO_VOXEL_BRICK_LIST 25
#define LUCENT_SSBO_DIRECTIONAL_BRICK_LIST 26  // the same for the directional volumes' level 0
// the scene's TEXCOORD_1 (Scene::texcoords1: vec2 per vertex, or one (0, 0) where no material reads it)
#define LUCENT_SSBO_SCENE_TEXCOORDS1 27

// Texture units: material slots (G-buffer and shadow passes)
#define LUCENT_TEX_BASE_COLOR 0
#define LUCENT_TEX_METALLIC_ROUGHNESS 1
#define LUCENT_TEX_NORMAL 2
#define LUCENT_TEX_OCCLUSION 3
#define LUCENT_TEX_EMISSIVE 4
// Texture units: G-buffer and shadows (lighting pass)
#define LUCENT_TEX_GBUFFER_ALBEDO 5
#define LUCENT_TEX_GBUFFER_NORMAL 6
#define LUCENT_TEX_GBUFFER_EMISSIVE 7
#define LUCENT_TEX_GBUFFER_DEPTH 8
#define LUCENT_TEX_SHADOW_MAPS 9
#define LUCENT_TEX_HDR 10
#define LUCENT_TEX_INDIRECT_DIFFUSE 11   // cone-traced irradiance / pi (rgb) and ambient occlusion (a)
#define LUCENT_TEX_INDIRECT_SPECULAR 12  // cone-traced specular radiance
#define LUCENT_TEX_VOXEL_RADIANCE 13     // base radiance volume (isotropic, full resolution)
#define LUCENT_TEX_VOXEL_DIRECTIONAL 14  // 6 units: +X -X +Y -Y +Z -Z directional mip volumes (14..19)
#define LUCENT_TEX_VOXEL_SOURCE 20       // input of filtering/mip passes
#define LUCENT_TEX_SCENE_DEPTH 21        // light grid: the depth pre-pass's depth (multisampled with MSAA)
#define LUCENT_TEX_CONE_DIFFUSE 22       // cone.downsample > 1: the downsampled traces the upsampling reads
#define LUCENT_TEX_CONE_SPECULAR 23
#define LUCENT_TEX_VISIBILITY 24             // visibility G-buffer: draw index + 1 and triangle (R32UI or RG32UI)
#define LUCENT_TEX_VOXEL_WALLS 25            // cone tracing: the wall flags volume (RG32UI, glsl/lib/voxel_walls.glsl)
#define LUCENT_TEX_VOXEL_EMISSION_SOURCE 26  // emission-only mips: the emission and albedo volumes (r32ui)
#define LUCENT_TEX_VOXEL_ALBEDO_SOURCE 27
#define LUCENT_TEX_VOXEL_BRICKS 28  // voxel.storage = bricks: the page table (r32ui, shared/voxel.h says what it holds)
// voxel.storage = bricks: the directional volumes' level 0 as six brick pools (29..34) and their page table; the
// units of LUCENT_TEX_VOXEL_DIRECTIONAL then hold levels 1.. (glsl/lib/voxel_directional.glsl)
#define LUCENT_TEX_VOXEL_DIRECTIONAL_POOL 29
#define LUCENT_TEX_VOXEL_DIRECTIONAL_BRICKS 35
#define LUCENT_TEX_ENVIRONMENT 36  // Scene::environment (equirectangular, mipmapped; shared/environment.h)
#define LUCENT_TEX_BRDF_ALBEDO 37
#define LUCENT_TEX_VOXEL_NORMAL_SOURCE 38  // the BRDF's directional albedo terms (shared/brdf.h, render/brdf_albedo.h)

// Image units
#define LUCENT_IMG_HDR 0
#define LUCENT_IMG_LDR 1
// Voxel passes (a GL 4.5 implementation guarantees 8 image units per stage)
#define LUCENT_IMG_VOXEL_ALBEDO 0
#define LUCENT_IMG_VOXEL_NORMAL 1
#define LUCENT_IMG_VOXEL_EMISSION 2
#define LUCENT_IMG_VOXEL_RADIANCE 3
#define LUCENT_IMG_VOXEL_VISIBILITY 4
#define LUCENT_IMG_VOXEL_MIP_OUT 0   // 6 units: directional outputs 0..5
#define LUCENT_IMG_VOXEL_FILTERED 0  // voxel filter: the filtered radiance it writes
#define LUCENT_IMG_VOXEL_DEBUG_OUT 5
#define LUCENT_IMG_VOXEL_WALLS_OUT 5  // walls pass: the walls or wall flags level it writes
#define LUCENT_IMG_VOXEL_BOUNCE 5     // inject, voxel bounce: each voxel's bounce light (R11F_G11F_B10F)
#define LUCENT_IMG_INDIRECT_DIFFUSE 0
#define LUCENT_IMG_INDIRECT_SPECULAR 1
#define LUCENT_IMG_GBUFFER_ALBEDO 3  // visibility G-buffer resolve: the G-buffer (albedo through an RGBA8 view)
#define LUCENT_IMG_GBUFFER_NORMAL 4
#define LUCENT_IMG_GBUFFER_EMISSIVE 5
#define LUCENT_IMG_RASTER_DEPTH 0       // compute rasterizer's resolve: the R32F depth
#define LUCENT_IMG_RASTER_VISIBILITY 1  // compute rasterizer's resolve: the packed R32UI visibility texture

// Explicit uniform locations (set with glProgramUniform, never looked up by name)
#define LUCENT_LOC_DRAW_INDEX 0
#define LUCENT_LOC_SHADOW_LAYER 1
#define LUCENT_LOC_VOXEL_REGION_MIN 2  // voxelization writes only voxels in [min, max)
#define LUCENT_LOC_VOXEL_REGION_MAX 3
#define LUCENT_LOC_EXPORT_TILE_LISTS 4   // lighting pass: entries per tile written to LUCENT_SSBO_TILE_LISTS (0: off)
#define LUCENT_LOC_TILE_OPTIONS 5        // lighting pass: bit 0 box test, 1 depth range by reduction, 2 2.5D depth mask
#define LUCENT_LOC_VOXEL_TRIANGLES 6     // compute voxelizer: the draw's first index, triangle count, base vertex
#define LUCENT_LOC_CONE_DOWNSAMPLE 7     // cone tracing and its upsampling: block side in pixels (cone.downsample)
#define LUCENT_LOC_VOXEL_LARGE_REGION 8  // compute voxelizer: the draw's large-triangle header and list start
#define LUCENT_LOC_MATERIAL_INDEX 9      // visibility G-buffer resolve: the material this dispatch resolves
#define LUCENT_LOC_MATERIAL_COUNT 10     // visibility G-buffer: materials in the scene (bins)
#define LUCENT_LOC_VISIBILITY_BITS 11    // visibility G-buffer: bits of the triangle in a packed texel (0: RG32UI)
#define LUCENT_LOC_TRIANGLE_OFFSET 12    // visibility buffer: the drawn chunk's first triangle within its draw
#define LUCENT_LOC_RASTER_TRIANGLES 13   // compute rasterizer: the draw's first index, triangles, base vertex, cull
#define LUCENT_LOC_RASTER_PASS 14        // compute rasterizer: pass, counter slot, list capacities
#define LUCENT_LOC_RASTER_CLIP_CAPACITY 15  // compute rasterizer: entries the clip list holds
// forward shading with GI: 1 reads the indirect light the cone passes traced for this pixel (opaque draws), 0 traces
// per fragment (blended)
#define LUCENT_LOC_FORWARD_TRACED 16
#define LUCENT_LOC_SOURCE_LEVEL 17       // voxel mipmaps and walls: the level a dispatch reads (or writes flags of)
#define LUCENT_LOC_FILTER_GAUSSIAN 18    // voxel filter: 1 binomial weights, 0 box
#define LUCENT_LOC_SCATTER_LAYER 19      // scatter injection: the shadow-map layer a dispatch reads
#define LUCENT_LOC_SCATTER_LIGHT_BIT 20  // scatter injection: that layer's light's bit in the visibility volume
// voxel bounce: x mask of the voxel classes (stagger - 1), y the class this dispatch gathers, z 1: no bounce light
// stored yet, w 1: collect stats
#define LUCENT_LOC_BOUNCE_SUBSET 21

// The voxel-average test shader (glsl/tests/voxel_average.comp): writers, group size, the pair merge
#define LUCENT_LOC_TEST_COUNT 22
#define LUCENT_LOC_TEST_GROUP 23
#define LUCENT_LOC_TEST_PAIR 24

// Fragment outputs (the colour attachment each writes)
#define LUCENT_OUT_COLOR 0  // visibility ids, forward radiance
#define LUCENT_OUT_GBUFFER_ALBEDO 0
#define LUCENT_OUT_GBUFFER_NORMAL 1
#define LUCENT_OUT_GBUFFER_EMISSIVE 2
#define LUCENT_OUT_FRAGMENT_DEPTH 3  // cone g-buffer: the fragment's own depth

// Vertex attribute locations
#define LUCENT_ATTR_POSITION 0
#define LUCENT_ATTR_NORMAL 1
#define LUCENT_ATTR_TANGENT 2
#define LUCENT_ATTR_TEXCOORD 3
#define LUCENT_ATTR_COLOR 4      // COLOR_0, normalized RGBA8 (one white for every vertex where the scene has none)
#define LUCENT_ATTR_TEXCOORD1 5  // TEXCOORD_1 ((0, 0) for every vertex where no material reads it)

// Compute work-group sizes
#define LUCENT_LIGHTING_GROUP 8
#define LUCENT_TONEMAP_GROUP 8
#define LUCENT_GRID_GROUP 64             // light grid passes that run a thread per cell or per light
#define LUCENT_GRID_LARGE_GROUP 256      // binned assignment: the work group that visits one large light's cells
#define LUCENT_VOXELIZE_GROUP 64         // compute voxelizer: triangles a work group shares out
#define LUCENT_VOXELIZE_LARGE_GROUP 256  // compute voxelizer: the work group of one large triangle
#define LUCENT_BIN_GROUP 8               // visibility G-buffer: tiles of 8x8 pixels, a work group each
#define LUCENT_RESOLVE_ROW 32768u        // visibility G-buffer: resolve groups per row of an indirect dispatch
#define LUCENT_RASTER_GROUP 64           // compute rasterizer: triangles a setup work group takes
// compute rasterizer: a triangle whose box holds at most this many pixel centres is rasterized by its own
// invocation, a larger one by tiles
#define LUCENT_RASTER_SMALL 32
#define LUCENT_RASTER_TILE 32     // compute rasterizer: tile side in pixels (a 16x16 work group per tile)
#define LUCENT_RASTER_GUARD 8192  // compute rasterizer: guard band in pixels around the viewport
