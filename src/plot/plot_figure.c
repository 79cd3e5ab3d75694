/* nutate plot — the time-series figure: a title, an optional figure legend, then panels
 * stacked top to bottom sharing one horizontal axis (tick labels on the bottom panel only),
 * each with its own vertical range, nice ticks, grid, unit label and an optional legend to the
 * right of the plot area (outside it, so it never hides data).
 *
 * Sizes are designed for 1600 x 1000 px and scale with the figure: s = min(W/1600, H/1000). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "plot_internal.h"

/* Ink by theme: light is the print figure (white page); dark is the same figure for the
 * animation's dark background (the frame shows through; text and rules light). */
typedef struct ink {
    nt_plot_rgb text, title, subtitle, grid, zero, frame;
} ink;

static const ink inks[2] = {
    { { 0.1, 0.1, 0.1 },
      { 0.05, 0.05, 0.05 },
      { 0.3, 0.3, 0.3 },
      { 0.88, 0.88, 0.88 },
      { 0.62, 0.62, 0.62 },
      { 0.25, 0.25, 0.25 } },
    { { 0.86, 0.88, 0.91 },
      { 0.95, 0.96, 0.97 },
      { 0.70, 0.72, 0.76 },
      { 0.24, 0.26, 0.30 },
      { 0.42, 0.44, 0.48 },
      { 0.55, 0.57, 0.61 } },
};

static const ink *ink_of(const nt_plot_figure_def *def)
{
    return &inks[def->theme == NT_PLOT_THEME_DARK ? 1 : 0];
}

typedef struct style {
    double s;                                    /* scale of the design */
    double title, subtitle, label, tick, legend; /* font sizes */
    double line;                                 /* series line width */
    double grid, frame;                          /* grid and frame line widths */
    const struct ink *ink;
} style;

/* A series colour as drawn: NT_PLOT_INK (negative components) is the theme's text ink, so a
 * curve meant to be "black" on paper is light on the dark theme. */
static nt_plot_rgb series_color(const style *st, nt_plot_rgb c)
{
    return c.r < 0.0 ? st->ink->text : c;
}

static style make_style(const nt_plot_figure_def *def, double w, double h)
{
    double s = def->scale > 0.0 ? def->scale : fmin(w / 1600.0, h / 1000.0);
    return (style){ .s = s,
                    .title = 27 * s,
                    .subtitle = 19 * s,
                    .label = 20 * s,
                    .tick = 17.5 * s,
                    .legend = 18 * s,
                    .line = 2.2 * s,
                    .grid = 1.0 * s,
                    .frame = 1.3 * s,
                    .ink = ink_of(def) };
}

nt_plot_figure_def nt_plot_figure_def_default(void)
{
    nt_plot_figure_def d;
    memset(&d, 0, sizeof d);
    d.xlabel = "time (s)";
    return d;
}

/* Default size by format: PNG in px, vector formats in pt (the same look at 1/2 scale). */
static void default_size(nt_plot_format f, double *w, double *h)
{
    if (*w > 0.0 && *h > 0.0)
        return;
    bool px = f == NT_PLOT_FORMAT_PNG;
    double dw = px ? 1600.0 : 800.0, dh = px ? 1000.0 : 500.0;
    if (*w > 0.0)
        *h = *w * dh / dw;
    else if (*h > 0.0)
        *w = *h * dw / dh;
    else {
        *w = dw;
        *h = dh;
    }
}

typedef nt_plot_area frame_map;

static double map_x(const frame_map *m, double v)
{
    return m->x0 + (v - m->xlo) / (m->xhi - m->xlo) * (m->x1 - m->x0);
}

static double map_y(const frame_map *m, double v)
{
    return m->y1 - (v - m->ylo) / (m->yhi - m->ylo) * (m->y1 - m->y0);
}

/* A hairline on a PNG lands on pixel centres so it stays one pixel sharp. */
static double crisp(const nt_plot_canvas *c, double v, double lw)
{
    if (c->format != NT_PLOT_FORMAT_PNG)
        return v;
    long w = lround(lw);
    return (w % 2) ? floor(v) + 0.5 : round(v);
}

static void data_x_range(const nt_plot_figure_def *def, double *lo, double *hi)
{
    double a = INFINITY, b = -INFINITY;
    for (int p = 0; p < def->panel_count; p++)
        for (int k = 0; k < def->panels[p].series_count; k++) {
            const nt_plot_series *s = &def->panels[p].series[k];
            for (int i = 0; i < s->count; i++)
                if (isfinite(s->x[i])) {
                    a = fmin(a, s->x[i]);
                    b = fmax(b, s->x[i]);
                }
        }
    if (!(b > a)) {
        a = isfinite(a) ? a : 0.0;
        b = a + 1.0;
    }
    *lo = a;
    *hi = b;
}

static void data_y_range(const nt_plot_panel *p, double xlo, double xhi, double *lo, double *hi)
{
    double a = INFINITY, b = -INFINITY;
    for (int k = 0; k < p->series_count; k++) {
        const nt_plot_series *s = &p->series[k];
        for (int i = 0; i < s->count; i++)
            if (isfinite(s->y[i]) && s->x[i] >= xlo && s->x[i] <= xhi) {
                a = fmin(a, s->y[i]);
                b = fmax(b, s->y[i]);
            }
    }
    nt_plot_axis_range(a, b, 0.06, p->include_zero, lo, hi);
    if (p->min_span > 0.0 && *hi - *lo < p->min_span) {
        double c = 0.5 * (*lo + *hi);
        if (p->include_zero && *lo >= 0.0 && c < 0.5 * p->min_span)
            c = 0.5 * p->min_span - 0.06 * p->min_span; /* keep 0 near the bottom, not centred */
        *lo = c - 0.5 * p->min_span;
        *hi = c + 0.5 * p->min_span;
    }
}

/* Draws one series clipped to the plot area. Far more points than pixels are reduced per
 * half-pixel column to the first, lowest, highest and last point (in their order), which
 * draws the same picture as every point would, with a bounded path. */
static void draw_series(nt_plot_canvas *c, const style *st, const frame_map *m, const nt_plot_series *s, double x_limit)
{
    cairo_t *cr = c->cr;
    double columns = 2.0 * (m->x1 - m->x0) * (c->format == NT_PLOT_FORMAT_PNG ? 1.0 : 4.0);
    bool reduce = s->count > 4.0 * columns;
    bool pen = false;
    long col = -1;
    int first = -1, lo = -1, hi = -1, last = -1;
#define EMIT(i)                                                                                                        \
    do {                                                                                                               \
        double px_ = map_x(m, s->x[i]), py_ = map_y(m, s->y[i]);                                                       \
        if (pen)                                                                                                       \
            cairo_line_to(cr, px_, py_);                                                                               \
        else                                                                                                           \
            cairo_move_to(cr, px_, py_);                                                                               \
        pen = true;                                                                                                    \
    } while (0)
#define FLUSH()                                                                                                        \
    do {                                                                                                               \
        if (first >= 0) {                                                                                              \
            int a_ = lo < hi ? lo : hi, b_ = lo < hi ? hi : lo;                                                        \
            EMIT(first);                                                                                               \
            if (a_ != first)                                                                                           \
                EMIT(a_);                                                                                              \
            if (b_ != a_ && b_ != first)                                                                               \
                EMIT(b_);                                                                                              \
            if (last != b_ && last != first)                                                                           \
                EMIT(last);                                                                                            \
        }                                                                                                              \
        first = lo = hi = last = -1;                                                                                   \
    } while (0)
    int end = s->count;
    while (end > 0 && s->x[end - 1] > x_limit) /* x ascends: the part drawn so far */
        end--;
    for (int i = 0; i < end; i++) {
        if (!isfinite(s->y[i]) || !isfinite(s->x[i])) {
            if (reduce)
                FLUSH();
            pen = false;
            continue;
        }
        if (!reduce) {
            EMIT(i);
            continue;
        }
        long k = (long)floor((s->x[i] - m->xlo) / (m->xhi - m->xlo) * columns);
        if (k != col) {
            FLUSH();
            col = k;
        }
        if (first < 0)
            first = lo = hi = i;
        if (s->y[i] < s->y[lo])
            lo = i;
        if (s->y[i] > s->y[hi])
            hi = i;
        last = i;
    }
    if (reduce)
        FLUSH();
    /* The line reaches the limit itself, interpolated, so a growing curve ends at the cursor. */
    if (pen && end > 0 && end < s->count && isfinite(s->y[end]) && s->x[end] > s->x[end - 1]) {
        double u = (x_limit - s->x[end - 1]) / (s->x[end] - s->x[end - 1]);
        cairo_line_to(cr, map_x(m, x_limit), map_y(m, s->y[end - 1] + u * (s->y[end] - s->y[end - 1])));
    }
#undef EMIT
#undef FLUSH
    nt_plot_set_color(cr, series_color(st, s->color));
    nt_plot_set_dash(cr, s->dash, st->line);
    cairo_set_line_width(cr, st->line);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke(cr);
    cairo_set_dash(cr, NULL, 0, 0.0);
}

/* A legend swatch: a short line in the series' style. */
static void draw_swatch(nt_plot_canvas *c, const style *st, double x, double y, double len, nt_plot_rgb color,
                        nt_plot_dash dash)
{
    cairo_t *cr = c->cr;
    cairo_move_to(cr, x, y);
    cairo_line_to(cr, x + len, y);
    nt_plot_set_color(cr, series_color(st, color));
    nt_plot_set_dash(cr, dash, st->line);
    cairo_set_line_width(cr, st->line * 1.2);
    cairo_stroke(cr);
    cairo_set_dash(cr, NULL, 0, 0.0);
}

static double panel_legend_width(nt_plot_canvas *c, const style *st, const nt_plot_panel *p)
{
    if (!p->legend)
        return 0.0;
    double w = 0.0;
    for (int k = 0; k < p->series_count; k++)
        if (p->series[k].label && p->series[k].label[0])
            w = fmax(w, nt_plot_text_width(c, NT_PLOT_FONT_REGULAR, st->legend, p->series[k].label));
    return w > 0.0 ? 44 * st->s + w : 0.0;
}

/* The vertical-axis label: lines split at '\n', read bottom to top, centred on the panel,
 * shrunk to fit the panel's height. */
static void draw_ylabel(nt_plot_canvas *c, const style *st, const char *label, double x, int slots, double yc,
                        double height)
{
    if (!label || !*label)
        return;
    char lines[4][160];
    int n = 0;
    for (const char *p = label; *p && n < 4; n++) {
        const char *e = strchr(p, '\n');
        size_t k = e ? (size_t)(e - p) : strlen(p);
        if (k >= sizeof lines[n])
            k = sizeof lines[n] - 1;
        memcpy(lines[n], p, k);
        lines[n][k] = 0;
        p = e ? e + 1 : p + k;
    }
    double size = st->label, w = 0.0;
    for (int i = 0; i < n; i++)
        w = fmax(w, nt_plot_text_width(c, NT_PLOT_FONT_REGULAR, size, lines[i]));
    if (w > 0.95 * height)
        size *= 0.95 * height / w;
    double lead = 1.25 * size;
    for (int i = 0; i < n; i++) {
        double xi = x + (i + slots - n) * lead; /* the last line nearest the axis */
        nt_plot_text_draw(c, NT_PLOT_FONT_REGULAR, size, lines[i], xi, yc, 0.5, 0.0, NT_PI / 2.0);
    }
}

static int ylabel_lines(const char *label)
{
    int n = 1;
    for (const char *p = label ? label : ""; *p; p++)
        n += *p == '\n';
    return n > 4 ? 4 : n;
}

static void draw_grid_and_ticks(nt_plot_canvas *c, const style *st, const frame_map *m, const nt_plot_ticks *xt,
                                const nt_plot_ticks *yt, bool x_labels)
{
    cairo_t *cr = c->cr;
    char buf[96];
    cairo_set_line_width(cr, st->grid);
    nt_plot_set_color(cr, st->ink->grid);
    for (int i = 0; i < xt->count; i++) {
        double x = crisp(c, map_x(m, xt->values[i]), st->grid);
        cairo_move_to(cr, x, m->y0);
        cairo_line_to(cr, x, m->y1);
    }
    for (int i = 0; i < yt->count; i++) {
        double y = crisp(c, map_y(m, yt->values[i]), st->grid);
        cairo_move_to(cr, m->x0, y);
        cairo_line_to(cr, m->x1, y);
    }
    cairo_stroke(cr);
    /* The zero line, where shown, a shade darker: drifts and rates read against it. */
    if (m->ylo < 0.0 && m->yhi > 0.0) {
        double y = crisp(c, map_y(m, 0.0), st->grid);
        nt_plot_set_color(cr, st->ink->zero);
        cairo_move_to(cr, m->x0, y);
        cairo_line_to(cr, m->x1, y);
        cairo_stroke(cr);
    }
    /* Outward tick marks and labels. */
    double tl = 6 * st->s;
    nt_plot_set_color(cr, st->ink->frame);
    cairo_set_line_width(cr, st->frame);
    for (int i = 0; i < xt->count; i++) {
        double x = crisp(c, map_x(m, xt->values[i]), st->frame);
        cairo_move_to(cr, x, m->y1);
        cairo_line_to(cr, x, m->y1 + tl);
    }
    for (int i = 0; i < yt->count; i++) {
        double y = crisp(c, map_y(m, yt->values[i]), st->frame);
        cairo_move_to(cr, m->x0, y);
        cairo_line_to(cr, m->x0 - tl, y);
    }
    cairo_stroke(cr);
    nt_plot_set_color(cr, st->ink->text);
    for (int i = 0; i < yt->count; i++) {
        nt_plot_tick_label(yt, yt->values[i], buf, sizeof buf);
        nt_plot_text_draw(c, NT_PLOT_FONT_REGULAR, st->tick, buf, m->x0 - tl - 5 * st->s, map_y(m, yt->values[i]), 1.0,
                          0.5, 0.0);
    }
    if (x_labels)
        for (int i = 0; i < xt->count; i++) {
            nt_plot_tick_label(xt, xt->values[i], buf, sizeof buf);
            nt_plot_text_draw(c, NT_PLOT_FONT_REGULAR, st->tick, buf, map_x(m, xt->values[i]), m->y1 + tl + 6 * st->s,
                              0.5, 0.0, 0.0);
        }
    nt_plot_ticks_note(yt, buf, sizeof buf);
    if (buf[0])
        nt_plot_text_draw(c, NT_PLOT_FONT_REGULAR, st->tick * 0.92, buf, m->x0, m->y0 - 5 * st->s, 0.0, 1.0, 0.0);
}

static void draw_frame(nt_plot_canvas *c, const style *st, const frame_map *m)
{
    cairo_t *cr = c->cr;
    double a = crisp(c, m->x0, st->frame), b = crisp(c, m->y0, st->frame);
    double w = crisp(c, m->x1, st->frame) - a, h = crisp(c, m->y1, st->frame) - b;
    cairo_rectangle(cr, a, b, w, h);
    nt_plot_set_color(cr, st->ink->frame);
    cairo_set_line_width(cr, st->frame);
    cairo_stroke(cr);
}

static void draw_panel_legend(nt_plot_canvas *c, const style *st, const nt_plot_panel *p, double x, double y)
{
    if (!p->legend)
        return;
    double row = 1.45 * st->legend;
    for (int k = 0; k < p->series_count; k++) {
        const nt_plot_series *s = &p->series[k];
        if (!s->label || !s->label[0])
            continue;
        double yc = y + 0.5 * row;
        draw_swatch(c, st, x, yc, 34 * st->s, s->color, s->dash);
        nt_plot_set_color(c->cr, st->ink->text);
        nt_plot_text_draw(c, NT_PLOT_FONT_REGULAR, st->legend, s->label, x + 42 * st->s, yc, 0.0, 0.5, 0.0);
        y += row;
    }
}

/* The figure legend: entries in rows centred under the title; returns the height used. */
static double draw_figure_legend(nt_plot_canvas *c, const style *st, const nt_plot_figure_def *def, double top,
                                 bool draw)
{
    if (def->legend_count <= 0)
        return 0.0;
    double sw = 40 * st->s, gap = 10 * st->s, sep = 34 * st->s, row = 1.6 * st->legend;
    double avail = c->width - 80 * st->s;
    int i = 0;
    double y = top;
    while (i < def->legend_count) {
        int j = i;
        double w = 0.0;
        while (j < def->legend_count) {
            double e = sw + gap + nt_plot_text_width(c, NT_PLOT_FONT_REGULAR, st->legend, def->legend[j].label);
            if (j > i && w + sep + e > avail)
                break;
            w += (j > i ? sep : 0.0) + e;
            j++;
        }
        if (draw) {
            double x = 0.5 * (c->width - w);
            for (int k = i; k < j; k++) {
                const nt_plot_legend_entry *e = &def->legend[k];
                draw_swatch(c, st, x, y + 0.5 * row, sw, e->color, e->dash);
                nt_plot_set_color(c->cr, st->ink->text);
                nt_plot_text_draw(c, NT_PLOT_FONT_REGULAR, st->legend, e->label, x + sw + gap, y + 0.5 * row, 0.0, 0.5,
                                  0.0);
                x += sw + gap + nt_plot_text_width(c, NT_PLOT_FONT_REGULAR, st->legend, e->label) + sep;
            }
        }
        y += row;
        i = j;
    }
    return y - top;
}

/* Lays the figure out on the canvas (header, ranges, ticks, margins, panel areas) and, when
 * `draw` is set, draws everything but the series: the static layer. */
static nt_result draw_frame_layer(nt_plot_canvas *c, const nt_plot_figure_def *def, bool draw,
                                  nt_plot_figure_layout *lay)
{
    style st = make_style(def, c->width, c->height);
    double s = st.s;
    cairo_t *cr = c->cr;
    lay->scale = s;

    /* Header: title, subtitle, figure legend. */
    double y = (def->compact ? 8 : 22) * s;
    if (def->title && def->title[0]) {
        nt_plot_set_color(cr, st.ink->title);
        if (draw)
            nt_plot_text_draw(c, NT_PLOT_FONT_BOLD, st.title, def->title, 0.5 * c->width, y, 0.5, 0.0, 0.0);
        y += st.title * 1.25;
    }
    if (def->subtitle && def->subtitle[0]) {
        nt_plot_set_color(cr, st.ink->subtitle);
        if (draw)
            nt_plot_text_draw(c, NT_PLOT_FONT_REGULAR, st.subtitle, def->subtitle, 0.5 * c->width, y + 4 * s, 0.5, 0.0,
                              0.0);
        y += st.subtitle * 1.35 + 4 * s;
    }
    if (def->legend_count > 0) {
        y += 6 * s;
        y += draw_figure_legend(c, &st, def, y, draw);
    }
    y += 26 * s; /* room for the first panel's axis note */

    /* Ranges and ticks. */
    double xlo = def->x_min, xhi = def->x_max;
    if (!(xhi > xlo))
        data_x_range(def, &xlo, &xhi);
    int n = def->panel_count;
    double ylo[8], yhi[8];
    nt_plot_ticks yt[8], xt;
    double bottom = c->height - (st.tick * 1.1 + 18 * s + st.label * 1.3 + 16 * s);
    double gap = 30 * s;
    double ph = (bottom - y - gap * (n - 1)) / n;
    if (ph < 20 * s)
        return NT_ERR_INPUT;
    int ymax = (int)floor(ph / (34 * s));
    ymax = ymax < 3 ? 3 : (ymax > 9 ? 9 : ymax);
    double label_w = 0.0, legend_w = 0.0;
    int max_lines = 1;
    char buf[96];
    for (int p = 0; p < n; p++) {
        data_y_range(&def->panels[p], xlo, xhi, &ylo[p], &yhi[p]);
        nt_plot_ticks_compute(ylo[p], yhi[p], ymax, &yt[p]);
        for (int i = 0; i < yt[p].count; i++) {
            nt_plot_tick_label(&yt[p], yt[p].values[i], buf, sizeof buf);
            label_w = fmax(label_w, nt_plot_text_width(c, NT_PLOT_FONT_REGULAR, st.tick, buf));
        }
        legend_w = fmax(legend_w, panel_legend_width(c, &st, &def->panels[p]));
        int l = ylabel_lines(def->panels[p].ylabel);
        max_lines = l > max_lines ? l : max_lines;
    }
    /* Label lines (cap top to descender of the last one), a gap, tick labels, tick marks. */
    double left = 24 * s + (max_lines - 1) * 1.25 * st.label + 1.0 * st.label + 14 * s + label_w + 11 * s;
    double right = c->width - (def->compact ? 14 : 36) * s - (legend_w > 0.0 ? legend_w + 22 * s : 0.0);
    int xmax = (int)floor((right - left) / ((def->compact ? 60 : 110) * s));
    xmax = xmax < 3 ? 3 : (xmax > 12 ? 12 : xmax);
    nt_plot_ticks_compute(xlo, xhi, xmax, &xt);

    lay->panel_count = n;
    for (int p = 0; p < n; p++) {
        const nt_plot_panel *panel = &def->panels[p];
        frame_map m = { left, y, right, y + ph, xlo, xhi, ylo[p], yhi[p] };
        lay->panels[p] = m;
        if (draw) {
            draw_grid_and_ticks(c, &st, &m, &xt, &yt[p], p == n - 1);
            draw_frame(c, &st, &m);
            nt_plot_set_color(cr, st.ink->text);
            draw_ylabel(c, &st, panel->ylabel, 24 * s, max_lines, y + 0.5 * ph, ph);
            draw_panel_legend(c, &st, panel, right + 22 * s, y);
        }
        y += ph + gap;
    }
    if (def->xlabel && draw) {
        nt_plot_set_color(cr, st.ink->text);
        nt_plot_text_draw(c, NT_PLOT_FONT_REGULAR, st.label, def->xlabel, 0.5 * (left + right), c->height - 16 * s, 0.5,
                          1.0, 0.0);
    }
    return NT_OK;
}

/* The data layer: each panel's series up to x_limit, clipped to its plot area, then the
 * cursor (a vertical rule at x_limit and a dot on each curve there). */
static void draw_data_layer(nt_plot_canvas *c, const nt_plot_figure_def *def, const nt_plot_figure_layout *lay,
                            double x_limit, bool cursor)
{
    style st = make_style(def, c->width, c->height);
    st.s = lay->scale;
    cairo_t *cr = c->cr;
    for (int p = 0; p < lay->panel_count && p < def->panel_count; p++) {
        const nt_plot_panel *panel = &def->panels[p];
        const frame_map *m = &lay->panels[p];
        cairo_save(cr);
        cairo_rectangle(cr, m->x0, m->y0, m->x1 - m->x0, m->y1 - m->y0);
        cairo_clip(cr);
        for (int k = 0; k < panel->series_count; k++)
            draw_series(c, &st, m, &panel->series[k], x_limit);
        if (cursor && x_limit >= m->xlo && x_limit <= m->xhi) {
            double x = crisp(c, map_x(m, x_limit), st.frame);
            cairo_move_to(cr, x, m->y0);
            cairo_line_to(cr, x, m->y1);
            nt_plot_set_color(cr, st.ink->zero);
            cairo_set_line_width(cr, st.frame);
            cairo_stroke(cr);
            for (int k = 0; k < panel->series_count; k++) {
                double v;
                if (!nt_plot_series_value(&panel->series[k], x_limit, &v))
                    continue;
                cairo_arc(cr, map_x(m, x_limit), map_y(m, v), 2.6 * st.line, 0.0, 2.0 * NT_PI);
                nt_plot_set_color(cr, series_color(&st, panel->series[k].color));
                cairo_fill(cr);
            }
        }
        cairo_restore(cr);
        draw_frame(c, &st, m); /* over the curves' ends, as a frame should be */
    }
}

bool nt_plot_series_value(const nt_plot_series *s, double x, double *dest)
{
    if (!s || !dest)
        return false;
    if (!s->x || !s->y || s->count < 1 || !(x >= s->x[0]) || x > s->x[s->count - 1])
        return false;
    int lo = 0, hi = s->count - 1; /* x[lo] <= x <= x[hi] */
    while (hi - lo > 1) {
        int mid = lo + (hi - lo) / 2;
        if (s->x[mid] <= x)
            lo = mid;
        else
            hi = mid;
    }
    double a = s->y[lo], b = s->y[hi], span = s->x[hi] - s->x[lo];
    double u = span > 0.0 ? (x - s->x[lo]) / span : 0.0;
    double v = a + u * (b - a);
    if (!isfinite(v))
        return false;
    *dest = v;
    return true;
}

/* A canvas over a caller's Cairo context: pixel format (crisp hairlines, pixel columns). */
static void region_canvas(nt_plot_canvas *c, cairo_t *cr, double w, double h)
{
    memset(c, 0, sizeof *c);
    c->format = NT_PLOT_FORMAT_PNG;
    c->width = w;
    c->height = h;
    c->cr = cr;
}

nt_result nt_plot_figure_draw_frame(struct _cairo *cr, double width, double height, const nt_plot_figure_def *def,
                                    nt_plot_figure_layout *dest, nt_error *err)
{
    nt_error scratch = { 0 }; /* err may be NULL: a message for this function to read back */
    if (!err)
        err = &scratch;
    if (!cr || !def || !dest)
        return nt_error_set(err, NT_ERR_INPUT, "nt_plot_figure_draw_frame: %s is NULL",
                            !cr    ? "cr"
                            : !def ? "def"
                                   : "dest");
    memset(dest, 0, sizeof *dest);
    if (def->panel_count < 1 || def->panel_count > 8 || !def->panels)
        return nt_error_set(err, NT_ERR_INPUT, "figure: 1 to 8 panels (got %d)", def->panel_count);
    nt_plot_canvas c;
    region_canvas(&c, cr, width, height);
    if (nt_plot_fonts_load(&c, err) != NT_OK)
        return err->code;
    cairo_save(cr);
    nt_result r = draw_frame_layer(&c, def, true, dest);
    nt_plot_fonts_release(&c);
    cairo_restore(cr);
    if (r != NT_OK)
        return nt_error_set(err, NT_ERR_INPUT, "figure: %g x %g is too small for %d panels", width, height,
                            def->panel_count);
    return NT_OK;
}

void nt_plot_figure_draw_data(struct _cairo *cr, double width, double height, const nt_plot_figure_def *def,
                              const nt_plot_figure_layout *layout, double x_limit, bool cursor)
{
    if (!cr || !def || !layout)
        return;
    nt_plot_canvas c;
    region_canvas(&c, cr, width, height);
    cairo_save(cr);
    draw_data_layer(&c, def, layout, x_limit, cursor);
    cairo_restore(cr);
}

nt_result nt_plot_figure_write(const nt_plot_figure_def *def, const char *path, nt_error *err)
{
    if (!def || !path)
        return nt_error_set(err, NT_ERR_INPUT, "nt_plot_figure_write: %s is NULL", !def ? "def" : "path");
    nt_plot_format format;
    nt_result r = nt_plot_format_from_path(path, &format, err);
    if (r != NT_OK)
        return r;
    if (def->panel_count < 1 || def->panel_count > 8 || !def->panels)
        return nt_error_set(err, NT_ERR_INPUT, "%s: a figure needs 1 to 8 panels (got %d)", path, def->panel_count);
    double w = def->width, h = def->height;
    default_size(format, &w, &h);
    nt_plot_canvas c;
    r = nt_plot_canvas_open(&c, path, w, h, err);
    if (r != NT_OK)
        return r;
    if (def->theme == NT_PLOT_THEME_DARK) {
        /* the page itself (a figure in a video frame lets the frame show through instead) */
        nt_plot_set_color(c.cr, nt_plot_background(def->theme));
        cairo_paint(c.cr);
    }
    nt_plot_figure_layout lay;
    if (draw_frame_layer(&c, def, true, &lay) != NT_OK) {
        nt_plot_canvas_abort(&c);
        return nt_error_set(err, NT_ERR_INPUT, "%s: %g x %g is too small for %d panels", path, w, h, def->panel_count);
    }
    draw_data_layer(&c, def, &lay, INFINITY, false);
    return nt_plot_canvas_commit(&c, err);
}
