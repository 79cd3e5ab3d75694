/* nutate plot — the dark theme (a scenario's view.theme = dark): the page takes the dark
 * background, the text and the frame turn light; the default stays white for print. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "nt_test.h"
#include "nutate/image.h"
#include "nutate/plot.h"
#include "nutate/png.h"

/* Fraction of pixels brighter than `level` (of 255) in every channel. */
static double bright_share(const nt_image *img, int level)
{
    long n = 0;
    for (int y = 0; y < img->height; y++) {
        const uint8_t *p = nt_image_row(img, y);
        for (int x = 0; x < img->width; x++, p += 4)
            n += p[0] > level && p[1] > level && p[2] > level;
    }
    return (double)n / ((double)img->width * img->height);
}

static void test_plot_dark_and_light(void)
{
    enum { N = 200 };
    static double t[N], y[N];
    for (int i = 0; i < N; i++) {
        t[i] = 0.05 * i;
        y[i] = sin(t[i]);
    }
    nt_plot_series s = { "sin t", t, y, N, nt_plot_palette(0), NT_PLOT_SOLID };
    nt_plot_panel p = { "y (m)", &s, 1, true, true, 0.0 };
    nt_error err = { 0 };
    double share[2];
    for (int dark = 0; dark < 2; dark++) {
        nt_plot_figure_def d = nt_plot_figure_def_default();
        d.title = "theme";
        d.panels = &p;
        d.panel_count = 1;
        d.width = 400;
        d.height = 250;
        d.theme = dark ? NT_PLOT_THEME_DARK : NT_PLOT_THEME_LIGHT;
        const char *path = dark ? "test_plot_theme_dark.png" : "test_plot_theme_light.png";
        ENSURE_OK(nt_plot_figure_write(&d, path, &err), &err);
        nt_image img = { 0 };
        ENSURE_OK(nt_png_read(path, &img, &err), &err);
        if (!img.pixels)
            return;
        const uint8_t *c = nt_image_row(&img, 0);
        nt_plot_rgb bg = nt_plot_background(dark ? NT_PLOT_THEME_DARK : NT_PLOT_THEME_LIGHT);
        /* The corner is the page: its colour within one level of the theme's background. */
        ENSURE_MSG(fabs(c[0] - 255.0 * bg.r) <= 1.0 && fabs(c[1] - 255.0 * bg.g) <= 1.0 &&
                       fabs(c[2] - 255.0 * bg.b) <= 1.0,
                   "%s corner %d %d %d", path, c[0], c[1], c[2]);
        share[dark] = bright_share(&img, dark ? 120 : 200);
        nt_image_destroy(&img);
        remove(path);
    }
    /* White page: most pixels above 200. Dark page: only the ink is above 120 (the text and
     * the frame, light there: at 400 x 250 px some 80 px), yet it is there. */
    ENSURE_MSG(share[0] > 0.8, "light: %.3f bright", share[0]);
    ENSURE_MSG(share[1] < 0.1 && share[1] > 0.0003, "dark: %.4f bright", share[1]);
}

int main(void)
{
    RUN(test_plot_dark_and_light);
    return nt_test_finish();
}
