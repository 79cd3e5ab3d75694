/* nutate — the study layer (src/study/study.c) and the CSV writer (src/output/csv.c) as a C user
 * calls them: composite expansion, overrides, the frame clock, integration, errors. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nt_test.h"
#include "nutate/csv.h"
#include "nutate/sim.h"
#include "nutate/study.h"

/* The default study is the composite direct-vs-retrograde: two panes, its title, its 20 s. */
static void test_composite_expands(void)
{
    nt_study_def def = nt_study_def_default();
    nt_scenario *panes = NULL;
    int n = 0;
    char title[NT_TEXT_MAX];
    nt_error err = { 0 };
    ENSURE_OK(nt_study_load_panes(&def, &panes, &n, title, sizeof title, &err), &err);
    ENSURE(n == 2);
    if (n == 2) {
        ENSURE(strcmp(panes[0].name, "direct") == 0);
        ENSURE(strcmp(panes[1].name, "retrograde") == 0);
        ENSURE(panes[0].physics.duration == 20.0 && panes[1].physics.duration == 20.0);
    }
    ENSURE(strcmp(title, "Direct versus retrograde precession") == 0);
    free(panes);
}

/* --set and --duration apply to every pane, after the composite's own duration. */
static void test_overrides_apply_to_each_pane(void)
{
    const char *sets[] = { "body.mass=123" };
    nt_study_def def = nt_study_def_default();
    def.sets = sets;
    def.set_count = 1;
    def.duration = 7.5;
    nt_scenario *panes = NULL;
    int n = 0;
    nt_error err = { 0 };
    ENSURE_OK(nt_study_load_panes(&def, &panes, &n, NULL, 0, &err), &err);
    for (int i = 0; i < n; i++) {
        ENSURE(panes[i].physics.duration == 7.5);
        ENSURE(panes[i].physics.body.mass == 123.0);
    }
    free(panes);
    static nt_scenario one;
    ENSURE_OK(nt_study_load_scenario(&def, "dzhanibekov", &one, &err), &err);
    ENSURE(one.physics.duration == 7.5 && one.physics.body.mass == 123.0);
}

/* The clock: 20 s in real time (automatic below a minute), 30 fps: 600 frames, frame k at k/30 s,
 * never past the end. Exact: k * 1 / 30 is one division. */
static void test_clock(void)
{
    nt_study_def def = nt_study_def_default();
    nt_study *s = NULL;
    nt_error err = { 0 };
    ENSURE_OK(nt_study_create(&def, &s, &err), &err);
    if (!s)
        return;
    ENSURE(nt_study_pane_count(s) == 2);
    ENSURE(strcmp(nt_study_name(s), "direct-vs-retrograde") == 0);
    ENSURE(nt_study_duration(s) == 20.0);
    ENSURE(nt_study_time_scale(s) == 1.0);
    ENSURE(nt_study_frame_count(s, 30) == 600.0);
    ENSURE(nt_study_frame_time(s, 599, 30) == 599.0 / 30.0);
    ENSURE(nt_study_frame_time(s, 10000, 30) == 20.0);
    nt_study_destroy(s);
}

/* A ten-minute scenario is time-lapsed into a 20 s video: time scale 30, 600 frames at 30 fps. */
static void test_clock_time_lapse(void)
{
    const char *names[] = { "direct" };
    nt_study_def def = nt_study_def_default();
    def.scenarios = names;
    def.scenario_count = 1;
    def.duration = 600.0;
    nt_study *s = NULL;
    nt_error err = { 0 };
    ENSURE_OK(nt_study_create(&def, &s, &err), &err);
    if (!s)
        return;
    ENSURE_NEAR(nt_study_time_scale(s), 30.0, 1e-12);
    ENSURE(nt_study_frame_count(s, 30) == 600.0);
    nt_study_destroy(s);
}

/* Integration: each pane's trajectory starts at 0, reaches t_end, samples every 1/60 s of video
 * time; the panes point at the study's own scenarios, models and trajectories. Angular momentum
 * is conserved torque-free to the integrator's tolerance (1e-9 relative is loose for it). */
static void test_integrate(void)
{
    const char *names[] = { "direct", "retrograde" };
    nt_study_def def = nt_study_def_default();
    def.scenarios = names;
    def.scenario_count = 2;
    def.duration = 2.0;
    nt_study *s = NULL;
    nt_error err = { 0 };
    ENSURE_OK(nt_study_create(&def, &s, &err), &err);
    if (!s)
        return;
    ENSURE_OK(nt_study_integrate(s, -1.0, 0.0, &err), &err);
    const nt_pane *p = nt_study_panes(s);
    for (int i = 0; i < nt_study_pane_count(s); i++) {
        const nt_trajectory *tr = p[i].trajectory;
        ENSURE(p[i].scenario == nt_study_scenario(s, i));
        ENSURE(tr->count >= 2);
        ENSURE_NEAR(tr->dt, 1.0 / 60.0, 1e-15);
        ENSURE(tr->samples[0].t == 0.0);
        ENSURE(tr->samples[tr->count - 1].t >= 2.0);
        double h0 = nt_vec3_norm(tr->samples[0].h), h1 = nt_vec3_norm(tr->samples[tr->count - 1].h);
        ENSURE_REL(h1, h0, 1e-9);
    }
    nt_study_destroy(s);
}

static void test_errors(void)
{
    nt_error err = { 0 };
    nt_study *s = NULL;
    const char *nine[9] = { "direct", "direct", "direct", "direct", "direct", "direct", "direct", "direct", "direct" };
    nt_study_def def = nt_study_def_default();
    def.scenarios = nine;
    def.scenario_count = 9;
    ENSURE(nt_study_create(&def, &s, &err) == NT_ERR_INPUT && s == NULL);
    ENSURE_MSG(strstr(err.message, "9 panes: at most 8 side by side") != NULL, "%s", err.message);
    const char *missing[] = { "no-such-preset" };
    def.scenarios = missing;
    def.scenario_count = 1;
    ENSURE(nt_study_create(&def, &s, &err) == NT_ERR_INPUT && s == NULL);
    const char *bad_set[] = { "body.mass=-1" };
    def = nt_study_def_default();
    def.sets = bad_set;
    def.set_count = 1;
    ENSURE(nt_study_create(&def, &s, &err) == NT_ERR_INPUT && s == NULL);
    ENSURE_MSG(strstr(err.message, "body.mass") != NULL, "%s", err.message);
    nt_study_destroy(NULL);
}

static void test_name_of(void)
{
    char name[NT_NAME_MAX];
    nt_study_name_of("examples/dzhanibekov.ini", name, sizeof name);
    ENSURE(strcmp(name, "dzhanibekov") == 0);
    nt_study_name_of(".hidden", name, sizeof name);
    ENSURE(strcmp(name, ".hidden") == 0);
    nt_study_name_of("a/b.c/direct", name, sizeof name);
    ENSURE(strcmp(name, "direct") == 0);
}

/* CSV rows: both ends included; 0.015 s at 100 Hz has rows at 0 and 0.01, then the end row. */
static void test_csv(void)
{
    ENSURE(nt_csv_row_count(1.0, 100.0) == 101.0);
    ENSURE(!nt_csv_needs_end_row(101, 1.0, 100.0));
    ENSURE(nt_csv_row_count(0.015, 100.0) == 2.0);
    ENSURE(nt_csv_needs_end_row(2, 0.015, 100.0));
    ENSURE(nt_csv_row_time(2, 2, 0.015, 100.0) == 0.015);
    ENSURE(nt_csv_row_time(1, 2, 0.015, 100.0) == 0.01);
    /* Both ends however short the run, and the last row at exactly the duration: 1e-9 s at
     * 10 Hz is t = 0 and t = 1e-9; 2.9999999995 s at 1 Hz ends at 2.9999999995, never at 3. */
    long rows = (long)nt_csv_row_count(1e-9, 10.0);
    ENSURE(rows == 1 && nt_csv_needs_end_row(rows, 1e-9, 10.0) && nt_csv_row_time(1, rows, 1e-9, 10.0) == 1e-9);
    ENSURE(nt_csv_row_time(0, rows, 1e-9, 10.0) == 0.0);
    rows = (long)nt_csv_row_count(2.9999999995, 1.0);
    long last = rows - 1 + (nt_csv_needs_end_row(rows, 2.9999999995, 1.0) ? 1 : 0);
    ENSURE(nt_csv_row_time(last, rows, 2.9999999995, 1.0) == 2.9999999995);
    ENSURE(nt_csv_row_time(last - 1, rows, 2.9999999995, 1.0) == 2.0);
    rows = (long)nt_csv_row_count(0.3, 10.0); /* 0.3 * 10 rounds to 3: the grid's last is the end */
    ENSURE(rows == 4 && !nt_csv_needs_end_row(rows, 0.3, 10.0) && nt_csv_row_time(3, rows, 0.3, 10.0) == 0.3);

    static nt_scenario sc;
    nt_error err = { 0 };
    nt_study_def def = nt_study_def_default();
    ENSURE_OK(nt_study_load_scenario(&def, "rw-balanced", &sc, &err), &err);
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (!f)
        return;
    nt_csv_write_header(f, &sc);
    nt_sample s = { .t = 0.1, .q = { 1, 0, 0, 0 }, .energy = 2.5, .wheel_count = 1 };
    s.wheel_speed[0] = -3.0;
    nt_csv_write_row(f, &s);
    fclose(f);
    char want_header[256] = "t,qw,qx,qy,qz,wx,wy,wz,hx,hy,hz,px,py,pz,energy,nutation";
    for (int k = 0; k < sc.physics.wheel_count; k++) {
        char w[64];
        snprintf(w, sizeof w, ",wheel%d_speed,wheel%d_angle", k + 1, k + 1);
        strcat(want_header, w);
    }
    if (sc.physics.orbit.enabled)
        strcat(want_header, ",rx,ry,rz,roll,pitch,yaw");
    strcat(want_header, "\n");
    ENSURE_MSG(strncmp(buf, want_header, strlen(want_header)) == 0, "%s", buf);
    ENSURE_MSG(strcmp(buf + strlen(want_header), "0.1,1,0,0,0,0,0,0,0,0,0,0,0,0,2.5,0,-3,0\n") == 0, "%s",
               buf + strlen(want_header));
    free(buf);
}

/* One default frame size and one rule for bad sizes: 0 takes the default side by side, negative
 * or oversized is refused, by the frame renderer too (before any GL context is made). */
static void test_frame_size(void)
{
    nt_error err = { 0 };
    int w = 0, h = 0;
    ENSURE_OK(nt_frame_size_resolve(&w, &h, &err), &err);
    ENSURE(w == NT_FRAME_DEFAULT_WIDTH && h == NT_FRAME_DEFAULT_HEIGHT && w == 1280 && h == 720);
    w = 0, h = 300;
    ENSURE_OK(nt_frame_size_resolve(&w, &h, &err), &err);
    ENSURE(w == 1280 && h == 300);
    w = -5, h = 720;
    ENSURE(nt_frame_size_resolve(&w, &h, &err) == NT_ERR_INPUT);
    ENSURE_MSG(strstr(err.message, "-5x720") != NULL, "%s", err.message);
    w = NT_FRAME_MAX_SIDE + 1, h = 1;
    ENSURE(nt_frame_size_resolve(&w, &h, &err) == NT_ERR_INPUT);
    nt_frame_renderer *fr = NULL;
    ENSURE(nt_frame_renderer_create(&(nt_frame_def){ .width = -1, .height = 90 }, &fr, &err) == NT_ERR_INPUT);
    ENSURE(fr == NULL);
}

/* A C user's scenario from the parts' defaults, with designated initialisers: a spinning box
 * with one wheel, validated and integrated. |h| is conserved torque-free (1e-9 relative). */
static void test_parts_defaults(void)
{
    static nt_scenario sc;
    nt_scenario_default(&sc);
    nt_body_def b = nt_body_def_default();
    nt_wheel_def w = nt_wheel_def_default();
    nt_view_def v = nt_view_def_default();
    ENSURE(sc.physics.body.mass == b.mass && sc.physics.body.shape == b.shape && sc.physics.body.size.z == b.size.z);
    ENSURE(sc.physics.wheels[3].axial_inertia == w.axial_inertia && sc.physics.wheels[3].axis.z == w.axis.z);
    ENSURE(sc.view.show_h == v.show_h && sc.view.elevation == v.elevation && sc.view.azimuth == v.azimuth);
    sc.physics.body = (nt_body_def){ .shape = NT_SHAPE_BOX, .size = { 0.3, 0.4, 0.5 }, .mass = 20.0 };
    w.speed = 300.0;
    sc.physics.wheels[0] = w;
    sc.physics.wheel_count = 1;
    sc.record.wheel_defined[0] = true; /* the parse record: which [wheel.N] sections appeared */
    sc.physics.initial.omega = (nt_vec3){ 0.1, 0.0, 0.5 };
    sc.physics.duration = 1.0;
    nt_error err = { 0 };
    ENSURE_OK(nt_scenario_validate(&sc, &err), &err);
    nt_model *m = NULL;
    nt_trajectory tr = { 0 };
    ENSURE_OK(nt_model_create(&sc.physics, &m, &err), &err);
    if (m) {
        ENSURE_OK(nt_trajectory_compute(m, 0.1, 11, &tr, &err), &err);
        if (tr.count == 11)
            ENSURE_REL(nt_vec3_norm(tr.samples[10].h), nt_vec3_norm(tr.samples[0].h), 1e-9);
    }
    nt_trajectory_destroy(&tr);
    nt_model_destroy(m);
}

int main(void)
{
    RUN(test_composite_expands);
    RUN(test_overrides_apply_to_each_pane);
    RUN(test_clock);
    RUN(test_clock_time_lapse);
    RUN(test_integrate);
    RUN(test_errors);
    RUN(test_name_of);
    RUN(test_csv);
    RUN(test_frame_size);
    RUN(test_parts_defaults);
    return nt_test_finish();
}
