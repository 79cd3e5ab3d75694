/* nutate — the frame's text, shaped by Pango (src/core/text.c) and drawn with Cairo. */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cairo.h>

#include "nutate/overlay.h"
#include "overlay_internal.h"
#include "text.h"

/* ---------------------------------------------------------------- overlay */

typedef struct title_fit {
    int lines;
    double size;         /* px */
    size_t cut;          /* the plain text's byte where line 2 starts (after the space) */
    double room1, room2; /* px: each line's ellipsis width (0: none) */
} title_fit;

struct nt_overlay {
    nt_theme theme;     /* the last pane's: the progress bar follows it */
    nt_text *text;      /* Pango: shapes, measures and caches every text of the frame */
    unsigned pen_flags; /* the text style set_font chose: NT_TEXT_BOLD, NT_TEXT_MARKUP */
    double pen_size;    /* px */
    /* The last title fitted, its size and room, and the fit: the header is measured several
     * times a frame with the same title and room (which hold for the whole run). */
    struct title_memo {
        char title[2 * NT_TEXT_MAX + 8];
        double size, room1, room2;
        title_fit fit;
    } last_title;
    /* The layout's notes already logged (FNV-1a of the text), so each is said once. */
    uint64_t said[16];
    int said_n;
    nt_overlay_box keep_clear[NT_OVERLAY_MAX_KEEP_CLEAR]; /* px, canvas: nt_overlay_keep_clear's */
    int keep_clear_n;
};

nt_result nt_overlay_keep_clear(nt_overlay *ov, const nt_overlay_box *boxes, int count, nt_error *err)
{
    if (!ov || (!boxes && count > 0))
        return nt_error_set(err, NT_ERR_INPUT, "nt_overlay_keep_clear: %s is NULL", !ov ? "ov" : "boxes");
    ov->keep_clear_n = 0;
    for (int i = 0; i < count && i < NT_OVERLAY_MAX_KEEP_CLEAR; i++)
        ov->keep_clear[ov->keep_clear_n++] = boxes[i];
    return NT_OK;
}

/* Logs a note of the overlay layout's (what it folded or left out) once per overlay and pane. */
static void say_once(nt_overlay *ov, const nt_overlay_pane *p, nt_log_level level, const char *why)
{
    if (!why[0])
        return;
    uint64_t h = 1469598103934665603ull;
    for (const char *c = why; *c; c++)
        h = (h ^ (unsigned char)*c) * 1099511628211ull;
    const char *name = p->scenario->name[0] ? p->scenario->name : p->scenario->title;
    for (const char *c = name; *c; c++)
        h = (h ^ (unsigned char)*c) * 1099511628211ull;
    for (int i = 0; i < ov->said_n; i++)
        if (ov->said[i] == h)
            return;
    ov->said[ov->said_n++ % 16] = h;
    if (ov->said_n > 16)
        ov->said_n = 16;
    nt_log(level, "%s: %s", name, why);
}

nt_overlay_def nt_overlay_def_default(void)
{
    return (nt_overlay_def){ .font_path = NULL, .bold_font_path = NULL };
}

nt_result nt_overlay_create(const nt_overlay_def *def, nt_overlay **out, nt_error *err)
{
    if (!out)
        return nt_error_set(err, NT_ERR_INPUT, "nt_overlay_create: %s is NULL", "out");
    *out = NULL;
    nt_overlay *ov = calloc(1, sizeof *ov);
    if (!ov)
        return nt_error_set(err, NT_ERR_NOMEM, "overlay: out of memory");
    nt_result r = nt_text_create(def ? def->font_path : NULL, def ? def->bold_font_path : NULL, &ov->text, err);
    if (r != NT_OK) {
        free(ov);
        return r;
    }
    ov->pen_size = 12.0;
    *out = ov;
    return NT_OK;
}

void nt_overlay_destroy(nt_overlay *ov)
{
    if (!ov)
        return;
    nt_text_destroy(ov->text);
    free(ov);
}

/* The public NT_OVERLAY_TEXT_* flags as the engine's. */
static unsigned text_flags(unsigned f)
{
    return (f & NT_OVERLAY_TEXT_BOLD ? NT_TEXT_BOLD : 0u) | (f & NT_OVERLAY_TEXT_MARKUP ? NT_TEXT_MARKUP : 0u);
}

/* The style of the texts that follow: flags NT_TEXT_BOLD, NT_TEXT_MARKUP; size px. */
static void set_font(nt_overlay *ov, unsigned flags, double size)
{
    ov->pen_flags = flags;
    ov->pen_size = size;
}

static void rgb(cairo_t *cr, nt_color c, double alpha)
{
    cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a * alpha);
}

/* s in the pen's style, ended with "…" past max_w px (0: no limit). */
static PangoLayout *pen_layout(nt_overlay *ov, const char *s, double max_w)
{
    return nt_text_layout(ov->text, s, ov->pen_size, ov->pen_flags, max_w, 0, 0);
}

static double text_width(nt_overlay *ov, const char *s)
{
    nt_text_extents e;
    nt_text_layout_extents(pen_layout(ov, s, 0.0), &e);
    return e.width;
}

/* s in the pen's style with its baseline's left end at (x, y), in the context's source. */
static void show(cairo_t *cr, nt_overlay *ov, double x, double y, const char *s)
{
    nt_text_show(cr, pen_layout(ov, s, 0.0), x, y);
}

/* A layout with a dark halo, so it reads on the hull as well as on the background: the glyphs
 * drawn dark at eight offsets around the spot, then in colour on top. Showing a laid-out text
 * composites cached glyph masks, several times cheaper than stroking the glyphs' outlines. */
static void outlined_layout(cairo_t *cr, PangoLayout *l, nt_color halo, double x, double y, nt_color c, double outline)
{
    double o = fmax(0.75, 0.5 * outline);
    cairo_set_source_rgba(cr, halo.r, halo.g, halo.b, halo.a);
    for (int k = 0; k < 8; k++) {
        double a = k * 0.785398163397448;
        nt_text_show(cr, l, x + o * cos(a), y + o * sin(a));
    }
    rgb(cr, c, 1.0);
    nt_text_show(cr, l, x, y);
}

static void outlined_text(cairo_t *cr, nt_overlay *ov, nt_color halo, double x, double y, const char *s, nt_color c,
                          double outline)
{
    outlined_layout(cr, pen_layout(ov, s, 0.0), halo, x, y, c, outline);
}

/* Shrinks the pen (down to 70 %) until s fits max_w px; what still does not fit is ended with
 * "…" by Pango. Returns the layout, and its width in *w. */
static PangoLayout *fit_text(nt_overlay *ov, unsigned flags, double size, const char *s, double max_w, double *w)
{
    set_font(ov, flags, size);
    double w0 = text_width(ov, s);
    PangoLayout *l = NULL;
    if (w0 <= max_w) {
        l = pen_layout(ov, s, 0.0);
    } else {
        set_font(ov, flags, fmax(fmin(size, 9.0), fmax(0.7 * size, size * max_w / w0))); /* never under 9 px */
        l = pen_layout(ov, s, text_width(ov, s) > max_w ? max_w : 0.0);
    }
    nt_text_extents e;
    nt_text_layout_extents(l, &e);
    *w = e.width;
    return l;
}

/* The title in what room there is: as it is; else one size step smaller (85 %); else two lines
 * at that size, broken at the last space that lets the first line fit room1 (the second may
 * use room2, the pane's width below the time); only then cut with "…". Titles are Pango markup
 * (drawn as written when they are not): the break is a byte of the plain text, each line keeps
 * its part of the markup's attributes. Sets h's lines as ranges of the plain text. */

static void fit_title_now(nt_overlay *ov, double size, const char *in, double room1, double room2, title_fit *f)
{
    const unsigned flags = NT_TEXT_BOLD | NT_TEXT_MARKUP;
    *f = (title_fit){ .lines = 1, .size = size };
    set_font(ov, flags, size);
    if (text_width(ov, in) <= room1)
        return;
    double s2 = fmax(fmin(size, 9.0), 0.85 * size); /* never under 9 px */
    f->size = s2;
    set_font(ov, flags, s2);
    if (text_width(ov, in) <= room1)
        return;
    char plain[2 * NT_TEXT_MAX + 8];
    snprintf(plain, sizeof plain, "%s", nt_text_plain(ov->text, in, flags));
    /* A break before "(" reads best ("Retrograde precession / (oblate body, C > A)"). */
    size_t len = strlen(plain), cut = 0, paren = 0;
    for (size_t i = 1; i < len; i++) {
        if (plain[i] != ' ')
            continue;
        nt_text_extents e;
        nt_text_layout_extents(nt_text_layout(ov->text, in, s2, flags, 0.0, 0, i), &e);
        if (e.width > room1)
            break;
        cut = i;
        if (plain[i + 1] == '(')
            paren = i;
    }
    if (paren > 0)
        cut = paren;
    if (cut == 0) {
        f->room1 = room1;
        return;
    }
    f->lines = 2;
    f->cut = cut + 1;
    f->room1 = room1;
    f->room2 = room2;
}

static void fit_title(nt_overlay *ov, double size, const char *in, double room1, double room2, title_fit *f)
{
    struct title_memo *m = &ov->last_title;
    if (m->size != size || m->room1 != room1 || m->room2 != room2 || strcmp(m->title, in) != 0) {
        fit_title_now(ov, size, in, room1, room2, &m->fit);
        snprintf(m->title, sizeof m->title, "%s", in);
        m->size = size;
        m->room1 = room1;
        m->room2 = room2;
    }
    *f = m->fit;
}

/* Line i (0, 1) of a fitted title. */
static PangoLayout *title_line(nt_overlay *ov, const char *title, const title_fit *f, int i)
{
    const unsigned flags = NT_TEXT_BOLD | NT_TEXT_MARKUP;
    if (f->lines == 1)
        return nt_text_layout(ov->text, title, f->size, flags, f->room1, 0, 0);
    size_t len = strlen(nt_text_plain(ov->text, title, flags));
    return i == 0 ? nt_text_layout(ov->text, title, f->size, flags, f->room1, 0, f->cut - 1)
                  : nt_text_layout(ov->text, title, f->size, flags, f->room2, f->cut, len);
}

/* The legend's rows: what the pane shows, most important first (the cones' rows are the first
 * to go when there is no room). */
enum { LEGEND_ROWS = 7 };
typedef struct legend_row {
    const char *sym;
    const char *text;
    int kind;
} legend_row;

static int legend_rows(const nt_overlay_pane *p, legend_row *rows)
{
    const nt_view_def *v = &p->scenario->view;
    bool lvlh = p->layout && p->layout->lvlh; /* no h, omega there; a dashed local vertical */
    bool orbit = p->layout && p->layout->camera_kind == NT_VIEW_CAMERA_ORBIT; /* no h, omega either */
    const nt_scene *sc = p->scene;
    bool cones = v->show_cones && sc && !lvlh;
    bool contact = cones && sc->cones[NT_CONE_BODY].shown && sc->cones[NT_CONE_SPACE].shown;
    struct {
        bool on;
        legend_row row;
    } all[LEGEND_ROWS] = {
        { v->show_h && !lvlh && !orbit, { "h", "angular momentum", 0 } },
        { v->show_omega && !lvlh && !orbit,
          { "\xcf\x89", contact ? "angular velocity (line of contact)" : "angular velocity", 1 } },
        { v->show_axes, { "x y z", "body axes", 2 } },
        { lvlh, { "", "local vertical", 3 } },
        { cones && sc->cones[NT_CONE_BODY].shown, { "", "body cone (half-angle \xce\xb3)", 4 + NT_CONE_BODY } },
        { cones && sc->cones[NT_CONE_SPACE].shown,
          { "", "space cone (|\xce\xb3 \xe2\x88\x92 \xce\xb8|)", 4 + NT_CONE_SPACE } },
        { cones && sc->cones[NT_CONE_NUTATION].shown, { "", "nutation cone (\xce\xb8)", 4 + NT_CONE_NUTATION } },
    };
    int n = 0;
    for (int i = 0; i < LEGEND_ROWS; i++)
        if (all[i].on)
            rows[n++] = all[i].row;
    return n;
}

/* One legend row with its baseline's left end at (x, y): a swatch, the symbol, the words.
 * With draw false only measured. Returns its width, px. */
static double legend_row_draw(cairo_t *cr, nt_overlay *ov, const nt_palette *pal, const legend_row *r, double x,
                              double y, double k, double fs, bool draw)
{
    double sw = 22.0 * k;
    double cy = y - 0.33 * fs;
    if (draw) {
        cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
        cairo_set_line_width(cr, fmax(1.5, 3.0 * k));
    }
    if (!draw) {
    } else if (r->kind < 2) {
        rgb(cr, r->kind == 0 ? pal->h : pal->omega, 1.0);
        cairo_move_to(cr, x, cy);
        cairo_line_to(cr, x + sw, cy);
        cairo_stroke(cr);
    } else if (r->kind >= 4) {
        /* A small cone seen from the side: apex left, rim an ellipse at the right. */
        nt_color c = pal->cone[r->kind - 4];
        double hh = 0.42 * fs;
        cairo_set_line_width(cr, fmax(1.0, 1.6 * k));
        cairo_move_to(cr, x, cy);
        cairo_line_to(cr, x + sw, cy - hh);
        cairo_line_to(cr, x + sw, cy + hh);
        cairo_close_path(cr);
        rgb(cr, c, 0.30);
        cairo_fill_preserve(cr);
        rgb(cr, c, 1.0);
        cairo_stroke(cr);
        cairo_save(cr);
        cairo_translate(cr, x + sw, cy);
        cairo_scale(cr, 0.32 * hh, hh);
        cairo_arc(cr, 0, 0, 1.0, 0, 2.0 * NT_PI);
        cairo_restore(cr);
        cairo_stroke(cr);
    } else if (r->kind == 3) {
        cairo_set_source_rgba(cr, 0.70, 0.78, 0.92, 0.8);
        cairo_set_line_width(cr, fmax(1.0, 1.5 * k));
        for (int a = 0; a < 3; a++) {
            cairo_move_to(cr, x + a * sw / 3.0, cy);
            cairo_line_to(cr, x + (a + 0.55) * sw / 3.0, cy);
        }
        cairo_stroke(cr);
    } else {
        for (int a = 0; a < 3; a++) {
            rgb(cr, pal->axis[a], 1.0);
            cairo_move_to(cr, x + a * sw / 3.0, cy);
            cairo_line_to(cr, x + (a + 0.7) * sw / 3.0, cy);
            cairo_stroke(cr);
        }
    }
    double tx = x + sw + 8.0 * k;
    if (r->kind < 2) {
        set_font(ov, NT_TEXT_BOLD, fs);
        if (draw)
            outlined_text(cr, ov, pal->halo, tx, y, r->sym, r->kind == 0 ? pal->h : pal->omega, 2.0 * k);
        tx += text_width(ov, r->sym) + 0.4 * fs;
    } else if (r->kind == 2) {
        for (int a = 0; a < 3; a++) {
            const char *s = a == 0 ? "x" : (a == 1 ? "y" : "z");
            set_font(ov, NT_TEXT_BOLD, fs);
            if (draw)
                outlined_text(cr, ov, pal->halo, tx, y, s, pal->axis[a], 2.0 * k);
            tx += text_width(ov, s) + 0.25 * fs;
        }
        tx += 0.15 * fs;
    }
    set_font(ov, 0, fs);
    if (draw)
        outlined_text(cr, ov, pal->halo, tx, y, r->text, pal->text, 2.0 * k);
    return tx + text_width(ov, r->text) - x;
}

/* The width (px) draw_rpy's line takes at fs: three names, three slots, two gaps. */
static double rpy_width(nt_overlay *ov, double fs)
{
    set_font(ov, 0, fs);
    return text_width(ov, "roll") + text_width(ov, "pitch") + text_width(ov, "yaw") + 3.0 * 0.2 * fs +
           3.0 * text_width(ov, "+00.0\xc2\xb0") + 2.0 * fs;
}

/* Roll, pitch and yaw (rad) in degrees, each number right-aligned in a slot as wide as
 * "+00.0°", so the line holds still while the values change. */
static void draw_rpy(cairo_t *cr, nt_overlay *ov, const nt_palette *pal, double x, double y, nt_vec3 rpy, double fs,
                     nt_color c, double k)
{
    static const char *names[3] = { "roll", "pitch", "yaw" };
    set_font(ov, 0, fs);
    double slot = text_width(ov, "+00.0\xc2\xb0"), gap = 1.0 * fs;
    for (int i = 0; i < 3; i++) {
        char num[32];
        snprintf(num, sizeof num, "%+.1f\xc2\xb0", nt_vec3_get(rpy, i) * 180.0 / NT_PI);
        outlined_text(cr, ov, pal->halo, x, y, names[i], c, 2.5 * k + 0.5);
        x += text_width(ov, names[i]) + 0.2 * fs;
        outlined_text(cr, ov, pal->halo, x + slot - text_width(ov, num), y, num, pal->text, 2.5 * k + 0.5);
        x += slot + gap;
    }
}

/* The parameter box, bottom right: the closed forms of the axisymmetric motion at t = 0
 * (include/nutate/analytic.h, nt_axisym_analyze, as `nutate info` prints them), one a row,
 * the name left, the value right-aligned. */
static void param_box(cairo_t *cr, nt_overlay *ov, const nt_overlay_pane *p, const nt_palette *pal, double k, double fs,
                      double x0, double y0, bool draw, double *w_out, double *h_out)
{
    const nt_scene_layout *l = p->layout;
    if (!l) { /* only a pane with the closed forms has a box (the layout decides) */
        *w_out = *h_out = 0.0;
        return;
    }
    const nt_axisym_motion *mo = &l->motion;
    double A = l->moment_transverse, C = l->moment_axial;
    char val[7][48];
    const char *names[7] = {
        "A", "C", "C/A", "n", "\xce\xbb = (C \xe2\x88\x92 A)/A \xc2\xb7 n", "\xcf\x86\xcc\x87 = |h|/A", NULL
    };
    snprintf(val[0], sizeof val[0], "%.3g kg m\xc2\xb2", A);
    snprintf(val[1], sizeof val[1], "%.3g kg m\xc2\xb2", C);
    snprintf(val[2], sizeof val[2], "%.3f", A > 0.0 ? C / A : 0.0);
    snprintf(val[3], sizeof val[3], "%.3f rad/s", mo->spin);
    /* U+2212 for the sign: a hyphen reads as a dash next to a number. */
    snprintf(val[4], sizeof val[4], "%s%.3f rad/s", mo->body_rate < 0.0 ? "\xe2\x88\x92" : "", fabs(mo->body_rate));
    snprintf(val[5], sizeof val[5], "%.3f rad/s", mo->precession_rate);
    snprintf(val[6], sizeof val[6], "%s precession",
             mo->type == NT_PRECESSION_DIRECT       ? "direct"
             : mo->type == NT_PRECESSION_RETROGRADE ? "retrograde"
                                                    : "no");
    set_font(ov, 0, fs);
    double name_w = 0.0, val_w = 0.0;
    for (int i = 0; i < 6; i++) {
        name_w = fmax(name_w, text_width(ov, names[i]));
        val_w = fmax(val_w, text_width(ov, val[i]));
    }
    set_font(ov, NT_TEXT_BOLD, fs);
    double last_w = text_width(ov, val[6]);
    double pad = 0.6 * fs, gap = 1.0 * fs, line = 1.38 * fs;
    double w = fmax(name_w + gap + val_w, last_w) + 2.0 * pad, h = 7.0 * line + 0.9 * pad;
    *w_out = w;
    *h_out = h;
    if (!draw)
        return;
    double rr = 0.4 * fs;
    nt_overlay_rounded_rect(cr, x0, y0, w, h, rr);
    rgb(cr, pal->panel, 1.0);
    cairo_fill_preserve(cr);
    rgb(cr, pal->panel_edge, 1.0);
    cairo_set_line_width(cr, fmax(1.0, 1.2 * k));
    cairo_stroke(cr);
    double y = y0 + pad + 0.85 * fs;
    set_font(ov, 0, fs);
    for (int i = 0; i < 6; i++, y += line) {
        rgb(cr, pal->text_dim, 1.0);
        show(cr, ov, x0 + pad, y, names[i]);
        rgb(cr, pal->text, 1.0);
        show(cr, ov, x0 + w - pad - text_width(ov, val[i]), y, val[i]);
    }
    set_font(ov, NT_TEXT_BOLD, fs);
    rgb(cr, mo->type == NT_PRECESSION_RETROGRADE ? pal->cone[NT_CONE_BODY] : pal->cone[NT_CONE_SPACE], 1.0);
    show(cr, ov, x0 + pad, y, val[6]);
}

static double label_font_size(const nt_overlay_pane *p)
{
    return fmax(10.0, 24.0 * p->height / 720.0);
}

/* Where the header's text goes: the time, the title in one or two lines, the subtitle. */
typedef struct header_metrics {
    char time[64];
    char title[2 * NT_TEXT_MAX + 8];   /* markup: the scenario's title, else its name escaped */
    title_fit fit;                     /* its lines and size */
    double time_w, base, line2, sub_y; /* px; base (title and time), line2 (the title's second line)
                                         * and sub_y are canvas baselines */
    double time_base;                  /* px, canvas: the time's baseline (base, or a line above) */
    double bottom;                     /* px, canvas y: below the subtitle's descenders and outline */
} header_metrics;

static void measure_header(nt_overlay *ov, const nt_overlay_pane *p, header_metrics *h)
{
    double k = p->height / 720.0;
    double title_fs = fmax(10.0, 26.0 * k), sub_fs = fmax(9.0, 17.0 * k), m = fmax(5.0, 18.0 * k);
    /* The title's room is what the widest time text of the run leaves (the one at its end:
     * DejaVu's digits share one advance), so the title does not rewrap when t gains a digit
     * and the header band the camera keeps free holds for the whole video. */
    nt_overlay_pane last = *p;
    last.t = fmax(p->t, p->duration);
    nt_overlay_time_text(&last, h->time, sizeof h->time);
    set_font(ov, 0, sub_fs * 1.15);
    double widest = text_width(ov, h->time);
    nt_overlay_time_text(p, h->time, sizeof h->time);
    h->time_w = text_width(ov, h->time);
    h->base = p->y + m + title_fs * 0.8;
    if (p->scenario->title[0])
        snprintf(h->title, sizeof h->title, "%s", p->scenario->title);
    else
        nt_markup_escape(p->scenario->name, h->title, sizeof h->title);
    double room = p->width - 3.0 * m - fmax(widest, h->time_w);
    bool own_line = room < 0.4 * (p->width - 2.0 * m);
    if (own_line) {
        /* A pane too narrow for the title beside the time: the time on a line of its own above. */
        h->time_base = p->y + m + 0.8 * 1.15 * sub_fs;
        h->base = h->time_base + 0.45 * sub_fs + 0.8 * title_fs;
        room = p->width - 2.0 * m;
    }
    fit_title(ov, title_fs, h->title, room, p->width - 2.0 * m, &h->fit);
    /* Markup may make the title taller than its size (<big>, <span size=...>): its ink stays
     * inside the frame, its second line below the first, the subtitle below both. Titles of
     * one size keep the spacing the layout always had (1.15 sizes, subtitle 1.5 sub_fs). */
    nt_text_extents e1, e2 = { 0 };
    nt_text_layout_extents(title_line(ov, h->title, &h->fit, 0), &e1);
    if (h->fit.lines == 2)
        nt_text_layout_extents(title_line(ov, h->title, &h->fit, 1), &e2);
    h->base = fmax(h->base, p->y + 0.5 * m - e1.ink_y0);
    if (!own_line)
        h->time_base = h->base;
    h->line2 = h->base + fmax(1.15 * h->fit.size, e1.ink_y1 - e2.ink_y0 + 0.1 * h->fit.size);
    double last_base = h->fit.lines == 2 ? h->line2 : h->base;
    double ink_bottom = last_base + (h->fit.lines == 2 ? e2.ink_y1 : e1.ink_y1);
    h->sub_y = fmax(last_base + 1.5 * sub_fs, ink_bottom + 0.9 * sub_fs);
    /* DejaVu's descent is 0.24 em; the roll/pitch/yaw line is 1.1 x sub_fs; plus the outline. */
    h->bottom = h->sub_y + 0.24 * 1.1 * sub_fs + 2.5 * k + 0.5;
}

double nt_overlay_header_bottom(nt_overlay *ov, const nt_overlay_pane *p)
{
    if (!ov || !p || !p->scenario)
        return 0.0;
    header_metrics hm;
    measure_header(ov, p, &hm);
    return hm.bottom - p->y;
}

double nt_overlay_footer_height(const nt_overlay_pane *p)
{
    if (!p)
        return NAN;
    double k = p->height / 720.0;
    /* The legend's block reaches 12 % up at 720 px; below 300 px there is no legend, only the
     * progress bar (fmax(3, 6 k) px) and the pane's margin. */
    if (p->height >= 300 && p->width >= 280) {
        /* With the cones' three rows the legend is taller than that: the band takes it all
         * (legend(): rows 1.45 fs apart above a 28 k margin, fs = 16 k, plus the ascent). */
        const nt_scene_layout *l = p->layout;
        const nt_view_def *v = p->scenario ? &p->scenario->view : NULL;
        double band = 0.12 * p->height;
        if (l && v && !l->lvlh && l->has_motion && v->show_cones) {
            int rows = v->show_h + v->show_omega + v->show_axes + 3;
            double fs = fmax(9.0, 16.0 * k);
            band = fmax(band, 28.0 * k + (rows - 1) * 1.45 * fs + 1.1 * fs);
        }
        /* The parameter box (param_box: seven rows 1.38 fs apart and its padding), when shown. */
        if (l && v && !l->lvlh && l->has_motion && v->show_params) {
            double fs = fmax(9.0, 14.5 * k);
            band = fmax(band, fmax(14.0, 28.0 * k) - 0.35 * fs + 7.0 * 1.38 * fs + 0.54 * fs);
        }
        return band;
    }
    return fmax(3.0, 6.0 * k) + fmax(5.0, 18.0 * k);
}

void nt_overlay_safe_area(nt_overlay *ov, const nt_overlay_pane *p, nt_scene_safe_area *dest)
{
    if (!ov || !p || !dest)
        return;
    double hgt = p->height > 0 ? p->height : 1;
    /* 12 % as before at full size, more when the header is taller; a gap of a third of the
     * label size so arrow tips do not touch the subtitle. */
    double gap = 0.35 * label_font_size(p);
    dest->top = fmax(0.12, (nt_overlay_header_bottom(ov, p) + gap) / hgt);
    dest->bottom = fmax(0.0, nt_overlay_footer_height(p) / hgt);
}

/* The overlay's boxes at the pane's bottom, laid out together so that none overlaps or clips
 * another: the legend at the left (in one column, or two when one would take more than a third
 * of the pane's height), at the right the parameter box with the wheels' speeds above it. When
 * they do not fit side by side the least important goes first: the parameter box, then the
 * wheels' speeds, then the legend's cone rows, then the legend; the line `why` says what went. */
typedef struct overlay_plan {
    double k, legend_fs, params_fs, line;
    legend_row rows[LEGEND_ROWS];
    int rows_n, cols, per_col; /* legend rows drawn, columns, rows in the first column */
    double col_x[2], first_y;  /* px: columns' left edges, the first row's baseline */
    bool legend, params, wheels;
    bool small; /* a pane under 280 x 300 px: none of them, by rule */
    char wheel_text[NT_MAX_WHEELS * 40];
    int wheel_rows;
    double wheel_right, wheel_last_y;                  /* px: right edge, last row's baseline */
    nt_overlay_box legend_box, params_box, wheels_box; /* px, canvas; x0 > x1 when not drawn */
} overlay_plan;

static double legend_width(nt_overlay *ov, const nt_palette *pal, const overlay_plan *o, int from, int to)
{
    double w = 0.0;
    for (int i = from; i < to; i++)
        w = fmax(w, legend_row_draw(NULL, ov, pal, &o->rows[i], 0.0, 0.0, o->k, o->legend_fs, false));
    return w;
}

static void plan_overlay(nt_overlay *ov, const nt_overlay_pane *p, overlay_plan *o, char *why, size_t why_n)
{
    memset(o, 0, sizeof *o);
    why[0] = '\0';
    const nt_palette *pal = nt_palette_of(p->layout ? p->layout->theme : NT_THEME_DARK);
    double k = p->height / 720.0;
    o->k = k;
    o->legend_fs = fmax(9.0, 16.0 * k);
    o->params_fs = fmax(9.0, 14.5 * k);
    o->line = 1.45 * o->legend_fs;
    nt_overlay_box none = { 1, 0, 0, 0 };
    o->legend_box = o->params_box = o->wheels_box = none;
    double mx = fmax(6.0, 16.0 * k), gap = fmax(8.0, 1.2 * o->legend_fs);
    double bottom = p->y + p->height - fmax(14.0, 28.0 * k); /* the last row's baseline, above the bar */
    double room = p->width - 2.0 * mx, max_h = p->height / 3.0;
    int all = legend_rows(p, o->rows);
    bool want_params = p->layout && p->layout->has_motion && !p->layout->lvlh && p->scenario->view.show_params;
    bool want_wheels = nt_overlay_wheel_lines(p, o->wheel_text, sizeof o->wheel_text) > 0;
    if (p->height < 300 || p->width < 280) {
        /* Text of 9 px and more leaves no room for the geometry in a smaller pane. */
        o->small = true;
        if (all > 0 || want_params || want_wheels)
            snprintf(why, why_n,
                     "%dx%d px: the legend%s left out (a pane under 280x300 px keeps its room for the view)", p->width,
                     p->height, want_params ? ", the parameter box" : "");
        return;
    }
    /* The right column's boxes. */
    double pw = 0.0, ph = 0.0, ww = 0.0, wh = 0.0;
    if (want_params)
        param_box(NULL, ov, p, pal, k, o->params_fs, 0.0, 0.0, false, &pw, &ph);
    if (want_wheels) {
        set_font(ov, 0, o->legend_fs);
        o->wheel_rows = 1;
        char tmp[sizeof o->wheel_text];
        snprintf(tmp, sizeof tmp, "%s", o->wheel_text);
        for (char *c = tmp; c && *c;) {
            char *e = strchr(c, '\n');
            if (e) {
                *e = '\0';
                o->wheel_rows++;
            }
            ww = fmax(ww, text_width(ov, c));
            c = e ? e + 1 : NULL;
        }
        wh = (o->wheel_rows - 1) * o->line + 1.05 * o->legend_fs;
    }
    /* A legend wider than the pane on its own is set smaller first (text scales, never under 9 px). */
    for (int it = 0; it < 3 && all > 0; it++) {
        double lw = legend_width(ov, pal, o, 0, all);
        if (lw <= room || o->legend_fs <= 9.0)
            break;
        o->legend_fs = fmax(9.0, o->legend_fs * 0.98 * room / lw);
        o->line = 1.45 * o->legend_fs;
    }
    /* Configurations, most complete first: legend rows kept, columns, parameter box, wheels. */
    int core_rows = 0;
    for (int i = 0; i < all; i++)
        core_rows += o->rows[i].kind < 4;
    struct {
        int rows, cols;
        bool params, wheels;
    } tries[] = {
        { all, 1, true, true },         { all, 2, true, true },         { all, 1, false, true },
        { all, 2, false, true },        { all, 1, false, false },       { all, 2, false, false },
        { core_rows, 1, false, false }, { core_rows, 2, false, false }, { 0, 1, false, false },
    };
    for (int t = 0; t < (int)(sizeof tries / sizeof tries[0]); t++) {
        int n = tries[t].rows, cols = n > 1 ? tries[t].cols : 1;
        int per = (n + cols - 1) / cols;
        double lw = n == 0      ? 0.0
                    : cols == 1 ? legend_width(ov, pal, o, 0, n)
                                : legend_width(ov, pal, o, 0, per) + gap + legend_width(ov, pal, o, per, n);
        double lh = n == 0 ? 0.0 : (per - 1) * o->line + 1.05 * o->legend_fs;
        bool p_on = want_params && tries[t].params, w_on = want_wheels && tries[t].wheels;
        double rw = fmax(p_on ? pw : 0.0, w_on ? ww : 0.0);
        double rh = (p_on ? ph : 0.0) + (w_on ? wh + (p_on ? 0.6 * o->legend_fs : 0.0) : 0.0);
        bool fits = lw + (lw > 0.0 && rw > 0.0 ? gap : 0.0) + rw <= room && lh <= max_h && rh <= 0.5 * p->height;
        /* Two columns only when one would be too tall; a dropped box only when it is wanted. */
        if (tries[t].cols == 2 && n > 1 && (n - 1) * o->line + 1.05 * o->legend_fs <= max_h)
            fits = false;
        if (fits) {
            o->rows_n = n;
            o->cols = cols;
            o->per_col = per;
            o->legend = n > 0;
            o->params = p_on;
            o->wheels = w_on;
            double x = p->x + mx;
            o->col_x[0] = x;
            o->col_x[1] = x + legend_width(ov, pal, o, 0, per) + gap;
            o->first_y = bottom - (per - 1) * o->line;
            if (o->legend)
                o->legend_box = (nt_overlay_box){ x, o->first_y - 0.8 * o->legend_fs, x + lw,
                                                  bottom + 0.25 * o->legend_fs };
            double right = p->x + p->width - mx, ybot = bottom + 0.35 * o->params_fs;
            if (p_on) {
                o->params_box = (nt_overlay_box){ right - pw, ybot - ph, right, ybot };
                ybot -= ph + 0.6 * o->legend_fs;
            }
            if (w_on) {
                o->wheel_right = right;
                o->wheel_last_y = p_on ? ybot - 0.25 * o->legend_fs : bottom;
                o->wheels_box = (nt_overlay_box){ right - ww,
                                                  o->wheel_last_y - (o->wheel_rows - 1) * o->line - 0.8 * o->legend_fs,
                                                  right, o->wheel_last_y + 0.25 * o->legend_fs };
            }
            break;
        }
    }
    /* What the picture lost, said once (the caller logs it). */
    char lost[160] = "";
    size_t u = 0;
    if (want_params && !o->params)
        u += (size_t)snprintf(lost + u, sizeof lost - u, "%sthe parameter box", u ? ", " : "");
    if (want_wheels && !o->wheels)
        u += (size_t)snprintf(lost + u, sizeof lost - u, "%sthe wheels' speeds", u ? ", " : "");
    if (o->rows_n < all && o->rows_n > 0)
        u += (size_t)snprintf(lost + u, sizeof lost - u, "%sthe legend's cone rows", u ? ", " : "");
    if (all > 0 && o->rows_n == 0)
        u += (size_t)snprintf(lost + u, sizeof lost - u, "%sthe legend", u ? ", " : "");
    if (u > 0)
        snprintf(why, why_n, "%dx%d px: %s left out (no room beside the rest%s)", p->width, p->height, lost,
                 o->cols == 2 ? "; the legend in two columns" : "");
    else if (o->cols == 2)
        snprintf(why, why_n, "%dx%d px: the legend in two columns (one would take over a third of the height)",
                 p->width, p->height);
}

/* What labels keep clear of beside the scene: the overlay's boxes and the pane's keep_clear
 * (nt_overlay_keep_clear's). Returns the count put in dest. */
static int keep_clear_of(nt_overlay *ov, const overlay_plan *plan, nt_overlay_box *dest)
{
    int n = 0;
    dest[n++] = plan->legend_box;
    dest[n++] = plan->params_box;
    dest[n++] = plan->wheels_box;
    for (int i = 0; i < ov->keep_clear_n; i++)
        dest[n++] = ov->keep_clear[i];
    return n;
}

typedef struct label_place {
    bool drawn, leader;
    unsigned flags;     /* NT_TEXT_BOLD for symbols, NT_TEXT_MARKUP for annotations */
    double x, y, size;  /* px: baseline start, font size */
    double ax, ay;      /* px: the anchor, where a leader line ends */
    nt_overlay_box box; /* px: Pango's logical box (advance x line height) */
    int crossings;      /* arrow shafts its box crosses (0 unless no spot was clear) */
} label_place;

/* The labels, placed by the label placer (overlay_labels.c) clear of each other, the arrow
 * shafts, the overlay's own boxes (extra, may be NULL) and the frame's edges, below the header.
 * Short symbols (h, ω) bold at label_fs, words smaller and regular, never under 9 px. */
static int place_labels(nt_overlay *ov, const nt_overlay_pane *p, double label_fs, const nt_overlay_box *extra,
                        int extra_n, label_place *lp)
{
    const nt_scene *sc = p->scene;
    int n = sc->label_count < NT_SCENE_MAX_LABELS ? sc->label_count : NT_SCENE_MAX_LABELS;
    header_metrics hm;
    measure_header(ov, p, &hm);
    nt_ov_obstacles obs = { 0 };
    nt_ov_obstacles_of_scene(p, &obs);
    double edge = fmax(2.0, 4.0 * p->height / 720.0);
    obs.area = (nt_overlay_box){ p->x + edge, hm.bottom + 1.0, p->x + p->width - edge,
                                 p->y + p->height - fmax(3.0, 6.0 * p->height / 720.0) - edge };
    for (int i = 0; i < extra_n; i++)
        nt_ov_obstacles_add_box(&obs, extra[i]);
    nt_ov_label_in in[NT_SCENE_MAX_LABELS];
    int idx[NT_SCENE_MAX_LABELS], m = 0;
    for (int i = 0; i < n; i++) {
        const nt_scene_label *l = &sc->labels[i];
        label_place *q = &lp[i];
        memset(q, 0, sizeof *q);
        q->box = (nt_overlay_box){ 1, 0, 0, 0 };
        double sx, sy;
        /* A label whose point is off the pane names nothing that shows: not drawn. */
        if (!nt_camera_project(&sc->camera, p->width, p->height, l->anchor, &sx, &sy) || sx < 0.0 || sy < 0.0 ||
            sx > p->width || sy > p->height)
            continue;
        /* Annotations are the user's markup; the scene's own labels are plain text. */
        q->flags = l->leader ? NT_TEXT_MARKUP : 0;
        bool word = strlen(nt_text_plain(ov->text, l->text, q->flags)) > 3;
        q->flags |= word ? 0 : NT_TEXT_BOLD;
        q->size = word ? fmax(9.0, (l->leader ? 0.8 : 0.68) * label_fs) : fmax(9.0, label_fs);
        q->ax = sx + p->x;
        q->ay = sy + p->y;
        /* The box placed is the text's logical one (advance x line height, from its top). */
        nt_text_extents e;
        nt_text_measure(ov->text, l->text, q->size, q->flags, &e);
        in[m] = (nt_ov_label_in){ q->ax, q->ay, 0.0, -e.ascent, e.width, e.height, q->size, l->leader };
        idx[m++] = i;
    }
    nt_ov_label_out out[NT_SCENE_MAX_LABELS];
    nt_ov_place_labels(&obs, in, m, out);
    nt_ov_obstacles_free(&obs);
    for (int k = 0; k < m; k++) {
        label_place *q = &lp[idx[k]];
        q->x = out[k].x;
        q->y = out[k].y;
        q->box = out[k].box;
        q->leader = out[k].leader;
        q->crossings = out[k].crossings;
        q->drawn = true;
    }
    return n;
}

/* The labels of the pane as drawn: placed clear of the overlay's own boxes and the keep-clear ones. */
static int placed_labels(nt_overlay *ov, const nt_overlay_pane *p, label_place *lp)
{
    overlay_plan plan;
    char why[256];
    plan_overlay(ov, p, &plan, why, sizeof why);
    nt_overlay_box taken[3 + NT_OVERLAY_MAX_KEEP_CLEAR];
    int n_taken = keep_clear_of(ov, &plan, taken);
    return place_labels(ov, p, label_font_size(p), taken, n_taken, lp);
}

int nt_overlay_label_boxes(nt_overlay *ov, const nt_overlay_pane *p, nt_overlay_box *boxes, int max)
{
    if (!ov || !p || !boxes)
        return 0;
    if (!p->scene || !p->scenario)
        return 0;
    label_place lp[NT_SCENE_MAX_LABELS];
    int n = placed_labels(ov, p, lp);
    for (int i = 0; i < n && i < max; i++)
        boxes[i] = lp[i].box;
    return n < max ? n : max;
}

nt_result nt_overlay_labels(nt_overlay *ov, const nt_overlay_pane *p, nt_overlay_label_info *dest, int max, int *count,
                            nt_error *err)
{
    if (!ov || !p || !dest || !count)
        return nt_error_set(err, NT_ERR_INPUT, "nt_overlay_labels: %s is NULL",
                            !ov     ? "ov"
                            : !p    ? "pane"
                            : !dest ? "dest"
                                    : "count");
    *count = 0;
    if (!p->scene || !p->scenario)
        return NT_OK;
    label_place lp[NT_SCENE_MAX_LABELS];
    int n = placed_labels(ov, p, lp);
    for (int i = 0; i < n && i < max; i++)
        dest[i] = (nt_overlay_label_info){ lp[i].box, lp[i].size, lp[i].ax, lp[i].ay, lp[i].leader, lp[i].crossings };
    *count = n;
    return NT_OK;
}

nt_result nt_overlay_items(nt_overlay *ov, const nt_overlay_pane *p, nt_overlay_item *dest, int max, int *count,
                           nt_error *err)
{
    if (!ov || !p || !dest || !count)
        return nt_error_set(err, NT_ERR_INPUT, "nt_overlay_items: %s is NULL",
                            !ov     ? "ov"
                            : !p    ? "pane"
                            : !dest ? "dest"
                                    : "count");
    *count = 0;
    if (!p->scenario)
        return NT_OK;
    header_metrics hm;
    measure_header(ov, p, &hm);
    overlay_plan plan;
    char why[256];
    plan_overlay(ov, p, &plan, why, sizeof why);
    double k = p->height / 720.0;
    nt_overlay_item all[NT_OVERLAY_MAX_ITEMS] = {
        { "header", { p->x, p->y, p->x + p->width, hm.bottom }, fmin(hm.fit.size, fmax(9.0, 17.0 * k)) },
        { "legend", plan.legend_box, plan.legend_fs },
        { "parameters", plan.params_box, plan.params_fs },
        { "wheels", plan.wheels_box, plan.legend_fs },
    };
    int n = 0;
    for (int i = 0; i < NT_OVERLAY_MAX_ITEMS; i++) {
        if (!(all[i].box.x0 < all[i].box.x1))
            continue;
        if (n < max)
            dest[n] = all[i];
        n++;
    }
    *count = n;
    return NT_OK;
}

nt_result nt_overlay_draw_pane(nt_overlay *ov, const nt_overlay_canvas *canvas, const nt_overlay_pane *p, nt_error *err)
{
    if (!ov || !canvas || !p)
        return nt_error_set(err, NT_ERR_INPUT, "nt_overlay_draw_pane: %s is NULL",
                            !ov       ? "ov"
                            : !canvas ? "canvas"
                                      : "p");
    cairo_surface_t *surf;
    cairo_t *cr = nt_overlay_canvas_cairo(canvas, &surf, err);
    if (!cr)
        return NT_ERR_INTERNAL;
    cairo_rectangle(cr, p->x, p->y, p->width, p->height);
    cairo_clip(cr);
    /* Sizes follow the pane's height (720 px = 1), with floors that keep 320 x 180 legible. */
    double k = p->height / 720.0;
    double sub_fs = fmax(9.0, 17.0 * k), label_fs = label_font_size(p);
    double m = fmax(5.0, 18.0 * k);
    const nt_palette *pal = nt_palette_of(p->layout ? p->layout->theme : NT_THEME_DARK);
    const nt_color white = pal->text, grey = pal->text_dim;
    ov->theme = p->layout ? p->layout->theme : NT_THEME_DARK;

    if (p->separator && p->x > 0) {
        cairo_set_source_rgba(cr, 0.5, 0.56, 0.68, 0.55);
        cairo_rectangle(cr, p->x, p->y, fmax(1.0, round(1.5 * k)), p->height);
        cairo_fill(cr);
    }

    /* Time, top right: DejaVu's digits share one advance, so the text does not jitter. */
    header_metrics hm;
    measure_header(ov, p, &hm);
    set_font(ov, 0, sub_fs * 1.15);
    outlined_text(cr, ov, pal->halo, p->x + p->width - m - hm.time_w, hm.time_base, hm.time, white, 2.5 * k + 0.5);

    /* Title, top left, in what room the time leaves (a second line may run under the time). */
    outlined_layout(cr, title_line(ov, hm.title, &hm.fit, 0), pal->halo, p->x + m, hm.base, white, 3.0 * k + 0.5);
    if (hm.fit.lines == 2)
        outlined_layout(cr, title_line(ov, hm.title, &hm.fit, 1), pal->halo, p->x + m, hm.line2, white, 3.0 * k + 0.5);
    double sub_y = hm.sub_y;
    /* What the picture is not (magnified, slowed), under the time, right-aligned, in the
     * colour of the time so it is not missed; the subtitle keeps what room is left. */
    double note_room = 0.0;
    char note[128];
    bool rpy = p->layout && (p->layout->lvlh || p->layout->camera_kind == NT_VIEW_CAMERA_ORBIT) && p->scene;
    if (nt_overlay_view_note(p, note, sizeof note) > 0) {
        double nw, note_max = 0.6 * (p->width - 2.0 * m);
        if (rpy) /* the roll/pitch/yaw line keeps its width: the note gets what it leaves */
            note_max = fmin(note_max, p->width - 2.0 * m - rpy_width(ov, sub_fs * 1.1) - sub_fs);
        PangoLayout *l = fit_text(ov, 0, sub_fs, note, fmax(note_max, 2.0 * sub_fs), &nw);
        outlined_layout(cr, l, pal->halo, p->x + p->width - m - nw, sub_y, white, 2.5 * k + 0.5);
        note_room = nw + m;
    }
    if (rpy) {
        draw_rpy(cr, ov, pal, p->x + m, sub_y, p->scene->sample.rpy, sub_fs * 1.1, grey, k);
    } else {
        char pbuf[128];
        if (nt_overlay_subtitle(p, pbuf, sizeof pbuf) > 0) {
            double pw;
            PangoLayout *l = fit_text(ov, 0, sub_fs, pbuf, p->width - 2.0 * m - note_room, &pw);
            outlined_layout(cr, l, pal->halo, p->x + m, sub_y, grey, 2.5 * k + 0.5);
        }
    }

    /* The boxes at the bottom first: the labels keep clear of them. */
    overlay_plan plan;
    char why[256];
    plan_overlay(ov, p, &plan, why, sizeof why);
    say_once(ov, p, plan.small ? NT_LOG_INFO : NT_LOG_WARN, why);

    /* Labels where the placer puts them; one set off from its anchor gets a thin leader (an
     * annotation also a dot at its point), each a halo in the background's colour behind it. */
    if (p->scene && p->scenario->view.show_labels) {
        label_place lp[NT_SCENE_MAX_LABELS];
        nt_overlay_box taken[3 + NT_OVERLAY_MAX_KEEP_CLEAR];
        int n_taken = keep_clear_of(ov, &plan, taken);
        int n = place_labels(ov, p, label_fs, taken, n_taken, lp);
        for (int i = 0; i < n; i++) {
            if (!lp[i].drawn)
                continue;
            set_font(ov, lp[i].flags, lp[i].size);
            const nt_scene_label *sl = &p->scene->labels[i];
            double f = fmin(fmax((lp[i].y - p->y) / fmax(1.0, p->height), 0.0), 1.0);
            nt_color bt = p->scene->background_top, bb = p->scene->background_bottom;
            nt_color bg = { bt.r + (bb.r - bt.r) * (float)f, bt.g + (bb.g - bt.g) * (float)f,
                            bt.b + (bb.b - bt.b) * (float)f, 0.55f };
            if (lp[i].leader) {
                /* From the anchor to the nearest point of the text's box. */
                const nt_overlay_box *b = &lp[i].box;
                double ex = fmin(fmax(lp[i].ax, b->x0 - 2.0), b->x1 + 2.0),
                       ey = fmin(fmax(lp[i].ay, b->y0 - 2.0), b->y1 + 2.0);
                nt_color c = sl->color;
                cairo_set_line_width(cr, fmax(1.0, 1.6 * k));
                cairo_set_source_rgba(cr, bg.r, bg.g, bg.b, 0.8);
                cairo_move_to(cr, lp[i].ax, lp[i].ay);
                cairo_line_to(cr, ex, ey);
                cairo_stroke(cr);
                cairo_set_line_width(cr, fmax(0.8, 1.0 * k));
                cairo_set_source_rgba(cr, c.r, c.g, c.b, 0.9);
                cairo_move_to(cr, lp[i].ax, lp[i].ay);
                cairo_line_to(cr, ex, ey);
                cairo_stroke(cr);
                if (sl->leader) {
                    cairo_arc(cr, lp[i].ax, lp[i].ay, fmax(1.5, 3.0 * k), 0.0, 2.0 * NT_PI);
                    cairo_fill(cr);
                }
            }
            outlined_text(cr, ov, bg, lp[i].x, lp[i].y, sl->text, sl->color, 3.0 * k + 1.2);
        }
    }

    /* The wheels' true speeds, bottom right (their marks turn slower: scene.h). */
    if (plan.wheels) {
        double y = plan.wheel_last_y - (plan.wheel_rows - 1) * plan.line;
        set_font(ov, 0, plan.legend_fs);
        for (char *c = plan.wheel_text; c && *c; y += plan.line) {
            char *e = strchr(c, '\n');
            if (e)
                *e = '\0';
            outlined_text(cr, ov, pal->halo, plan.wheel_right - text_width(ov, c), y, c, grey, 2.0 * k);
            c = e ? e + 1 : NULL;
        }
    }
    /* Legend, bottom left, in one column or two. */
    for (int i = 0; plan.legend && i < plan.rows_n; i++) {
        int col = i < plan.per_col ? 0 : 1, row = col ? i - plan.per_col : i;
        legend_row_draw(cr, ov, pal, &plan.rows[i], plan.col_x[col], plan.first_y + row * plan.line, k, plan.legend_fs,
                        true);
    }
    if (plan.params) {
        double pw, ph;
        param_box(cr, ov, p, pal, k, plan.params_fs, plan.params_box.x0, plan.params_box.y0, true, &pw, &ph);
    }

    return nt_overlay_canvas_finish(cr, surf, err);
}

nt_result nt_overlay_draw_progress(nt_overlay *ov, const nt_overlay_canvas *canvas, double t, double duration,
                                   nt_error *err)
{
    if (!canvas)
        return nt_error_set(err, NT_ERR_INPUT, "nt_overlay_draw_progress: %s is NULL", "canvas");
    if (!(duration > 0.0))
        return NT_OK;
    const nt_palette *pal = nt_palette_of(ov ? ov->theme : NT_THEME_DARK);
    cairo_surface_t *surf;
    cairo_t *cr = nt_overlay_canvas_cairo(canvas, &surf, err);
    if (!cr)
        return NT_ERR_INTERNAL;
    double k = canvas->height / 720.0;
    double h = fmax(2.0, round(5.0 * k));
    double y = canvas->height - h;
    double f = fmin(fmax(t / duration, 0.0), 1.0);
    rgb(cr, pal->text, 0.10);
    cairo_rectangle(cr, 0, y, canvas->width, h);
    cairo_fill(cr);
    rgb(cr, pal->h, 0.9);
    cairo_rectangle(cr, 0, y, f * canvas->width, h);
    cairo_fill(cr);
    return nt_overlay_canvas_finish(cr, surf, err);
}

static uint8_t unpremultiply(unsigned v, unsigned a)
{
    if (a == 0)
        return 0;
    unsigned u = (v * 255u + a / 2) / a;
    return (uint8_t)(u > 255u ? 255u : u);
}

nt_result nt_overlay_text_measure(nt_overlay *ov, const char *utf8, double size_px, unsigned flags,
                                  nt_overlay_text_extents *out, nt_error *err)
{
    if (!ov || !utf8 || !out)
        return nt_error_set(err, NT_ERR_INPUT, "nt_overlay_text_measure: %s is NULL",
                            !ov     ? "ov"
                            : !utf8 ? "utf8"
                                    : "out");
    if (!(size_px > 0.0) || !isfinite(size_px))
        return nt_error_set(err, NT_ERR_INPUT, "nt_overlay_text_measure: size %g px is not positive", size_px);
    nt_text_extents e;
    nt_text_measure(ov->text, utf8, size_px, text_flags(flags), &e);
    *out = (nt_overlay_text_extents){
        .width = e.width, .height = e.height, .ascent = e.ascent, .ink = { e.ink_x0, e.ink_y0, e.ink_x1, e.ink_y1 }
    };
    return NT_OK;
}

nt_result nt_overlay_text_rgba(nt_overlay *ov, nt_image *img, double x, double y, double size_px, const char *utf8,
                               nt_color color, nt_error *err)
{
    if (!ov || !img || !utf8)
        return nt_error_set(err, NT_ERR_INPUT, "nt_overlay_text_rgba: %s is NULL", !ov ? "ov" : !img ? "img" : "utf8");
    return nt_overlay_text_rgba_flags(ov, img, x, y, size_px, utf8, 0, color, err);
}

nt_result nt_overlay_text_rgba_flags(nt_overlay *ov, nt_image *img, double x, double y, double size_px,
                                     const char *utf8, unsigned flags, nt_color color, nt_error *err)
{
    if (!ov || !img || !utf8)
        return nt_error_set(err, NT_ERR_INPUT, "nt_overlay_text_rgba_flags: %s is NULL",
                            !ov    ? "ov"
                            : !img ? "img"
                                   : "utf8");
    size_t stride = (size_t)img->width * 4;
    uint8_t *buf = malloc(stride * (size_t)img->height);
    if (!buf)
        return nt_error_set(err, NT_ERR_NOMEM, "overlay: out of memory");
    /* RGBA straight -> BGRA premultiplied (cairo ARGB32 on little-endian). */
    for (int r = 0; r < img->height; r++) {
        const uint8_t *s = nt_image_row(img, r);
        uint8_t *d = buf + (size_t)r * stride;
        for (int c = 0; c < img->width; c++, s += 4, d += 4) {
            unsigned a = s[3];
            d[0] = (uint8_t)((s[2] * a + 127) / 255);
            d[1] = (uint8_t)((s[1] * a + 127) / 255);
            d[2] = (uint8_t)((s[0] * a + 127) / 255);
            d[3] = (uint8_t)a;
        }
    }
    nt_overlay_canvas canvas = { buf, stride, img->width, img->height };
    cairo_surface_t *surf;
    cairo_t *cr = nt_overlay_canvas_cairo(&canvas, &surf, err);
    if (!cr) {
        free(buf);
        return NT_ERR_INTERNAL;
    }
    set_font(ov, text_flags(flags), size_px);
    rgb(cr, color, 1.0);
    show(cr, ov, x, y, utf8);
    nt_result drawn = nt_overlay_canvas_finish(cr, surf, err);
    if (drawn != NT_OK) {
        free(buf);
        return drawn;
    }
    for (int r = 0; r < img->height; r++) {
        const uint8_t *s = buf + (size_t)r * stride;
        uint8_t *d = nt_image_row(img, r);
        for (int c = 0; c < img->width; c++, s += 4, d += 4) {
            unsigned a = s[3];
            d[0] = unpremultiply(s[2], a);
            d[1] = unpremultiply(s[1], a);
            d[2] = unpremultiply(s[0], a);
            d[3] = (uint8_t)a;
        }
    }
    free(buf);
    return NT_OK;
}
