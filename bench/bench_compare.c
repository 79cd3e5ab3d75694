/* nutate — speed of the compare metrics on two 1280x720 frames (docs/design.md: < 50 ms for all
 * metrics). Prints the median of 15 runs of nt_compare_images (all metrics, antialias on: wall
 * and CPU time on one thread, wall on as many threads as processors), of SSIM alone, and of
 * the diff image. Usage: bench_compare [EXPECTED.png ACTUAL.png] */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>

#include "nutate/compare.h"
#include "nutate/png.h"
#include "bench_util.h"

#include <unistd.h>

/* CPU time of the process, s (user + sys of every thread). */
static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* A synthetic frame: gradients and discs, the second one shifted by a pixel in a band. */
static void synth(nt_image *img, int shift)
{
    for (int y = 0; y < img->height; y++)
        for (int x = 0; x < img->width; x++) {
            uint8_t *p = nt_image_row(img, y) + 4 * x;
            int xs = (y > 300 && y < 400) ? x + shift : x;
            int dx = xs - 640, dy = y - 360;
            int in = dx * dx + dy * dy < 200 * 200;
            p[0] = (uint8_t)(in ? 220 : xs / 5);
            p[1] = (uint8_t)(in ? 90 : y / 3);
            p[2] = (uint8_t)((xs + y) / 8);
            p[3] = 255;
        }
}

int main(int argc, char **argv)
{
    nt_image a = { 0 }, b = { 0 };
    nt_error err;
    if (argc == 3) {
        if (nt_png_read(argv[1], &a, &err) != NT_OK || nt_png_read(argv[2], &b, &err) != NT_OK) {
            fprintf(stderr, "%s\n", err.message);
            return 2;
        }
    } else {
        if (nt_image_create(&a, 1280, 720, &err) != NT_OK || nt_image_create(&b, 1280, 720, &err) != NT_OK)
            return 3;
        synth(&a, 0);
        synth(&b, 1);
    }
    enum { RUNS = 15 };
    double t_all[RUNS], c_all[RUNS], t_par[RUNS], t_ssim[RUNS], t_diff[RUNS], t_png[RUNS];
    double t_def[RUNS], c_def[RUNS], t_defpar[RUNS];
    nt_compare_def plain = nt_compare_def_default(); /* what `nutate compare` does by default */
    long procs = sysconf(_SC_NPROCESSORS_ONLN);
    nt_compare_def def = nt_compare_def_default();
    def.antialias = true;
    def.threads = 1;
    nt_compare_metrics m = { 0 };
    float *la = malloc(sizeof(float) * (size_t)a.width * (size_t)a.height * 2);
    for (int i = 0; i < RUNS; i++) {
        double c0 = cpu_now(), t0 = nt_bench_now();
        nt_compare_images(&a, &b, &def, &m, &err);
        double t1 = nt_bench_now();
        c_all[i] = cpu_now() - c0;
        def.threads = (int)procs;
        nt_compare_images(&a, &b, &def, &m, &err);
        t_par[i] = nt_bench_now() - t1;
        def.threads = 1;
        plain.threads = 1;
        double c3 = cpu_now(), t3p = nt_bench_now();
        nt_compare_images(&a, &b, &plain, &m, &err);
        t_def[i] = nt_bench_now() - t3p;
        c_def[i] = cpu_now() - c3;
        plain.threads = (int)procs;
        t3p = nt_bench_now();
        nt_compare_images(&a, &b, &plain, &m, &err);
        t_defpar[i] = nt_bench_now() - t3p;
        nt_compare_images(&a, &b, &def, &m, &err); /* m: the antialias run's, printed below */
        t1 = nt_bench_now();
        double s;
        nt_compare_luma(&a, la);
        nt_compare_luma(&b, la + (size_t)a.width * a.height);
        nt_compare_ssim_luma(la, la + (size_t)a.width * a.height, a.width, a.height, &s, &err);
        double t2 = nt_bench_now();
        nt_image d = { 0 };
        nt_compare_diff_image(&a, &b, &def, &d, &err);
        double t3 = nt_bench_now();
        nt_image_destroy(&d);
        t_all[i] = t1 - t0, t_ssim[i] = t2 - t1, t_diff[i] = t3 - t2;
        if (argc == 3) {
            nt_image x = { 0 }, y = { 0 };
            double t4 = nt_bench_now();
            nt_png_read(argv[1], &x, &err);
            nt_png_read(argv[2], &y, &err);
            t_png[i] = nt_bench_now() - t4;
            nt_image_destroy(&x);
            nt_image_destroy(&y);
        } else {
            t_png[i] = 0;
        }
    }
    printf("%dx%d: all metrics %.1f ms (cpu %.1f ms; on %ld threads %.1f ms; ssim alone %.1f ms), diff image "
           "%.1f ms, reading both PNGs %.1f ms (medians of %d)\n",
           a.width, a.height, 1e3 * nt_bench_median(t_all, RUNS), 1e3 * nt_bench_median(c_all, RUNS), procs,
           1e3 * nt_bench_median(t_par, RUNS), 1e3 * nt_bench_median(t_ssim, RUNS), 1e3 * nt_bench_median(t_diff, RUNS),
           1e3 * nt_bench_median(t_png, RUNS), RUNS);
    printf("%dx%d defaults (no antialias, SSIM included): %.1f ms (cpu %.1f ms; on %ld threads %.1f ms)\n", a.width,
           a.height, 1e3 * nt_bench_median(t_def, RUNS), 1e3 * nt_bench_median(c_def, RUNS), procs,
           1e3 * nt_bench_median(t_defpar, RUNS));
    printf("max_diff %d bad %lld aa %lld rmse %.4f psnr %.3f ssim %.6f\n", m.max_diff, m.bad_pixels, m.aa_pixels,
           m.rmse, m.psnr, m.ssim);
    free(la);
    nt_image_destroy(&a);
    nt_image_destroy(&b);
    return 0;
}
