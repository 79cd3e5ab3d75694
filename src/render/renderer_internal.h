/* nutate — the renderer's state, shared by the files of the renderer (renderer.c: context,
 * meshes, drawing, readback; shaders.c: the GLSL programs; bg_cache.c: the background cache).
 * Internal to src/render. Thread rule: a renderer is used by one thread at a time. */
#ifndef NT_RENDERER_INTERNAL_H
#define NT_RENDERER_INTERNAL_H

#include <stdbool.h>
#include <stdint.h>

#include <cglm/cglm.h>

#include "backend.h"
#include "gl_api.h"
#include "nutate/mesh.h"
#include "nutate/render.h"

typedef struct program {
    GLuint id;
    GLint u_model, u_normal_matrix, u_view_proj, u_color, u_pattern, u_eye, u_key_dir, u_fill_dir, u_emissive,
        u_viewport, u_top, u_bottom;
} program;

#define BG_MAX_RECTS 8

typedef struct gpu_mesh {
    GLuint vao, vbo;
    GLsizei count;
} gpu_mesh;

struct nt_renderer {
    nt_gl_backend backend_id;
    const nt_gl_backend_ops *backend;
    void *backend_ctx;
    nt_gl gl;
    int width, height, samples;
    char info[320];
    char gl_renderer[128], gl_version[128], gl_device[160];
    program mesh_prog, line_prog, bg_prog;
    gpu_mesh meshes[NT_MESH_ALL_COUNT];
    GLuint empty_vao;
    GLuint line_vao, line_vbo;
    size_t line_capacity; /* floats */
    float *line_data;     /* staging for the line VBO */
    GLuint fbo_ms, rb_color_ms, rb_depth_ms;
    GLuint fbo_resolve, rb_color_resolve;
    /* The background cache (see "Background cache" below): a multisampled colour buffer holding
     * the background of the panes in bg_rects, black elsewhere. */
    GLuint fbo_bg, rb_color_bg;
    int bg_rects[BG_MAX_RECTS][4];       /* x, y, w, h px */
    nt_color bg_colors[BG_MAX_RECTS][2]; /* top, bottom of each cached pane's gradient */
    nt_color bg_top, bg_bottom;          /* the gradient of the pane being drawn */
    bool bg_drawn[BG_MAX_RECTS];         /* this frame drew that pane already */
    int bg_count;
    bool frame_from_cache; /* begin copied the cache into the frame */
    long frames_begun;     /* nt_renderer_begin calls: the cache starts with the second */
    /* The depth left dirty (see "Depth clear" below): window px x0, y0, x1, y1 (half-open) that
     * meshes may have written since the last clear; outside it, every sample holds the clear
     * depth. depth_known is false until the first whole clear. */
    bool depth_known;
    int depth_dirty[4];
    /* The resolve (see "Partial resolve" in renderer.c): window px x0, y0, x1, y1 (half-open) of
     * what this frame drew over the background, and what the last frame drew; resolve_chain:
     * the resolve buffer holds the last frame, which started from the background cache and drew
     * every cached pane (so outside its drawing it holds the cache's background, resolved). */
    int color_dirty[4], color_dirty_last[4];
    bool resolve_chain;
    bool chain_begun;                     /* this frame began after one that ended with resolve_chain */
    float mesh_box[NT_MESH_ALL_COUNT][6]; /* each unit mesh's bounds: min x, y, z, max x, y, z */
    mat4 draw_vp;                         /* the pane being drawn: view-projection, viewport */
    int draw_viewport[4];
    uint8_t *readback; /* width * height * 4, BGRA top-down */
    float line_width;  /* px */
};

/* Links the program of shaders vs and fs (stems of shaders/NAME.glsl: read from dir when given,
 * else the embedded copies) into *p with its uniforms' locations (shaders.c). A shader that does
 * not compile or link is NT_ERR_INPUT from dir, NT_ERR_GL when embedded. */
nt_result nt_render_link_program(nt_renderer *r, const char *dir, const char *vs, const char *fs, program *p,
                                 nt_error *err);

/* The background cache (bg_cache.c). nt_bg_cache_begin starts a frame from the cache when it
 * holds panes (sets frame_from_cache; the multisampled frame buffer bound for drawing after
 * it); nt_bg_cache_pane puts pane x, y, w, h's background (r->bg_top, r->bg_bottom) into the
 * frame, from the cache or drawn, and teaches the cache new panes; nt_bg_cache_leave clears what
 * the cache put into panes this frame did not draw. */
void nt_bg_cache_begin(nt_renderer *r);
nt_result nt_bg_cache_pane(nt_renderer *r, int x, int y, int w, int h, nt_error *err);
void nt_bg_cache_leave(nt_renderer *r);

#endif
