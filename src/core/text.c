/* nutate — text shaped by Pango and HarfBuzz, drawn through Cairo (see text.h). */
#include "text.h"

#include <ctype.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <fontconfig/fontconfig.h>
#include <pango/pangofc-fontmap.h>

#include "fonts.h"

/* Enough for every text of a frame (title, time, subtitle, legend, labels, parameter box,
 * captions: about 40) so that only what changes (the time) is shaped again. */
#define LAYOUT_CACHE 96

typedef struct cached_layout {
    char *text; /* the key: the caller's text, flags, size, width and range */
    unsigned flags;
    double size, max_w;
    size_t start, end;
    PangoLayout *layout; /* NULL: a free slot */
    uint64_t used;       /* the use count when last hit: the least recent one goes first */
} cached_layout;

struct nt_text {
    PangoFontMap *map;
    PangoContext *context;
    PangoFontDescription *face[2]; /* regular, bold */
    cached_layout cache[LAYOUT_CACHE];
    uint64_t clock;
};

/* The family of the font file at path (fontconfig's query of the file), or false. */
static bool file_family(const char *path, char *family, size_t n)
{
    int count = 0;
    FcPattern *p = FcFreeTypeQuery((const FcChar8 *)path, 0, NULL, &count);
    FcChar8 *f = NULL;
    bool ok = p && FcPatternGetString(p, FC_FAMILY, 0, &f) == FcResultMatch && f;
    if (ok)
        snprintf(family, n, "%s", (const char *)f);
    if (p)
        FcPatternDestroy(p);
    return ok;
}

/* The engine's font map: the process's fontconfig fonts, and with font files given, a private
 * fontconfig configuration holding them as well. */
static nt_result open_fonts(nt_text *t, const char *font_path, const char *bold_path, nt_error *err)
{
    char family[2][256] = { "DejaVu Sans", "DejaVu Sans" };
    if (font_path && !file_family(font_path, family[0], sizeof family[0]))
        return nt_error_set(err, NT_ERR_INPUT, "%s: cannot load the font", font_path);
    if (bold_path && !file_family(bold_path, family[1], sizeof family[1]))
        bold_path = NULL; /* the regular face's bold weight, as before */
    if (font_path && !bold_path)
        snprintf(family[1], sizeof family[1], "%s", family[0]);
    if (!font_path && !bold_path) {
        char found[1024];
        /* No font at all is an error here, not a box of missing glyphs on every frame. */
        if (nt_fonts_find(false, found, sizeof found, err) != NT_OK)
            return err ? err->code : NT_ERR_INPUT;
    }
    t->map = pango_cairo_font_map_new();
    if (!t->map)
        return nt_error_set(err, NT_ERR_INTERNAL, "Pango has no font map");
    if ((font_path || bold_path) && PANGO_IS_FC_FONT_MAP(t->map)) {
        FcConfig *config = FcInitLoadConfigAndFonts();
        bool added = config && (!font_path || FcConfigAppFontAddFile(config, (const FcChar8 *)font_path)) &&
                     (!bold_path || FcConfigAppFontAddFile(config, (const FcChar8 *)bold_path));
        if (added)
            pango_fc_font_map_set_config(PANGO_FC_FONT_MAP(t->map), config);
        if (config)
            FcConfigDestroy(config); /* the font map holds its own reference */
        if (!added)
            return nt_error_set(err, NT_ERR_INPUT, "%s: fontconfig cannot add the font",
                                font_path ? font_path : bold_path);
    }
    for (int i = 0; i < 2; i++) {
        t->face[i] = pango_font_description_new();
        pango_font_description_set_family(t->face[i], family[i]);
        pango_font_description_set_weight(t->face[i], i ? PANGO_WEIGHT_BOLD : PANGO_WEIGHT_NORMAL);
        pango_font_description_set_absolute_size(t->face[i], 12.0 * PANGO_SCALE);
    }
    return NT_OK;
}

nt_result nt_text_create(const char *font_path, const char *bold_path, nt_text **out, nt_error *err)
{
    if (!out)
        return nt_error_set(err, NT_ERR_INPUT, "nt_text_create: %s is NULL", "out");
    *out = NULL;
    nt_text *t = calloc(1, sizeof *t);
    if (!t)
        return nt_error_set(err, NT_ERR_NOMEM, "text: out of memory");
    nt_result r = open_fonts(t, font_path, bold_path, err);
    if (r != NT_OK) {
        nt_text_destroy(t);
        return r;
    }
    t->context = pango_font_map_create_context(t->map);
    /* No hinting and unrounded positions: glyph shapes and advances do not depend on the pixel
     * grid, so text lays out the same at every size and on every machine with the font. */
    cairo_font_options_t *fo = cairo_font_options_create();
    cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
    cairo_font_options_set_antialias(fo, CAIRO_ANTIALIAS_GRAY);
    pango_cairo_context_set_font_options(t->context, fo);
    cairo_font_options_destroy(fo);
    pango_cairo_context_set_resolution(t->context, 72.0);
    pango_context_set_round_glyph_positions(t->context, FALSE);
    *out = t;
    return NT_OK;
}

static void drop(cached_layout *c)
{
    if (c->layout)
        g_object_unref(c->layout);
    free(c->text);
    memset(c, 0, sizeof *c);
}

void nt_text_destroy(nt_text *t)
{
    if (!t)
        return;
    for (int i = 0; i < LAYOUT_CACHE; i++)
        drop(&t->cache[i]);
    for (int i = 0; i < 2; i++)
        if (t->face[i])
            pango_font_description_free(t->face[i]);
    if (t->context)
        g_object_unref(t->context);
    if (t->map)
        g_object_unref(t->map);
    free(t);
}

bool nt_markup_check(const char *s, char *why, size_t why_size)
{
    GError *e = NULL;
    bool ok = pango_parse_markup(s ? s : "", -1, 0, NULL, NULL, NULL, &e);
    if (!ok && why && why_size) {
        /* GMarkup's words, less its position in Pango's own <markup> wrapper ("Error on line 1
         * char 37: "), and an unclosed tag said as such. */
        const char *m = e && e->message ? e->message : "not valid markup";
        const char *colon = strncmp(m, "Error on line", 13) == 0 ? strstr(m, ": ") : NULL;
        if (colon)
            m = colon + 2;
        const char *open = strstr(m, "was closed, but the currently open element is ");
        if (strstr(m, "\xe2\x80\x9cmarkup\xe2\x80\x9d was closed") && open)
            snprintf(why, why_size, "the text ends with element %s still open",
                     open + strlen("was closed, but the currently open element is "));
        else
            snprintf(why, why_size, "%s", m);
    }
    if (e)
        g_error_free(e);
    return ok;
}

bool nt_markup_intended(const char *s)
{
    for (const char *p = s ? s : ""; *p; p++) {
        if (*p == '<' && (isalpha((unsigned char)p[1]) || p[1] == '/' || p[1] == '!'))
            return true;
        if (*p == '&') {
            const char *q = p + 1;
            if (*q == '#')
                q++;
            while (isalnum((unsigned char)*q))
                q++;
            if (q > p + 1 && *q == ';')
                return true;
        }
    }
    return false;
}

size_t nt_markup_escape(const char *s, char *out, size_t n)
{
    if (!out || n == 0)
        return 0;
    size_t k = 0;
    for (const char *p = s ? s : ""; *p; p++) {
        const char *rep = *p == '&' ? "&amp;" : *p == '<' ? "&lt;" : *p == '>' ? "&gt;" : NULL;
        size_t len = rep ? strlen(rep) : 1;
        /* never cut inside a UTF-8 character: its continuation bytes go with it or not at all */
        size_t whole = len;
        if (!rep && ((unsigned char)*p & 0xC0) == 0xC0)
            while ((((unsigned char)p[whole]) & 0xC0) == 0x80)
                whole++;
        if (k + whole >= n)
            break;
        if (rep) {
            memcpy(out + k, rep, len);
            k += len;
        } else {
            memcpy(out + k, p, whole);
            k += whole;
            p += whole - 1;
        }
    }
    out[k] = '\0';
    return k;
}

/* A new layout of s as the key says: markup parsed (as written when it is not markup), the
 * range cut out with its attributes, the face and size, the ellipsis. */
static PangoLayout *make_layout(nt_text *t, const char *s, double size, unsigned flags, double max_w, size_t start,
                                size_t end)
{
    PangoLayout *l = pango_layout_new(t->context);
    if (!l)
        return NULL;
    char *plain = NULL;
    PangoAttrList *attrs = NULL;
    if (!(flags & NT_TEXT_MARKUP) || !pango_parse_markup(s, -1, 0, &attrs, &plain, NULL, NULL)) {
        /* Pango takes valid UTF-8 only (and complains on stderr otherwise): a bad byte is drawn
         * as U+FFFD. The scenario refuses such text; this is for the library's other callers. */
        plain = g_utf8_validate(s, -1, NULL) ? g_strdup(s) : g_utf8_make_valid(s, -1);
        attrs = pango_attr_list_new();
    }
    size_t len = strlen(plain);
    if (end > start && start < len) {
        if (end > len)
            end = len;
        pango_attr_list_update(attrs, 0, (int)start, 0);
        pango_layout_set_text(l, plain + start, (int)(end - start));
    } else {
        pango_layout_set_text(l, plain, -1);
    }
    pango_layout_set_attributes(l, attrs);
    pango_attr_list_unref(attrs);
    g_free(plain);
    PangoFontDescription *d = pango_font_description_copy_static(t->face[flags & NT_TEXT_BOLD ? 1 : 0]);
    pango_font_description_set_absolute_size(d, size * PANGO_SCALE);
    pango_layout_set_font_description(l, d);
    pango_font_description_free(d);
    if (max_w > 0.0) {
        pango_layout_set_width(l, (int)(max_w * PANGO_SCALE));
        pango_layout_set_ellipsize(l, PANGO_ELLIPSIZE_END);
    }
    return l;
}

PangoLayout *nt_text_layout(nt_text *t, const char *s, double size_px, unsigned flags, double max_w, size_t start,
                            size_t end)
{
    if (!t)
        return NULL;
    if (!s)
        s = "";
    if (!(size_px > 0.0))
        size_px = 1.0;
    if (!(max_w > 0.0))
        max_w = 0.0;
    if (end <= start)
        start = end = 0;
    int victim = 0;
    for (int i = 0; i < LAYOUT_CACHE; i++) {
        cached_layout *c = &t->cache[i];
        if (c->layout && c->flags == flags && c->size == size_px && c->max_w == max_w && c->start == start &&
            c->end == end && strcmp(c->text, s) == 0) {
            c->used = ++t->clock;
            return c->layout;
        }
        if (!c->layout || (t->cache[victim].layout && c->used < t->cache[victim].used))
            victim = i;
    }
    cached_layout *c = &t->cache[victim];
    drop(c);
    char *key = strdup(s);
    PangoLayout *l = key ? make_layout(t, s, size_px, flags, max_w, start, end) : NULL;
    if (!l) {
        free(key);
        return NULL;
    }
    *c = (cached_layout){ .text = key,
                          .flags = flags,
                          .size = size_px,
                          .max_w = max_w,
                          .start = start,
                          .end = end,
                          .layout = l,
                          .used = ++t->clock };
    return l;
}

const char *nt_text_plain(nt_text *t, const char *s, unsigned flags)
{
    PangoLayout *l = nt_text_layout(t, s, 12.0, flags, 0.0, 0, 0);
    return l ? pango_layout_get_text(l) : "";
}

void nt_text_layout_extents(PangoLayout *layout, nt_text_extents *e)
{
    memset(e, 0, sizeof *e);
    if (!layout)
        return;
    PangoRectangle ink, logical;
    pango_layout_get_extents(layout, &ink, &logical);
    double base = (double)pango_layout_get_baseline(layout) / PANGO_SCALE;
    double ox = (double)logical.x / PANGO_SCALE;
    e->width = (double)logical.width / PANGO_SCALE;
    e->height = (double)logical.height / PANGO_SCALE;
    e->ascent = base - (double)logical.y / PANGO_SCALE;
    e->ink_x0 = (double)ink.x / PANGO_SCALE - ox;
    e->ink_x1 = e->ink_x0 + (double)ink.width / PANGO_SCALE;
    e->ink_y0 = (double)ink.y / PANGO_SCALE - base;
    e->ink_y1 = e->ink_y0 + (double)ink.height / PANGO_SCALE;
}

void nt_text_measure(nt_text *t, const char *s, double size_px, unsigned flags, nt_text_extents *e)
{
    nt_text_layout_extents(nt_text_layout(t, s, size_px, flags, 0.0, 0, 0), e);
}

double nt_text_width(nt_text *t, const char *s, double size_px, unsigned flags)
{
    nt_text_extents e;
    nt_text_measure(t, s, size_px, flags, &e);
    return e.width;
}

void nt_text_show(cairo_t *cr, PangoLayout *layout, double x, double y)
{
    if (!cr || !layout)
        return;
    PangoRectangle logical;
    pango_layout_get_extents(layout, NULL, &logical);
    double base = (double)pango_layout_get_baseline(layout) / PANGO_SCALE;
    cairo_move_to(cr, x - (double)logical.x / PANGO_SCALE, y - base);
    pango_cairo_show_layout(cr, layout);
    cairo_new_path(cr); /* no current point left behind */
}
