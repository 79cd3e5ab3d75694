/* nutate — the scene builder, with numbers: the camera frames everything, the h arrow points
 * along the sample's h, the hull's pose is the sample's q, interpolation, precession kind, the
 * shape drawn for a body given only by its inertia. No GL here. */
#include <string.h>

#include "nt_test.h"
#include "nutate/scene.h"
#include "test_render_fixture.h"

static void cylinder_scenario(nt_scenario *sc, double radius, double length)
{
    nt_scenario_default(sc);
    sc->physics.body.shape = NT_SHAPE_CYLINDER;
    sc->physics.body.radius = radius;
    sc->physics.body.length = length;
    sc->physics.body.mass = 100.0;
    sc->physics.initial.omega = (nt_vec3){ 0.3, 0.0, 2.0 };
    sc->physics.duration = 10.0;
}

/* Every drawn point must project inside the pane: hull box corners, arrow ends, traces, grid. */
static int count_outside(const nt_scene *s, double w, double h)
{
    int out = 0;
    double x, y;
#define CHECK(p)                                                                                                       \
    do {                                                                                                               \
        if (!nt_camera_project(&s->camera, w, h, (p), &x, &y) || x < 0 || y < 0 || x > w || y > h)                     \
            out++;                                                                                                     \
    } while (0)
    for (int i = 0; i < s->mesh_count; i++) {
        const nt_scene_mesh *m = &s->meshes[i];
        if (m->kind == NT_MESH_CONE || m->kind == NT_MESH_DISC) {
            /* apex and base circle (the disc: its rim) */
            for (int c = 0; c <= 16; c++) {
                double a = c * NT_PI / 8.0;
                nt_vec3 u = c == 16 ? nt_vec3_zero() : (nt_vec3){ cos(a), sin(a), m->kind == NT_MESH_CONE ? 1.0 : 0.0 };
                nt_vec3 p = { u.x * m->scale.x, u.y * m->scale.y, u.z * m->scale.z };
                CHECK(nt_vec3_add(m->position, nt_quat_rotate(m->rotation, p)));
            }
            continue;
        }
        for (int c = 0; c < 8; c++) {
            /* the unit meshes lie within [-1, 1]^3 (cone and disc within [-1, 1] x [-1, 1] x [0, 1]) */
            nt_vec3 u = { (c & 1) ? 1 : -1, (c & 2) ? 1 : -1, (c & 4) ? 1 : -1 };
            if (m->kind == NT_MESH_BOX || m->kind == NT_MESH_CYLINDER || m->kind == NT_MESH_TUBE)
                u = nt_vec3_scale(u, 0.5), u.x *= m->kind == NT_MESH_BOX ? 1 : 2, u.y *= m->kind == NT_MESH_BOX ? 1 : 2;
            nt_vec3 p = { u.x * m->scale.x, u.y * m->scale.y, u.z * m->scale.z };
            CHECK(nt_vec3_add(m->position, nt_quat_rotate(m->rotation, p)));
        }
    }
    for (int i = 0; i < s->arrow_count; i++) {
        CHECK(s->arrows[i].origin);
        CHECK(s->arrows[i].tip);
    }
    for (int t = 0; t < s->trace_count; t++)
        for (int i = 0; i < s->traces[t].count; i++)
            CHECK(s->traces[t].points[i]);
    for (int i = 0; i < s->grid.count; i++)
        CHECK(s->grid.points[i]);
#undef CHECK
    return out;
}

static void test_scene_camera_frames_all_geometry(void)
{
    nt_scenario sc;
    nt_trajectory traj;
    const double aspects[3] = { 16.0 / 9.0, 8.0 / 9.0, 1.0 / 3.0 }; /* one, two, five panes */
    for (int shape = 0; shape < 2; shape++) {
        if (shape == 0) {
            cylinder_scenario(&sc, 1.0, 0.6); /* oblate: C = 50, A = 28 */
            fixture_axisym_trajectory(28.0, 50.0, 0.3, 2.0, 1.0 / 30.0, 301, &traj);
        } else {
            cylinder_scenario(&sc, 0.3, 2.0); /* prolate: C = 4.5, A = 35.6 */
            fixture_axisym_trajectory(35.58, 4.5, 0.4, 2.0, 1.0 / 30.0, 301, &traj);
        }
        sc.view.show_cones = true;
        for (int a = 0; a < 3; a++) {
            nt_scene_layout lay;
            nt_scene s = { 0 };
            nt_error err = { 0 };
            ENSURE_OK(nt_scene_layout_compute(&sc, NULL, &traj, aspects[a], &lay, &err), &err);
            double h = 360.0, w = h * aspects[a];
            int outside = 0, points = 0;
            for (int k = 0; k <= 20; k++) {
                ENSURE_OK(nt_scene_build(&lay, &sc, &traj, 0.5 * k, &s, &err), &err);
                outside += count_outside(&s, w, h);
                points += s.arrow_count + s.grid.count;
            }
            ENSURE_MSG(outside == 0 && points > 100, "shape %d aspect %.2f: %d points outside", shape, aspects[a],
                       outside);
            nt_scene_destroy(&s);
        }
        nt_trajectory_destroy(&traj);
    }
}

static void test_scene_h_arrow_along_h_and_pose_is_q(void)
{
    nt_scenario sc;
    nt_trajectory traj;
    cylinder_scenario(&sc, 1.0, 0.6);
    fixture_axisym_trajectory(28.0, 50.0, 0.3, 2.0, 0.05, 101, &traj);
    /* tilt h away from Z so the check is not trivially about one axis */
    nt_quat tilt = nt_quat_from_axis_angle((nt_vec3){ 1, 2, 0 }, 0.7);
    for (int k = 0; k < traj.count; k++) {
        traj.samples[k].q = nt_quat_mul(tilt, traj.samples[k].q);
        traj.samples[k].h = nt_quat_rotate(tilt, traj.samples[k].h);
    }
    nt_scene_layout lay;
    nt_scene s = { 0 };
    nt_error err = { 0 };
    ENSURE_OK(nt_scene_layout_compute(&sc, NULL, &traj, 16.0 / 9.0, &lay, &err), &err);
    /* screen-up is h(0), to rounding */
    ENSURE_NEAR(nt_vec3_angle(lay.up, traj.samples[0].h), 0.0, 1e-12);
    for (int k = 0; k < traj.count; k += 7) {
        const nt_sample *smp = &traj.samples[k];
        ENSURE_OK(nt_scene_build(&lay, &sc, &traj, smp->t, &s, &err), &err);
        ENSURE(s.h_arrow >= 0 && s.omega_arrow >= 0);
        if (s.h_arrow < 0 || s.omega_arrow < 0)
            break;
        const nt_scene_arrow *ha = &s.arrows[s.h_arrow];
        /* 1e-12 rad: the arrow is h scaled, so only rounding separates them */
        ENSURE_NEAR(nt_vec3_angle(nt_vec3_sub(ha->tip, ha->origin), smp->h), 0.0, 1e-12);
        ENSURE_NEAR(nt_vec3_norm(nt_vec3_sub(ha->tip, ha->origin)), 1.5 * lay.body_size, 1e-12);
        nt_vec3 w_inertial = nt_quat_rotate(smp->q, smp->omega);
        const nt_scene_arrow *wa = &s.arrows[s.omega_arrow];
        ENSURE_NEAR(nt_vec3_angle(nt_vec3_sub(wa->tip, wa->origin), w_inertial), 0.0, 1e-12);
        /* the hull (mesh 0) is posed by q itself: a cylinder needs no shape-axes rotation */
        const nt_scene_mesh *hull = &s.meshes[0];
        ENSURE(hull->kind == NT_MESH_CYLINDER);
        ENSURE_NEAR(fabs(hull->rotation.w * smp->q.w + hull->rotation.x * smp->q.x + hull->rotation.y * smp->q.y +
                         hull->rotation.z * smp->q.z),
                    1.0, 1e-12);
        ENSURE_NEAR(hull->scale.x, 1.0, 0.0);
        ENSURE_NEAR(hull->scale.z, 0.6, 0.0);
        /* the label "h" is anchored at the tip */
        ENSURE(s.label_count >= 1 && strcmp(s.labels[0].text, "h") == 0 &&
               nt_vec3_norm(nt_vec3_sub(s.labels[0].anchor, ha->tip)) == 0.0);
    }
    nt_scene_destroy(&s);
    nt_trajectory_destroy(&traj);
}

static void test_scene_interpolates_between_samples(void)
{
    nt_trajectory traj;
    fixture_axisym_trajectory(28.0, 50.0, 0.3, 2.0, 0.1, 11, &traj);
    nt_sample s;
    nt_trajectory_sample_at(&traj, 0.3, &s); /* a sample time, up to rounding of 0.3 / 0.1 */
    ENSURE(memcmp(&s.q, &traj.samples[3].q, sizeof s.q) == 0);
    nt_trajectory_sample_at(&traj, 0.35, &s);
    /* midway: nlerp of two attitudes 0.1 s apart is within 1e-4 rad of the true motion there
     * (the rotation between them is ~0.36 rad; nlerp's angle error is ~theta^3/48 ~ 1e-3 of it) */
    nt_trajectory fine;
    fixture_axisym_trajectory(28.0, 50.0, 0.3, 2.0, 0.05, 21, &fine);
    nt_quat e = nt_quat_mul(nt_quat_conj(fine.samples[7].q), s.q);
    ENSURE_NEAR(2.0 * asin(fmin(1.0, sqrt(e.x * e.x + e.y * e.y + e.z * e.z))), 0.0, 1e-3);
    ENSURE_NEAR(nt_quat_norm(s.q), 1.0, 1e-15);
    nt_trajectory_sample_at(&traj, 99.0, &s); /* clamped */
    ENSURE(s.t == traj.samples[10].t);
    nt_trajectory_destroy(&traj);
    nt_trajectory_destroy(&fine);
}

static void test_scene_precession_kind_and_ratio(void)
{
    nt_scenario sc;
    nt_trajectory traj;
    nt_scene_layout lay;
    nt_error err = { 0 };
    cylinder_scenario(&sc, 1.0, 0.6);
    fixture_axisym_trajectory(28.0, 50.0, 0.3, 2.0, 0.1, 11, &traj);
    ENSURE_OK(nt_scene_layout_compute(&sc, NULL, &traj, 1.0, &lay, &err), &err);
    ENSURE(lay.axisymmetric && lay.precession == NT_PRECESSION_RETROGRADE);
    ENSURE_NEAR(lay.ratio, 50.0 / 28.0, 1e-9); /* C = m r^2/2, A = m(3r^2 + l^2)/12 */
    cylinder_scenario(&sc, 0.3, 2.0);
    ENSURE_OK(nt_scene_layout_compute(&sc, NULL, &traj, 1.0, &lay, &err), &err);
    ENSURE(lay.axisymmetric && lay.precession == NT_PRECESSION_DIRECT);
    ENSURE_NEAR(lay.ratio, 4.5 / (100.0 * (3 * 0.09 + 4.0) / 12.0), 1e-9);
    nt_trajectory_destroy(&traj);
}

static void test_scene_inertia_only_body_looks_oblate(void)
{
    nt_scenario sc;
    nt_trajectory traj;
    nt_scene_layout lay;
    nt_scene s = { 0 };
    nt_error err = { 0 };
    nt_scenario_default(&sc);
    sc.physics.body.shape = NT_SHAPE_AUTO;
    sc.physics.body.mass = 100.0;
    sc.physics.body.has_inertia = true;
    sc.physics.body.inertia = nt_mat3_diag(10.0, 10.0, 18.0);
    sc.physics.initial.omega = (nt_vec3){ 0.3, 0.0, 2.0 };
    fixture_axisym_trajectory(10.0, 18.0, 0.3, 2.0, 0.1, 11, &traj);
    ENSURE_OK(nt_scene_layout_compute(&sc, NULL, &traj, 1.0, &lay, &err), &err);
    ENSURE_OK(nt_scene_build(&lay, &sc, &traj, 0.0, &s, &err), &err);
    const nt_scene_mesh *hull = &s.meshes[0];
    ENSURE(hull->kind == NT_MESH_CYLINDER);
    /* drawn axis along body z (the unique moment): the mesh's z maps to q z */
    nt_vec3 z_mesh = nt_quat_rotate(hull->rotation, (nt_vec3){ 0, 0, 1 });
    nt_vec3 z_body = nt_quat_rotate(traj.samples[0].q, (nt_vec3){ 0, 0, 1 });
    ENSURE_NEAR(fabs(nt_vec3_dot(z_mesh, z_body)), 1.0, 1e-9);
    /* oblate: diameter larger than length (C > A means a flat disc) */
    ENSURE_MSG(2.0 * hull->scale.x > hull->scale.z, "r %g l %g", hull->scale.x, hull->scale.z);
    ENSURE(lay.precession == NT_PRECESSION_RETROGRADE);
    nt_scene_destroy(&s);
    nt_trajectory_destroy(&traj);
}

static void test_scene_traces_end_at_the_tips(void)
{
    nt_scenario sc;
    nt_trajectory traj;
    nt_scene_layout lay;
    nt_scene s = { 0 };
    nt_error err = { 0 };
    cylinder_scenario(&sc, 1.0, 0.6);
    fixture_axisym_trajectory(28.0, 50.0, 0.3, 2.0, 1.0 / 30.0, 301, &traj);
    ENSURE_OK(nt_scene_layout_compute(&sc, NULL, &traj, 1.0, &lay, &err), &err);
    ENSURE_OK(nt_scene_build(&lay, &sc, &traj, 8.0, &s, &err), &err);
    ENSURE(s.trace_count == 2);
    /* trace_seconds auto = 6 s at 30 Hz: 181 samples, the newest at the omega arrow's tip */
    ENSURE(s.traces[0].count == 181);
    if (s.trace_count == 2 && s.omega_arrow >= 0 && s.traces[0].count > 0)
        ENSURE_NEAR(nt_vec3_norm(nt_vec3_sub(s.traces[0].points[s.traces[0].count - 1], s.arrows[s.omega_arrow].tip)),
                    0.0, 1e-12);
    sc.view.show_trace = false;
    ENSURE_OK(nt_scene_build(&lay, &sc, &traj, 8.0, &s, &err), &err);
    ENSURE(s.trace_count == 0);
    nt_scene_destroy(&s);
    nt_trajectory_destroy(&traj);
}

/* What the physics does stays visible: in Explorer I's flat spin omega lies along h and is set
 * beside h's shaft (parallel to omega, across the line of sight, NT_SCENE_OMEGA_BESIDE hull sizes
 * off); the damper is a ball at the CM, labelled; in the orbit camera the nadir arrow lies
 * outside the Earth and points down at the satellite. */
static void test_scene_flat_spin_damper_and_nadir(void)
{
    fixture_run r;
    ENSURE(fixture_run_open(&r, "explorer1", 240.0, 10.0));
    if (!r.model)
        return;
    nt_scene_layout lay;
    nt_scene s = { 0 };
    nt_error err = { 0 };
    ENSURE_OK(nt_scene_layout_compute(&r.sc, r.model, &r.traj, 16.0 / 9.0, &lay, &err), &err);
    ENSURE_OK(nt_scene_build(&lay, &r.sc, &r.traj, 235.0, &s, &err), &err);
    ENSURE(s.h_arrow >= 0 && s.omega_arrow >= 0);
    if (s.h_arrow >= 0 && s.omega_arrow >= 0) {
        const nt_scene_arrow *w = &s.arrows[s.omega_arrow];
        nt_vec3 h = s.arrows[s.h_arrow].tip, view = nt_vec3_sub(s.camera.target, s.camera.eye);
        ENSURE_NEAR(nt_vec3_norm(w->origin), NT_SCENE_OMEGA_BESIDE * lay.body_size, 1e-9 * lay.body_size);
        ENSURE_NEAR(nt_vec3_dot(w->origin, h), 0.0, 1e-9 * nt_vec3_norm(h) * lay.body_size);
        ENSURE_NEAR(nt_vec3_dot(w->origin, view), 0.0, 1e-9 * nt_vec3_norm(view) * lay.body_size);
        ENSURE(nt_vec3_angle(nt_vec3_sub(w->tip, w->origin), h) < 0.05);
    }
    int balls = 0, named = 0;
    for (int i = 0; i < s.mesh_count; i++)
        balls += s.meshes[i].kind == NT_MESH_SPHERE && nt_vec3_norm(s.meshes[i].position) < 1e-12;
    for (int i = 0; i < s.label_count; i++)
        named += strcmp(s.labels[i].text, "damper") == 0;
    ENSURE(balls == 1 && named == 1);
    /* Early on (nutation 16 deg) omega is far from h: drawn from the CM as before. */
    ENSURE_OK(nt_scene_build(&lay, &r.sc, &r.traj, 1.0, &s, &err), &err);
    ENSURE(s.omega_arrow >= 0 && nt_vec3_norm(s.arrows[s.omega_arrow].origin) == 0.0);
    fixture_run_close(&r);

    ENSURE(fixture_run_open(&r, "gravity-gradient", 600.0, 1.0));
    if (!r.model)
        return;
    r.sc.view.camera = NT_VIEW_CAMERA_ORBIT;
    ENSURE_OK(nt_scene_layout_compute(&r.sc, r.model, &r.traj, 16.0 / 9.0, &lay, &err), &err);
    ENSURE_OK(nt_scene_build(&lay, &r.sc, &r.traj, 100.0, &s, &err), &err);
    ENSURE(s.nadir_arrow >= 0);
    if (s.nadir_arrow >= 0) {
        const nt_scene_arrow *a = &s.arrows[s.nadir_arrow];
        double re = 6378137.0, rn = nt_vec3_norm(s.sample.r);
        ENSURE(nt_vec3_norm(a->tip) > re && nt_vec3_norm(a->origin) > nt_vec3_norm(a->tip));
        ENSURE(nt_vec3_angle(nt_vec3_sub(a->tip, a->origin), nt_vec3_scale(s.sample.r, -1.0)) < 1e-6);
        ENSURE(nt_vec3_norm(a->tip) > rn); /* above the satellite, pointing down at it */
    }
    nt_scene_destroy(&s);
    fixture_run_close(&r);
}

/* [camera.N] keyframes: at each keyframe the camera looks from its azimuth and elevation at its
 * target, half way between two keyframes it is half way (smoothstep), before the first it eases
 * from the view's own; [annotation.N]: a leader label at the point it follows, only in its window. */
static void test_scene_camera_keys_and_annotations(void)
{
    nt_scenario sc;
    nt_trajectory traj;
    nt_scene_layout lay;
    nt_scene s = { 0 };
    nt_error err = { 0 };
    cylinder_scenario(&sc, 1.0, 0.6);
    fixture_axisym_trajectory(28.0, 50.0, 0.6, 2.0, 1.0 / 30.0, 301, &traj);
    sc.camera_key_count = 2;
    sc.camera_keys[0] = nt_camera_key_def_default();
    sc.camera_keys[0].t = 4.0;
    sc.camera_keys[0].azimuth = 90.0 * NT_PI / 180.0;
    sc.camera_keys[1] = nt_camera_key_def_default();
    sc.camera_keys[1].t = 8.0;
    sc.camera_keys[1].elevation = 60.0 * NT_PI / 180.0;
    sc.camera_keys[1].target = NT_CAMERA_TARGET_H;
    sc.camera_keys[1].distance = 25.0;
    sc.annotation_count = 1;
    sc.annotations[0] = (nt_annotation_def){ .t = 2.0, .duration = 3.0, .text = "the spin axis", .at = "axis.3" };
    ENSURE_OK(nt_scenario_validate(&sc, &err), &err);
    ENSURE_OK(nt_scene_layout_compute(&sc, NULL, &traj, 16.0 / 9.0, &lay, &err), &err);
    nt_vec3 e1 = { 1, 0, 0 };
    e1 = nt_vec3_normalize(nt_vec3_sub(e1, nt_vec3_scale(lay.up, nt_vec3_dot(lay.up, e1))));
    nt_vec3 e2 = nt_vec3_cross(lay.up, e1);
    const double times[4] = { 0.0, 2.0, 4.0, 8.0 };
    const double want_az[4] = { 30.0, 60.0, 90.0, 90.0 }, want_el[4] = { 20.0, 20.0, 20.0, 60.0 };
    for (int k = 0; k < 4; k++) {
        ENSURE_OK(nt_scene_build(&lay, &sc, &traj, times[k], &s, &err), &err);
        nt_vec3 d = nt_vec3_normalize(nt_vec3_sub(s.camera.eye, s.camera.target));
        double el = asin(nt_vec3_dot(d, lay.up)) * 180.0 / NT_PI;
        double az = atan2(nt_vec3_dot(d, e2), nt_vec3_dot(d, e1)) * 180.0 / NT_PI;
        ENSURE_MSG(fabs(az - want_az[k]) < 1e-9 && fabs(el - want_el[k]) < 1e-9, "t %g: az %.9f el %.9f, want %g %g",
                   times[k], az, el, want_az[k], want_el[k]);
        ENSURE(nt_vec3_dot(s.camera.up, d) < 1e-12 && fabs(nt_vec3_norm(s.camera.up) - 1.0) < 1e-12);
        int leaders = 0;
        for (int i = 0; i < s.label_count; i++)
            leaders += s.labels[i].leader && strcmp(s.labels[i].text, "the spin axis") == 0;
        ENSURE_MSG(leaders == (times[k] >= 2.0 && times[k] <= 5.0), "t %g: %d annotations", times[k], leaders);
    }
    /* At the last keyframe: 25 m from h's tip. */
    double hn = nt_vec3_norm(s.sample.h);
    nt_vec3 htip = nt_vec3_scale(s.sample.h, lay.h_length / hn);
    ENSURE_NEAR(nt_vec3_norm(nt_vec3_sub(s.camera.target, htip)), 0.0, 1e-9);
    ENSURE_NEAR(nt_vec3_norm(nt_vec3_sub(s.camera.eye, s.camera.target)), 25.0, 1e-9);
    /* A keyframe out of order, an elevation past 90, an anchor that is none: refused. */
    sc.camera_keys[1].t = 3.0;
    ENSURE(nt_scenario_validate(&sc, &err) == NT_ERR_INPUT && strstr(err.message, "time order"));
    sc.camera_keys[1].t = 8.0;
    sc.camera_keys[1].elevation = 2.0;
    ENSURE(nt_scenario_validate(&sc, &err) == NT_ERR_INPUT && strstr(err.message, "-90..90"));
    sc.camera_keys[1].elevation = 1.0;
    snprintf(sc.annotations[0].at, sizeof sc.annotations[0].at, "axis.4");
    ENSURE(nt_scenario_validate(&sc, &err) == NT_ERR_INPUT && strstr(err.message, "annotation.1.at"));
    ENSURE(nt_scene_camera_at(NULL, &sc, &s.sample, 0.0, &s.camera, &err) == NT_ERR_INPUT);
    nt_scene_destroy(&s);
    nt_trajectory_destroy(&traj);
}

int main(void)
{
    RUN(test_scene_camera_keys_and_annotations);
    RUN(test_scene_flat_spin_damper_and_nadir);
    RUN(test_scene_camera_frames_all_geometry);
    RUN(test_scene_h_arrow_along_h_and_pose_is_q);
    RUN(test_scene_interpolates_between_samples);
    RUN(test_scene_precession_kind_and_ratio);
    RUN(test_scene_inertia_only_body_looks_oblate);
    RUN(test_scene_traces_end_at_the_tips);
    return nt_test_finish();
}
