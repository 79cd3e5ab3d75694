/* nutate — the one text engine of the overlay, the captions and the figures (internal: public
 * headers do not include Pango). Text is shaped by Pango with HarfBuzz (right-to-left scripts,
 * combining marks, ligatures) in the sans family found through fontconfig (DejaVu Sans, see
 * fonts.h), with hinting off and unrounded glyph positions, so a text's layout depends on the
 * font file alone.
 *
 * A text is plain (drawn as written) or Pango markup (NT_TEXT_MARKUP: `<i>`, `<b>`, `<sub>`,
 * `<sup>`, `&lt;` ...); a text flagged as markup that is not valid markup is drawn as written
 * (nt_markup_check says why, for the scenario's warning). Laid-out texts are cached per
 * engine (text, size, flags, width, range), so a text that does not change from frame to frame
 * is shaped once. Threads: one thread at a time per nt_text; different ones in parallel. */
#ifndef NT_CORE_TEXT_H
#define NT_CORE_TEXT_H

#include <stdbool.h>
#include <stddef.h>

#include <cairo.h>
#include <pango/pangocairo.h>

#include "nutate/result.h"

typedef struct nt_text nt_text;

enum {
    NT_TEXT_BOLD = 1u,   /* the bold weight of the family */
    NT_TEXT_MARKUP = 2u, /* Pango markup; invalid markup is drawn as written */
};

/* A laid-out text's size (px, y down): the logical rectangle (the advance width, and the line
 * height from ascent to descent, what boxes are made of), the ink rectangle, both from the
 * baseline's left end; with several lines, of all of them. */
typedef struct nt_text_extents {
    double width, height;                  /* px, logical */
    double ascent;                         /* px, from the logical top to the first baseline */
    double ink_x0, ink_y0, ink_x1, ink_y1; /* px, from the baseline's left end */
} nt_text_extents;

/* An engine over its own Pango font map. font_path / bold_path (either may be NULL): font files
 * to use instead of the family found through fontconfig. No font at all, or a file that does
 * not load: NT_ERR_INPUT naming it. */
nt_result nt_text_create(const char *font_path, const char *bold_path, nt_text **out, nt_error *err);
void nt_text_destroy(nt_text *t);

/* The layout of s (UTF-8; bytes [start, end) of its plain text when end > start, e.g. one line
 * of a title broken by the caller; end = 0: all of it) at size_px, flags NT_TEXT_*, ended with
 * "…" where it would pass max_w px (max_w <= 0: no limit). Borrowed from the engine's cache:
 * valid until the next nt_text_layout on t. NULL only when out of memory. */
PangoLayout *nt_text_layout(nt_text *t, const char *s, double size_px, unsigned flags, double max_w, size_t start,
                            size_t end);
/* The plain text of s (markup parsed when flags have NT_TEXT_MARKUP and it is valid), borrowed
 * like nt_text_layout's result; "" when out of memory. */
const char *nt_text_plain(nt_text *t, const char *s, unsigned flags);
void nt_text_layout_extents(PangoLayout *layout, nt_text_extents *e);
/* nt_text_layout then its extents; all zero when the layout cannot be made. */
void nt_text_measure(nt_text *t, const char *s, double size_px, unsigned flags, nt_text_extents *e);
/* Logical advance width (px) of s. */
double nt_text_width(nt_text *t, const char *s, double size_px, unsigned flags);
/* Draws the layout in the context's source with its first baseline's left end at (x, y). */
void nt_text_show(cairo_t *cr, PangoLayout *layout, double x, double y);

/* Whether s is valid Pango markup; why (may be NULL) says where it is not. For the scenario's
 * check of its titles and captions; no engine needed. */
bool nt_markup_check(const char *s, char *why, size_t why_size);
/* Whether s looks meant as markup: a tag ("<" then a letter, "/" or "!") or an entity ("&" then
 * a name or "#" and ";"). "C < A" or "Tom & Jerry" are not: text written before titles took
 * markup, drawn as written without a word; "x<sub>1" is, and is worth a warning. */
bool nt_markup_intended(const char *s);
/* s with &, < and > written as entities, so that it reads as plain text in markup (truncated to
 * n, never inside a character). Returns the length. */
size_t nt_markup_escape(const char *s, char *out, size_t n);

#endif
