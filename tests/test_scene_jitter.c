/* nutate — the imbalance presets' picture, with numbers (no GL): view.magnify draws the hull's
 * deviation from the controller's target magnify times larger (axis kept), the wheels ride
 * with it, each imbalance mark sits at its wheel's angle, the mark never turns half a turn or
 * more between frames (nor backwards), and the overlay states the magnification, the slow
 * motion and the wheels' true speeds. */
#include <string.h>

#include "nt_test.h"
#include "nutate/analytic.h"
#include "nutate/massprops.h"
#include "nutate/overlay.h"
#include "nutate/scene.h"
#include "test_render_fixture.h"

/* The deviation is micro-radians; both the scene and the test take its angle from a
 * quaternion's vector part with atan2 (relative error ~1e-16 / 1e-6 = 1e-10), and the
 * estimate's rotation vector 2 q_vec differs from the angle by phi^2 / 24 ~ 1e-12 relative:
 * 1e-9 relative leaves room for both and would catch any slip of the factor. */
#define TOL_MAGNIFY 1e-9
/* The mark's position is built from the wheel angle by rotations of O(1) vectors: rounding. */
#define TOL_MARK 1e-9

static double quat_angle(nt_quat q)
{
    double v = sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    return 2.0 * atan2(v, fabs(q.w));
}

static double wrap(double a)
{
    return a - 2.0 * NT_PI * floor((a + NT_PI) / (2.0 * NT_PI));
}

/* A preset's run and its layout (16:9); false when either fails (checked). */
static bool open_with_layout(const char *name, double seconds, double fps, fixture_run *run, nt_scene_layout *l)
{
    ENSURE(fixture_run_open(run, name, seconds, fps));
    if (!run->model)
        return false;
    nt_error err = { 0 };
    ENSURE_OK(nt_scene_layout_compute(&run->sc, run->model, &run->traj, 16.0 / 9.0, l, &err), &err);
    return err.message[0] == '\0';
}

/* The hull is the first mesh; imbalance balls are the spheres, in wheel order. */
static void test_magnify(const char *name, double magnify)
{
    fixture_run run;
    ENSURE(fixture_run_open(&run, name, 0.05, 400.0));
    if (!run.model)
        return;
    ENSURE_REL(run.sc.view.magnify, magnify, 0.0);
    nt_error err = { 0 };
    nt_scene_layout lm, l1;
    ENSURE_OK(nt_scene_layout_compute(&run.sc, run.model, &run.traj, 16.0 / 9.0, &lm, &err), &err);
    nt_scenario plain = run.sc;
    plain.view.magnify = 1.0;
    ENSURE_OK(nt_scene_layout_compute(&plain, run.model, &run.traj, 16.0 / 9.0, &l1, &err), &err);
    ENSURE(!lm.lvlh && l1.magnify == 1.0);
    nt_scene sm = { 0 }, s1 = { 0 };
    double seen_max = 0.0;
    for (int k = 0; k < run.traj.count; k += 3) {
        double t = run.traj.samples[k].t;
        ENSURE_OK(nt_scene_build(&lm, &run.sc, &run.traj, t, &sm, &err), &err);
        ENSURE_OK(nt_scene_build(&l1, &plain, &run.traj, t, &s1, &err), &err);
        nt_quat q = sm.sample.q;
        /* Unmagnified, the hull is drawn at q (inertial camera); magnified at qd, found from
         * the two meshes' rotations (both q ⊗ the hull's shape axes, which cancel). */
        nt_quat qd = nt_quat_mul(nt_quat_mul(sm.meshes[0].rotation, nt_quat_conj(s1.meshes[0].rotation)), q);
        nt_quat dev = nt_quat_mul(nt_quat_conj(run.sc.physics.control.target), qd);
        nt_vec3 truth = nt_jitter_attitude_error(&run.sc.physics, q); /* 2 q_vec: the true deviation */
        double phi = nt_vec3_norm(truth);
        ENSURE(phi > 1e-8 && phi < 1e-4); /* micro-radians: the reason for magnify */
        seen_max = fmax(seen_max, magnify * phi);
        ENSURE_MSG(fabs(quat_angle(dev) - magnify * phi) <= TOL_MAGNIFY * magnify * phi,
                   "%s t = %.4f: drawn %.12g rad, magnify x true %.12g rad", name, t, quat_angle(dev), magnify * phi);
        /* The same axis: the drawn deviation's vector part along the true one. */
        nt_vec3 dv = { dev.x, dev.y, dev.z };
        if (dev.w < 0.0)
            dv = nt_vec3_neg(dv);
        ENSURE_NEAR(nt_vec3_angle(dv, truth), 0.0, 1e-6);
        /* The wheels ride with the drawn hull: wheel 1's centre is qd(position). */
        nt_vec3 p1 = nt_quat_rotate(qd, run.sc.physics.wheels[0].position);
        ENSURE_NEAR(nt_vec3_norm(nt_vec3_sub(sm.meshes[1].position, p1)), 0.0, 1e-12);
    }
    /* Visible: at least a few degrees of shaking, below a quarter turn. */
    ENSURE_MSG(seen_max > 2.0 * NT_PI / 180.0 && seen_max < 0.5 * NT_PI, "%s: drawn deviation up to %.3g rad", name,
               seen_max);
    nt_scene_destroy(&sm);
    nt_scene_destroy(&s1);
    fixture_run_close(&run);
}

static void test_magnify_static(void)
{
    test_magnify("rw-static-imbalance", 1e5);
}
static void test_magnify_dynamic(void)
{
    test_magnify("rw-dynamic-imbalance", 1e6);
}

/* The static imbalance's ball follows its wheel's angle: its offset from the wheel's centre,
 * in the drawn wheel frame (a, b from nt_wheel_frame, carried by the pose), is at the mark
 * angle, which at 1/100 speed is the true wheel angle. */
static void test_marks_follow_wheels(void)
{
    fixture_run run;
    nt_scene_layout l;
    if (!open_with_layout("rw-static-imbalance", 0.02, 1000.0, &run, &l))
        return;
    nt_error err = { 0 };
    nt_scene s = { 0 };
    int labels_static = 0;
    for (int k = 0; k < run.traj.count; k += 2) {
        double t = run.traj.samples[k].t;
        ENSURE_OK(nt_scene_build(&l, &run.sc, &run.traj, t, &s, &err), &err);
        nt_quat pose = nt_scene_drawn_attitude(&l, s.sample.q);
        int ball = 0;
        for (int w = 0; w < run.sc.physics.wheel_count; w++) {
            ENSURE(l.wheel_mark_true[w]); /* 5000 rpm at 1/100 speed: 0.83 turn per video s */
            double angle = nt_scene_wheel_mark_angle(&l, &run.sc, &s.sample, w);
            ENSURE_NEAR(angle, s.sample.wheel_angle[w], 0.0);
            nt_vec3 e = nt_vec3_normalize(run.sc.physics.wheels[w].axis), a, b;
            nt_wheel_frame(e, &a, &b);
            /* The next sphere mesh is this wheel's ball. */
            while (ball < s.mesh_count && s.meshes[ball].kind != NT_MESH_SPHERE)
                ball++;
            ENSURE(ball < s.mesh_count);
            if (ball >= s.mesh_count)
                break;
            nt_vec3 c = nt_quat_rotate(pose, run.sc.physics.wheels[w].position);
            nt_vec3 d = nt_quat_rotate_inv(pose, nt_vec3_sub(s.meshes[ball].position, c));
            double got = atan2(nt_vec3_dot(d, b), nt_vec3_dot(d, a));
            ENSURE_MSG(fabs(wrap(got - angle)) < TOL_MARK, "wheel %d t = %.4f: ball at %.12f rad, wheel at %.12f rad",
                       w + 1, t, got, angle);
            ball++;
        }
        labels_static = 0;
        for (int i = 0; i < s.label_count; i++)
            labels_static += strcmp(s.labels[i].text, "static imbalance") == 0;
    }
    ENSURE(labels_static == 1); /* named once, not per wheel */
    nt_scene_destroy(&s);
    fixture_run_close(&run);
}

/* Between two video frames (30 fps) the mark turns less than half a turn, in the wheel's own
 * sense: at 1/100 speed (true angle) and at full speed, where 5000 rpm would be 2.8 turns a
 * frame and the mark falls back to a steady apparent rate. */
static void test_marks_do_not_strobe(void)
{
    const double fps = 30.0;
    for (int pass = 0; pass < 2; pass++) {
        fixture_run run;
        ENSURE(fixture_run_open(&run, "rw-dynamic-imbalance", 0.05, 2000.0));
        if (!run.model)
            return;
        if (pass == 1)
            run.sc.view.time_scale = 1.0;
        nt_error err = { 0 };
        nt_scene_layout l;
        ENSURE_OK(nt_scene_layout_compute(&run.sc, run.model, &run.traj, 16.0 / 9.0, &l, &err), &err);
        ENSURE(l.wheel_mark_true[0] == (pass == 0));
        double dt = l.time_scale / fps; /* simulated s between frames */
        for (double t = 0.0; t + dt <= 0.05; t += dt) {
            nt_sample a, b;
            nt_trajectory_sample_at(&run.traj, t, &a);
            nt_trajectory_sample_at(&run.traj, t + dt, &b);
            for (int w = 0; w < run.sc.physics.wheel_count; w++) {
                double turn = nt_scene_wheel_mark_angle(&l, &run.sc, &b, w) -
                              nt_scene_wheel_mark_angle(&l, &run.sc, &a, w);
                if (pass == 0) /* the true angle: unwrap with the known speed, then compare */
                    turn = a.wheel_speed[w] * dt + wrap(turn - a.wheel_speed[w] * dt);
                ENSURE_MSG(turn > 0.0 && turn < NT_PI, "pass %d wheel %d t = %.4f: %.3f rad a frame", pass, w + 1, t,
                           turn);
            }
        }
        fixture_run_close(&run);
    }
}

/* The overlay says what the picture is not: magnified, slowed, and the wheels' true rpm. */
static void test_overlay_statements(void)
{
    fixture_run run;
    nt_scene_layout l;
    if (!open_with_layout("rw-static-imbalance", 0.01, 1000.0, &run, &l))
        return;
    nt_error err = { 0 };
    nt_scene s = { 0 };
    ENSURE_OK(nt_scene_build(&l, &run.sc, &run.traj, 0.0, &s, &err), &err);
    nt_overlay_pane p = { 0, 0, 1280, 720, &run.sc, &l, &s, 0.0, 0.3, false };
    char buf[256];
    nt_overlay_view_note(&p, buf, sizeof buf);
    ENSURE_MSG(strcmp(buf, "motion \xc3\x97 10\xe2\x81\xb5 \xc2\xb7 1/100 speed") == 0, "note: '%s'", buf);
    nt_overlay_wheel_lines(&p, buf, sizeof buf);
    ENSURE_MSG(strcmp(buf, "wheel 1: 5 000 rpm\nwheel 2: 5 000 rpm\nwheel 3: 5 000 rpm") == 0, "wheels: '%s'", buf);
    nt_overlay_time_text(&p, buf, sizeof buf);
    ENSURE_MSG(strcmp(buf, "t = 0.000 s") == 0, "time: '%s'", buf); /* not 0.00 orbits */
    nt_scene_layout l2 = l;
    l2.magnify = 2.5e-3;
    l2.time_scale = 300.0;
    p.layout = &l2;
    nt_overlay_view_note(&p, buf, sizeof buf);
    ENSURE_MSG(strcmp(buf, "motion \xc3\x97 2.5\xc2\xb7"
                           "10\xe2\x81\xbb\xc2\xb3 \xc2\xb7 300\xc3\x97 speed") == 0,
               "note: '%s'", buf);
    l2.magnify = 1.0;
    l2.time_scale = 1.0;
    ENSURE(nt_overlay_view_note(&p, buf, sizeof buf) == 0 && buf[0] == '\0');
    nt_scene_destroy(&s);
    fixture_run_close(&run);
}

/* view.magnify: a positive factor, and only about a controller's target. */
static void test_magnify_validation(void)
{
    nt_scenario sc;
    nt_error err = { 0 };
    ENSURE_OK(nt_scenario_load(&sc, "rw-static-imbalance", &err), &err);
    ENSURE_OK(nt_scenario_set(&sc, "view.magnify=0", &err), &err);
    ENSURE(nt_scenario_validate(&sc, &err) == NT_ERR_INPUT && strstr(err.message, "view.magnify") != NULL);
    ENSURE_OK(nt_scenario_load(&sc, "direct", &err), &err);
    ENSURE(sc.view.magnify == 1.0);
    ENSURE_OK(nt_scenario_set(&sc, "view.magnify=100", &err), &err);
    ENSURE(nt_scenario_validate(&sc, &err) == NT_ERR_INPUT && strstr(err.message, "[control]") != NULL);
}

int main(void)
{
    RUN(test_magnify_static);
    RUN(test_magnify_dynamic);
    RUN(test_marks_follow_wheels);
    RUN(test_marks_do_not_strobe);
    RUN(test_overlay_statements);
    RUN(test_magnify_validation);
    return nt_test_finish();
}
