/* nutate — the compare module's metrics against values worked out by hand on small images. */
#include <math.h>
#include <string.h>

#include "nt_test.h"
#include "nutate/compare.h"

static nt_image make(int w, int h, uint8_t r, uint8_t g, uint8_t b, uint8_t a)
{
    nt_image img;
    nt_error err_, *err = &err_;
    if (nt_image_create(&img, w, h, err) != NT_OK)
        abort();
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            uint8_t *p = nt_image_row(&img, y) + 4 * x;
            p[0] = r, p[1] = g, p[2] = b, p[3] = a;
        }
    return img;
}

static void set_px(nt_image *img, int x, int y, uint8_t r, uint8_t g, uint8_t b)
{
    uint8_t *p = nt_image_row(img, y) + 4 * x;
    p[0] = r, p[1] = g, p[2] = b;
}

static void test_identical_images_are_perfect(void)
{
    nt_image a = make(20, 15, 10, 200, 30, 255), b = make(20, 15, 10, 200, 30, 255);
    nt_compare_metrics m;
    nt_error err_, *err = &err_;
    nt_compare_def def = nt_compare_def_default();
    ENSURE_OK(nt_compare_images(&a, &b, &def, &m, err), err);
    ENSURE(m.max_diff == 0);
    ENSURE(m.bad_pixels == 0);
    ENSURE(m.rmse == 0.0);
    ENSURE(isinf(m.psnr) && m.psnr > 0);
    ENSURE(m.ssim == 1.0);
    nt_compare_limits lim = nt_compare_limits_default();
    ENSURE(nt_compare_judge(&m, &lim).all);
    nt_image_destroy(&a);
    nt_image_destroy(&b);
}

/* One pixel of 4x4 differs by 30 in R only: MSE over R, G, B = 30^2 / (16 * 3) = 18.75,
 * RMSE = 4.330127..., PSNR = 10 log10(65025 / 18.75) = 35.400791 dB. */
static void test_one_pixel_by_hand(void)
{
    nt_image a = make(4, 4, 100, 100, 100, 255), b = make(4, 4, 100, 100, 100, 255);
    set_px(&b, 2, 1, 130, 100, 100);
    nt_compare_metrics m;
    nt_error err_, *err = &err_;
    nt_compare_def def = nt_compare_def_default();
    ENSURE_OK(nt_compare_images(&a, &b, &def, &m, err), err);
    ENSURE(m.max_diff == 30);
    ENSURE(m.bad_pixels == 1); /* 30 > the default threshold 16 */
    ENSURE_NEAR(m.bad_fraction, 1.0 / 16.0, 1e-15);
    ENSURE_NEAR(m.mse, 18.75, 1e-12);
    ENSURE_NEAR(m.rmse, sqrt(18.75), 1e-12);
    ENSURE_NEAR(m.psnr, 10.0 * log10(65025.0 / 18.75), 1e-12);
    ENSURE_NEAR(m.psnr, 35.400791, 1e-6);
    /* default limits: identical required */
    nt_compare_limits lim = nt_compare_limits_default();
    ENSURE(!nt_compare_judge(&m, &lim).all);
    lim.has_max_diff = true, lim.max_diff = 30;
    ENSURE(nt_compare_judge(&m, &lim).all);
    lim.max_diff = 29;
    ENSURE(!nt_compare_judge(&m, &lim).all);
    lim = nt_compare_limits_default();
    lim.has_max_bad = true, lim.max_bad = 0.0625, lim.bad_is_fraction = true;
    ENSURE(nt_compare_judge(&m, &lim).all);
    lim.max_bad = 0.06;
    ENSURE(!nt_compare_judge(&m, &lim).all);
    lim = nt_compare_limits_default();
    lim.has_min_psnr = true, lim.min_psnr = 35.4;
    ENSURE(nt_compare_judge(&m, &lim).all);
    lim.min_psnr = 35.5;
    ENSURE(!nt_compare_judge(&m, &lim).psnr);
    def.pixel_threshold = 30; /* "more than the threshold": 30 is not bad at 30 */
    ENSURE_OK(nt_compare_images(&a, &b, &def, &m, err), err);
    ENSURE(m.bad_pixels == 0);
    nt_image_destroy(&a);
    nt_image_destroy(&b);
}

/* Alpha counts for max_diff and bad pixels, not for RMSE/PSNR/SSIM (defined over R, G, B). */
static void test_alpha_only_difference(void)
{
    nt_image a = make(3, 3, 50, 60, 70, 255), b = make(3, 3, 50, 60, 70, 200);
    nt_compare_metrics m;
    nt_error err_, *err = &err_;
    ENSURE_OK(nt_compare_images(&a, &b, NULL, &m, err), err);
    ENSURE(m.max_diff == 55);
    ENSURE(m.bad_pixels == 9);
    ENSURE(m.rmse == 0.0);
    ENSURE(isinf(m.psnr));
    nt_image_destroy(&a);
    nt_image_destroy(&b);
}

static void test_size_mismatch_is_bad_input(void)
{
    nt_image a = make(4, 4, 0, 0, 0, 255), b = make(4, 5, 0, 0, 0, 255);
    nt_compare_metrics m;
    nt_error err_ = { 0 }, *err = &err_;
    ENSURE(nt_compare_images(&a, &b, NULL, &m, err) == NT_ERR_INPUT);
    ENSURE_MSG(strstr(err->message, "4x4") && strstr(err->message, "4x5"), "%s", err->message);
    nt_image_destroy(&a);
    nt_image_destroy(&b);
}

/* SSIM with one window: on an 11x11 image there is a single valid position, so SSIM is the
 * formula applied to Gaussian-weighted moments, computed here directly in double. */
static void test_ssim_single_window_by_hand(void)
{
    enum { N = 11 };
    float a[N * N], b[N * N];
    double w[N], ws = 0;
    for (int k = 0; k < N; k++)
        ws += (w[k] = exp(-(k - 5) * (k - 5) / (2 * 1.5 * 1.5)));
    for (int i = 0; i < N * N; i++) {
        a[i] = (float)((i * 37) % 256);
        b[i] = (float)((i * 37 + (i % 7) * 11) % 256);
    }
    double ma = 0, mb = 0, maa = 0, mbb = 0, mab = 0;
    for (int y = 0; y < N; y++)
        for (int x = 0; x < N; x++) {
            double g = w[x] * w[y] / (ws * ws), va = a[y * N + x], vb = b[y * N + x];
            ma += g * va, mb += g * vb, maa += g * va * va, mbb += g * vb * vb, mab += g * va * vb;
        }
    double c1 = 6.5025, c2 = 58.5225;
    double va = maa - ma * ma, vb = mbb - mb * mb, cov = mab - ma * mb;
    double expect = (2 * ma * mb + c1) * (2 * cov + c2) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
    double s;
    nt_error err_, *err = &err_;
    ENSURE_OK(nt_compare_ssim_luma(a, b, N, N, &s, err), err);
    /* float moments: ~1e-7 relative on values up to 65025, tolerance 1e-4 on SSIM. */
    ENSURE_NEAR(s, expect, 1e-4);
    ENSURE(s < 0.9); /* the test images do differ */
    ENSURE_OK(nt_compare_ssim_luma(a, a, N, N, &s, err), err);
    ENSURE(s == 1.0);
}

/* The classic SSIM property: a constant offset of luma changes only the luminance term. For a
 * uniform image of 100 against 110 the structure terms are (0 + C2)/(0 + C2) = 1 and
 * SSIM = (2*100*110 + C1) / (100^2 + 110^2 + C1) at every window position. */
static void test_ssim_uniform_offset(void)
{
    nt_image a = make(40, 30, 100, 100, 100, 255), b = make(40, 30, 110, 110, 110, 255);
    nt_compare_metrics m;
    nt_error err_, *err = &err_;
    ENSURE_OK(nt_compare_images(&a, &b, NULL, &m, err), err);
    double c1 = 6.5025;
    /* luma of (100,100,100) is 100 up to float rounding of 0.299 + 0.587 + 0.114 */
    ENSURE_NEAR(m.ssim, (2 * 100.0 * 110.0 + c1) / (100.0 * 100.0 + 110.0 * 110.0 + c1), 1e-5);
    nt_image_destroy(&a);
    nt_image_destroy(&b);
}

/* SSIM on several threads (bands of rows) is the very same double as on one, and as from whole
 * luma planes: each row's sum is computed alone and the rows are added in order. 300 x 700 of pseudo-random noise, and a
 * copy with every 7th pixel changed, on 1 to 7 threads (700 rows: bands of 98 to 690 rows). */
static void test_ssim_threads_same_value(void)
{
    nt_image a = make(300, 700, 0, 0, 0, 255), b = make(300, 700, 0, 0, 0, 255);
    unsigned seed = 12345;
    for (int y = 0; y < 700; y++)
        for (int x = 0; x < 300; x++) {
            seed = seed * 1103515245u + 12345u;
            uint8_t v = (uint8_t)(seed >> 16);
            set_px(&a, x, y, v, (uint8_t)(v / 2), (uint8_t)(255 - v));
            set_px(&b, x, y, (uint8_t)((x + y) % 7 ? v : v / 3), (uint8_t)(v / 2), (uint8_t)(255 - v));
        }
    nt_compare_def def = nt_compare_def_default();
    nt_compare_metrics one, many;
    nt_error err_, *err = &err_;
    def.threads = 1;
    ENSURE_OK(nt_compare_images(&a, &b, &def, &one, err), err);
    ENSURE(one.ssim > 0.3 && one.ssim < 0.99);
    /* nt_compare_images computes luma row by row: the same double as from whole luma planes. */
    float *la = malloc(2 * sizeof(float) * 300 * 700);
    double from_planes = -2;
    ENSURE(la != NULL);
    if (la) {
        nt_compare_luma(&a, la);
        nt_compare_luma(&b, la + 300 * 700);
        ENSURE_OK(nt_compare_ssim_luma(la, la + 300 * 700, 300, 700, &from_planes, err), err);
        free(la);
    }
    ENSURE(from_planes == one.ssim);
    for (int t = 2; t <= 7; t++) {
        def.threads = t;
        ENSURE_OK(nt_compare_images(&a, &b, &def, &many, err), err);
        ENSURE(many.ssim == one.ssim);
    }
    nt_image_destroy(&a);
    nt_image_destroy(&b);
}

/* An antialiased edge: a black square on white; the expected has a grey edge column of blend
 * values, the actual has a slightly different blend there. The pixels differ by 40 (over the
 * threshold) but they are edge pixels between two solid regions: excused with antialias. A lone
 * pixel changed in the middle of the white region is not. */
static void test_antialiased_edge_is_excused(void)
{
    nt_image a = make(12, 12, 255, 255, 255, 255), b = make(12, 12, 255, 255, 255, 255);
    for (int y = 2; y < 10; y++) {
        for (int x = 2; x < 6; x++) {
            set_px(&a, x, y, 0, 0, 0);
            set_px(&b, x, y, 0, 0, 0);
        }
        set_px(&a, 6, y, 128, 128, 128);
        set_px(&b, 6, y, 168, 168, 168);
    }
    nt_compare_metrics m;
    nt_error err_, *err = &err_;
    nt_compare_def def = nt_compare_def_default();
    ENSURE_OK(nt_compare_images(&a, &b, &def, &m, err), err);
    ENSURE(m.bad_pixels == 8);
    def.antialias = true;
    ENSURE_OK(nt_compare_images(&a, &b, &def, &m, err), err);
    ENSURE_MSG(m.bad_pixels == 0 && m.aa_pixels == 8, "bad %lld aa %lld", m.bad_pixels, m.aa_pixels);
    set_px(&b, 9, 5, 200, 200, 200); /* a real defect in the flat white */
    ENSURE_OK(nt_compare_images(&a, &b, &def, &m, err), err);
    ENSURE_MSG(m.bad_pixels == 1, "bad %lld", m.bad_pixels);

    nt_image d;
    ENSURE_OK(nt_compare_diff_image(&a, &b, &def, &d, err), err);
    const uint8_t *bg = nt_image_row(&d, 0), *edge = nt_image_row(&d, 5) + 4 * 6, *defect = nt_image_row(&d, 5) + 4 * 9;
    ENSURE(bg[0] == bg[1] && bg[1] == bg[2] && bg[0] >= 229); /* faded white */
    ENSURE(edge[0] == 0 && edge[2] > 200);                    /* cyan: excused */
    ENSURE(defect[0] > 200 && defect[2] < 60);                /* heat: red-orange */
    const uint8_t *inside = nt_image_row(&d, 5) + 4 * 3;      /* black, faded: 255 - 0.1 * 255 = 229.5 */
    ENSURE(inside[0] == 230);
    nt_image_destroy(&d);
    nt_image_destroy(&a);
    nt_image_destroy(&b);
}

int main(void)
{
    RUN(test_identical_images_are_perfect);
    RUN(test_one_pixel_by_hand);
    RUN(test_alpha_only_difference);
    RUN(test_size_mismatch_is_bad_input);
    RUN(test_ssim_single_window_by_hand);
    RUN(test_ssim_uniform_offset);
    RUN(test_ssim_threads_same_value);
    RUN(test_antialiased_edge_is_excused);
    return nt_test_finish();
}
