/* nutate — one whole frame: panes side by side, each a scene drawn by the renderer, then the
 * overlay's text on top, then the BGRA readback converted to the RGBA nt_image. */
#include <stdlib.h>
#include <string.h>

#include "nutate/atomic_file.h"
#include "nutate/frame.h"
#include "nutate/json.h"
#include "nutate/overlay.h"
#include "nutate/plot_video.h"
#include "nutate/render.h"
#include "nutate/scene.h"

#define MAX_PANES 8

typedef struct pane_cache {
    const nt_scenario *scenario;
    const nt_model *model;
    const nt_trajectory *trajectory;
    const nt_sample *samples;
    int count;
    int width, height;
    double time_scale; /* the clock's, simulated s per video s */
    nt_scene_layout layout;
    bool valid;
} pane_cache;

struct nt_frame_renderer {
    nt_frame_def def;
    nt_renderer *gl;
    nt_overlay *overlay;
    pane_cache cache[MAX_PANES];
    nt_scene scenes[MAX_PANES];
    nt_plot_video *plots[MAX_PANES]; /* panels and captions, made with the pane's layout */
    /* The last frame rendered, for nt_frame_layout_write. */
    int last_count;
    double last_t, last_duration;
    nt_plot_rect last_views[MAX_PANES], last_plots[MAX_PANES];
    const nt_scenario *last_scenarios[MAX_PANES];
};

nt_frame_def nt_frame_def_default(void)
{
    return (nt_frame_def){ .width = NT_FRAME_DEFAULT_WIDTH,
                           .height = NT_FRAME_DEFAULT_HEIGHT,
                           .msaa_samples = 4,
                           .no_overlay = false,
                           .shader_dir = NULL,
                           .gl_backend = NT_GL_AUTO };
}

nt_result nt_frame_renderer_create(const nt_frame_def *def, nt_frame_renderer **out, nt_error *err)
{
    nt_error scratch = { 0 }; /* err may be NULL: a message for this function to read back */
    if (!err)
        err = &scratch;
    if (!out)
        return nt_error_set(err, NT_ERR_INPUT, "nt_frame_renderer_create: %s is NULL", "out");
    *out = NULL;
    nt_frame_renderer *r = calloc(1, sizeof *r);
    if (!r)
        return nt_error_set(err, NT_ERR_NOMEM, "frame renderer: out of memory");
    if (def)
        r->def = *def;
    if (nt_frame_size_resolve(&r->def.width, &r->def.height, err) != NT_OK) {
        free(r);
        return err->code;
    }
    if (r->def.msaa_samples <= 0)
        r->def.msaa_samples = 4;
    nt_renderer_def rd = { .width = r->def.width,
                           .height = r->def.height,
                           .msaa_samples = r->def.msaa_samples,
                           .shader_dir = r->def.shader_dir,
                           .backend = r->def.gl_backend };
    nt_result res = nt_renderer_create(&rd, &r->gl, err);
    if (res == NT_OK && !r->def.no_overlay)
        res = nt_overlay_create(NULL, &r->overlay, err);
    if (res != NT_OK) {
        nt_frame_renderer_destroy(r);
        return res;
    }
    *out = r;
    return NT_OK;
}

void nt_frame_renderer_destroy(nt_frame_renderer *r)
{
    if (!r)
        return;
    for (int i = 0; i < MAX_PANES; i++) {
        nt_scene_destroy(&r->scenes[i]);
        nt_plot_video_destroy(r->plots[i]);
    }
    nt_overlay_destroy(r->overlay);
    nt_renderer_destroy(r->gl);
    free(r);
}

const char *nt_frame_renderer_info(const nt_frame_renderer *r)
{
    if (!r)
        return "";
    return nt_renderer_info(r->gl);
}

nt_gl_backend nt_frame_renderer_backend(const nt_frame_renderer *r)
{
    if (!r)
        return (nt_gl_backend)0;
    return nt_renderer_backend(r->gl);
}

static nt_result pane_layout(nt_frame_renderer *r, int i, const nt_pane *p, nt_video_clock clock, int w, int h,
                             nt_error *err)
{
    pane_cache *c = &r->cache[i];
    if (c->valid && c->scenario == p->scenario && c->model == p->model && c->trajectory == p->trajectory &&
        c->samples == p->trajectory->samples && c->count == p->trajectory->count && c->width == w && c->height == h &&
        c->time_scale == clock.time_scale)
        return NT_OK;
    c->valid = false;
    nt_plot_video_destroy(r->plots[i]);
    r->plots[i] = NULL;
    /* The geometry goes below the overlay's header (measured with the run's last time text,
     * the widest) and above its legend or progress bar; without an overlay, the default bands. */
    nt_scene_safe_area safe = { 0.12, 0.12 }, *sp = NULL;
    if (r->overlay) {
        /* The header's time text needs the orbit period: a first layout with the default
         * bands gives it (and the lvlh flag), the second one is framed for the header. */
        nt_result res0 = nt_scene_layout_compute_safe(p->scenario, p->model, p->trajectory, (double)w / (double)h, NULL,
                                                      clock.time_scale, &c->layout, err);
        if (res0 != NT_OK)
            return res0;
        nt_overlay_pane op = { .width = w,
                               .height = h,
                               .scenario = p->scenario,
                               .layout = &c->layout,
                               .t = clock.duration,
                               .duration = clock.duration };
        nt_overlay_safe_area(r->overlay, &op, &safe);
        sp = &safe;
    }
    nt_result res = nt_scene_layout_compute_safe(p->scenario, p->model, p->trajectory, (double)w / (double)h, sp,
                                                 clock.time_scale, &c->layout, err);
    if (res != NT_OK)
        return res;
    *c = (pane_cache){ p->scenario,      p->model,  p->trajectory, p->trajectory->samples, p->trajectory->count, w, h,
                       clock.time_scale, c->layout, true };
    return NT_OK;
}

nt_result nt_frame_render(nt_frame_renderer *r, const nt_pane *panes, int pane_count, double t, nt_image *dest,
                          nt_error *err)
{
    if (!r || !dest)
        return nt_error_set(err, NT_ERR_INPUT, "nt_frame_render: %s is NULL", !r ? "r" : "dest");
    if (pane_count < 1 || pane_count > MAX_PANES || !panes)
        return nt_error_set(err, NT_ERR_INPUT, "frame: %d panes (1..%d)", pane_count, MAX_PANES);
    int W = r->def.width, H = r->def.height;
    if (W < pane_count)
        return nt_error_set(err, NT_ERR_INPUT, "frame: %d px is too narrow for %d panes", W, pane_count);
    for (int i = 0; i < pane_count; i++)
        if (!panes[i].scenario || !panes[i].trajectory || panes[i].trajectory->count < 1)
            return nt_error_set(err, NT_ERR_INTERNAL, "frame: pane %d has no scenario or trajectory", i + 1);
    nt_result res = nt_renderer_begin(r->gl, err);
    if (res != NT_OK)
        return res;
    nt_video_clock clock = nt_video_clock_of(panes, pane_count);
    double duration = clock.duration;
    /* Each pane: the 3-D view, and beside or below it the plots its scenario asks for. */
    nt_plot_rect views[MAX_PANES], plot_rects[MAX_PANES];
    for (int i = 0; i < pane_count; i++) {
        int x0 = (int)((long)W * i / pane_count), x1 = (int)((long)W * (i + 1) / pane_count);
        nt_plot_rect pane = { x0, 0, x1 - x0, H };
        if (!r->overlay || !nt_plot_video_split(panes[i].scenario, pane, &views[i], &plot_rects[i])) {
            views[i] = pane;
            plot_rects[i] = (nt_plot_rect){ x0, 0, 0, 0 };
        }
        const nt_plot_rect *v = &views[i];
        res = pane_layout(r, i, &panes[i], clock, v->width, v->height, err);
        if (res == NT_OK && r->overlay && !r->plots[i])
            res = nt_plot_video_create(panes[i].scenario, panes[i].model, panes[i].trajectory, clock, &r->plots[i],
                                       err);
        if (res == NT_OK)
            res = nt_scene_build(&r->cache[i].layout, panes[i].scenario, panes[i].trajectory, t, &r->scenes[i], err);
        if (res == NT_OK)
            res = nt_renderer_draw(r->gl, &r->scenes[i], v->x, v->y, v->width, v->height, err);
        if (res != NT_OK)
            return res;
    }
    uint8_t *px;
    size_t stride;
    res = nt_renderer_end_bgra(r->gl, &px, &stride, err);
    if (res != NT_OK)
        return res;
    if (r->overlay) {
        nt_overlay_canvas canvas = { px, stride, W, H };
        for (int i = 0; i < pane_count; i++) {
            const nt_plot_rect *v = &views[i];
            nt_overlay_pane op = { .x = v->x,
                                   .y = v->y,
                                   .width = v->width,
                                   .height = v->height,
                                   .scenario = panes[i].scenario,
                                   .layout = &r->cache[i].layout,
                                   .scene = &r->scenes[i],
                                   .t = t,
                                   .duration = duration,
                                   .separator = pane_count > 1 };
            /* The captions are drawn last; the labels keep clear of where they will be. */
            double hb = nt_overlay_header_bottom(r->overlay, &op), fh = nt_overlay_footer_height(&op);
            nt_overlay_box caps[8];
            int nc = 0;
            if (r->plots[i])
                nt_plot_video_caption_boxes(r->plots[i], *v, hb, fh, t, caps, 8, &nc, NULL);
            nt_overlay_keep_clear(r->overlay, caps, nc, NULL);
            res = nt_overlay_draw_pane(r->overlay, &canvas, &op, err);
            if (res == NT_OK)
                res = nt_plot_video_draw_plots(r->plots[i], &canvas, plot_rects[i], t, err);
            if (res == NT_OK)
                res = nt_plot_video_draw_captions_in(r->plots[i], &canvas, *v, hb, fh, t, err);
            if (res != NT_OK)
                return res;
        }
        nt_overlay_keep_clear(r->overlay, NULL, 0, NULL);
        res = nt_overlay_draw_progress(r->overlay, &canvas, t, duration, err);
        if (res != NT_OK)
            return res;
    }
    r->last_count = pane_count;
    r->last_t = t;
    r->last_duration = duration;
    for (int i = 0; i < pane_count; i++) {
        r->last_views[i] = views[i];
        r->last_plots[i] = plot_rects[i];
        r->last_scenarios[i] = panes[i].scenario;
    }
    return nt_bgra_to_image(px, stride, W, H, dest, err);
}

static void json_box(nt_json *j, const char *key, double x0, double y0, double x1, double y1)
{
    nt_json_open(j, key, '[');
    nt_json_num(j, NULL, x0);
    nt_json_num(j, NULL, y0);
    nt_json_num(j, NULL, x1);
    nt_json_num(j, NULL, y1);
    nt_json_close(j, ']');
}

nt_result nt_frame_layout_write(nt_frame_renderer *r, const char *path, nt_error *err)
{
    if (!r || !path)
        return nt_error_set(err, NT_ERR_INPUT, "layout: NULL renderer or path");
    if (r->last_count < 1)
        return nt_error_set(err, NT_ERR_INPUT, "layout: no frame rendered yet");
    nt_atomic_file f;
    nt_result res = nt_atomic_file_open(&f, path, err);
    if (res != NT_OK)
        return res;
    nt_json j = nt_json_def_default(f.fp);
    nt_json_open(&j, NULL, '{');
    nt_json_int(&j, "width", r->def.width);
    nt_json_int(&j, "height", r->def.height);
    nt_json_num(&j, "t", r->last_t);
    nt_json_open(&j, "panes", '[');
    for (int i = 0; i < r->last_count; i++) {
        const nt_plot_rect *v = &r->last_views[i], *pl = &r->last_plots[i];
        const nt_scene *s = &r->scenes[i];
        nt_overlay_pane op = { .x = (int)v->x,
                               .y = (int)v->y,
                               .width = (int)v->width,
                               .height = (int)v->height,
                               .scenario = r->last_scenarios[i],
                               .layout = &r->cache[i].layout,
                               .scene = s,
                               .t = r->last_t,
                               .duration = r->last_duration,
                               .separator = r->last_count > 1 };
        nt_overlay_box caps[8];
        int nc = 0;
        if (r->overlay && r->plots[i])
            nt_plot_video_caption_boxes(r->plots[i], *v, nt_overlay_header_bottom(r->overlay, &op),
                                        nt_overlay_footer_height(&op), r->last_t, caps, 8, &nc, NULL);
        if (r->overlay)
            nt_overlay_keep_clear(r->overlay, caps, nc, NULL);
        nt_json_open(&j, NULL, '{');
        json_box(&j, "view", v->x, v->y, v->x + v->width, v->y + v->height);
        if (pl->width > 0 && pl->height > 0)
            json_box(&j, "plots", pl->x, pl->y, pl->x + pl->width, pl->y + pl->height);
        if (r->overlay) {
            double hb = nt_overlay_header_bottom(r->overlay, &op), fh = nt_overlay_footer_height(&op);
            json_box(&j, "header", v->x, v->y, v->x + v->width, v->y + hb);
            json_box(&j, "footer", v->x, v->y + v->height - fh, v->x + v->width, v->y + v->height);
        }
        /* The overlay's text blocks (header, legend, parameter box, wheels' speeds). */
        if (r->overlay) {
            nt_overlay_item items[NT_OVERLAY_MAX_ITEMS];
            int ni = 0;
            nt_overlay_items(r->overlay, &op, items, NT_OVERLAY_MAX_ITEMS, &ni, NULL);
            nt_json_open(&j, "overlay", '[');
            for (int k = 0; k < ni && k < NT_OVERLAY_MAX_ITEMS; k++) {
                nt_json_open(&j, NULL, '{');
                nt_json_str(&j, "name", items[k].name);
                json_box(&j, "box", items[k].box.x0, items[k].box.y0, items[k].box.x1, items[k].box.y1);
                nt_json_num(&j, "size", items[k].size);
                nt_json_close(&j, '}');
            }
            for (int k = 0; k < nc; k++) {
                nt_json_open(&j, NULL, '{');
                nt_json_str(&j, "name", "caption");
                json_box(&j, "box", caps[k].x0, caps[k].y0, caps[k].x1, caps[k].y1);
                nt_json_num(&j, "size", 13.0);
                nt_json_close(&j, '}');
            }
            nt_json_close(&j, ']');
        }
        /* The labels as the overlay places them (canvas px, y down), with their text. */
        nt_json_open(&j, "labels", '[');
        nt_overlay_label_info li[NT_SCENE_MAX_LABELS];
        int n = 0;
        if (r->overlay && op.scenario->view.show_labels)
            nt_overlay_labels(r->overlay, &op, li, NT_SCENE_MAX_LABELS, &n, NULL);
        for (int k = 0; k < n && k < NT_SCENE_MAX_LABELS; k++) {
            if (li[k].box.x0 > li[k].box.x1)
                continue; /* not drawn */
            nt_json_open(&j, NULL, '{');
            nt_json_str(&j, "text", s->labels[k].text);
            json_box(&j, "box", li[k].box.x0, li[k].box.y0, li[k].box.x1, li[k].box.y1);
            nt_json_bool(&j, "leader", li[k].leader);
            nt_json_bool(&j, "annotation", s->labels[k].leader);
            nt_json_num(&j, "size", li[k].size);
            nt_json_open(&j, "anchor", '[');
            nt_json_num(&j, NULL, li[k].ax);
            nt_json_num(&j, NULL, li[k].ay);
            nt_json_close(&j, ']');
            nt_json_close(&j, '}');
        }
        nt_json_close(&j, ']');
        /* Each trace's extent on screen (canvas px): the box of its points in front of the camera. */
        nt_json_open(&j, "traces", '[');
        for (int k = 0; k < s->trace_count; k++) {
            double bx0 = 1e300, by0 = 1e300, bx1 = -1e300, by1 = -1e300;
            for (int q = 0; q < s->traces[k].count; q++) {
                double x, y;
                if (!nt_camera_project(&s->camera, v->width, v->height, s->traces[k].points[q], &x, &y))
                    continue;
                bx0 = x < bx0 ? x : bx0;
                by0 = y < by0 ? y : by0;
                bx1 = x > bx1 ? x : bx1;
                by1 = y > by1 ? y : by1;
            }
            if (bx0 > bx1)
                continue;
            nt_json_open(&j, NULL, '{');
            json_box(&j, "box", bx0 + v->x, by0 + v->y, bx1 + v->x, by1 + v->y);
            nt_json_close(&j, '}');
        }
        nt_json_close(&j, ']');
        /* Each arrow's shaft on screen: origin to tip, projected (canvas px). */
        nt_json_open(&j, "arrows", '[');
        for (int k = 0; k < s->arrow_count; k++) {
            double x0, y0, x1, y1;
            if (!nt_camera_project(&s->camera, v->width, v->height, s->arrows[k].origin, &x0, &y0) ||
                !nt_camera_project(&s->camera, v->width, v->height, s->arrows[k].tip, &x1, &y1))
                continue;
            nt_json_open(&j, NULL, '{');
            nt_json_str(&j, "name", s->arrows[k].name);
            json_box(&j, "segment", x0 + v->x, y0 + v->y, x1 + v->x, y1 + v->y);
            nt_json_close(&j, '}');
        }
        nt_json_close(&j, ']');
        nt_json_close(&j, '}');
    }
    nt_json_close(&j, ']');
    nt_json_close(&j, '}');
    if (r->overlay)
        nt_overlay_keep_clear(r->overlay, NULL, 0, NULL);
    fputc('\n', f.fp);
    return nt_atomic_file_commit(&f, err);
}
