// Binding points shared by the engine and the shaders: the only place their numbers are
// written. C++ includes this file through src/gpu/bindings.h; GLSL through #include.
// Plain #define lines only: the one preprocessor syntax both languages read.
#ifndef PENUMBRA_BINDINGS_H
#define PENUMBRA_BINDINGS_H

// Texture units of the frame passes (shade, accumulation, debug views).
#define BIND_TEX_GBUFFER_POSITION 0  // RGBA32F: xyz (metres, scene-local), w = coverage
#define BIND_TEX_GBUFFER_NORMAL 1    // RGBA16F: octahedral shading and geometric normals
#define BIND_TEX_GBUFFER_ALBEDO 2    // SRGB8_ALPHA8
#define BIND_TEX_VIEW_MAPS 3         // DEPTH32F arrays: hard shadow maps, a batch of sample views
#define BIND_TEX_SHADOW_INPUT 4      // RG32F: a shadow factor computed elsewhere (CPU, accumulation, LAM)
#define BIND_TEX_LAM 5               // RG32UI array: the LAM's packed entries
#define BIND_TEX_LAM_FALLBACK 6      // DEPTH32F array: the LAM's resident sample views
#define BIND_TEX_DEBUG_SHADOW_A 2    // debug views: the interactive shadow factor
#define BIND_TEX_DEBUG_SHADOW_B 3    // debug views: the still's
// Single-input passes (present, LAM peel, vote and finalize, the G-buffer's base colour).
#define BIND_TEX_PASS_INPUT 0

// Image units.
#define BIND_IMAGE_OUTPUT 0  // the compute passes' target (accumulation, LAM votes, finalize, display)

// Shader storage buffers (std430; layouts in src/render/gpu_layouts.h and shaders/common.glsl).
#define BIND_SSBO_VIEWS 0       // LightViewGpu[]: the sample views being voted
#define BIND_SSBO_LIGHTS 1      // LightGpu[]: the layout probe's (the shade pass reads BIND_UBO_LIGHTS)
#define BIND_SSBO_HARD_VIEWS 3  // LightViewGpu[]: the hard shadow maps' views, past MAX_HARD_VIEWS (HARD_VIEWS_SSBO)
#define BIND_SSBO_FACE_VIEWS 5  // LightViewGpu[]: the centre views of a light's faces (accumulation)
#define BIND_SSBO_LAM_FALLBACK 6  // the LAM display's fallback list (lam_shadow.comp): dispatch args, counts, pixels

// Uniform buffers (std140).
#define BIND_UBO_SAMPLE_VIEWS 1  // vec4[1024]: the sample views' shears (sample_views.glsl)
// The shade pass's lights and rect outlines: uniform blocks, because llvmpipe reads a uniform
// block at a uniform index once per 8 pixels and a storage buffer per pixel (a gather): with
// storage buffers a rect scene's shadowless frame took 1.2x as long.
#define BIND_UBO_LIGHTS 2        // LightGpu[MAX_LIGHTS]
#define BIND_UBO_OUTLINES 3      // vec4[4 * MAX_LIGHTS]: each rect light's four corners
// Most lights a scene may have (scene::kMaxLights): the blocks above then take 15 KB and 12 KB,
// within the 16 KB every OpenGL 4.5 implementation gives a uniform block.
#define MAX_LIGHTS 192
// The LAM's resident sample views, face by face (LightViewGpu[MAX_LAM_RESIDENT], 12.5 KB): a
// uniform block for the same reason (lam_lookup.glsl).
#define BIND_UBO_LAM_RESIDENT 4
// The hard shadow maps' views (a light's faces in a row; LightViewGpu[MAX_HARD_VIEWS], 15 KB),
// the same way; a scene with more such views than that reads them from BIND_SSBO_HARD_VIEWS
// (the shade pass's define HARD_VIEWS_SSBO).
#define BIND_UBO_HARD_VIEWS 5
#define MAX_HARD_VIEWS 96

// Most faces a light's views are split into (shadow/light_view.h: a hemicube's five).
#define MAX_LIGHT_FACES 5

// The LAM display pass's work groups (lam_shadow.comp): llvmpipe runs a work group as one
// task, so 8 x 8 groups at 720p spent a fifth of the pass starting 14,400 tasks on 2 threads.
#define LAM_DISPLAY_GROUP_X 32
#define LAM_DISPLAY_GROUP_Y 8
// The fallback pass's (lam_fallback.comp), over the listed pixels; the list counts its groups.
#define LAM_FALLBACK_GROUP 64

// Resident sample views a LAM keeps per face for its fallback (render/lam.cpp), and in all.
#define LAM_RESIDENT_PER_FACE 16
#define MAX_LAM_RESIDENT (LAM_RESIDENT_PER_FACE * MAX_LIGHT_FACES)

#endif
