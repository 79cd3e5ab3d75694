/* nutate — orbit scenarios are drawn in LVLH: at a sample a quarter orbit on (the LVLH frame
 * has turned 90 degrees in inertial space), the "to Earth" arrow points at the Earth's centre
 * and down the screen, along-track points right, the hull's pose is the LVLH-relative attitude
 * and agrees with the sample's roll, pitch and yaw; h and omega are not drawn. No GL here. */
#include <string.h>

#include "nt_test.h"
#include "nutate/attitude.h"
#include "nutate/scene.h"
#include "test_render_fixture.h"

/* LVLH -> inertial built here from its definition (docs/interface.md), independently of the scene. */
static nt_quat lvlh_of(nt_vec3 r, nt_vec3 v)
{
    nt_vec3 o3 = nt_vec3_neg(nt_vec3_normalize(r));
    nt_vec3 o2 = nt_vec3_neg(nt_vec3_normalize(nt_vec3_cross(r, v)));
    nt_vec3 o1 = nt_vec3_cross(o2, o3);
    nt_mat3 m = { { { o1.x, o2.x, o3.x }, { o1.y, o2.y, o3.y }, { o1.z, o2.z, o3.z } } };
    return nt_quat_normalize(nt_quat_from_mat3(m));
}

/* |q - p| up to the sign of a quaternion */
static double quat_dist(nt_quat q, nt_quat p)
{
    double s = q.w * p.w + q.x * p.x + q.y * p.y + q.z * p.z < 0.0 ? -1.0 : 1.0;
    return sqrt(pow(q.w - s * p.w, 2) + pow(q.x - s * p.x, 2) + pow(q.y - s * p.y, 2) + pow(q.z - s * p.z, 2));
}

static void test_scene_lvlh_nadir_down_and_pose_relative(void)
{
    fixture_run r;
    /* 1500 s at 0.1 Hz: a quarter of the 5677 s orbit. */
    ENSURE(fixture_run_open(&r, "gravity-gradient", 1500.0, 0.1));
    if (!r.model)
        return;
    nt_scene_layout lay;
    nt_scene s = { 0 };
    nt_error err = { 0 };
    const double W = 1280.0, Hh = 720.0;
    ENSURE_OK(nt_scene_layout_compute(&r.sc, r.model, &r.traj, W / Hh, &lay, &err), &err);
    ENSURE(lay.lvlh);
    /* T = 2 pi sqrt(r^3 / mu), r = 6378137 + 500e3 m: 5676.98 s */
    ENSURE_NEAR(lay.orbit_period, 2.0 * NT_PI * sqrt(pow(6878137.0, 3) / 3.986004418e14), 1e-9);
    double t = 1500.0;
    ENSURE_OK(nt_scene_build(&lay, &r.sc, &r.traj, t, &s, &err), &err);
    const nt_sample *smp = &r.traj.samples[r.traj.count - 1];
    ENSURE_NEAR(smp->t, t, 1e-9);
    double anomaly = atan2(smp->r.y, smp->r.x);
    ENSURE_MSG(anomaly > 1.4 && anomaly < 1.9, "anomaly %.3f rad: a quarter orbit", anomaly);

    /* Pose: the hull (a box given by its shape: mesh axes = body axes) is q_LI* ⊗ q, to 1e-12
     * (one quaternion product and a normalisation in double). */
    nt_quat q_li = lvlh_of(smp->r, smp->v);
    nt_quat rel = nt_quat_normalize(nt_quat_mul(nt_quat_conj(q_li), smp->q));
    ENSURE(s.mesh_count >= 1 && s.meshes[0].kind == NT_MESH_BOX);
    ENSURE_MSG(quat_dist(s.meshes[0].rotation, rel) < 1e-12, "pose off by %.3g", quat_dist(s.meshes[0].rotation, rel));
    ENSURE(quat_dist(s.display_q, q_li) < 1e-12);
    /* ... and it is the sample's roll, pitch, yaw (1-2-3 from LVLH): the simulator's own
     * LVLH, same construction; 1e-9 allows the Euler extraction's rounding. */
    nt_euler_seq seq;
    ENSURE(nt_euler_seq_parse(123, &seq));
    ENSURE_MSG(quat_dist(nt_euler_to_quat(seq, smp->rpy), rel) < 1e-9, "rpy pose off by %.3g",
               quat_dist(nt_euler_to_quat(seq, smp->rpy), rel));
    /* The libration is visible: pitch is several degrees, so the pose is not LVLH itself. */
    ENSURE(fabs(smp->rpy.y) > 1.0 * NT_PI / 180.0);

    /* Nadir: the arrow, turned back to inertial, points at the Earth's centre (-r), to 1e-12;
     * on screen it points down: its tip lies below its root, nearly straight (the 8 degree
     * azimuth and perspective can lean a vertical line off the pane's centre line by a few
     * hundredths). */
    ENSURE(s.nadir_arrow >= 0 && s.along_arrow >= 0);
    if (s.nadir_arrow >= 0) {
        const nt_scene_arrow *na = &s.arrows[s.nadir_arrow];
        nt_vec3 d = nt_vec3_normalize(nt_quat_rotate(s.display_q, nt_vec3_sub(na->tip, na->origin)));
        ENSURE_NEAR(nt_vec3_norm(nt_vec3_sub(d, nt_vec3_neg(nt_vec3_normalize(smp->r)))), 0.0, 1e-12);
        double x0, y0, x1, y1;
        ENSURE(nt_camera_project(&s.camera, W, Hh, na->origin, &x0, &y0));
        ENSURE(nt_camera_project(&s.camera, W, Hh, na->tip, &x1, &y1));
        ENSURE_MSG(y1 - y0 > 40.0, "nadir arrow %.1f px down", y1 - y0);
        ENSURE_MSG(fabs(x1 - x0) < 0.03 * (y1 - y0), "nadir arrow leans %.2f px over %.1f", x1 - x0, y1 - y0);
        /* and the body's centre sits above it */
        double xc, yc;
        ENSURE(nt_camera_project(&s.camera, W, Hh, nt_vec3_zero(), &xc, &yc));
        ENSURE(yc < y0);
    }
    if (s.along_arrow >= 0) {
        /* Along-track: to the right on screen, and along v in inertial space (circular orbit). */
        const nt_scene_arrow *aa = &s.arrows[s.along_arrow];
        double x0, y0, x1, y1;
        ENSURE(nt_camera_project(&s.camera, W, Hh, aa->origin, &x0, &y0));
        ENSURE(nt_camera_project(&s.camera, W, Hh, aa->tip, &x1, &y1));
        ENSURE_MSG(x1 - x0 > 40.0 && fabs(y1 - y0) < 0.05 * (x1 - x0), "along-track %.1f, %.1f px", x1 - x0, y1 - y0);
        nt_vec3 d = nt_vec3_normalize(nt_quat_rotate(s.display_q, nt_vec3_sub(aa->tip, aa->origin)));
        ENSURE_NEAR(nt_vec3_dot(d, nt_vec3_normalize(smp->v)), 1.0, 1e-9);
    }
    /* h and omega are not drawn in LVLH; the local vertical and the limb are. */
    ENSURE(s.h_arrow < 0 && s.omega_arrow < 0);
    ENSURE(s.line_count >= 2 && s.lines[0].count >= 2);
    nt_scene_destroy(&s);
    fixture_run_close(&r);
}

static void test_scene_wheel_mark_rate(void)
{
    /* dual-spin: 12000 rpm over a 240 s run (time scale 12 s per video second) is 2400 turns
     * per video second: the mark is drawn at 0.75 turn per video second instead. */
    fixture_run r;
    ENSURE(fixture_run_open(&r, "dual-spin", 1.0, 30.0));
    if (!r.model)
        return;
    nt_scene_layout lay;
    nt_error err = { 0 };
    ENSURE_OK(nt_scene_layout_compute(&r.sc, r.model, &r.traj, 16.0 / 9.0, &lay, &err), &err);
    ENSURE_NEAR(lay.time_scale, 12.0, 1e-12);
    ENSURE(!lay.wheel_mark_true[0]);
    ENSURE_NEAR(lay.wheel_mark_rate[0], 0.75 * 2.0 * NT_PI / 12.0, 1e-12);
    fixture_run_close(&r);
}

int main(void)
{
    RUN(test_scene_lvlh_nadir_down_and_pose_relative);
    RUN(test_scene_wheel_mark_rate);
    return nt_test_finish();
}
