/* nutate — the off-screen OpenGL renderer: draws scenes (scene.h) into panes of one frame and
 * reads the frame back.
 *
 * It owns a GL 3.3 core context from a backend chosen at run time (nt_gl_backend: EGL
 * surfaceless or OSMesa, both loaded with dlopen; src/render/backend.h, docs/rendering.md),
 * the unit meshes in vertex buffers, the shader programs
 * (GLSL 3.30 from shaders/, embedded at build time, or read from def.shader_dir), a 4x
 * multisampled framebuffer resolved into a single-sampled one, and the readback buffer: all
 * made once, reused by every frame.
 *
 * Frames are drawn with the image's row 0 at the top (the projection flips y), so the readback
 * needs no flip. Owner: the render module.
 * Threads: any thread, one at a time per nt_renderer (each owns its GL context; the backend
 * loads once); different ones in parallel. */
#ifndef NUTATE_RENDER_H
#define NUTATE_RENDER_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "nutate/export.h"
#include "nutate/image.h"
#include "nutate/result.h"
#include "nutate/scene.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Which library gives the GL context. NT_GL_AUTO tries EGL, then OSMesa (docs/rendering.md
 * gives the reason for the order). */
typedef enum nt_gl_backend {
    NT_GL_AUTO = 0,
    NT_GL_OSMESA,
    NT_GL_EGL,
} nt_gl_backend;

/* "auto", "osmesa", "egl"; false for anything else. */
NT_API bool nt_gl_backend_parse(const char *name, nt_gl_backend *out);
NT_API const char *nt_gl_backend_name(nt_gl_backend b);
/* The backend the environment variable NUTATE_GL asks for (auto, osmesa or egl): *out =
 * NT_GL_AUTO when it is unset or empty, NT_ERR_INPUT naming NUTATE_GL for any other value.
 * The library reads NUTATE_GL only here: a renderer uses the backend of its definition. */
NT_API nt_result nt_gl_backend_from_env(nt_gl_backend *out, nt_error *err);

typedef struct nt_renderer_def {
    int width, height;      /* px, whole frame; 0: NT_FRAME_DEFAULT_WIDTH x _HEIGHT (nt_frame_size_resolve) */
    int msaa_samples;       /* 0 = 4; 1 = no multisampling; clamped to GL_MAX_SAMPLES */
    const char *shader_dir; /* NULL: embedded shaders; else reads DIR/<stem>.glsl */
    nt_gl_backend backend;  /* NT_GL_AUTO (the default): EGL, else OSMesa */
} nt_renderer_def;

NT_API nt_renderer_def nt_renderer_def_default(void);

typedef struct nt_renderer nt_renderer;

/* NT_ERR_GL when the backend asked for gives no GL 3.3 core context; for NT_GL_AUTO, when
 * neither does, with both reasons in the message. */
NT_API nt_result nt_renderer_create(const nt_renderer_def *def, nt_renderer **out, nt_error *err);
NT_API void nt_renderer_destroy(nt_renderer *r);
/* "OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits), 4x MSAA" */
NT_API const char *nt_renderer_info(const nt_renderer *r);
/* The backend in use (never NT_GL_AUTO), and GL_RENDERER and GL_VERSION as the context
 * reported them (valid for the renderer's life). */
NT_API nt_gl_backend nt_renderer_backend(const nt_renderer *r);
NT_API const char *nt_renderer_gl_renderer(const nt_renderer *r);
NT_API const char *nt_renderer_gl_version(const nt_renderer *r);
/* Which device draws: "hardware: EGL device 0 of 2 (/dev/dri/renderD128)", "EGL surfaceless
 * platform (no hardware EGL device among 1)", "software: OSMesa (...)"; NUTATE_GL_DEVICE chooses
 * among EGL's devices (docs/rendering.md). "" for NULL. */
NT_API const char *nt_renderer_gl_device(const nt_renderer *r);
NT_API int nt_renderer_samples(const nt_renderer *r);

/* Starts a frame (makes the context current on this thread) and clears colour and depth of the
 * whole frame: panes drawn in one frame must not overlap (none clears depth again). */
NT_API nt_result nt_renderer_begin(nt_renderer *r, nt_error *err);
/* Draws one scene into the pane x..x+w-1 (px from the left), y..y+h-1 (px from the top):
 * background, ground, traces, meshes, arrows, cones. */
NT_API nt_result nt_renderer_draw(nt_renderer *r, const nt_scene *scene, int x, int y, int w, int h, nt_error *err);
/* Resolves the multisampled frame and reads it back into the renderer's own buffer, as rows
 * top to bottom of B, G, R, A bytes (A = 255): exactly cairo's CAIRO_FORMAT_ARGB32 on a
 * little-endian machine, so the overlay can draw on it in place. Valid until the next call. */
NT_API nt_result nt_renderer_end_bgra(nt_renderer *r, uint8_t **pixels, size_t *stride, nt_error *err);

#ifdef __cplusplus
}
#endif
#endif
