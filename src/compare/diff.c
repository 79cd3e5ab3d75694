/* nutate — the difference image: where two images differ, and by how much, at a glance.
 *
 * Background: the expected image's luma, faded to 10 % contrast towards white (as pixelmatch's
 * diff output), so the scene stays recognisable without competing with the marks. Marks: the
 * largest channel difference d of each differing pixel through a heat ramp on a square-root scale
 * (small differences must stay visible): pale yellow (d = 1) -> orange (d = 16) -> red (d = 64)
 * -> dark red (d = 255). Pixels excused as antialiasing are cyan, so a reader sees both what was
 * forgiven and what was not. */
#include "nutate/compare.h"

#include <math.h>
#include <stdlib.h>

#include "antialias.h"

typedef struct rgb {
    uint8_t r, g, b;
} rgb;

/* Heat ramp stops on t = sqrt(d / 255): d = 1, 16, 64, 255. */
static rgb heat(int d)
{
    static const struct {
        double t;
        double r, g, b;
    } stops[] = {
        { 0.0626, 255, 236, 120 }, /* d = 1: pale yellow */
        { 0.2505, 255, 150, 0 },   /* d = 16: orange */
        { 0.5010, 230, 0, 0 },     /* d = 64: red */
        { 1.0000, 110, 0, 20 },    /* d = 255: dark red */
    };
    double t = sqrt(d / 255.0);
    int n = (int)(sizeof stops / sizeof stops[0]);
    if (t <= stops[0].t)
        return (rgb){ 255, 236, 120 };
    for (int i = 1; i < n; i++) {
        if (t <= stops[i].t) {
            double f = (t - stops[i - 1].t) / (stops[i].t - stops[i - 1].t);
            return (rgb){ (uint8_t)lround(stops[i - 1].r + f * (stops[i].r - stops[i - 1].r)),
                          (uint8_t)lround(stops[i - 1].g + f * (stops[i].g - stops[i - 1].g)),
                          (uint8_t)lround(stops[i - 1].b + f * (stops[i].b - stops[i - 1].b)) };
        }
    }
    return (rgb){ 110, 0, 20 };
}

nt_result nt_compare_diff_image(const nt_image *expected, const nt_image *actual, const nt_compare_def *def,
                                nt_image *dest, nt_error *err)
{
    if (!dest)
        return nt_error_set(err, NT_ERR_INPUT, "diff image: dest is NULL");
    nt_result r = nt_compare_check_sizes(expected, actual, err);
    if (r != NT_OK)
        return r;
    r = nt_image_create(dest, expected->width, expected->height, err);
    if (r != NT_OK)
        return r;
    rgb lut[256];
    for (int d = 0; d < 256; d++)
        lut[d] = heat(d);
    const bool aa = def && def->antialias;
    const int thr = (!def || def->pixel_threshold < 0) ? NT_COMPARE_PIXEL_THRESHOLD : def->pixel_threshold;
    for (int y = 0; y < expected->height; y++) {
        const uint8_t *p = nt_image_row(expected, y), *q = nt_image_row(actual, y);
        uint8_t *o = nt_image_row(dest, y);
        for (int x = 0; x < expected->width; x++, p += 4, q += 4, o += 4) {
            int d = 0;
            for (int c = 0; c < 4; c++) {
                int e = abs((int)p[c] - (int)q[c]);
                d = e > d ? e : d;
            }
            rgb c;
            if (d == 0) {
                /* Luma composited over white by its alpha, then faded: 255 + 0.1 (Y - 255). */
                double yl = (0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2]) * p[3] / 255.0 + (255 - p[3]);
                uint8_t g = (uint8_t)lround(255.0 + 0.1 * (yl - 255.0));
                c = (rgb){ g, g, g };
            } else if (aa && d > thr &&
                       (nt_compare_is_antialiased(expected, actual, x, y) ||
                        nt_compare_is_antialiased(actual, expected, x, y))) {
                c = (rgb){ 0, 200, 230 };
            } else {
                c = lut[d];
            }
            o[0] = c.r, o[1] = c.g, o[2] = c.b, o[3] = 255;
        }
    }
    return NT_OK;
}
