/* nutate plot — colours and dash patterns. */
#include "nutate/scene.h"
#include "plot_internal.h"

nt_plot_rgb nt_plot_palette(int index)
{
    /* The palette's series (src/scene/palette.c): apart under the common colour-vision
     * deficiencies on both pages; past the sixth, colours repeat and dashes tell them apart. */
    nt_color c =
        nt_palette_of(NT_THEME_DARK)->series[((index % NT_PALETTE_SERIES) + NT_PALETTE_SERIES) % NT_PALETTE_SERIES];
    return (nt_plot_rgb){ c.r, c.g, c.b };
}

void nt_plot_set_color(cairo_t *cr, nt_plot_rgb c)
{
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
}

void nt_plot_set_dash(cairo_t *cr, nt_plot_dash dash, double lw)
{
    /* Patterns in line widths, as matplotlib's (dashed 3.7/1.6, dotted 1/1.65, dash-dot). */
    double d[4];
    switch (dash) {
    case NT_PLOT_DASHED:
        d[0] = 3.7 * lw;
        d[1] = 1.6 * lw;
        cairo_set_dash(cr, d, 2, 0.0);
        cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
        return;
    case NT_PLOT_DOTTED:
        /* Round caps turn zero-length dashes into dots. */
        d[0] = 0.0;
        d[1] = 2.0 * lw;
        cairo_set_dash(cr, d, 2, 0.0);
        cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
        return;
    case NT_PLOT_DASHDOT:
        d[0] = 6.4 * lw;
        d[1] = 1.6 * lw;
        d[2] = 0.0;
        d[3] = 1.6 * lw;
        cairo_set_dash(cr, d, 4, 0.0);
        cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
        return;
    case NT_PLOT_SOLID: break;
    }
    cairo_set_dash(cr, NULL, 0, 0.0);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
}

/* The page of a figure in either theme: white for print, blue-black for the dark theme (the
 * colour of the animation's background, so a figure and a video sit together on a slide). */
nt_plot_rgb nt_plot_background(nt_plot_theme theme)
{
    nt_color c = nt_palette_of(theme == NT_PLOT_THEME_DARK ? NT_THEME_DARK : NT_THEME_LIGHT)->plot_background;
    return (nt_plot_rgb){ c.r, c.g, c.b };
}
