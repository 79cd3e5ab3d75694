/* nutate — the panels and captions inside the animation, drawn on a canvas without GL: the
 * video's panels are the series `nutate plot` builds (same function, same values), the panel
 * column is drawn (not blank), its curve grows with t and stops at the cursor, and a caption
 * is on the frame only within its window. */
#include <math.h>
#include <string.h>

#include "nt_test.h"
#include "nutate/plot_video.h"
#include "test_render_fixture.h"

#define W 512
#define H 720

static uint8_t px[W * H * 4];

static void fill(void)
{
    for (int i = 0; i < W * H; i++) {
        px[4 * i + 0] = 30;
        px[4 * i + 1] = 20;
        px[4 * i + 2] = 10;
        px[4 * i + 3] = 255;
    }
}

static int changed(int x0, int y0, int x1, int y1)
{
    int n = 0;
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++) {
            const uint8_t *p = px + 4 * (y * W + x);
            n += p[0] != 30 || p[1] != 20 || p[2] != 10;
        }
    return n;
}

/* Pixels near Tableau blue (31, 119, 180), the one series of a one-component panel: count and
 * the rightmost column where one is. */
static int blue_pixels(int *max_x)
{
    int n = 0;
    *max_x = -1;
    nt_plot_rgb c = nt_plot_palette(0); /* the first series' colour */
    int r = (int)lround(255.0 * c.r), g = (int)lround(255.0 * c.g), b = (int)lround(255.0 * c.b);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            const uint8_t *p = px + 4 * (y * W + x);
            if (abs(p[2] - r) < 30 && abs(p[1] - g) < 30 && abs(p[0] - b) < 30) {
                n++;
                if (x > *max_x)
                    *max_x = x;
            }
        }
    return n;
}

static const nt_overlay_canvas canvas = { px, W * 4, W, H };

/* The video's panels and those `nutate plot --panels omega,nutation` builds (the CLI calls
 * nt_plot_data_compute and nt_plot_panel_set_build as below) are the same values, and they are
 * the trajectory's. */
static void test_video_panels_are_the_plot_panels(void)
{
    fixture_run r;
    ENSURE(fixture_run_open(&r, "dzhanibekov", 30.0, 60.0));
    if (!r.model)
        return;
    r.sc.view.plot_count = 2;
    r.sc.view.plots[0] = NT_PLOT_OMEGA;
    r.sc.view.plots[1] = NT_PLOT_NUTATION;
    nt_error err = { 0 };
    nt_plot_video *v = NULL;
    ENSURE_OK(nt_plot_video_create(&r.sc, r.model, &r.traj, (nt_video_clock){ 30.0, 0.0 }, &v, &err), &err);
    if (!v)
        return;
    nt_plot_data d;
    ENSURE_OK(nt_plot_data_compute(&r.sc, &r.traj, &d, &err), &err);
    static nt_plot_panel_set set;
    const nt_plot_kind kinds[2] = { NT_PLOT_OMEGA, NT_PLOT_NUTATION };
    nt_plot_panel_set_build(&set, kinds, 2, &d, 1);
    const nt_plot_panel_set *vs = nt_plot_video_panels(v);
    ENSURE(vs->panel_count == 2 && set.panel_count == 2);
    ENSURE(vs->series_count == set.series_count && set.series_count == 4);
    for (int k = 0; k < vs->series_count && k < set.series_count; k++) {
        const nt_plot_series *a = &vs->series[k], *b = &set.series[k];
        ENSURE(a->count == b->count && a->count == r.traj.count);
        ENSURE(strcmp(a->label, b->label) == 0);
        ENSURE(memcmp(a->y, b->y, sizeof(double) * (size_t)a->count) == 0);
    }
    /* The values are the trajectory's: omega_y (rad/s) and the nutation in degrees. */
    for (int i = 0; i < r.traj.count; i += 97) {
        ENSURE(vs->series[1].y[i] == r.traj.samples[i].omega.y);
        ENSURE_NEAR(vs->series[3].y[i], r.traj.samples[i].nutation * 180.0 / NT_PI, 1e-12);
    }
    nt_plot_data_destroy(&d);
    nt_plot_video_destroy(v);
    fixture_run_close(&r);
}

/* A nutation panel at t = 10 and t = 20 of a 30 s run: the column is drawn, the curve is
 * there, and it reaches about a third, then two thirds, of the way across. */
static void test_panel_drawn_and_growing(void)
{
    fixture_run r;
    ENSURE(fixture_run_open(&r, "explorer1", 240.0, 10.0));
    if (!r.model)
        return;
    r.sc.view.plot_count = 1;
    r.sc.view.plots[0] = NT_PLOT_NUTATION;
    nt_error err = { 0 };
    nt_plot_video *v = NULL;
    ENSURE_OK(nt_plot_video_create(&r.sc, r.model, &r.traj, (nt_video_clock){ 240.0, 0.0 }, &v, &err), &err);
    if (!v)
        return;
    nt_plot_rect rect = { 0, 0, W, H };
    int x80, x160, n0, x0;
    fill();
    ENSURE_OK(nt_plot_video_draw_plots(v, &canvas, rect, 0.0, &err), &err);
    n0 = blue_pixels(&x0);
    ENSURE_MSG(changed(0, 0, W, H) > W * H * 9 / 10, "the column is painted (%d of %d px)", changed(0, 0, W, H), W * H);
    fill();
    ENSURE_OK(nt_plot_video_draw_plots(v, &canvas, rect, 80.0, &err), &err);
    int n80 = blue_pixels(&x80);
    fill();
    ENSURE_OK(nt_plot_video_draw_plots(v, &canvas, rect, 160.0, &err), &err);
    int n160 = blue_pixels(&x160);
    printf("  curve pixels: %d at 0 s, %d at 80 s (right end x = %d), %d at 160 s (x = %d)\n", n0, n80, x80, n160,
           x160);
    ENSURE(n80 > n0 + 200);
    ENSURE(n160 > n80 + 100);
    /* The plot area is most of the width: 80 s further is a third of it, well over 80 px. */
    ENSURE(x160 - x80 > 80);
    ENSURE(x80 < W / 2 + 40);
    /* The same frame twice gives the same pixels (the cached frame layer is reused as is). */
    static uint8_t again[W * H * 4];
    memcpy(again, px, sizeof px);
    fill();
    ENSURE_OK(nt_plot_video_draw_plots(v, &canvas, rect, 160.0, &err), &err);
    ENSURE(memcmp(again, px, sizeof px) == 0);
    nt_plot_video_destroy(v);
    fixture_run_close(&r);
}

/* Caption timing: fade in, hold, fade out, in video seconds (time_scale simulated s each). An
 * event's caption holds 2 s, a scenario's own 3 s or its duration (s simulated). */
static void test_caption_alpha(void)
{
    ENSURE(nt_caption_alpha(1.99, 2.0, 1.0) == 0.0);
    ENSURE(nt_caption_alpha(2.0, 2.0, 1.0) == 0.0);
    ENSURE_NEAR(nt_caption_alpha(2.15, 2.0, 1.0), 0.5, 1e-12);
    ENSURE(nt_caption_alpha(3.0, 2.0, 1.0) == 1.0);
    ENSURE(nt_caption_alpha(4.0, 2.0, 1.0) == 1.0);
    ENSURE_NEAR(nt_caption_alpha(4.25, 2.0, 1.0), 0.5, 1e-12); /* half way through the fade out */
    ENSURE(nt_caption_alpha(4.5, 2.0, 1.0) == 0.0);
    ENSURE(nt_caption_alpha(25.0, 2.0, 12.0) == 1.0); /* a 12x time lapse holds it 24 s */
    ENSURE(nt_caption_alpha(32.1, 2.0, 12.0) == 0.0);
    nt_event flip = { .t = 2.0, .kind = NT_EVENT_FLIP };
    nt_event own = { .t = 2.0, .kind = NT_EVENT_CAPTION };
    nt_event timed = { .t = 2.0, .kind = NT_EVENT_CAPTION, .duration = 8.0 };
    ENSURE(nt_caption_hold(&flip, 1.0) == 2.0);
    ENSURE(nt_caption_hold(&own, 4.0) == 3.0);
    ENSURE(nt_caption_hold(&timed, 4.0) == 2.0); /* 8 s simulated at 4x: 2 s of video */
    ENSURE(nt_caption_hold(NULL, 1.0) == 0.0);
    ENSURE(nt_caption_alpha_hold(9.9, 2.0, 8.0, 1.0) == 1.0);
    ENSURE(nt_caption_alpha_hold(10.5, 2.0, 8.0, 1.0) == 0.0);
}

/* A scenario's caption at t = 2 s: on the canvas at 2.5 s, not at 1.9 s nor at 5.6 s. */
static void test_caption_only_within_window(void)
{
    nt_scenario sc;
    nt_scenario_default(&sc);
    sc.physics.initial.omega = (nt_vec3){ 0.0, 0.0, 1.0 }; /* a steady spin: no events of its own */
    sc.physics.duration = 10.0;
    sc.caption_count = 1;
    sc.record.caption_defined[0] = true;
    sc.captions[0] = nt_caption_def_default();
    sc.captions[0].t = 2.0;
    snprintf(sc.captions[0].text, sizeof sc.captions[0].text, "the body spins_steadily");
    nt_error err = { 0 };
    nt_model *model = NULL;
    nt_trajectory traj = { 0 };
    ENSURE_OK(nt_model_create(&sc.physics, &model, &err), &err);
    ENSURE_OK(nt_trajectory_compute(model, 0.05, 201, &traj, &err), &err);
    nt_plot_video *v = NULL;
    ENSURE_OK(nt_plot_video_create(&sc, model, &traj, (nt_video_clock){ 10.0, 0.0 }, &v, &err), &err);
    if (!v)
        return;
    ENSURE(nt_plot_video_captions(v)->count == 1);
    nt_plot_rect view = { 0, 0, W, H };
    const double times[3] = { 1.9, 2.5, 5.6 };
    int n[3];
    for (int k = 0; k < 3; k++) {
        fill();
        ENSURE_OK(nt_plot_video_draw_captions(v, &canvas, view, 60.0, times[k], &err), &err);
        n[k] = changed(0, 0, W, H);
    }
    ENSURE(n[0] == 0);
    ENSURE(n[2] == 0);
    ENSURE_MSG(n[1] > 2000, "caption at 2.5 s: %d px", n[1]);
    /* Low in the view, above the 60 px footer, centred. */
    fill();
    ENSURE_OK(nt_plot_video_draw_captions(v, &canvas, view, 60.0, 2.5, &err), &err);
    ENSURE(changed(0, H - 60, W, H) == 0);
    ENSURE(changed(0, 0, W, H / 2) == 0);
    ENSURE(changed(0, H / 2, W / 2, H) > 500 && changed(W / 2, H / 2, W, H) > 500);
    nt_plot_video_destroy(v);
    /* position = top: under the header (here 50 px), clear of the lower half and of the header;
     * a duration of 6 s holds it to 8 s, gone 0.5 s later. */
    sc.captions[0].position = NT_CAPTION_TOP;
    sc.captions[0].duration = 6.0;
    ENSURE_OK(nt_plot_video_create(&sc, model, &traj, (nt_video_clock){ 10.0, 0.0 }, &v, &err), &err);
    fill();
    ENSURE_OK(nt_plot_video_draw_captions_in(v, &canvas, view, 50.0, 60.0, 7.9, &err), &err);
    ENSURE(changed(0, 0, W, 50) == 0);
    ENSURE(changed(0, H / 2, W, H) == 0);
    ENSURE(changed(0, 50, W, H / 2) > 2000);
    fill();
    ENSURE_OK(nt_plot_video_draw_captions_in(v, &canvas, view, 50.0, 60.0, 8.6, &err), &err);
    ENSURE(changed(0, 0, W, H) == 0);
    /* center: across the middle line. */
    nt_plot_video_destroy(v);
    sc.captions[0].position = NT_CAPTION_CENTER;
    ENSURE_OK(nt_plot_video_create(&sc, model, &traj, (nt_video_clock){ 10.0, 0.0 }, &v, &err), &err);
    fill();
    ENSURE_OK(nt_plot_video_draw_captions_in(v, &canvas, view, 50.0, 60.0, 5.0, &err), &err);
    ENSURE(changed(0, H / 2, W, H / 2 + 8) > 200);
    ENSURE(changed(0, 0, W, H / 2 - 2) == 0);
    ENSURE(nt_plot_video_draw_captions_in(NULL, &canvas, view, 50.0, 60.0, 5.0, &err) == NT_ERR_INPUT);
    nt_plot_video_destroy(v);
    nt_trajectory_destroy(&traj);
    nt_model_destroy(model);
}

int main(void)
{
    RUN(test_video_panels_are_the_plot_panels);
    RUN(test_panel_drawn_and_growing);
    RUN(test_caption_alpha);
    RUN(test_caption_only_within_window);
    return nt_test_finish();
}
