/* nutate — text on the frame, drawn with Cairo: per pane the title, the precession kind, the
 * time, a legend and the labels at the arrow tips; across the frame a thin progress bar.
 *
 * Text is shaped by Pango with HarfBuzz (right-to-left scripts, combining marks) in DejaVu Sans
 * found through fontconfig, with hinting off and grey antialiasing, so the same frame gives the
 * same bytes on any machine with the same font file. The scenario's title and annotations are
 * Pango markup (`<i>`, `<b>`, `<sub>`, `<sup>`, `&lt;`, `&amp;`; docs/scenario.md): a text that
 * is not valid markup is drawn as written. Everything else (labels, legend, readouts) is plain
 * text. Each overlay keeps its own font map and a cache of laid-out texts (freed by
 * nt_overlay_destroy).
 *
 * The canvas is the renderer's readback: top-down rows of B, G, R, A bytes with A = 255, which
 * is cairo's CAIRO_FORMAT_ARGB32 on a little-endian machine (premultiplied and opaque are the
 * same thing there), so text is drawn in place with no conversion. Owner: the overlay module.
 * Threads: any thread, one at a time per nt_overlay and canvas; different ones in parallel. */
#ifndef NUTATE_OVERLAY_H
#define NUTATE_OVERLAY_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "nutate/export.h"
#include "nutate/image.h"
#include "nutate/result.h"
#include "nutate/scenario.h"
#include "nutate/scene.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct nt_overlay_def {
    const char *font_path;      /* NULL: DejaVu Sans through fontconfig (NT_ERR_INPUT when no font
                                  * is installed at all) */
    const char *bold_font_path; /* NULL: its bold face through fontconfig; the regular face when
                                  * no bold one loads */
} nt_overlay_def;

/* The fonts found through fontconfig (both paths NULL). */
NT_API nt_overlay_def nt_overlay_def_default(void);

typedef struct nt_overlay nt_overlay;

/* A missing or unreadable font is NT_ERR_INPUT naming the path. */
NT_API nt_result nt_overlay_create(const nt_overlay_def *def, nt_overlay **out, nt_error *err);
NT_API void nt_overlay_destroy(nt_overlay *ov);

typedef struct nt_overlay_canvas {
    uint8_t *pixels;   /* BGRA rows, top first, A = 255 (cairo ARGB32, little-endian) */
    size_t stride;     /* bytes, a multiple of 4 */
    int width, height; /* px */
} nt_overlay_canvas;

/* A Cairo context drawing on the canvas in place (NULL with err set when Cairo refuses the
 * buffer), and its end: flushes into the pixels, frees both, and turns a Cairo error (sticky
 * on the context) into an nt_result. For whatever draws on a frame after the renderer. */
struct _cairo;
struct _cairo_surface;
NT_API struct _cairo *nt_overlay_canvas_cairo(const nt_overlay_canvas *c, struct _cairo_surface **surf, nt_error *err);
NT_API nt_result nt_overlay_canvas_finish(struct _cairo *cr, struct _cairo_surface *surf, nt_error *err);
/* Adds a closed rectangle path with corners rounded to radius r (px) at (x, y), w x h px: the
 * boxes of the parameter panel and the captions. */
NT_API void nt_overlay_rounded_rect(struct _cairo *cr, double x, double y, double w, double h, double r);

typedef struct nt_overlay_pane {
    int x, y, width, height;       /* px, the pane within the canvas */
    const nt_scenario *scenario;   /* title, view flags */
    const nt_scene_layout *layout; /* precession kind, ratio */
    const nt_scene *scene;         /* labels and camera */
    double t;                      /* s */
    double duration;               /* s, of the longest pane */
    bool separator;                /* a thin line at the pane's left edge (when x > 0) */
} nt_overlay_pane;

NT_API nt_result nt_overlay_draw_pane(nt_overlay *ov, const nt_overlay_canvas *canvas, const nt_overlay_pane *pane,
                                      nt_error *err);
/* The bar along the bottom of the whole canvas, filled to t / duration; ov may be NULL (the
 * dark theme's colours). */
NT_API nt_result nt_overlay_draw_progress(nt_overlay *ov, const nt_overlay_canvas *canvas, double t, double duration,
                                          nt_error *err);

/* The texts the pane shows, for tests and logs (UTF-8, NUL-terminated, truncated to n):
 * the time ("t = 3.00 s", or with an orbit "t = 1.23 orbits (6 981 s)") and the line under the
 * title (the precession kind; with wheels "dual spin · h_w = 12.6 N m s · 12 000 rpm" or
 * "gyrostat · ..."; with an orbit the roll, pitch and yaw from LVLH in degrees). Return the
 * text's length. */
NT_API size_t nt_overlay_time_text(const nt_overlay_pane *pane, char *buf, size_t n);
NT_API size_t nt_overlay_subtitle(const nt_overlay_pane *pane, char *buf, size_t n);
/* What the picture is not, under the time: "motion × 3·10⁴ · 1/100 speed" (view.magnify and
 * the time scale, each when it is not 1), "" when both are 1. */
NT_API size_t nt_overlay_view_note(const nt_overlay_pane *pane, char *buf, size_t n);
/* For a scenario with imbalanced wheels, each wheel's true speed, one line each ("wheel 1:
 * 5 000 rpm\nwheel 2: ..."), drawn at the pane's bottom right: the marks turn at a rate the
 * eye can follow, the text says how fast the wheels really turn. "" otherwise. */
NT_API size_t nt_overlay_wheel_lines(const nt_overlay_pane *pane, char *buf, size_t n);

/* The boxes (px, canvas coordinates, y down) of the arrow labels as drawn: one per label of
 * pane->scene, in order; each is the text's logical box (nt_overlay_text_measure: advance
 * width x line height, at the baseline it is drawn on); a label that is not drawn (behind the
 * camera, or its point off the pane) has x0 > x1. Labels are placed by the label placer (see
 * nt_overlay_labels). Returns the count. */
typedef struct nt_overlay_box {
    double x0, y0, x1, y1;
} nt_overlay_box;
NT_API int nt_overlay_label_boxes(nt_overlay *ov, const nt_overlay_pane *pane, nt_overlay_box *boxes, int max);

/* The labels as drawn, one per label of pane->scene in order (at most max into dest; *count is
 * how many there are): the ink box (x0 > x1 when not drawn: behind the camera), the font size,
 * the anchor the label names, whether it is drawn with a leader line to that anchor (an
 * annotation always; another label when the placer set it off), and how many arrow shafts its
 * box still crosses (0 unless no spot around the anchor was clear). NT_ERR_INPUT for NULLs. */
typedef struct nt_overlay_label_info {
    nt_overlay_box box; /* px, canvas, y down */
    double size;        /* px, font size */
    double ax, ay;      /* px, canvas: the anchor */
    bool leader;
    int crossings;
} nt_overlay_label_info;
NT_API nt_result nt_overlay_labels(nt_overlay *ov, const nt_overlay_pane *pane, nt_overlay_label_info *dest, int max,
                                   int *count, nt_error *err);

/* The overlay's text blocks as the pane lays them out (at most max into dest; *count is how
 * many there are): "header" (the title, time and subtitle; size the title's px), "legend",
 * "parameters" (the closed forms' box) and "wheels" (the wheels' speeds), each with its box and
 * its smallest font size; a block left out for want of room is not listed (the drawing logs
 * what it left out or folded, NT_LOG_WARN, once per overlay). NT_ERR_INPUT for NULLs. */
typedef struct nt_overlay_item {
    char name[16];
    nt_overlay_box box; /* px, canvas, y down */
    double size;        /* px, smallest font size in it */
} nt_overlay_item;
#define NT_OVERLAY_MAX_ITEMS 4
NT_API nt_result nt_overlay_items(nt_overlay *ov, const nt_overlay_pane *pane, nt_overlay_item *dest, int max,
                                  int *count, nt_error *err);

/* Boxes (px, canvas) that what is drawn over the frame later takes (the captions shown at t),
 * kept by ov for the labels of the draws and queries that follow: labels keep clear of them.
 * At most NT_OVERLAY_MAX_KEEP_CLEAR; count 0 forgets them. NT_ERR_INPUT for NULL ov, or NULL
 * boxes with count > 0. */
#define NT_OVERLAY_MAX_KEEP_CLEAR 8
NT_API nt_result nt_overlay_keep_clear(nt_overlay *ov, const nt_overlay_box *boxes, int count, nt_error *err);

/* The header band and the footer band of a pane (px from the pane's top, and px up from its
 * bottom): the title's one or two lines and the subtitle as nt_overlay_draw_pane lays them out
 * for pane->t (pass the run's end so that the widest time text is measured), and the legend or
 * the progress bar. nt_overlay_safe_area turns them into the fractions of the pane height that
 * nt_scene_layout_compute_safe keeps free of geometry; labels are never drawn in the header. */
NT_API double nt_overlay_header_bottom(nt_overlay *ov, const nt_overlay_pane *pane);
NT_API double nt_overlay_footer_height(const nt_overlay_pane *pane);
NT_API void nt_overlay_safe_area(nt_overlay *ov, const nt_overlay_pane *pane, nt_scene_safe_area *dest);

/* Text styles of nt_overlay_text_measure and nt_overlay_text_rgba_flags: the bold face; Pango
 * markup (not valid markup: measured and drawn as written). 0: regular, plain text. */
#define NT_OVERLAY_TEXT_BOLD 1u
#define NT_OVERLAY_TEXT_MARKUP 2u

/* A text's size as Pango lays it out (px, y down): the logical rectangle (the advance width and
 * the line height from ascent to descent: what label boxes are made of) and the ink rectangle
 * of the glyphs, both relative to the left end of the (first) baseline. */
typedef struct nt_overlay_text_extents {
    double width, height; /* px: logical advance width and height (all lines) */
    double ascent;        /* px: from the logical top down to the first baseline */
    nt_overlay_box ink;   /* px: the glyphs' ink, from the baseline's left end (y0 < 0 above it) */
} nt_overlay_text_extents;

/* Measures UTF-8 text at size_px (> 0) in the style of flags (NT_OVERLAY_TEXT_*), exactly as the
 * overlay lays it out. Broken UTF-8 is measured and drawn with U+FFFD for each bad byte. */
NT_API nt_result nt_overlay_text_measure(nt_overlay *ov, const char *utf8, double size_px, unsigned flags,
                                         nt_overlay_text_extents *out, nt_error *err);

/* Text of the given size (px) with its baseline's left end at (x, y) on an RGBA nt_image (any
 * alpha): converts to cairo's premultiplied ARGB32 and back. For figures and tests. The _flags
 * form takes NT_OVERLAY_TEXT_* (markup, bold). */
NT_API nt_result nt_overlay_text_rgba(nt_overlay *ov, nt_image *img, double x, double y, double size_px,
                                      const char *utf8, nt_color color, nt_error *err);
NT_API nt_result nt_overlay_text_rgba_flags(nt_overlay *ov, nt_image *img, double x, double y, double size_px,
                                            const char *utf8, unsigned flags, nt_color color, nt_error *err);

#ifdef __cplusplus
}
#endif
#endif
