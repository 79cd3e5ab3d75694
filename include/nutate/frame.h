/* nutate — one whole frame: for each pane (one scenario each, side by side on one time axis)
 * build the scene at time t, draw it with the renderer, then the overlay (title, labels,
 * legend, time). This is what `render`, `still` and the benchmark call.
 *
 *   nt_frame_renderer *r;  nt_frame_renderer_create(&(nt_frame_def){ .width = 1280, .height = 720 }, &r, &err);
 *   nt_image img = { 0 };
 *   for each frame k:  nt_frame_render(r, panes, n, k / fps, &img, &err);  -> nt_video_writer_add(w, &img, ...)
 *   nt_image_destroy(&img);  nt_frame_renderer_destroy(r);
 *
 * Panes split the width equally (pane i spans [W i / n, W (i + 1) / n)), full height, one
 * clock. In each pane the camera puts the initial angular momentum h(0) vertical on screen (the
 * way precession diagrams are drawn; inertial z when h(0) = 0) and frames everything the whole
 * run draws, so the framing holds still; it fits that geometry between the overlay's header
 * (title and subtitle, nt_overlay_header_bottom) and its legend or progress bar, so at small
 * sizes the text does not cover the scene (nt_overlay_safe_area, nt_scene_layout_compute_safe). The per-pane layout is computed once per pane and
 * cached while the pane's scenario, model and trajectory pointers and sample count stay the
 * same. Same inputs give the same bytes, in one process and across processes.
 * Owner: the frame module.
 * Threads: any thread, one at a time per nt_frame_renderer (each owns its GL context);
 * different ones in parallel. */
#ifndef NUTATE_FRAME_H
#define NUTATE_FRAME_H

#include <stdbool.h>

#include "nutate/export.h"
#include "nutate/image.h"
#include "nutate/pane.h"
#include "nutate/plot_video.h"
#include "nutate/render.h"
#include "nutate/result.h"
#include "nutate/scenario.h"
#include "nutate/sim.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct nt_frame_def {
    int width, height;        /* px; 0: NT_FRAME_DEFAULT_WIDTH x _HEIGHT, negative: NT_ERR_INPUT */
    int msaa_samples;         /* 0 = 4 */
    bool no_overlay;          /* true: 3-D scene only (no text) */
    const char *shader_dir;   /* NULL: the shaders embedded at build time */
    nt_gl_backend gl_backend; /* NT_GL_AUTO (0): EGL, else OSMesa (render.h) */
} nt_frame_def;

/* 1280 x 720 (NT_FRAME_DEFAULT_WIDTH x _HEIGHT), 4x MSAA, with the overlay, the embedded
 * shaders, NT_GL_AUTO (EGL, else OSMesa; nt_gl_backend_from_env reads NUTATE_GL). */
NT_API nt_frame_def nt_frame_def_default(void);

typedef struct nt_frame_renderer nt_frame_renderer;

/* NT_ERR_GL when no GL 3.3 core context can be made; NT_ERR_INPUT for a shader_dir whose
 * shaders are missing or do not compile, or a missing font. */
NT_API nt_result nt_frame_renderer_create(const nt_frame_def *def, nt_frame_renderer **out, nt_error *err);
NT_API void nt_frame_renderer_destroy(nt_frame_renderer *r);
/* The GL version, renderer, samples and backend in use, for logs and --version style reports. */
NT_API const char *nt_frame_renderer_info(const nt_frame_renderer *r);
/* The backend the frames are drawn with (never NT_GL_AUTO). */
NT_API nt_gl_backend nt_frame_renderer_backend(const nt_frame_renderer *r);
/* Renders all panes (1..8) at time t (s) into dest (created by the call when dest->pixels is
 * NULL, else it must be width x height). t outside the trajectory clamps to its ends. */
NT_API nt_result nt_frame_render(nt_frame_renderer *r, const nt_pane *panes, int pane_count, double t, nt_image *dest,
                                 nt_error *err);
/* Writes where the last frame rendered put things, as JSON (atomic; `still --layout-json`):
 * {"width", "height", "t", "panes": [{"view": [x0, y0, x1, y1], "plots" (when shown),
 * "header", "footer", "labels": [{"text", "box", "leader"}], "arrows": [{"name", "segment":
 * [x0, y0, x1, y1]}]}]}, canvas px, y down; a segment runs from the arrow's origin to its tip.
 * NT_ERR_INPUT for NULLs or before any frame; NT_ERR_IO when the file cannot be written. */
NT_API nt_result nt_frame_layout_write(nt_frame_renderer *r, const char *path, nt_error *err);

#ifdef __cplusplus
}
#endif

#endif
