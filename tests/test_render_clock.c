/* nutate — one clock for panes of different lengths (nt_video_clock_of, nutate/plot_video.h):
 * a 30 s pane shown beside a 120 s one runs on the 120 s run's automatic clock, 6 simulated s
 * per video s, in its view (trace length, wheel marks, the "6x speed" note), its overlay, plots
 * and captions, as the study's frame count does. Proof by pixels: the frame with both panes
 * on the automatic clock is byte-identical to the frame with view.time_scale = 6 set on both,
 * and differs from the frame drawn with the short pane on its own clock (1 s per s), which is
 * what its layout used before the rule had one owner. 320 x 180, 4x MSAA. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "nt_test.h"
#include "test_render_fixture.h"
#include "nutate/frame.h"
#include "nutate/overlay.h"
#include "nutate/plot_video.h"
#include "nutate/study.h"

#define W 320
#define H 180

static nt_scenario sc[2];
static nt_model *model[2];
static nt_trajectory traj[2];

static int load(int i, const char *preset, double duration, double time_scale)
{
    nt_error err = { 0 };
    nt_model_destroy(model[i]);
    nt_trajectory_destroy(&traj[i]);
    model[i] = NULL;
    if (nt_scenario_load(&sc[i], preset, &err) != NT_OK) {
        fprintf(stderr, "%s: %s\n", preset, err.message);
        return 0;
    }
    sc[i].physics.duration = duration;
    sc[i].view.time_scale = time_scale;
    sc[i].view.plot_count = 1; /* a plot column: its time axis and captions follow the clock too */
    sc[i].view.plots[0] = NT_PLOT_OMEGA;
    if (nt_scenario_validate(&sc[i], &err) != NT_OK || nt_model_create(&sc[i].physics, &model[i], &err) != NT_OK ||
        nt_trajectory_compute(model[i], 0.1, (int)(duration / 0.1) + 1, &traj[i], &err) != NT_OK) {
        fprintf(stderr, "%s: %s\n", preset, err.message);
        return 0;
    }
    return 1;
}

/* Both panes, the 30 s direct one and the 120 s retrograde one, at the given view.time_scale. */
static int load_pair(nt_pane *panes, double scale0, double scale1)
{
    if (!load(0, "direct", 30.0, scale0) || !load(1, "retrograde", 120.0, scale1))
        return 0;
    for (int i = 0; i < 2; i++)
        panes[i] = (nt_pane){ .scenario = &sc[i], .model = model[i], .trajectory = &traj[i] };
    return 1;
}

static int render(nt_frame_renderer *r, const nt_pane *panes, int n, double t, nt_image *img)
{
    nt_error err = { 0 };
    if (nt_frame_render(r, panes, n, t, img, &err) != NT_OK) {
        fprintf(stderr, "render: %s\n", err.message);
        return 0;
    }
    return 1;
}

static void test_mixed_lengths_share_the_longest_clock(void)
{
    nt_pane panes[2];
    if (!load_pair(panes, 0.0, 0.0)) {
        ENSURE(0);
        return;
    }
    nt_video_clock c = nt_video_clock_of(panes, 2);
    ENSURE(c.duration == 120.0 && c.time_scale == 6.0); /* 120 s in a 20 s video */
    nt_video_clock own = nt_video_clock_of(panes, 1);
    ENSURE(own.duration == 30.0 && own.time_scale == 1.0);

    /* the study of a composite whose panes keep their own lengths: the same clock */
    char dir[] = "/tmp/nt_clock_XXXXXX", path[3][64];
    ENSURE(mkdtemp(dir) != NULL);
    const char *text[3] = { "[scenario]\nduration = 30\n[initial]\nomega = 0.1 0 1\n",
                            "[scenario]\nduration = 120\n[initial]\nomega = 0.1 0 1\n",
                            "[scenario]\npanes = a.ini b.ini\n" };
    const char *names[3] = { "a.ini", "b.ini", "c.ini" };
    for (int i = 0; i < 3; i++) {
        snprintf(path[i], sizeof path[i], "%s/%s", dir, names[i]);
        FILE *f = fopen(path[i], "w");
        ENSURE(f && fputs(text[i], f) >= 0 && fclose(f) == 0);
    }
    nt_study_def def = nt_study_def_default();
    const char *one[] = { path[2] };
    def.scenarios = one;
    def.scenario_count = 1;
    nt_study *s = NULL;
    nt_error err = { 0 };
    ENSURE_OK(nt_study_create(&def, &s, &err), &err);
    if (s) {
        ENSURE(nt_study_pane_count(s) == 2 && nt_study_duration(s) == 120.0 && nt_study_time_scale(s) == 6.0);
        ENSURE(nt_study_frame_count(s, 30) == 600.0 && nt_study_frame_time(s, 599, 30) == 599.0 * 6.0 / 30.0);
    }
    nt_study_destroy(s);
    for (int i = 0; i < 3; i++)
        remove(path[i]);
    rmdir(dir);

    nt_frame_def fd = { .width = W, .height = H, .msaa_samples = 4 };
    nt_frame_renderer *r = NULL;
    ENSURE_OK(nt_frame_renderer_create(&fd, &r, &err), &err);
    if (!r)
        return;
    const double t = 24.0; /* s: inside both runs; the short pane's trace is 6x longer on the shared clock */
    nt_image automatic = { 0 }, explicit_clock = { 0 }, own_clock = { 0 };
    ENSURE(render(r, panes, 2, t, &automatic));

    ENSURE(load_pair(panes, 6.0, 6.0) && render(r, panes, 2, t, &explicit_clock));
    ENSURE_MSG(automatic.pixels && explicit_clock.pixels && fixture_frames_equal(&automatic, &explicit_clock),
               "the automatic clock of a 30 s and a 120 s pane is not the explicit 6 s per s");

    /* the first pane's time scale is the clock's: at 1 s per s both panes are another picture */
    ENSURE(load_pair(panes, 1.0, 6.0) && render(r, panes, 2, t, &own_clock));
    ENSURE_MSG(own_clock.pixels && explicit_clock.pixels && !fixture_frames_equal(&own_clock, &explicit_clock),
               "the clock's time scale does not reach the frame");
    nt_image_destroy(&automatic);
    nt_image_destroy(&explicit_clock);
    nt_image_destroy(&own_clock);
    nt_frame_renderer_destroy(r);
    for (int i = 0; i < 2; i++) {
        nt_trajectory_destroy(&traj[i]);
        nt_model_destroy(model[i]);
    }
}

int main(void)
{
    RUN(test_mixed_lengths_share_the_longest_clock);
    return nt_test_finish();
}
