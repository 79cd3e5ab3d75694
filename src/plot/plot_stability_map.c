/* nutate plot — the gravity-gradient stability diagram: the k1-k3 square with the Lagrange and
 * DeBra-Delp regions filled from their exact outlines (plot_gg_regions.c), the pitch-unstable
 * half (k1 < k3) grey, the condition curves drawn, regions labelled, and scenarios marked.
 * A key to the right lists the fills, the curves and each scenario's k1, k3 and region.
 *
 * Sizes are designed for 1400 x 1000 px and scale with the figure. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "plot_internal.h"

#define CURVE_SAMPLES 600

nt_plot_stability_map_def nt_plot_stability_map_def_default(void)
{
    nt_plot_stability_map_def d;
    memset(&d, 0, sizeof d);
    return d;
}

typedef struct square {
    double x0, y0, side; /* page units: top-left corner and side of [-1, 1]^2 */
} square;

static double sq_x(const square *q, double k1)
{
    return q->x0 + (k1 + 1.0) * 0.5 * q->side;
}
static double sq_y(const square *q, double k3)
{
    return q->y0 + (1.0 - k3) * 0.5 * q->side;
}

static nt_plot_rgb tint(nt_plot_rgb c, double amount)
{
    return (nt_plot_rgb){ 1.0 - amount * (1.0 - c.r), 1.0 - amount * (1.0 - c.g), 1.0 - amount * (1.0 - c.b) };
}

static const nt_plot_rgb grey_fill = { 0.87, 0.87, 0.87 };

static nt_plot_rgb lagrange_color(void)
{
    return nt_plot_palette(0);
}
static nt_plot_rgb debra_color(void)
{
    return nt_plot_palette(1);
}

static void region_path(cairo_t *cr, const square *q, nt_gg_region region)
{
    double xy[2 * (CURVE_SAMPLES + 3)];
    int n = nt_plot_gg_region_outline(region, CURVE_SAMPLES, xy, CURVE_SAMPLES + 3);
    for (int i = 0; i < n; i++) {
        if (i == 0)
            cairo_move_to(cr, sq_x(q, xy[0]), sq_y(q, xy[1]));
        else
            cairo_line_to(cr, sq_x(q, xy[2 * i]), sq_y(q, xy[2 * i + 1]));
    }
    cairo_close_path(cr);
}

/* The discriminant curve L^2 = 16 k1 k3 across the third quadrant, k1 from -1 to where it
 * leaves the square at k3 = -1 (flat part sampled in k1, steep part through the outline). */
static void discriminant_path(cairo_t *cr, const square *q)
{
    double corner = nt_plot_debra_delp_corner();
    for (int i = 0; i <= CURVE_SAMPLES; i++) {
        double k1 = -1.0 + (corner + 1.0) * i / CURVE_SAMPLES;
        double k3 = i == CURVE_SAMPLES ? corner : nt_plot_debra_delp_lower(k1);
        if (i == 0)
            cairo_move_to(cr, sq_x(q, k1), sq_y(q, k3));
        else
            cairo_line_to(cr, sq_x(q, k1), sq_y(q, k3));
    }
    double xy[2 * (CURVE_SAMPLES + 3)];
    int n = nt_plot_gg_region_outline(NT_GG_DEBRA_DELP, CURVE_SAMPLES, xy, CURVE_SAMPLES + 3);
    for (int i = n - 1; i >= 3; i--) /* the outline's curve runs bottom to corner: reverse it */
        cairo_line_to(cr, sq_x(q, xy[2 * i]), sq_y(q, xy[2 * i + 1]));
}

/* L = 0: k1 = -1 / (3 + k3), k3 in [-1, 1]. */
static void linear_path(cairo_t *cr, const square *q)
{
    for (int i = 0; i <= 200; i++) {
        double k3 = -1.0 + 2.0 * i / 200.0;
        double k1 = -1.0 / (3.0 + k3);
        if (i == 0)
            cairo_move_to(cr, sq_x(q, k1), sq_y(q, k3));
        else
            cairo_line_to(cr, sq_x(q, k1), sq_y(q, k3));
    }
}

static void stroke_styled(cairo_t *cr, nt_plot_rgb color, nt_plot_dash dash, double lw)
{
    nt_plot_set_color(cr, color);
    nt_plot_set_dash(cr, dash, lw);
    cairo_set_line_width(cr, lw);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke(cr);
    cairo_set_dash(cr, NULL, 0, 0.0);
}

static const nt_plot_rgb ink = { 0.1, 0.1, 0.1 };
static const nt_plot_rgb curve_ink = { 0.25, 0.25, 0.25 };

static void draw_square(nt_plot_canvas *c, const square *q, double s)
{
    cairo_t *cr = c->cr;
    /* Fills: white (roll-yaw unstable), the k1 < k3 triangle grey (pitch unstable), regions. */
    cairo_move_to(cr, sq_x(q, -1), sq_y(q, -1));
    cairo_line_to(cr, sq_x(q, 1), sq_y(q, 1));
    cairo_line_to(cr, sq_x(q, -1), sq_y(q, 1));
    cairo_close_path(cr);
    nt_plot_set_color(cr, grey_fill);
    cairo_fill(cr);
    region_path(cr, q, NT_GG_LAGRANGE);
    nt_plot_set_color(cr, tint(lagrange_color(), 0.35));
    cairo_fill_preserve(cr);
    stroke_styled(cr, lagrange_color(), NT_PLOT_SOLID, 2.4 * s);
    region_path(cr, q, NT_GG_DEBRA_DELP);
    nt_plot_set_color(cr, tint(debra_color(), 0.5));
    cairo_fill_preserve(cr);
    stroke_styled(cr, debra_color(), NT_PLOT_SOLID, 2.4 * s);

    /* Grid at the ticks, the axes k1 = 0 and k3 = 0. */
    cairo_set_line_width(cr, 1.0 * s);
    cairo_set_source_rgba(cr, 0.0, 0.0, 0.0, 0.12);
    for (int i = 1; i < 8; i++) {
        double v = -1.0 + 0.25 * i;
        if (i == 4)
            continue;
        cairo_move_to(cr, sq_x(q, v), sq_y(q, -1));
        cairo_line_to(cr, sq_x(q, v), sq_y(q, 1));
        cairo_move_to(cr, sq_x(q, -1), sq_y(q, v));
        cairo_line_to(cr, sq_x(q, 1), sq_y(q, v));
    }
    cairo_stroke(cr);
    cairo_move_to(cr, sq_x(q, 0), sq_y(q, -1));
    cairo_line_to(cr, sq_x(q, 0), sq_y(q, 1));
    cairo_move_to(cr, sq_x(q, -1), sq_y(q, 0));
    cairo_line_to(cr, sq_x(q, 1), sq_y(q, 0));
    stroke_styled(cr, curve_ink, NT_PLOT_SOLID, 1.3 * s);

    /* The condition curves, clipped to the square. */
    cairo_save(cr);
    cairo_rectangle(cr, q->x0, q->y0, q->side, q->side);
    cairo_clip(cr);
    cairo_move_to(cr, sq_x(q, -1), sq_y(q, -1));
    cairo_line_to(cr, sq_x(q, 1), sq_y(q, 1));
    stroke_styled(cr, curve_ink, NT_PLOT_SOLID, 1.8 * s);
    linear_path(cr, q);
    stroke_styled(cr, curve_ink, NT_PLOT_DASHED, 1.8 * s);
    discriminant_path(cr, q);
    stroke_styled(cr, curve_ink, NT_PLOT_DOTTED, 2.2 * s);
    cairo_restore(cr);

    /* Frame, ticks, labels. */
    cairo_rectangle(cr, q->x0, q->y0, q->side, q->side);
    stroke_styled(cr, curve_ink, NT_PLOT_SOLID, 1.4 * s);
    double fs = 18 * s, tl = 7 * s;
    char buf[32];
    nt_plot_ticks t;
    nt_plot_ticks_compute(-1.0, 1.0, 9, &t);
    cairo_set_line_width(cr, 1.4 * s);
    for (int i = 0; i < t.count; i++) {
        double v = t.values[i];
        nt_plot_set_color(cr, curve_ink);
        cairo_move_to(cr, sq_x(q, v), sq_y(q, -1));
        cairo_line_to(cr, sq_x(q, v), sq_y(q, -1) + tl);
        cairo_move_to(cr, sq_x(q, -1), sq_y(q, v));
        cairo_line_to(cr, sq_x(q, -1) - tl, sq_y(q, v));
        cairo_stroke(cr);
        nt_plot_tick_label(&t, v, buf, sizeof buf);
        nt_plot_set_color(cr, ink);
        nt_plot_text_draw(c, NT_PLOT_FONT_REGULAR, fs, buf, sq_x(q, v), sq_y(q, -1) + tl + 6 * s, 0.5, 0.0, 0.0);
        nt_plot_text_draw(c, NT_PLOT_FONT_REGULAR, fs, buf, sq_x(q, -1) - tl - 6 * s, sq_y(q, v), 1.0, 0.5, 0.0);
    }
    double ls = 21 * s;
    nt_plot_text_draw(c, NT_PLOT_FONT_REGULAR, ls, "k_1 = (I_2 \xe2\x88\x92 I_3) / I_1", q->x0 + 0.5 * q->side,
                      sq_y(q, -1) + tl + 6 * s + fs + 14 * s, 0.5, 0.0, 0.0);
    nt_plot_text_draw(c, NT_PLOT_FONT_REGULAR, ls, "k_3 = (I_2 \xe2\x88\x92 I_1) / I_3",
                      sq_x(q, -1) - tl - 6 * s - 3.2 * fs - 14 * s, q->y0 + 0.5 * q->side, 0.5, 1.0, NT_PI / 2.0);
}

static void draw_region_labels(nt_plot_canvas *c, const square *q, double s)
{
    cairo_t *cr = c->cr;
    double fs = 21 * s;
    cairo_set_source_rgb(cr, 0.05, 0.25, 0.45);
    nt_plot_text_draw(c, NT_PLOT_FONT_BOLD, fs, "Lagrange", sq_x(q, 0.68), sq_y(q, 0.24), 0.5, 0.5, 0.0);
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    nt_plot_text_draw(c, NT_PLOT_FONT_REGULAR, fs * 0.8, "unstable in pitch (k_1 < k_3)", sq_x(q, -0.6), sq_y(q, 0.62),
                      0.5, 0.5, 0.0);
    nt_plot_text_draw(c, NT_PLOT_FONT_REGULAR, fs * 0.8, "unstable in roll\xe2\x80\x93yaw", sq_x(q, 0.5),
                      sq_y(q, -0.42), 0.5, 0.5, 0.0);
    /* The DeBra-Delp sliver is narrow: its label sits beside it, with a leader line. */
    double lx = sq_x(q, 0.1), ly = sq_y(q, -0.82);
    double tx = sq_x(q, -0.03), ty = sq_y(q, -0.74);
    cairo_move_to(cr, lx - 5 * s, ly);
    cairo_line_to(cr, tx, ty);
    stroke_styled(cr, (nt_plot_rgb){ 0.55, 0.27, 0.0 }, NT_PLOT_SOLID, 1.5 * s);
    cairo_arc(cr, tx, ty, 3.0 * s, 0, 2 * NT_PI);
    cairo_set_source_rgb(cr, 0.55, 0.27, 0.0);
    cairo_fill(cr);
    nt_plot_text_draw(c, NT_PLOT_FONT_BOLD, fs,
                      "DeBra\xe2\x80\x93"
                      "Delp",
                      lx, ly, 0.0, 0.5, 0.0);
}

static void draw_marker(cairo_t *cr, double x, double y, double r, nt_plot_rgb color)
{
    cairo_arc(cr, x, y, r, 0, 2 * NT_PI);
    nt_plot_set_color(cr, color);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
    cairo_set_line_width(cr, r * 0.28);
    cairo_stroke(cr);
}

static void draw_points(nt_plot_canvas *c, const nt_plot_stability_map_def *def, const square *q, double s)
{
    cairo_t *cr = c->cr;
    double fs = 18 * s, r = 7 * s;
    for (int i = 0; i < def->point_count; i++) {
        const nt_plot_map_point *p = &def->points[i];
        if (!isfinite(p->k1) || !isfinite(p->k3))
            continue;
        double k1 = fmax(-1.0, fmin(1.0, p->k1)), k3 = fmax(-1.0, fmin(1.0, p->k3));
        double x = sq_x(q, k1), y = sq_y(q, k3);
        draw_marker(cr, x, y, r, nt_plot_palette(i + 2));
        const char *label = p->label ? p->label : "";
        if (!*label)
            continue;
        /* Name beside the dot, on a translucent white box so it reads over any fill; on the
         * left of the dot near the right edge. */
        double w = nt_plot_text_width(c, NT_PLOT_FONT_REGULAR, fs, label);
        bool left = x + r + 8 * s + w > q->x0 + q->side;
        double tx = left ? x - r - 6 * s : x + r + 6 * s;
        double ty = y - r - 2 * s;
        double bx = left ? tx - w - 4 * s : tx - 4 * s;
        cairo_rectangle(cr, bx, ty - 0.5 * fs - 4 * s, w + 8 * s, fs + 8 * s);
        cairo_set_source_rgba(cr, 1.0, 1.0, 1.0, 0.78);
        cairo_fill(cr);
        nt_plot_set_color(cr, ink);
        nt_plot_text_draw(c, NT_PLOT_FONT_REGULAR, fs, label, tx, ty, left ? 1.0 : 0.0, 0.5, 0.0);
    }
}

/* The key: fills, curves, then the scenarios with their numbers. */
static void draw_key(nt_plot_canvas *c, const nt_plot_stability_map_def *def, double x, double y, double s)
{
    cairo_t *cr = c->cr;
    double fs = 17 * s, row = 1.55 * fs, sw = 36 * s;
    struct {
        const char *label;
        nt_plot_rgb fill, edge;
    } fills[4] = {
        { "Lagrange region (k_1 > k_3 > 0)", tint(lagrange_color(), 0.35), lagrange_color() },
        { "DeBra\xe2\x80\x93"
          "Delp region",
          tint(debra_color(), 0.5), debra_color() },
        { "unstable in pitch (I_1 < I_3)", grey_fill, grey_fill },
        { "unstable in roll\xe2\x80\x93yaw", { 1, 1, 1 }, { 0.6, 0.6, 0.6 } },
    };
    for (int i = 0; i < 4; i++) {
        cairo_rectangle(cr, x, y + 0.5 * row - 0.4 * fs, sw, 0.8 * fs);
        nt_plot_set_color(cr, fills[i].fill);
        cairo_fill_preserve(cr);
        stroke_styled(cr, fills[i].edge, NT_PLOT_SOLID, 1.6 * s);
        nt_plot_set_color(cr, ink);
        nt_plot_text_draw(c, NT_PLOT_FONT_REGULAR, fs, fills[i].label, x + sw + 10 * s, y + 0.5 * row, 0.0, 0.5, 0.0);
        y += row;
    }
    y += 0.4 * row;
    struct {
        const char *label;
        nt_plot_dash dash;
        double lw;
    } curves[3] = {
        { "k_1 = k_3", NT_PLOT_SOLID, 1.8 },
        { "1 + 3k_1 + k_1k_3 = 0", NT_PLOT_DASHED, 1.8 },
        { "(1 + 3k_1 + k_1k_3)^2 = 16k_1k_3", NT_PLOT_DOTTED, 2.2 },
    };
    for (int i = 0; i < 3; i++) {
        cairo_move_to(cr, x, y + 0.5 * row);
        cairo_line_to(cr, x + sw, y + 0.5 * row);
        stroke_styled(cr, curve_ink, curves[i].dash, curves[i].lw * s);
        nt_plot_set_color(cr, ink);
        nt_plot_text_draw(c, NT_PLOT_FONT_REGULAR, fs, curves[i].label, x + sw + 10 * s, y + 0.5 * row, 0.0, 0.5, 0.0);
        y += row;
    }
    if (def->point_count <= 0)
        return;
    y += 0.6 * row;
    nt_plot_text_draw(c, NT_PLOT_FONT_BOLD, fs, "Scenarios", x, y + 0.5 * row, 0.0, 0.5, 0.0);
    y += row;
    for (int i = 0; i < def->point_count && y < c->height - row; i++) {
        const nt_plot_map_point *p = &def->points[i];
        draw_marker(cr, x + 0.5 * sw, y + 0.5 * row, 6 * s, nt_plot_palette(i + 2));
        char buf[320];
        nt_gg_region reg = nt_gg_classify(p->k1, p->k3, NULL);
        nt_plot_set_color(cr, ink);
        nt_plot_text_draw(c, NT_PLOT_FONT_REGULAR, fs, p->label ? p->label : "", x + sw + 10 * s, y + 0.5 * row, 0.0,
                          0.5, 0.0);
        y += row * 0.95;
        snprintf(buf, sizeof buf, "k_1 = %.3f, k_3 = %.3f: %s", p->k1, p->k3,
                 reg == NT_GG_LAGRANGE     ? "Lagrange"
                 : reg == NT_GG_DEBRA_DELP ? "DeBra\xe2\x80\x93"
                                             "Delp"
                                           : "unstable");
        for (char *m = buf; (m = strchr(m, '-')) != NULL;) { /* the typographic minus */
            memmove(m + 3, m + 1, strlen(m + 1) + 1);
            memcpy(m, "\xe2\x88\x92", 3);
        }
        cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
        nt_plot_text_draw(c, NT_PLOT_FONT_REGULAR, fs * 0.85, buf, x + sw + 10 * s, y + 0.5 * row, 0.0, 0.5, 0.0);
        y += row * 1.15;
    }
}

static void draw_map(nt_plot_canvas *c, const nt_plot_stability_map_def *def)
{
    double s = fmin(c->width / 1400.0, c->height / 1000.0);
    const char *title = def->title && def->title[0] ? def->title : "Gravity-gradient stability (linear theory)";
    cairo_set_source_rgb(c->cr, 0.05, 0.05, 0.05);
    nt_plot_text_draw(c, NT_PLOT_FONT_BOLD, 27 * s, title, 0.5 * c->width, 22 * s, 0.5, 0.0, 0.0);
    double top = 22 * s + 27 * s * 1.25 + 24 * s;
    double bottom = 18 * s + 21 * s + 18 * s + 34 * s;
    double left = 30 * s + 21 * s + 3.2 * 18 * s + 40 * s;
    double key_w = 420 * s;
    double side = fmin(c->height - top - bottom, c->width - left - key_w - 40 * s);
    square q = { left, top, side };
    draw_square(c, &q, s);
    draw_region_labels(c, &q, s);
    draw_points(c, def, &q, s);
    draw_key(c, def, left + side + 40 * s, top, s);
}

nt_result nt_plot_stability_map_write(const nt_plot_stability_map_def *def, const char *path, nt_error *err)
{
    if (!def || !path)
        return nt_error_set(err, NT_ERR_INPUT, "nt_plot_stability_map_write: %s is NULL", !def ? "def" : "path");
    nt_plot_format format;
    nt_result r = nt_plot_format_from_path(path, &format, err);
    if (r != NT_OK)
        return r;
    double w = def->width, h = def->height;
    bool px = format == NT_PLOT_FORMAT_PNG;
    double dw = px ? 1400.0 : 700.0, dh = px ? 1000.0 : 500.0;
    if (!(w > 0.0) && !(h > 0.0)) {
        w = dw;
        h = dh;
    } else if (!(h > 0.0)) {
        h = w * dh / dw;
    } else if (!(w > 0.0)) {
        w = h * dw / dh;
    }
    nt_plot_canvas c;
    r = nt_plot_canvas_open(&c, path, w, h, err);
    if (r != NT_OK)
        return r;
    draw_map(&c, def);
    return nt_plot_canvas_commit(&c, err);
}
