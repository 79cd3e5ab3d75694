/* nutate — image metrics: max difference, bad pixels, RMSE, PSNR (SSIM in ssim.c).
 *
 * One integer pass over the pixels gives the largest channel difference, the sum of squared
 * R, G, B differences (exact in 64 bits: at most 3 * 255^2 per pixel) and the candidates for
 * bad pixels; only those candidates pay for the antialiasing test. */
#include "nutate/compare.h"
#include "nutate/limits.h"

#include <math.h>
#include <stdlib.h>

#include "antialias.h"
#include "compare_internal.h"

nt_compare_def nt_compare_def_default(void)
{
    return (nt_compare_def){ .pixel_threshold = NT_COMPARE_PIXEL_THRESHOLD,
                             .antialias = false,
                             .max_pixels = NT_LIMIT_READ_PIXELS };
}

static int threshold_of(const nt_compare_def *def)
{
    if (!def || def->pixel_threshold < 0)
        return NT_COMPARE_PIXEL_THRESHOLD;
    return def->pixel_threshold > 255 ? 255 : def->pixel_threshold;
}

double nt_compare_psnr_from_mse(double mse)
{
    /* FFmpeg vf_psnr: 10 log10(max^2 / mse), the mse averaged over the components weighted by
     * their plane sizes (equal for RGB). */
    if (!(mse > 0))
        return INFINITY;
    return 10.0 * log10(255.0 * 255.0 / mse);
}

nt_result nt_compare_check_sizes(const nt_image *a, const nt_image *b, nt_error *err)
{
    if (!a || !b || !a->pixels || !b->pixels)
        return nt_error_set(err, NT_ERR_INPUT, "compare: an image is empty");
    if (a->width != b->width || a->height != b->height)
        return nt_error_set(err, NT_ERR_INPUT, "the images differ in size: expected is %dx%d, actual is %dx%d",
                            a->width, a->height, b->width, b->height);
    return NT_OK;
}

/* Largest channel difference of one pixel, R G B A. */
static inline int pixel_diff(const uint8_t *p, const uint8_t *q)
{
    int m = 0;
    for (int c = 0; c < 4; c++) {
        int d = abs((int)p[c] - (int)q[c]);
        m = d > m ? d : m;
    }
    return m;
}

nt_result nt_compare_images(const nt_image *expected, const nt_image *actual, const nt_compare_def *def,
                            nt_compare_metrics *out, nt_error *err)
{
    if (!out)
        return nt_error_set(err, NT_ERR_INPUT, "compare: out is NULL");
    nt_result r = nt_compare_check_sizes(expected, actual, err);
    if (r != NT_OK)
        return r;
    const int w = expected->width, h = expected->height;
    const int thr = threshold_of(def);
    const bool aa = def && def->antialias;
    *out = (nt_compare_metrics){ .width = w, .height = h, .ssim = 1.0 };

    uint64_t sq = 0;
    int max_diff = 0;
    long long bad = 0, excused = 0;
    for (int y = 0; y < h; y++) {
        const uint8_t *p = nt_image_row(expected, y), *q = nt_image_row(actual, y);
        /* Row sums in 32 bits (at most 16384 * 3 * 65025 < 2^32), vectorisable. */
        uint32_t row_sq = 0;
        uint8_t row_max = 0;
        for (int i = 0; i < 4 * w; i++) {
            int d = (int)p[i] - (int)q[i];
            uint8_t ad = (uint8_t)(d < 0 ? -d : d);
            row_max = ad > row_max ? ad : row_max;
            row_sq += (i & 3) == 3 ? 0u : (uint32_t)(d * d);
        }
        sq += row_sq;
        if (row_max > max_diff)
            max_diff = row_max;
        if (row_max <= thr)
            continue;
        for (int x = 0; x < w; x++) {
            if (pixel_diff(p + 4 * x, q + 4 * x) <= thr)
                continue;
            if (aa && (nt_compare_is_antialiased(expected, actual, x, y) ||
                       nt_compare_is_antialiased(actual, expected, x, y))) {
                excused++;
                continue;
            }
            bad++;
        }
    }
    double n = (double)w * (double)h;
    out->max_diff = max_diff;
    out->bad_pixels = bad;
    out->aa_pixels = excused;
    out->bad_fraction = (double)bad / n;
    out->mse = (double)sq / (3.0 * n);
    out->rmse = sqrt(out->mse);
    out->psnr = nt_compare_psnr_from_mse(out->mse);

    if (def && def->skip_ssim)
        return NT_OK;
    if (max_diff == 0)
        return NT_OK; /* identical pixels: SSIM is exactly 1 */
    return nt_compare_ssim_images_threads(expected, actual, def ? def->threads : 1, &out->ssim, err);
}

nt_compare_limits nt_compare_limits_default(void)
{
    return (nt_compare_limits){ 0 };
}

bool nt_compare_limits_any(const nt_compare_limits *lim)
{
    if (!lim)
        return false;
    return lim->has_max_diff || lim->has_max_bad || lim->has_max_rmse || lim->has_min_psnr || lim->has_min_ssim;
}

nt_compare_verdict nt_compare_judge(const nt_compare_metrics *m, const nt_compare_limits *lim)
{
    nt_compare_verdict v = { true, true, true, true, true, true };
    if (!m) /* nothing measured passes nothing */
        return (nt_compare_verdict){ false, false, false, false, false, false };
    static const nt_compare_limits none = { 0 }; /* a compound literal here would die with the if */
    if (!lim)
        lim = &none;
    if (!nt_compare_limits_any(lim)) {
        v.max_diff = m->max_diff == 0;
    } else {
        if (lim->has_max_diff)
            v.max_diff = m->max_diff <= lim->max_diff;
        if (lim->has_max_bad)
            v.bad = lim->bad_is_fraction ? m->bad_fraction <= lim->max_bad : (double)m->bad_pixels <= lim->max_bad;
        if (lim->has_max_rmse)
            v.rmse = m->rmse <= lim->max_rmse;
        /* psnr is +INFINITY for identical RGB, which passes any minimum. */
        if (lim->has_min_psnr)
            v.psnr = m->psnr >= lim->min_psnr;
        if (lim->has_min_ssim)
            v.ssim = m->ssim >= lim->min_ssim;
    }
    v.all = v.max_diff && v.bad && v.rmse && v.psnr && v.ssim;
    return v;
}
