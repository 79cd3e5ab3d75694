/* nutate — drawing with Cairo on an overlay canvas (the renderer's BGRA readback), for the
 * overlay's text and the figure inside the animation (src/plot/plot_video.c). */
#include <cairo.h>

#include "nutate/overlay.h"
#include "nutate/vecmath.h"

cairo_t *nt_overlay_canvas_cairo(const nt_overlay_canvas *c, cairo_surface_t **surf, nt_error *err)
{
    if (!c || !surf)
        return NULL;
    *surf = cairo_image_surface_create_for_data(c->pixels, CAIRO_FORMAT_ARGB32, c->width, c->height, (int)c->stride);
    if (cairo_surface_status(*surf) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(*surf);
        nt_error_set(err, NT_ERR_INTERNAL, "overlay: cairo surface %dx%d stride %zu refused", c->width, c->height,
                     c->stride);
        return NULL;
    }
    cairo_t *cr = cairo_create(*surf);
    return cr;
}

/* Ends drawing on a canvas from nt_overlay_canvas_cairo: flushes into the pixels, frees both, and turns
 * a Cairo error (sticky on the context) into an nt_result. */
nt_result nt_overlay_canvas_finish(cairo_t *cr, cairo_surface_t *surf, nt_error *err)
{
    if (!cr || !surf)
        return nt_error_set(err, NT_ERR_INPUT, "nt_overlay_canvas_finish: %s is NULL", !cr ? "cr" : "surf");
    cairo_status_t st = cairo_status(cr);
    cairo_destroy(cr);
    cairo_surface_flush(surf);
    cairo_surface_destroy(surf);
    if (st != CAIRO_STATUS_SUCCESS)
        return nt_error_set(err, NT_ERR_INTERNAL, "overlay: cairo: %s", cairo_status_to_string(st));
    return NT_OK;
}

void nt_overlay_rounded_rect(cairo_t *cr, double x, double y, double w, double h, double r)
{
    if (!cr)
        return;
    cairo_new_sub_path(cr);
    cairo_arc(cr, x + w - r, y + r, r, -0.5 * NT_PI, 0.0);
    cairo_arc(cr, x + w - r, y + h - r, r, 0.0, 0.5 * NT_PI);
    cairo_arc(cr, x + r, y + h - r, r, 0.5 * NT_PI, NT_PI);
    cairo_arc(cr, x + r, y + r, r, NT_PI, 1.5 * NT_PI);
    cairo_close_path(cr);
}
