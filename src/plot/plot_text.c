/* nutate plot — fonts and marked-up text. The sans face is found through fontconfig and loaded
 * through FreeType (src/core/fonts.c, shared with the overlay) with hinting off, so a figure's
 * glyph positions depend on the font file alone. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fonts.h"
#include "plot_internal.h"

nt_result nt_plot_fonts_load(nt_plot_canvas *c, nt_error *err)
{
    /* Load flags 0: hinting is off through the font options below. A bold face that does not
     * load falls back to the regular one; no font at all is an error. */
    for (int i = 0; i < 2; i++) {
        cairo_font_face_t *f = nt_fonts_sans(i == 1, 0, i == 0 ? err : NULL);
        if (!f && i == 1)
            f = c->fonts[0];
        if (!f) /* only the regular face can fail, before anything is held */
            return err ? err->code : NT_ERR_INPUT;
        c->fonts[i] = cairo_font_face_reference(f); /* the cache keeps its own */
    }
    nt_plot_fonts_options(c->cr);
    return NT_OK;
}

void nt_plot_fonts_options(cairo_t *cr)
{
    cairo_font_options_t *fo = cairo_font_options_create();
    cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
    cairo_font_options_set_antialias(fo, CAIRO_ANTIALIAS_GRAY);
    cairo_set_font_options(cr, fo);
    cairo_font_options_destroy(fo);
}

void nt_plot_fonts_release(nt_plot_canvas *c)
{
    for (int i = 0; i < 2; i++) {
        if (c->fonts[i])
            cairo_font_face_destroy(c->fonts[i]);
        c->fonts[i] = NULL;
    }
}

/* Markup runs: plain text, or one sub/superscript group. */
typedef struct run {
    char text[256];
    int level; /* 0 normal, -1 subscript, +1 superscript */
} run;

#define MAX_RUNS 32
#define SCRIPT_SCALE 0.7

static size_t utf8_len(unsigned char c)
{
    return c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 1;
}

static int parse_markup(const char *s, run *runs)
{
    int n = 0;
    size_t len = 0;
    runs[0].level = 0;
    runs[0].text[0] = 0;
    for (const char *p = s; *p && n < MAX_RUNS - 2;) {
        if (*p == '\\' && (p[1] == '_' || p[1] == '^')) {
            if (len + 1 < sizeof runs[n].text)
                runs[n].text[len++] = p[1];
            runs[n].text[len] = 0;
            p += 2;
            continue;
        }
        if (*p == '_' || *p == '^') {
            int level = *p == '_' ? -1 : 1;
            p++;
            const char *start = p, *end;
            if (*p == '{') {
                start = ++p;
                end = strchr(p, '}');
                if (!end)
                    end = p + strlen(p);
                p = *end ? end + 1 : end;
            } else {
                end = p + (*p ? utf8_len((unsigned char)*p) : 0);
                p = end;
            }
            if (len > 0)
                n++;
            size_t k = (size_t)(end - start);
            if (k >= sizeof runs[n].text)
                k = sizeof runs[n].text - 1;
            memcpy(runs[n].text, start, k);
            runs[n].text[k] = 0;
            runs[n].level = level;
            n++;
            runs[n].level = 0;
            runs[n].text[0] = 0;
            len = 0;
            continue;
        }
        if (len + 1 < sizeof runs[n].text)
            runs[n].text[len++] = *p;
        runs[n].text[len] = 0;
        p++;
    }
    return runs[n].text[0] ? n + 1 : n;
}

static double run_size(const run *r, double size)
{
    return r->level ? size * SCRIPT_SCALE : size;
}

/* Baseline shift of a run, up positive, in font sizes. */
static double run_rise(const run *r, double size)
{
    return r->level < 0 ? -0.22 * size : (r->level > 0 ? 0.42 * size : 0.0);
}

double nt_plot_text_width(nt_plot_canvas *c, nt_plot_font font, double size, const char *markup)
{
    run runs[MAX_RUNS];
    int n = parse_markup(markup ? markup : "", runs);
    cairo_save(c->cr);
    cairo_set_font_face(c->cr, c->fonts[font]);
    double w = 0.0;
    for (int i = 0; i < n; i++) {
        cairo_text_extents_t ext;
        cairo_set_font_size(c->cr, run_size(&runs[i], size));
        cairo_text_extents(c->cr, runs[i].text, &ext);
        w += ext.x_advance;
    }
    cairo_restore(c->cr);
    return w;
}

/* Capital height of DejaVu Sans: 1493 / 2048 em. */
#define CAP_HEIGHT 0.729

void nt_plot_text_draw(nt_plot_canvas *c, nt_plot_font font, double size, const char *markup, double x,
                       double y, double halign, double valign, double angle)
{
    if (!markup || !*markup)
        return;
    double w = nt_plot_text_width(c, font, size, markup);
    run runs[MAX_RUNS];
    int n = parse_markup(markup, runs);
    cairo_t *cr = c->cr;
    cairo_save(cr);
    cairo_translate(cr, x, y);
    cairo_rotate(cr, -angle);
    cairo_set_font_face(cr, c->fonts[font]);
    double pen = -halign * w;
    double base = CAP_HEIGHT * size * (1.0 - valign);
    for (int i = 0; i < n; i++) {
        double s = run_size(&runs[i], size);
        cairo_set_font_size(cr, s);
        cairo_move_to(cr, pen, base - run_rise(&runs[i], size));
        cairo_show_text(cr, runs[i].text);
        cairo_text_extents_t ext;
        cairo_text_extents(cr, runs[i].text, &ext);
        pen += ext.x_advance;
    }
    cairo_new_path(cr); /* show_text leaves a current point; the path outlives cairo_restore */
    cairo_restore(cr);
}
