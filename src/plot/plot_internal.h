/* nutate plot — private: the drawing canvas (a Cairo surface being written to a temporary
 * file), fonts and marked-up text, line styles. Shared by the figure kinds of src/plot. */
#ifndef NUTATE_PLOT_INTERNAL_H
#define NUTATE_PLOT_INTERNAL_H

#include <cairo.h>

#include "nutate/atomic_file.h"
#include "nutate/plot.h"

typedef enum nt_plot_font { NT_PLOT_FONT_REGULAR, NT_PLOT_FONT_BOLD } nt_plot_font;

typedef struct nt_plot_canvas {
    nt_plot_format format;
    double width, height; /* px (PNG) or pt (SVG, PDF): the user-space size */
    cairo_surface_t *surface;
    cairo_t *cr;
    nt_atomic_file file;  /* the temporary being written, renamed by commit */
    struct nt_text *text; /* the Pango engine of the canvas's texts (src/core/text.h) */
} nt_plot_canvas;

/* Checks the extension, opens the temporary beside `path` (unwritable: NT_ERR_INPUT), makes
 * the surface and fills it white. width, height > 0. */
nt_result nt_plot_canvas_open(nt_plot_canvas *c, const char *path, double width, double height, nt_error *err);
/* Finishes the surface, writes it, renames the temporary into place; aborts on failure. */
nt_result nt_plot_canvas_commit(nt_plot_canvas *c, nt_error *err);
/* Drops everything and removes the temporary; safe after commit or on a zeroed canvas. */
void nt_plot_canvas_abort(nt_plot_canvas *c);

/* Fonts (plot_text.c): a Pango engine over the sans family found through fontconfig
 * (src/core/text.h), hinting off; NT_ERR_INPUT when no font is installed. Load does nothing
 * when the canvas has its engine already. */
nt_result nt_plot_fonts_load(nt_plot_canvas *c, nt_error *err);
void nt_plot_fonts_release(nt_plot_canvas *c);

/* What a text is: the plot's own markup (`_x`, `^{...}`, see plot.h), Pango markup (the user's
 * captions: drawn as written when not valid markup), or plain text. */
typedef enum nt_plot_text_kind { NT_PLOT_TEXT_PLOT, NT_PLOT_TEXT_MARKUP, NT_PLOT_TEXT_PLAIN } nt_plot_text_kind;

/* Marked-up text (see plot.h): width in user units at font size `size`. */
double nt_plot_text_width(nt_plot_canvas *c, nt_plot_font font, double size, const char *markup);
/* Draws text anchored at (x, y): halign 0 left, 0.5 centre, 1 right of the text; valign 0 top,
 * 0.5 middle, 1 bottom of the capital letters (the baseline); angle in rad, counter-clockwise
 * on the page (pi/2 for a vertical axis label read bottom to top). */
void nt_plot_text_draw(nt_plot_canvas *c, nt_plot_font font, double size, const char *markup, double x, double y,
                       double halign, double valign, double angle);
/* The same for text of any kind. */
double nt_plot_text_width_as(nt_plot_canvas *c, nt_plot_font font, double size, const char *text,
                             nt_plot_text_kind kind);
void nt_plot_text_draw_as(nt_plot_canvas *c, nt_plot_font font, double size, const char *text, nt_plot_text_kind kind,
                          double x, double y, double halign, double valign, double angle);

/* Line styles (plot_style.c): sets colour and the dash pattern scaled to line width lw. */
void nt_plot_set_color(cairo_t *cr, nt_plot_rgb c);
void nt_plot_set_dash(cairo_t *cr, nt_plot_dash dash, double lw);

#endif
