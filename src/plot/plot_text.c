/* nutate plot — fonts and marked-up text, shaped by Pango (src/core/text.c, shared with the
 * overlay): the sans family through fontconfig with hinting off, so a figure's glyph positions
 * depend on the font file alone. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "text.h"
#include "plot_internal.h"

nt_result nt_plot_fonts_load(nt_plot_canvas *c, nt_error *err)
{
    /* One Pango engine per canvas (text.h): the sans family through fontconfig, hinting off;
     * no font at all is an error. */
    if (c->text)
        return NT_OK;
    return nt_text_create(NULL, NULL, &c->text, err);
}

void nt_plot_fonts_release(nt_plot_canvas *c)
{
    nt_text_destroy(c->text);
    c->text = NULL;
}

/* The plot's markup as Pango's: `_x` / `_{...}` a subscript, `^x` / `^{...}` a superscript,
 * `\_` and `\^` literal, everything else as written (&, <, > escaped). Truncated to n. */
static void plot_markup(const char *s, char *out, size_t n)
{
    size_t k = 0;
    out[0] = '\0';
#define PUT(str)                                                                                                       \
    do {                                                                                                               \
        size_t l_ = strlen(str);                                                                                       \
        if (k + l_ >= n)                                                                                               \
            return;                                                                                                    \
        memcpy(out + k, str, l_);                                                                                      \
        k += l_;                                                                                                       \
        out[k] = '\0';                                                                                                 \
    } while (0)
    for (const char *p = s; *p;) {
        if (*p == '\\' && (p[1] == '_' || p[1] == '^')) {
            char one[2] = { p[1], 0 };
            PUT(one);
            p += 2;
            continue;
        }
        if (*p == '_' || *p == '^') {
            const char *tag = *p == '_' ? "sub" : "sup";
            p++;
            const char *start = p, *end;
            if (*p == '{') {
                start = ++p;
                end = strchr(p, '}');
                if (!end)
                    end = p + strlen(p);
                p = *end ? end + 1 : end;
            } else {
                end = p;
                if (*end) /* one character, UTF-8 aware */
                    do {
                        end++;
                    } while ((*(const unsigned char *)end & 0xC0) == 0x80);
                p = end;
            }
            char group[256], esc[768], open_[8], close_[8];
            size_t len = (size_t)(end - start) < sizeof group ? (size_t)(end - start) : sizeof group - 1;
            memcpy(group, start, len);
            group[len] = '\0';
            nt_markup_escape(group, esc, sizeof esc);
            snprintf(open_, sizeof open_, "<%s>", tag);
            snprintf(close_, sizeof close_, "</%s>", tag);
            if (k + strlen(open_) + strlen(esc) + strlen(close_) >= n)
                return;
            PUT(open_);
            PUT(esc);
            PUT(close_);
            continue;
        }
        char one[8];
        size_t len = 1;
        while ((((const unsigned char *)p)[len] & 0xC0) == 0x80 && len < 4)
            len++;
        if (*p == '&' || *p == '<' || *p == '>') {
            nt_markup_escape((char[]){ *p, 0 }, one, sizeof one);
        } else {
            memcpy(one, p, len);
            one[len] = '\0';
        }
        PUT(one);
        p += len;
    }
#undef PUT
}

/* text in the kind's form as the engine's markup and flags. */
static unsigned prepare(nt_plot_text_kind kind, nt_plot_font font, const char *text, char *buf, size_t n,
                        const char **out)
{
    unsigned flags = font == NT_PLOT_FONT_BOLD ? NT_TEXT_BOLD : 0u;
    if (kind == NT_PLOT_TEXT_PLOT) {
        plot_markup(text ? text : "", buf, n);
        *out = buf;
        return flags | NT_TEXT_MARKUP;
    }
    *out = text ? text : "";
    return flags | (kind == NT_PLOT_TEXT_MARKUP ? NT_TEXT_MARKUP : 0u);
}

double nt_plot_text_width_as(nt_plot_canvas *c, nt_plot_font font, double size, const char *text,
                             nt_plot_text_kind kind)
{
    char buf[2048];
    const char *s;
    unsigned flags = prepare(kind, font, text, buf, sizeof buf, &s);
    return nt_text_width(c->text, s, size, flags);
}

double nt_plot_text_width(nt_plot_canvas *c, nt_plot_font font, double size, const char *markup)
{
    return nt_plot_text_width_as(c, font, size, markup, NT_PLOT_TEXT_PLOT);
}

/* Capital height of DejaVu Sans: 1493 / 2048 em. */
#define CAP_HEIGHT 0.729

void nt_plot_text_draw_as(nt_plot_canvas *c, nt_plot_font font, double size, const char *text, nt_plot_text_kind kind,
                          double x, double y, double halign, double valign, double angle)
{
    if (!text || !*text)
        return;
    char buf[2048];
    const char *s;
    unsigned flags = prepare(kind, font, text, buf, sizeof buf, &s);
    PangoLayout *l = nt_text_layout(c->text, s, size, flags, 0.0, 0, 0);
    nt_text_extents e;
    nt_text_layout_extents(l, &e);
    cairo_t *cr = c->cr;
    cairo_save(cr);
    cairo_translate(cr, x, y);
    cairo_rotate(cr, -angle);
    nt_text_show(cr, l, -halign * e.width, CAP_HEIGHT * size * (1.0 - valign));
    cairo_restore(cr);
}

void nt_plot_text_draw(nt_plot_canvas *c, nt_plot_font font, double size, const char *markup, double x, double y,
                       double halign, double valign, double angle)
{
    nt_plot_text_draw_as(c, font, size, markup, NT_PLOT_TEXT_PLOT, x, y, halign, valign, angle);
}
