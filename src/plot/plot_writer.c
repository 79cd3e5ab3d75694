/* nutate plot — the canvas: a Cairo surface (image for PNG, vector for SVG and PDF) streamed
 * into a temporary file beside the target and renamed into place once complete. */
#include <math.h>
#include <string.h>
#include <strings.h>

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include "plot_internal.h"

nt_result nt_plot_format_from_path(const char *path, nt_plot_format *dest, nt_error *err)
{
    if (!path || !dest)
        return nt_error_set(err, NT_ERR_INPUT, "nt_plot_format_from_path: %s is NULL", !path ? "path" : "dest");
    const char *slash = strrchr(path, '/');
    const char *base = slash ? slash + 1 : path;
    const char *dot = strrchr(base, '.');
    if (dot && dot != base) {
        if (strcasecmp(dot, ".png") == 0) {
            *dest = NT_PLOT_FORMAT_PNG;
            return NT_OK;
        }
        if (strcasecmp(dot, ".svg") == 0) {
            *dest = NT_PLOT_FORMAT_SVG;
            return NT_OK;
        }
        if (strcasecmp(dot, ".pdf") == 0) {
            *dest = NT_PLOT_FORMAT_PDF;
            return NT_OK;
        }
    }
    return nt_error_set(err, NT_ERR_INPUT, "%s: unknown figure format %s%s (use .png, .svg or .pdf)", path,
                        dot && dot != base ? "'" : "(no extension)", dot && dot != base ? dot : "");
}

static cairo_status_t write_stream(void *closure, const unsigned char *data, unsigned int length)
{
    FILE *fp = closure;
    return fwrite(data, 1, length, fp) == length ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

nt_result nt_plot_canvas_open(nt_plot_canvas *c, const char *path, double width, double height, nt_error *err)
{
    nt_error scratch = { 0 }; /* err may be NULL: a message for this function to read back */
    if (!err)
        err = &scratch;
    memset(c, 0, sizeof *c);
    nt_result r = nt_plot_format_from_path(path, &c->format, err);
    if (r != NT_OK)
        return r;
    if (!(width >= 16.0 && height >= 16.0 && width <= 16384.0 && height <= 16384.0))
        return nt_error_set(err, NT_ERR_INPUT, "%s: figure size %g x %g out of range (16..16384)", path, width, height);
    r = nt_atomic_file_open(&c->file, path, err);
    if (r != NT_OK)
        return r;
    c->width = width;
    c->height = height;
    switch (c->format) {
    case NT_PLOT_FORMAT_PNG:
        c->surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)ceil(width), (int)ceil(height));
        break;
    case NT_PLOT_FORMAT_SVG:
        c->surface = cairo_svg_surface_create_for_stream(write_stream, c->file.fp, width, height);
        break;
    case NT_PLOT_FORMAT_PDF:
        c->surface = cairo_pdf_surface_create_for_stream(write_stream, c->file.fp, width, height);
        cairo_pdf_surface_set_metadata(c->surface, CAIRO_PDF_METADATA_CREATOR, "nutate " NUTATE_VERSION);
        break;
    }
    if (cairo_surface_status(c->surface) != CAIRO_STATUS_SUCCESS) {
        cairo_status_t st = cairo_surface_status(c->surface);
        nt_plot_canvas_abort(c);
        return nt_error_set(err, st == CAIRO_STATUS_NO_MEMORY ? NT_ERR_NOMEM : NT_ERR_IO,
                            "%s: cannot make the figure: %s", path, cairo_status_to_string(st));
    }
    c->cr = cairo_create(c->surface);
    cairo_set_source_rgb(c->cr, 1.0, 1.0, 1.0);
    cairo_paint(c->cr);
    if (nt_plot_fonts_load(c, err) != NT_OK) {
        nt_plot_canvas_abort(c);
        return err->code;
    }
    return NT_OK;
}

nt_result nt_plot_canvas_commit(nt_plot_canvas *c, nt_error *err)
{
    cairo_status_t st = cairo_status(c->cr);
    cairo_destroy(c->cr);
    c->cr = NULL;
    if (st == CAIRO_STATUS_SUCCESS) {
        if (c->format == NT_PLOT_FORMAT_PNG) {
            cairo_surface_flush(c->surface);
            st = cairo_surface_write_to_png_stream(c->surface, write_stream, c->file.fp);
        } else {
            cairo_surface_finish(c->surface);
            st = cairo_surface_status(c->surface);
        }
    }
    if (st != CAIRO_STATUS_SUCCESS) {
        char path[sizeof c->file.path];
        memcpy(path, c->file.path, sizeof path);
        nt_plot_canvas_abort(c);
        return nt_error_set(err, st == CAIRO_STATUS_NO_MEMORY ? NT_ERR_NOMEM : NT_ERR_IO,
                            "%s: writing the figure failed: %s", path, cairo_status_to_string(st));
    }
    cairo_surface_destroy(c->surface);
    c->surface = NULL;
    nt_plot_fonts_release(c);
    return nt_atomic_file_commit(&c->file, err);
}

void nt_plot_canvas_abort(nt_plot_canvas *c)
{
    if (!c)
        return;
    if (c->cr)
        cairo_destroy(c->cr);
    c->cr = NULL;
    if (c->surface) {
        /* A vector surface writes its tail into the stream when finished: do it before the
         * file closes, then the temporary goes. */
        cairo_surface_finish(c->surface);
        cairo_surface_destroy(c->surface);
    }
    c->surface = NULL;
    nt_plot_fonts_release(c);
    nt_atomic_file_abort(&c->file);
}
