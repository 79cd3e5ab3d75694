/* Tests of the plot module: the nice-tick algorithm, tick labels, axis ranges, the exact
 * outlines of the gravity-gradient stability regions checked against the four roll-yaw
 * conditions, and a figure written to each format. */
#include <string.h>

#include "nt_test.h"
#include "nutate/plot.h"

static void expect_ticks(double lo, double hi, int max, const double *want, int n)
{
    nt_plot_ticks t;
    nt_plot_ticks_compute(lo, hi, max, &t);
    ENSURE_MSG(t.count == n, "[%g, %g] max %d: %d ticks, want %d", lo, hi, max, t.count, n);
    for (int i = 0; i < n && i < t.count; i++)
        ENSURE_NEAR(t.values[i], want[i], 1e-12 * fabs(hi - lo)); /* multiples of the step */
}

static void test_ticks_one_two_five(void)
{
    expect_ticks(0.0, 7.3, 7, (const double[]){ 0, 2, 4, 6 }, 4);
    expect_ticks(0.0, 20.0, 11, (const double[]){ 0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20 }, 11);
    expect_ticks(0.0, 20.0, 7, (const double[]){ 0, 5, 10, 15, 20 }, 5);
    expect_ticks(0.0, 12000.0, 7, (const double[]){ 0, 2000, 4000, 6000, 8000, 10000, 12000 }, 7);
    expect_ticks(-0.013, 0.021, 4, (const double[]){ -0.01, 0.0, 0.01, 0.02 }, 4);
    expect_ticks(-0.013, 0.021, 7, (const double[]){ -0.01, -0.005, 0.0, 0.005, 0.01, 0.015, 0.02 }, 7);
    nt_plot_ticks t;
    nt_plot_ticks_compute(-1.0, 1.0, 9, &t);
    ENSURE_NEAR(t.step, 0.5, 1e-15); /* 0.25 is not 1-2-5: the next step up is 0.5 */
    /* The ends sit on ticks despite rounding in the range (0.1 + 0.2 > 0.3). */
    nt_plot_ticks_compute(0.0, 0.1 + 0.2, 4, &t);
    ENSURE(t.count == 4 && fabs(t.values[3] - 0.3) < 1e-15);
    /* Step is always 1, 2 or 5 times a power of ten, and count within max, for many ranges. */
    for (int i = 1; i < 400; i++) {
        double lo = -0.37 * i * i, hi = 1.1 * i * i * i;
        nt_plot_ticks_compute(lo, hi, 6, &t);
        double m = t.step / pow(10.0, floor(log10(t.step) + 1e-12));
        ENSURE_MSG(fabs(m - 1) < 1e-9 || fabs(m - 2) < 1e-9 || fabs(m - 5) < 1e-9, "step %g", t.step);
        ENSURE(t.count >= 2 && t.count <= 6);
    }
}

static void test_tick_labels(void)
{
    nt_plot_ticks t;
    char buf[64];
    nt_plot_ticks_compute(-0.013, 0.021, 4, &t);
    nt_plot_tick_label(&t, t.values[0], buf, sizeof buf);
    ENSURE_MSG(strcmp(buf, "\xe2\x88\x92"
                           "0.01") == 0,
               "got '%s'", buf); /* U+2212 minus */
    nt_plot_tick_label(&t, t.values[1], buf, sizeof buf);
    ENSURE_MSG(strcmp(buf, "0.00") == 0, "got '%s'", buf);
    nt_plot_ticks_note(&t, buf, sizeof buf);
    ENSURE(buf[0] == 0);
    /* Tiny values share a power of ten. */
    nt_plot_ticks_compute(-2.1e-12, 1.05e-12, 5, &t);
    ENSURE(t.exponent == -12);
    nt_plot_tick_label(&t, t.values[t.count - 1], buf, sizeof buf);
    ENSURE_MSG(strcmp(buf, "1") == 0, "got '%s'", buf);
    nt_plot_ticks_note(&t, buf, sizeof buf);
    ENSURE_MSG(strcmp(buf, "\xc3\x97"
                           "10^{\xe2\x88\x92"
                           "12}") == 0,
               "got '%s'", buf);
    /* A narrow range far from zero gets an offset. */
    nt_plot_ticks_compute(5000.0001, 5000.0009, 5, &t);
    ENSURE_NEAR(t.offset, 5000.0, 1e-9);
    nt_plot_ticks_note(&t, buf, sizeof buf);
    ENSURE_MSG(strstr(buf, "+ 5000") != NULL, "got '%s'", buf);
}

static void test_axis_range(void)
{
    double lo, hi;
    nt_plot_axis_range(0.0, 10.0, 0.05, false, &lo, &hi);
    ENSURE_NEAR(lo, -0.5, 1e-12);
    ENSURE_NEAR(hi, 10.5, 1e-12);
    nt_plot_axis_range(2.0, 3.0, 0.0, true, &lo, &hi);
    ENSURE_NEAR(lo, 0.0, 0.0);
    ENSURE_NEAR(hi, 3.0, 0.0);
    /* Flat, and variation under 1e-9 relative (integrator noise): widened to +-1 %. */
    nt_plot_axis_range(4.8, 4.8 + 1e-10, 0.05, false, &lo, &hi);
    ENSURE(lo < 4.76 && hi > 4.84);
    nt_plot_axis_range(0.0, 0.0, 0.05, false, &lo, &hi);
    ENSURE(lo == -1.0 && hi == 1.0);
}

/* The four roll-yaw conditions written out here, independent of the library's classifier. */
static int region_by_conditions(double k1, double k3)
{
    double l = 1.0 + 3.0 * k1 + k1 * k3;
    bool stable = k1 > k3 && k1 * k3 > 0.0 && l > 0.0 && l * l - 16.0 * k1 * k3 > 0.0;
    return !stable ? NT_GG_UNSTABLE : (k3 > 0.0 ? NT_GG_LAGRANGE : NT_GG_DEBRA_DELP);
}

static void test_regions_at_known_points(void)
{
    ENSURE(nt_gg_classify(0.5, 0.2, NULL) == NT_GG_LAGRANGE);
    ENSURE(region_by_conditions(0.5, 0.2) == NT_GG_LAGRANGE);
    /* (-0.05, -0.5): L = 0.875, L^2 = 0.766 > 16 k1 k3 = 0.4, k1 > k3: DeBra-Delp. */
    ENSURE(nt_gg_classify(-0.05, -0.5, NULL) == NT_GG_DEBRA_DELP);
    ENSURE(region_by_conditions(-0.05, -0.5) == NT_GG_DEBRA_DELP);
    /* (-0.5, -0.9): L = -0.05 < 0, unstable (the region is a sliver near k1 = 0). */
    ENSURE(nt_gg_classify(-0.5, -0.9, NULL) == NT_GG_UNSTABLE);
    ENSURE(region_by_conditions(-0.5, -0.9) == NT_GG_UNSTABLE);
    ENSURE(nt_gg_classify(0.2, 0.5, NULL) == NT_GG_UNSTABLE); /* k1 < k3: pitch */
    /* The boundary formulas: on the curve the discriminant vanishes; the corner is on k1 = k3. */
    double c = nt_plot_debra_delp_corner();
    ENSURE_NEAR(c, -0.145898033750315, 1e-14);
    ENSURE_NEAR(nt_plot_debra_delp_lower(c), c, 1e-12);
    for (double k1 = -0.99; k1 < -0.01; k1 += 0.01) {
        double k3 = nt_plot_debra_delp_lower(k1);
        double l = 1.0 + 3.0 * k1 + k1 * k3;
        ENSURE_NEAR(l * l - 16.0 * k1 * k3, 0.0, 1e-9 * (1.0 + l * l));
    }
    /* Just above the curve DeBra-Delp, just below unstable (k1 = -0.08: k3_low = -0.5). */
    ENSURE_NEAR(nt_plot_debra_delp_lower(-0.08), -0.5, 1e-12);
    ENSURE(region_by_conditions(-0.08, -0.5 + 1e-6) == NT_GG_DEBRA_DELP);
    ENSURE(region_by_conditions(-0.08, -0.5 - 1e-6) == NT_GG_UNSTABLE);
}

static bool inside(const double *xy, int n, double x, double y)
{
    bool in = false;
    for (int i = 0, j = n - 1; i < n; j = i++) {
        double xi = xy[2 * i], yi = xy[2 * i + 1], xj = xy[2 * j], yj = xy[2 * j + 1];
        if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi)
            in = !in;
    }
    return in;
}

/* The filled outlines agree with the conditions on a 401 x 401 grid of the square, except
 * within 2e-3 of a boundary (the grid cannot tell sides apart there; the sampled curve's chord
 * error is below 1e-5 with 600 samples). */
static void test_region_outlines_match_conditions(void)
{
    static double lag[2 * 8], dd[2 * 700];
    int nl = nt_plot_gg_region_outline(NT_GG_LAGRANGE, 600, lag, 8);
    int nd = nt_plot_gg_region_outline(NT_GG_DEBRA_DELP, 600, dd, 700);
    ENSURE(nl == 3);
    ENSURE(nd == 603);
    ENSURE(nt_plot_gg_region_outline(NT_GG_UNSTABLE, 600, dd, 700) == 0);
    int checked = 0, in_dd = 0, mismatches = 0;
    const double d = 2e-3;
    for (int i = 1; i < 400; i++) /* the square's edges are the outlines' edges: skipped */
        for (int j = 1; j < 400; j++) {
            double k1 = -1.0 + i / 200.0, k3 = -1.0 + j / 200.0;
            int r = region_by_conditions(k1, k3);
            bool near = k1 == 0.0 || k3 == 0.0 || k1 == k3; /* on a straight boundary */
            for (int a = -1; a <= 1; a++)
                for (int b = -1; b <= 1; b++)
                    near = near || region_by_conditions(k1 + a * d, k3 + b * d) != r;
            if (near)
                continue;
            int got = inside(lag, nl, k1, k3)  ? NT_GG_LAGRANGE
                      : inside(dd, nd, k1, k3) ? NT_GG_DEBRA_DELP
                                               : NT_GG_UNSTABLE;
            checked++;
            in_dd += r == NT_GG_DEBRA_DELP;
            if (got != r && mismatches++ < 5)
                fprintf(stderr, "(%g, %g): outline says %d, conditions %d\n", k1, k3, got, r);
        }
    ENSURE(mismatches == 0);
    ENSURE(checked > 140000);
    ENSURE(in_dd > 300); /* the sliver really was sampled */
}

static bool file_starts_with(const char *path, const char *magic, size_t n)
{
    FILE *f = fopen(path, "rb");
    char buf[16] = { 0 };
    size_t got = f ? fread(buf, 1, n, f) : 0;
    if (f)
        fclose(f);
    return got == n && memcmp(buf, magic, n) == 0;
}

static void test_write_formats(void)
{
    enum { N = 500 };
    static double t[N], y[N];
    for (int i = 0; i < N; i++) {
        t[i] = 0.02 * i;
        y[i] = i == 250 ? NAN : sin(t[i]);
    }
    nt_plot_series s = { "sin t", t, y, N, nt_plot_palette(0), NT_PLOT_SOLID };
    nt_plot_panel p = { "y (m)", &s, 1, true, true, 0.0 };
    nt_plot_figure_def d = nt_plot_figure_def_default();
    d.title = "test";
    d.panels = &p;
    d.panel_count = 1;
    d.width = 400;
    d.height = 250;
    nt_error err = { 0 };
    ENSURE_OK(nt_plot_figure_write(&d, "test_plot_out.png", &err), &err);
    ENSURE(file_starts_with("test_plot_out.png", "\x89PNG\r\n\x1a\n", 8));
    ENSURE_OK(nt_plot_figure_write(&d, "test_plot_out.PDF", &err), &err);
    ENSURE(file_starts_with("test_plot_out.PDF", "%PDF", 4));
    ENSURE_OK(nt_plot_figure_write(&d, "test_plot_out.svg", &err), &err);
    ENSURE(file_starts_with("test_plot_out.svg", "<?xml", 5));
    ENSURE(nt_plot_figure_write(&d, "test_plot_out.jpg", &err) == NT_ERR_INPUT);
    ENSURE(strstr(err.message, ".jpg") != NULL);
    ENSURE(nt_plot_figure_write(&d, "no-such-dir/x.png", &err) == NT_ERR_INPUT);
    d.panel_count = 0;
    ENSURE(nt_plot_figure_write(&d, "test_plot_out2.png", &err) == NT_ERR_INPUT);
    nt_plot_map_point pt = { "body", 0.9, 0.4 };
    nt_plot_stability_map_def m = nt_plot_stability_map_def_default();
    m.points = &pt;
    m.point_count = 1;
    ENSURE_OK(nt_plot_stability_map_write(&m, "test_plot_map.pdf", &err), &err);
    ENSURE(file_starts_with("test_plot_map.pdf", "%PDF", 4));
    remove("test_plot_out.png");
    remove("test_plot_out.PDF");
    remove("test_plot_out.svg");
    remove("test_plot_map.pdf");
}

int main(void)
{
    RUN(test_ticks_one_two_five);
    RUN(test_tick_labels);
    RUN(test_axis_range);
    RUN(test_regions_at_known_points);
    RUN(test_region_outlines_match_conditions);
    RUN(test_write_formats);
    return nt_test_finish();
}
