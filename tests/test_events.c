/* nutate — events found in a run: the Dzhanibekov flips at the zeros of the Jacobi elliptic
 * solution's sn (omega_2 = 0), Explorer I's nutation passing 45 deg between the samples that
 * bracket it, and the flat spin; a stable spin has none. */
#include <math.h>
#include <stdbool.h>
#include <string.h>

#include "nt_test.h"
#include "nutate/analytic.h"
#include "nutate/events.h"
#include "test_render_fixture.h"

/* A preset run at `fps` over `seconds` and its events into ev; false (after a failed check)
 * when the run could not be made. */
static bool run_events(const char *name, double seconds, double fps, fixture_run *r, nt_event_list *ev)
{
    ENSURE(fixture_run_open(r, name, seconds, fps));
    if (!r->model)
        return false;
    nt_error err = { 0 };
    ev->count = 0;
    ev->events = NULL;
    ENSURE_OK(nt_events_find(r->model, &r->traj, ev, &err), &err);
    return true;
}

/* The flips against the closed form: omega_2 = s_2 amp_2 sn(rate t + u0), whose zeros are at
 * u = 2 K m, i.e. t_m = (2 K m - u0) / rate. The integrator runs at rtol 1e-10 and the root is
 * found on a cubic through samples 1/60 s apart (error O(dt^4)). Measured here: 1.8e-9 s at
 * worst over the five flips of 30 s; 1e-6 s leaves room for another CPU's rounding while a
 * detector off by a sample (17 ms), or a tenth of one, fails. */
static void test_dzhanibekov_flips_at_elliptic_zeros(void)
{
    fixture_run r;
    nt_event_list ev;
    if (!run_events("dzhanibekov", 30.0, 60.0, &r, &ev))
        return;
    nt_error err = { 0 };
    nt_elliptic_motion m;
    const nt_mass_props *mp = nt_model_mass_props(r.model);
    ENSURE_OK(nt_elliptic_from_state(mp->inertia, r.sc.physics.initial.omega, &m, &err), &err);
    int expected = 0;
    double worst = 0.0;
    for (int k = -2; k < 20; k++) {
        double tk = (2.0 * m.quarter * k - m.u0) / m.rate;
        if (tk <= 0.05 || tk >= 29.95) /* a zero at either end of the run cannot be confirmed */
            continue;
        ENSURE_MSG(expected < ev.count, "flip %d at t = %.6f s not found", expected + 1, tk);
        if (expected < ev.count) {
            ENSURE(ev.events[expected].kind == NT_EVENT_FLIP);
            double e = fabs(ev.events[expected].t - tk);
            worst = fmax(worst, e);
            ENSURE_MSG(e < 1e-6, "flip %d: found %.9f s, closed form %.9f s", expected + 1, ev.events[expected].t, tk);
        }
        expected++;
    }
    printf("  %d flips, worst |t - t_closed| = %.3g s, half period %.6f s\n", expected, worst, 0.5 * m.period);
    ENSURE(expected == 5);
    ENSURE(ev.count == expected);
    for (int i = 1; i < ev.count; i++)
        ENSURE(ev.events[i].t > ev.events[i - 1].t);
    nt_event_list_destroy(&ev);
    fixture_run_close(&r);
}

/* Explorer I: one 45 deg event, between the two samples whose nutation brackets 45 deg, and
 * a flat spin after it when the nutation has reached 85 deg for good. */
static void test_explorer1_nutation_and_flat_spin(void)
{
    fixture_run r;
    nt_event_list ev;
    if (!run_events("explorer1", 240.0, 10.0, &r, &ev))
        return;
    ENSURE(ev.count == 2);
    if (ev.count == 2) {
        ENSURE(ev.events[0].kind == NT_EVENT_NUTATION_45);
        ENSURE(ev.events[1].kind == NT_EVENT_FLAT_SPIN);
        int i = 1;
        while (i < r.traj.count && r.traj.samples[i].nutation < 45.0 * NT_PI / 180.0)
            i++;
        const nt_sample *a = &r.traj.samples[i - 1], *b = &r.traj.samples[i];
        ENSURE(ev.events[0].t >= a->t && ev.events[0].t <= b->t);
        /* Linear interpolation in the bracket agrees to the curvature's share of a 0.1 s step. */
        double lin = a->t + (45.0 * NT_PI / 180.0 - a->nutation) / (b->nutation - a->nutation) * (b->t - a->t);
        ENSURE_NEAR(ev.events[0].t, lin, 2e-3);
        for (int k = 0; k < r.traj.count; k++)
            if (r.traj.samples[k].t > ev.events[1].t + 0.1)
                ENSURE(fabs(r.traj.samples[k].nutation - NT_PI / 2.0) <= 5.0 * NT_PI / 180.0);
        ENSURE(ev.events[1].t > ev.events[0].t);
    }
    nt_event_list_destroy(&ev);
    fixture_run_close(&r);
}

/* A stable spin about the major axis (retrograde) and the axisymmetric direct one: nothing. */
static void test_stable_spins_have_no_events(void)
{
    const char *names[] = { "retrograde", "direct" };
    for (int p = 0; p < 2; p++) {
        fixture_run r;
        nt_event_list ev;
        if (!run_events(names[p], 20.0, 30.0, &r, &ev))
            continue;
        ENSURE_MSG(ev.count == 0, "%s: %d events", names[p], ev.count);
        nt_event_list_destroy(&ev);
        fixture_run_close(&r);
    }
}

/* A wheel spun up by a constant motor torque reaches its rated speed when the closed form says:
 * about the hull's axis of symmetry, with no friction, h stays (J_sys w' + Ia W' = 0) and the
 * wheel obeys Ia (w' + W') = u, so its speed relative to the hull grows at
 * W' = u J_sys / (Ia (J_sys - Ia)), J_sys the system's moment about that axis (the hull turns
 * the other way). 1e-6 s: the root of a cubic through samples 1/30 s apart
 * on a straight line is exact to rounding; a detector off by a sample fails. */
static void test_wheel_reaches_full_speed(void)
{
    static nt_scenario sc; /* large: not on the stack */
    nt_error err = { 0 };
    ENSURE_OK(nt_scenario_load(&sc, "retrograde", &err), &err);
    const char *sets[] = { "initial.omega=0 0 2", "wheel.1.axis=0 0 1", "wheel.1.motor_torque=0.004",
                           "wheel.1.max_speed_rpm=3000", "scenario.duration=20" };
    for (int i = 0; i < 5; i++)
        ENSURE_OK(nt_scenario_set(&sc, sets[i], &err), &err);
    ENSURE_OK(nt_scenario_validate(&sc, &err), &err);
    nt_event_list ev = { 0 };
    ENSURE_OK(nt_events_compute(&sc.physics, &ev, &err), &err);
    ENSURE_MSG(ev.count == 1, "%d events", ev.count);
    if (ev.count == 1) {
        nt_model *m = NULL;
        ENSURE_OK(nt_model_create(&sc.physics, &m, &err), &err);
        double j_sys = nt_model_mass_props(m)->inertia.m[2][2];
        double ia = sc.physics.wheels[0].axial_inertia;
        double rate = 0.004 * j_sys / (ia * (j_sys - ia)); /* rad/s^2, relative to the hull */
        double want = 3000.0 * 2.0 * NT_PI / 60.0 / rate;
        ENSURE_MSG(ev.events[0].kind == NT_EVENT_WHEEL_FULL_SPEED, "kind %d", (int)ev.events[0].kind);
        ENSURE_MSG(fabs(ev.events[0].t - want) < 1e-6, "t %.9f s, closed form %.9f s", ev.events[0].t, want);
        ENSURE_MSG(strcmp(ev.events[0].text, "wheel 1 at full speed (3000 rpm)") == 0, "text '%s'", ev.events[0].text);
        nt_model_destroy(m);
    }
    nt_event_list_destroy(&ev);
}

/* The scenario's captions merge in time order, after an event at the same time. */
static void test_captions_merge_in_time_order(void)
{
    fixture_run r;
    nt_event_list ev;
    if (!run_events("dzhanibekov", 30.0, 60.0, &r, &ev))
        return;
    nt_error err = { 0 };
    int n = ev.count;
    r.sc.caption_count = 2;
    r.sc.record.caption_defined[0] = r.sc.record.caption_defined[1] = true;
    r.sc.captions[0] = (nt_caption_def){ .t = 20.0, .text = "late" };
    r.sc.captions[1] = (nt_caption_def){ .t = 1.0, .text = "early" };
    ENSURE_OK(nt_events_add_captions(&r.sc, &ev, &err), &err);
    ENSURE(ev.count == n + 2);
    ENSURE(ev.events[0].kind == NT_EVENT_CAPTION && strcmp(ev.events[0].text, "early") == 0);
    for (int i = 1; i < ev.count; i++)
        ENSURE(ev.events[i].t >= ev.events[i - 1].t);
    nt_event_list_destroy(&ev);
    fixture_run_close(&r);
}

/* The dzhanibekov box started at omega = (0, 3, 2.5) rad/s: h^2 / 2T = 0.599 kg m^2 > I2 =
 * 0.542, so the polhode circles the major axis and h's component along the intermediate axis
 * swings between +-0.70 |h| without the body ever spinning about that axis: no flip (a
 * detector at +-0.5 |h| would report one every half period). */
static void test_wobble_about_major_axis_is_no_flip(void)
{
    fixture_run r;
    memset(&r, 0, sizeof r);
    nt_error err = { 0 };
    ENSURE_OK(nt_scenario_load(&r.sc, "dzhanibekov", &err), &err);
    r.sc.physics.initial.omega = (nt_vec3){ 0.0, 3.0, 2.5 };
    ENSURE_OK(nt_scenario_validate(&r.sc, &err), &err);
    ENSURE_OK(nt_model_create(&r.sc.physics, &r.model, &err), &err);
    if (!r.model)
        return;
    ENSURE_OK(nt_trajectory_compute(r.model, 1.0 / 60.0, 1801, &r.traj, &err), &err);
    double cmax = 0.0;
    const nt_mass_props *mp = nt_model_mass_props(r.model);
    for (int i = 0; i < r.traj.count; i++) {
        nt_vec3 hb = nt_quat_rotate_inv(r.traj.samples[i].q, r.traj.samples[i].h);
        cmax = fmax(cmax, fabs(nt_vec3_dot(hb, nt_mat3_row(mp->principal_axes, 1))) / nt_vec3_norm(hb));
    }
    ENSURE(cmax > 0.6 && cmax < 0.8);
    nt_event_list ev = { 0 };
    ENSURE_OK(nt_events_find(r.model, &r.traj, &ev, &err), &err);
    ENSURE_MSG(ev.count == 0, "%d events (max |h_2| / |h| = %.3f)", ev.count, cmax);
    nt_event_list_destroy(&ev);
    fixture_run_close(&r);
}

int main(void)
{
    RUN(test_dzhanibekov_flips_at_elliptic_zeros);
    RUN(test_explorer1_nutation_and_flat_spin);
    RUN(test_stable_spins_have_no_events);
    RUN(test_wobble_about_major_axis_is_no_flip);
    RUN(test_captions_merge_in_time_order);
    RUN(test_wheel_reaches_full_speed);
    return nt_test_finish();
}
