/* nutate — the cost of the "view + plots" layout: ms per frame of a preset with its panels
 * against the same preset's view alone ([view] plots = none), 1280 x 720, 4x MSAA, overlay on,
 * no encoding; and the panels' own drawing per frame (the cached frame layer copied, the curves
 * up to t and the cursor drawn) on a canvas without GL.
 *
 *   bench_plots [PRESET] [FRAMES] [RUNS] [with|without]   (defaults: dzhanibekov, 120 frames,
 *                                                         5 runs, both layouts)
 *
 * Each run renders FRAMES frames of each layout, alternating which goes first; the figures are
 * the medians over the runs of each run's median ms/frame, and their ratio; in wall time, and in
 * the process's CPU time per frame (all threads: llvmpipe's rasterisers too), which a machine
 * shared with other jobs disturbs less. */
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "nutate/frame.h"
#include "nutate/plot_video.h"
#include "bench_util.h"

static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Median wall ms per frame; *cpu_ms gets the mean CPU ms per frame. */
static double run_frames(nt_frame_renderer *fr, const nt_pane *pane, int frames, double fps, nt_image *img,
                         double *cpu_ms)
{
    double c0 = cpu_now();
    double *ms = malloc((size_t)frames * sizeof *ms);
    nt_error err = { 0 };
    for (int i = 0; i < frames; i++) {
        double a = nt_bench_now();
        if (nt_frame_render(fr, pane, 1, i / fps, img, &err) != NT_OK) {
            fprintf(stderr, "bench_plots: %s\n", err.message);
            exit(3);
        }
        ms[i] = 1e3 * (nt_bench_now() - a);
    }
    *cpu_ms = 1e3 * (cpu_now() - c0) / frames;
    double m = nt_bench_median(ms, frames);
    free(ms);
    return m;
}

int main(int argc, char **argv)
{
    const char *preset = argc > 1 ? argv[1] : "dzhanibekov";
    int frames = argc > 2 ? atoi(argv[2]) : 120, runs = argc > 3 ? atoi(argv[3]) : 5;
    /* One layout only (for a profiler): the other's figure is reported as 0. */
    const char *only = argc > 4 ? argv[4] : "";
    bool do_with = strcmp(only, "without") != 0, do_without = strcmp(only, "with") != 0;
    if (frames < 3 || runs < 1 || runs > 64)
        return 2;
    static nt_scenario with, without;
    nt_error err = { 0 };
    if (nt_scenario_load(&with, preset, &err) != NT_OK || nt_scenario_validate(&with, &err) != NT_OK) {
        fprintf(stderr, "bench_plots: %s\n", err.message);
        return 3;
    }
    if (with.view.plot_count == 0) {
        with.view.plot_count = 2;
        with.view.plots[0] = NT_PLOT_OMEGA;
        with.view.plots[1] = NT_PLOT_NUTATION;
    }
    without = with;
    without.view.plot_count = 0;
    /* Samples as `render` takes them: 60 a video second. */
    double scale = nt_video_time_scale(with.physics.duration, with.view.time_scale), fps = 30.0 / scale;
    nt_model *model = NULL;
    nt_trajectory traj = { 0 };
    int count = (int)(with.physics.duration * 60.0 / scale) + 2;
    if (nt_model_create(&with.physics, &model, &err) != NT_OK ||
        nt_trajectory_compute(model, scale / 60.0, count, &traj, &err) != NT_OK) {
        fprintf(stderr, "bench_plots: %s\n", err.message);
        return 3;
    }
    nt_frame_def def = { .width = 1280, .height = 720, .msaa_samples = 4 };
    nt_frame_renderer *fa = NULL, *fb = NULL;
    if (nt_frame_renderer_create(&def, &fa, &err) != NT_OK || nt_frame_renderer_create(&def, &fb, &err) != NT_OK) {
        fprintf(stderr, "bench_plots: %s\n", err.message);
        return 3;
    }
    nt_pane pw = { &with, model, &traj }, po = { &without, model, &traj };
    nt_image ia = { 0 }, ib = { 0 };
    double cpu;
    run_frames(fa, &pw, 3, fps, &ia, &cpu); /* warm up: layouts, caches, first-use paging */
    run_frames(fb, &po, 3, fps, &ib, &cpu);
    double *mw = malloc((size_t)runs * sizeof *mw), *mo = malloc((size_t)runs * sizeof *mo);
    double *cw = calloc((size_t)runs, sizeof *cw), *co = calloc((size_t)runs, sizeof *co);
    for (int r = 0; r < runs; r++) {
        mw[r] = mo[r] = 0.0;
        if (r % 2 == 0) {
            mw[r] = do_with ? run_frames(fa, &pw, frames, fps, &ia, &cw[r]) : 0.0;
            mo[r] = do_without ? run_frames(fb, &po, frames, fps, &ib, &co[r]) : 0.0;
        } else {
            mo[r] = do_without ? run_frames(fb, &po, frames, fps, &ib, &co[r]) : 0.0;
            mw[r] = do_with ? run_frames(fa, &pw, frames, fps, &ia, &cw[r]) : 0.0;
        }
    }
    double a = nt_bench_median(mw, runs), b = nt_bench_median(mo, runs);
    double ca = nt_bench_median(cw, runs), cb = nt_bench_median(co, runs);

    /* The panels alone: 512 x 720 (the column at 1280 x 720). */
    nt_plot_video *v = NULL;
    if (nt_plot_video_create(&with, model, &traj, (nt_video_clock){ with.physics.duration, 0.0 }, &v, &err) != NT_OK) {
        fprintf(stderr, "bench_plots: %s\n", err.message);
        return 3;
    }
    static uint8_t px[512 * 720 * 4];
    nt_overlay_canvas canvas = { px, 512 * 4, 512, 720 };
    nt_plot_rect rect = { 0, 0, 512, 720 };
    double *mp = malloc((size_t)frames * sizeof *mp);
    for (int i = 0; i < frames; i++) {
        double t0 = nt_bench_now();
        nt_plot_video_draw_plots(v, &canvas, rect, with.physics.duration * i / frames, &err);
        mp[i] = 1e3 * (nt_bench_now() - t0);
    }
    double p = nt_bench_median(mp, frames);

    printf("renderer: %s\n", nt_frame_renderer_info(fa));
    printf("%s, 1280x720, %d frames x %d runs (medians of the runs' medians):\n", preset, frames, runs);
    printf("  view + plots  %.2f ms/frame wall, %.2f ms CPU\n", a, ca);
    printf("  view alone    %.2f ms/frame wall, %.2f ms CPU\n", b, cb);
    printf("  ratio         %.3f wall, %.3f CPU\n", a / b, ca / cb);
    printf("  panels alone (512x720 column, frame layer cached): %.3f ms/frame\n", p);
    free(mw);
    free(mo);
    free(cw);
    free(co);
    free(mp);
    nt_plot_video_destroy(v);
    nt_image_destroy(&ia);
    nt_image_destroy(&ib);
    nt_frame_renderer_destroy(fa);
    nt_frame_renderer_destroy(fb);
    nt_trajectory_destroy(&traj);
    nt_model_destroy(model);
    return 0;
}
