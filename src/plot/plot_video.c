/* nutate plot — the panels and captions inside the animation (include/nutate/plot_video.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nutate/plot_video.h"
#include "plot_internal.h"

/* The plot column's ground and the rule beside the view, per theme: in the dark theme a flat
 * slate a shade lighter than the view's background (the renderer's gradient), in the light one
 * a near-white a shade darker than the page, so the column reads as a figure beside the scene. */
static const nt_plot_rgb column_ground[2] = { { 0.965, 0.969, 0.976 }, { 0.082, 0.094, 0.118 } };
static const nt_plot_rgb column_rule[2] = { { 0.78, 0.79, 0.82 }, { 0.28, 0.30, 0.34 } };

struct nt_plot_video {
    const nt_scenario *sc;
    double duration;   /* s, the shared time axis */
    double time_scale; /* simulated s per video s */
    nt_plot_data data;
    nt_plot_panel_set *set;
    nt_plot_figure_def def;
    nt_event_list captions;
    /* The frame layer for one size, opaque, and the layout it was drawn with. */
    cairo_surface_t *frame;
    int frame_w, frame_h, frame_fig_h;
    nt_plot_figure_layout layout;
    nt_plot_canvas text; /* fonts for the captions (cr set per draw) */
};

bool nt_plot_video_whole_run(const nt_scenario *sc)
{
    if (!sc)
        return false;
    return sc->view.plot_count > 0 || sc->caption_count > 0;
}

bool nt_plot_video_split(const nt_scenario *sc, nt_plot_rect pane, nt_plot_rect *view, nt_plot_rect *plots)
{
    if (!view || !plots)
        return false;
    *view = pane;
    *plots = (nt_plot_rect){ pane.x, pane.y, 0, 0 };
    /* Below 480 x 270 px the column's text would be too small to read: the view alone. */
    if (!sc || sc->view.plot_count < 1 || pane.width < 480 || pane.height < 270)
        return false;
    if (pane.width >= 1.2 * pane.height) {
        int pw = (int)lround(0.4 * pane.width);
        *view = (nt_plot_rect){ pane.x, pane.y, pane.width - pw, pane.height };
        *plots = (nt_plot_rect){ pane.x + pane.width - pw, pane.y, pw, pane.height };
    } else {
        int ph = (int)lround(0.4 * pane.height);
        *view = (nt_plot_rect){ pane.x, pane.y, pane.width, pane.height - ph };
        *plots = (nt_plot_rect){ pane.x, pane.y + pane.height - ph, pane.width, ph };
    }
    return true;
}

double nt_caption_alpha_hold(double t, double t_event, double hold, double time_scale)
{
    double u = (t - t_event) / (time_scale > 0.0 ? time_scale : 1.0); /* video s since the event */
    if (!(hold > NT_CAPTION_FADE_IN))
        hold = NT_CAPTION_FADE_IN; /* at least the fade in, at most what a run can last */
    if (!(u >= 0.0) || u >= hold + NT_CAPTION_FADE_OUT)
        return 0.0;
    double a = u < NT_CAPTION_FADE_IN ? u / NT_CAPTION_FADE_IN : 1.0;
    if (u > hold)
        a = fmin(a, 1.0 - (u - hold) / NT_CAPTION_FADE_OUT);
    return a * a * (3.0 - 2.0 * a); /* smoothstep: no visible jump at either end */
}

double nt_caption_alpha(double t, double t_event, double time_scale)
{
    return nt_caption_alpha_hold(t, t_event, NT_CAPTION_HOLD, time_scale);
}

double nt_caption_hold(const nt_event *e, double time_scale)
{
    if (!e)
        return 0.0;
    if (e->kind != NT_EVENT_CAPTION)
        return NT_CAPTION_HOLD;
    if (e->duration > 0.0)
        return e->duration / (time_scale > 0.0 ? time_scale : 1.0);
    return NT_CAPTION_HOLD_OWN;
}

static double event_alpha(const nt_event *e, double t, double time_scale)
{
    return nt_caption_alpha_hold(t, e->t, nt_caption_hold(e, time_scale), time_scale);
}

nt_result nt_plot_video_create(const nt_scenario *sc, const nt_model *model, const nt_trajectory *traj,
                               nt_video_clock clock, nt_plot_video **out, nt_error *err)
{
    if (!sc || !model || !traj || !out)
        return nt_error_set(err, NT_ERR_INPUT, "nt_plot_video_create: %s is NULL",
                            !sc      ? "sc"
                            : !model ? "model"
                            : !traj  ? "traj"
                                     : "out");
    *out = NULL;
    nt_plot_video *v = calloc(1, sizeof *v);
    if (!v || !(v->set = calloc(1, sizeof *v->set))) {
        free(v);
        return nt_error_set(err, NT_ERR_NOMEM, "plots: out of memory");
    }
    v->sc = sc;
    v->duration = clock.duration > 0.0 ? clock.duration : sc->physics.duration;
    v->time_scale = clock.time_scale > 0.0 ? clock.time_scale : nt_video_time_scale(v->duration, sc->view.time_scale);
    nt_result r = NT_OK;
    if (sc->view.plot_count > 0) {
        r = nt_plot_data_compute(sc, traj, &v->data, err);
        if (r == NT_OK) {
            nt_plot_kind kinds[NT_PLOT_MAX_PANELS];
            int n = sc->view.plot_count < NT_PLOT_MAX_PANELS ? sc->view.plot_count : NT_PLOT_MAX_PANELS;
            for (int i = 0; i < n; i++)
                kinds[i] = sc->view.plots[i];
            nt_plot_panel_set_build(v->set, kinds, n, &v->data, 1);
        }
    }
    if (r == NT_OK)
        r = nt_events_find(model, traj, &v->captions, err);
    if (r == NT_OK)
        r = nt_events_add_captions(sc, &v->captions, err);
    if (r != NT_OK) {
        nt_plot_video_destroy(v);
        return r;
    }
    v->def = nt_plot_figure_def_default();
    v->def.panels = v->set->panels;
    v->def.panel_count = v->set->panel_count;
    v->def.x_min = 0.0;
    v->def.x_max = v->duration;
    v->def.theme = sc->view.theme == NT_THEME_LIGHT ? NT_PLOT_THEME_LIGHT : NT_PLOT_THEME_DARK;
    v->def.compact = true;
    *out = v; /* the captions' fonts load on the first caption drawn */
    return NT_OK;
}

void nt_plot_video_destroy(nt_plot_video *v)
{
    if (!v)
        return;
    if (v->frame)
        cairo_surface_destroy(v->frame);
    nt_plot_fonts_release(&v->text);
    nt_event_list_destroy(&v->captions);
    nt_plot_data_destroy(&v->data);
    free(v->set);
    free(v);
}

const nt_plot_panel_set *nt_plot_video_panels(const nt_plot_video *v)
{
    if (!v)
        return NULL;
    return v->set;
}

const nt_event_list *nt_plot_video_captions(const nt_plot_video *v)
{
    return v ? &v->captions : NULL;
}

/* The frame layer for a w x h column: ground, a rule on the side facing the view, the axes of
 * a figure fig_h tall at its top. */
static nt_result frame_layer(nt_plot_video *v, int w, int h, int fig_h, bool beside)
{
    if (v->frame && v->frame_w == w && v->frame_h == h && v->frame_fig_h == fig_h)
        return NT_OK;
    if (v->frame)
        cairo_surface_destroy(v->frame);
    v->frame = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    v->frame_w = w;
    v->frame_h = h;
    v->frame_fig_h = fig_h;
    cairo_t *cr = cairo_create(v->frame);
    int dark = v->def.theme == NT_PLOT_THEME_DARK;
    nt_plot_set_color(cr, column_ground[dark]);
    cairo_paint(cr);
    nt_plot_set_color(cr, column_rule[dark]);
    cairo_set_line_width(cr, 1.0);
    if (beside) {
        cairo_move_to(cr, 0.5, 0.0);
        cairo_line_to(cr, 0.5, h);
    } else {
        cairo_move_to(cr, 0.0, 0.5);
        cairo_line_to(cr, w, 0.5);
    }
    cairo_stroke(cr);
    /* The design is 1600 x 1000 px; a 720 px column reads well at 0.8 of it, and below half
     * the text is too small to read in a video. */
    v->def.scale = fmax(0.5, fmin(fmin(1.2, fig_h / 900.0 * (v->set->panel_count > 3 ? 0.85 : 1.0)), w / 560.0));
    /* Too small a column for its panels is not an error of the frame (the caller skips it):
     * its message stays out of err. */
    nt_error quiet = { 0 };
    nt_result r = nt_plot_figure_draw_frame(cr, w, fig_h, &v->def, &v->layout, &quiet);
    cairo_destroy(cr);
    cairo_surface_flush(v->frame);
    if (r != NT_OK) {
        cairo_surface_destroy(v->frame);
        v->frame = NULL;
    }
    return r;
}

nt_result nt_plot_video_draw_plots(nt_plot_video *v, const nt_overlay_canvas *canvas, nt_plot_rect rect, double t,
                                   nt_error *err)
{
    if (!v || !canvas)
        return nt_error_set(err, NT_ERR_INPUT, "nt_plot_video_draw_plots: %s is NULL", !v ? "v" : "canvas");
    if (v->set->panel_count < 1 || rect.width < 16 || rect.height < 16)
        return NT_OK;
    /* A column on the frame's bottom edge keeps clear of the overlay's progress bar there
     * (max(2, 5 H / 720) px, src/overlay/overlay.c). */
    int bar = rect.y + rect.height >= canvas->height ? (int)fmax(2.0, round(5.0 * canvas->height / 720.0)) : 0;
    nt_result r = frame_layer(v, rect.width, rect.height, rect.height - bar, rect.y == 0 && rect.x > 0);
    if (r == NT_ERR_INPUT) /* too small for its panels: the column stays as the renderer left it */
        return NT_OK;
    if (r != NT_OK)
        return r;
    cairo_surface_t *surf;
    cairo_t *cr = nt_overlay_canvas_cairo(canvas, &surf, err);
    if (!cr)
        return NT_ERR_NOMEM;
    cairo_translate(cr, rect.x, rect.y);
    cairo_rectangle(cr, 0, 0, rect.width, rect.height);
    cairo_clip(cr);
    cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
    cairo_set_source_surface(cr, v->frame, 0, 0);
    cairo_paint(cr);
    cairo_set_operator(cr, CAIRO_OPERATOR_OVER);
    nt_plot_figure_draw_data(cr, rect.width, rect.height - bar, &v->def, &v->layout, t, true);
    /* The events so far, as faint amber rules through every panel: the captions' times, where
     * the curves show them (a flip where omega_2 crosses zero, Explorer I at 45 deg). */
    cairo_set_source_rgba(cr, 0.98, 0.72, 0.22, 0.55);
    cairo_set_line_width(cr, fmax(1.0, v->layout.scale * 1.3));
    double dash[2] = { 4.0 * v->layout.scale, 4.0 * v->layout.scale };
    cairo_set_dash(cr, dash, 2, 0.0);
    for (int i = 0; i < v->captions.count; i++) {
        const nt_event *e = &v->captions.events[i];
        if (e->kind == NT_EVENT_CAPTION || e->t > t)
            continue;
        for (int p = 0; p < v->layout.panel_count; p++) {
            const nt_plot_area *m = &v->layout.panels[p];
            if (!(e->t >= m->xlo && e->t <= m->xhi))
                continue;
            double x = floor(m->x0 + (e->t - m->xlo) / (m->xhi - m->xlo) * (m->x1 - m->x0)) + 0.5;
            cairo_move_to(cr, x, m->y0 + 1.0);
            cairo_line_to(cr, x, m->y1 - 1.0);
        }
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, NULL, 0, 0.0);
    return nt_overlay_canvas_finish(cr, surf, err);
}

nt_result nt_plot_video_draw_captions(nt_plot_video *v, const nt_overlay_canvas *canvas, nt_plot_rect view,
                                      double bottom, double t, nt_error *err)
{
    return nt_plot_video_draw_captions_in(v, canvas, view, 0.14 * view.height, bottom, t, err);
}

/* The captions visible at t on cr: each one's box (px, canvas) into boxes (at most max, *count
 * of them), and drawn when draw is set. The fonts load on first use. */
static nt_result captions_walk(nt_plot_video *v, cairo_t *cr, nt_plot_rect view, double top, double bottom, double t,
                               bool draw, nt_overlay_box *boxes, int max, int *count, nt_error *err)
{
    *count = 0;
    int shown[8], n = 0;
    for (int i = 0; i < v->captions.count && n < 8; i++)
        if (event_alpha(&v->captions.events[i], t, v->time_scale) > 0.0)
            shown[n++] = i;
    if (n == 0)
        return NT_OK;
    if (nt_plot_fonts_load(&v->text, err) != NT_OK)
        return err->code;
    v->text.cr = cr;
    v->text.format = NT_PLOT_FORMAT_PNG;
    double size = fmax(13.0, fmin(30.0, view.height * 0.034)), pad = 0.55 * size;
    /* Each position stacks its own: low ones upwards from the footer (the newest lowest), top
     * ones downwards from under the header, centred ones downwards from the middle. */
    double y_at[3] = { view.y + view.height - bottom - 0.6 * size, view.y + top + 0.4 * size,
                       view.y + 0.5 * view.height };
    for (int pos = NT_CAPTION_BOTTOM; pos <= NT_CAPTION_CENTER; pos++) {
        double y = y_at[pos];
        for (int j = 0; j < n; j++) {
            int k = pos == NT_CAPTION_BOTTOM ? n - 1 - j : j;
            const nt_event *e = &v->captions.events[shown[k]];
            if (e->position != pos)
                continue;
            double a = event_alpha(e, t, v->time_scale);
            /* The scenario's captions are its author's markup (docs/scenario.md); an event's
             * caption is the library's plain text. */
            nt_plot_text_kind kind = e->kind == NT_EVENT_CAPTION ? NT_PLOT_TEXT_MARKUP : NT_PLOT_TEXT_PLAIN;
            const char *text = e->text;
            double w = nt_plot_text_width_as(&v->text, NT_PLOT_FONT_BOLD, size, text, kind);
            double maxw = view.width - 4.0 * pad;
            double s = w > maxw ? size * maxw / w : size;
            w = fmin(w, maxw);
            double bh = 1.0 * s + 2.0 * pad, bw = w + 2.4 * pad;
            double x0 = view.x + 0.5 * (view.width - bw);
            double y0 = pos == NT_CAPTION_BOTTOM ? y - bh : y;
            if (*count < max)
                boxes[*count] = (nt_overlay_box){ x0, y0, x0 + bw, y0 + bh };
            (*count)++;
            y = pos == NT_CAPTION_BOTTOM ? y0 - 0.5 * pad : y0 + bh + 0.5 * pad;
            if (!draw)
                continue;
            double r = 0.35 * bh;
            nt_overlay_rounded_rect(cr, x0, y0, bw, bh, r);
            cairo_set_source_rgba(cr, 0.04, 0.05, 0.07, 0.78 * a);
            cairo_fill_preserve(cr);
            /* An event's caption is edged in amber, the scenario's own in grey. */
            if (e->kind == NT_EVENT_CAPTION)
                cairo_set_source_rgba(cr, 0.6, 0.62, 0.66, 0.9 * a);
            else
                cairo_set_source_rgba(cr, 0.98, 0.72, 0.22, 0.95 * a);
            cairo_set_line_width(cr, fmax(1.0, 0.09 * s));
            cairo_stroke(cr);
            cairo_set_source_rgba(cr, 0.97, 0.97, 0.98, a);
            nt_plot_text_draw_as(&v->text, NT_PLOT_FONT_BOLD, s, text, kind, view.x + 0.5 * view.width, y0 + 0.5 * bh,
                                 0.5, 0.5, 0.0);
        }
    }
    v->text.cr = NULL;
    return NT_OK;
}

nt_result nt_plot_video_draw_captions_in(nt_plot_video *v, const nt_overlay_canvas *canvas, nt_plot_rect view,
                                         double top, double bottom, double t, nt_error *err)
{
    nt_error scratch = { 0 }; /* err may be NULL: a message for this function to read back */
    if (!err)
        err = &scratch;
    if (!v || !canvas)
        return nt_error_set(err, NT_ERR_INPUT, "captions: NULL plot video or canvas");
    cairo_surface_t *surf;
    cairo_t *cr = nt_overlay_canvas_cairo(canvas, &surf, err);
    if (!cr)
        return NT_ERR_NOMEM;
    nt_overlay_box boxes[8];
    int count;
    nt_result res = captions_walk(v, cr, view, top, bottom, t, true, boxes, 8, &count, err);
    if (res != NT_OK) {
        nt_overlay_canvas_finish(cr, surf, NULL);
        return res;
    }
    return nt_overlay_canvas_finish(cr, surf, err);
}

nt_result nt_plot_video_caption_boxes(nt_plot_video *v, nt_plot_rect view, double top, double bottom, double t,
                                      nt_overlay_box *dest, int max, int *count, nt_error *err)
{
    nt_error scratch = { 0 };
    if (!err)
        err = &scratch;
    if (!v || !dest || !count)
        return nt_error_set(err, NT_ERR_INPUT, "nt_plot_video_caption_boxes: %s is NULL",
                            !v      ? "v"
                            : !dest ? "dest"
                                    : "count");
    *count = 0;
    cairo_surface_t *surf = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
    cairo_t *cr = cairo_create(surf);
    nt_result res = captions_walk(v, cr, view, top, bottom, t, false, dest, max, count, err);
    cairo_destroy(cr);
    cairo_surface_destroy(surf);
    if (*count > max)
        *count = max;
    return res;
}
