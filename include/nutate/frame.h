/* nutate — one whole frame: for each pane (one scenario each, side by side on one time axis)
 * build the scene at time t, draw it with the renderer, then the overlay (title, labels,
 * legend, time). This is what `render`, `still` and the benchmark call.
 * Owner: the render module. */
#ifndef NUTATE_FRAME_H
#define NUTATE_FRAME_H

#include <stdbool.h>

#include "nutate/image.h"
#include "nutate/result.h"
#include "nutate/scenario.h"
#include "nutate/sim.h"

typedef struct nt_pane {
    const nt_scenario *scenario;
    const nt_model *model;
    const nt_trajectory *trajectory;  /* sampled from t = 0; frames at t use samples up to t */
} nt_pane;

typedef struct nt_frame_def {
    int width, height;         /* px; 0 = 1280 x 720 */
    int msaa_samples;          /* 0 = 4 */
    bool no_overlay;           /* true: 3-D scene only (no text) */
    const char *shader_dir;    /* NULL: the shaders embedded at build time */
} nt_frame_def;

typedef struct nt_frame_renderer nt_frame_renderer;

nt_result nt_frame_renderer_create(const nt_frame_def *def, nt_frame_renderer **out, nt_error *err);
void nt_frame_renderer_destroy(nt_frame_renderer *r);
/* Renders all panes at time t (s) into dest (created by the call when dest->pixels is NULL,
 * else it must be width x height). */
nt_result nt_frame_render(nt_frame_renderer *r, const nt_pane *panes, int pane_count, double t,
                          nt_image *dest, nt_error *err);

#endif
