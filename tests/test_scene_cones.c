/* nutate — the cones of the precession presets, with numbers (no GL): each cone's axis and
 * half-angle against the closed forms and against the state drawn, the line of contact
 * against omega, direct against retrograde rolling, and the body and momentum cameras. */
#include <string.h>

#include "nt_test.h"
#include "nutate/analytic.h"
#include "nutate/scene.h"
#include "test_render_fixture.h"

/* Tolerances. The scene evaluates nt_axisym_analyze for the sample it draws and builds the cones
 * from its vectors, so against that state everything holds to rounding: 1e-9 rad leaves room
 * for the acos of nearly parallel unit vectors (its error ~ 1e-16 / sin, about 1e-12 here).
 * Against the t = 0 closed form the drift of the integration also enters: DOP853 at the
 * presets' rtol 1e-10 keeps n and omega_t to ~1e-10 relative over 10 s, so 1e-7 rad. */
#define TOL_STATE 1e-9
#define TOL_DRIFT 1e-7

static void check_preset_cones(const char *name, nt_precession kind)
{
    fixture_run run;
    ENSURE(fixture_run_open(&run, name, 10.0, 10.0));
    if (!run.model)
        return;
    ENSURE(run.sc.view.show_cones && run.sc.view.show_params); /* on by default in the preset */
    nt_error err = { 0 };
    nt_scene_layout lay;
    ENSURE_OK(nt_scene_layout_compute(&run.sc, run.model, &run.traj, 16.0 / 9.0, &lay, &err), &err);
    ENSURE(lay.has_motion);
    ENSURE(lay.motion.type == kind);
    /* The t = 0 closed form, independently: the cylinder's axis is body z, so A and C are the
     * tensor's xx and zz. */
    const nt_mass_props *mp = nt_model_mass_props(run.model);
    nt_axisym_motion m0;
    double A = mp->inertia.m[0][0], C = mp->inertia.m[2][2];
    ENSURE_REL(lay.moment_transverse, A, 1e-12);
    ENSURE_REL(lay.moment_axial, C, 1e-12);
    nt_axisym_analyze(A, C, run.sc.physics.initial.omega, &m0);
    ENSURE_NEAR(lay.motion.precession_rate, m0.precession_rate, 1e-12);
    ENSURE_NEAR(lay.motion.body_rate, m0.body_rate, 1e-12);

    nt_scene s = { 0 };
    for (int k = 0; k <= 10; k++) {
        /* Sample times (dt = 0.1 s): between samples the state is interpolated (q by nlerp,
         * omega and h linearly), which holds these relations only to ~1e-4 rad. */
        double t = 0.9 * k;
        ENSURE_OK(nt_scene_build(&lay, &run.sc, &run.traj, t, &s, &err), &err);
        const nt_sample *smp = &s.sample;
        for (int c = 0; c < NT_CONE_COUNT; c++)
            ENSURE_MSG(s.cones[c].shown, "%s t = %.2f: cone %d not shown", name, t, c);
        /* The state drawn: omega, h and the spin axis, inertial. */
        nt_vec3 w = nt_quat_rotate(smp->q, smp->omega);
        nt_vec3 hd = nt_vec3_normalize(smp->h);
        nt_vec3 sd = nt_quat_rotate(smp->q, lay.spin_axis);
        if (nt_vec3_dot(sd, w) < 0.0)
            sd = nt_vec3_neg(sd);
        nt_spin_analysis sa;
        nt_spin_analyze(mp, smp->omega, nt_vec3_zero(), &sa);
        const nt_scene_cone *body = &s.cones[NT_CONE_BODY], *space = &s.cones[NT_CONE_SPACE],
                            *nut = &s.cones[NT_CONE_NUTATION];
        /* Axes: the spin axis (body cone), h (space and nutation cones). */
        ENSURE_NEAR(nt_vec3_angle(body->axis, sd), 0.0, TOL_STATE);
        ENSURE_NEAR(nt_vec3_angle(space->axis, hd), 0.0, TOL_STATE);
        ENSURE_NEAR(nt_vec3_angle(nut->axis, hd), 0.0, TOL_STATE);
        /* Half-angles: gamma, |gamma - theta|, theta of the state (the spin analysis measures
         * them as angles between vectors, a different road from the closed form's atan). */
        ENSURE_NEAR(body->half_angle, sa.omega_angle, TOL_STATE);
        ENSURE_NEAR(space->half_angle, fabs(sa.omega_angle - sa.nutation), TOL_STATE);
        ENSURE_NEAR(nut->half_angle, sa.nutation, TOL_STATE);
        /* ... and of t = 0: the motion keeps them. */
        ENSURE_NEAR(body->half_angle, m0.body_cone, TOL_DRIFT);
        ENSURE_NEAR(space->half_angle, m0.space_cone, TOL_DRIFT);
        ENSURE_NEAR(nut->half_angle, m0.nutation, TOL_DRIFT);
        /* The line of contact is omega, on both cones' surfaces; the spin axis on the nutation cone. */
        ENSURE_NEAR(nt_vec3_angle(s.contact, w), 0.0, TOL_STATE);
        ENSURE_NEAR(nt_vec3_angle(s.contact, body->axis), body->half_angle, TOL_STATE);
        ENSURE_NEAR(nt_vec3_angle(s.contact, space->axis), space->half_angle, TOL_STATE);
        ENSURE_NEAR(nt_vec3_angle(sd, nut->axis), nut->half_angle, TOL_STATE);
        /* Rolling: the axes are theta apart; the body cone touches the space cone from outside
         * (theta = gamma + space) for direct precession, encloses it (theta = gamma - space)
         * for retrograde. */
        double between = nt_vec3_angle(body->axis, space->axis);
        if (kind == NT_PRECESSION_DIRECT)
            ENSURE_NEAR(between, body->half_angle + space->half_angle, TOL_STATE);
        else
            ENSURE_NEAR(between, body->half_angle - space->half_angle, TOL_STATE);
        /* The slant reaches the omega arrow's tip. */
        ENSURE_NEAR(body->slant, lay.omega_length * nt_vec3_norm(w) / lay.omega_max, 1e-12);
    }
    /* Angle labels name the values in degrees, to 0.1 (rounded from the state's). */
    char want[40];
    snprintf(want, sizeof want, "\xce\xb8 = %.1f\xc2\xb0", s.cones[NT_CONE_NUTATION].half_angle * 180.0 / NT_PI);
    int found = 0;
    for (int i = 0; i < s.label_count; i++)
        found += strcmp(s.labels[i].text, want) == 0;
    ENSURE_MSG(found == 1, "%s: label \"%s\" found %d times", name, want, found);
    nt_scene_destroy(&s);
    fixture_run_close(&run);
}

static void test_scene_cones_direct(void)
{
    check_preset_cones("direct", NT_PRECESSION_DIRECT);
}
static void test_scene_cones_retrograde(void)
{
    check_preset_cones("retrograde", NT_PRECESSION_RETROGRADE);
}

/* Camera-space coordinates (right, up, towards the eye) of the unit vector v. */
static nt_vec3 in_camera(const nt_camera *c, nt_vec3 v)
{
    nt_vec3 back = nt_vec3_normalize(nt_vec3_sub(c->eye, c->target));
    nt_vec3 right = nt_vec3_normalize(nt_vec3_cross(c->up, back));
    nt_vec3 up = nt_vec3_cross(back, right);
    return (nt_vec3){ nt_vec3_dot(v, right), nt_vec3_dot(v, up), nt_vec3_dot(v, back) };
}

/* Under view.camera = body the body cone stands still on screen while omega and h circle it;
 * under momentum the camera looks down h and the space cone stands still. */
static void test_scene_cameras_body_and_momentum(void)
{
    fixture_run run;
    ENSURE(fixture_run_open(&run, "direct", 10.0, 10.0));
    if (!run.model)
        return;
    nt_error err = { 0 };
    nt_scene s = { 0 };
    for (int cam = 0; cam < 2; cam++) {
        run.sc.view.camera = cam == 0 ? NT_VIEW_CAMERA_BODY : NT_VIEW_CAMERA_MOMENTUM;
        nt_scene_layout lay;
        ENSURE_OK(nt_scene_layout_compute(&run.sc, run.model, &run.traj, 16.0 / 9.0, &lay, &err), &err);
        nt_vec3 first = { 0, 0, 0 }, first_h = { 0, 0, 0 };
        double h_moved = 0.0, cone_moved = 0.0;
        for (int k = 0; k <= 8; k++) {
            ENSURE_OK(nt_scene_build(&lay, &run.sc, &run.traj, 1.1 * k, &s, &err), &err);
            int which = cam == 0 ? NT_CONE_BODY : NT_CONE_SPACE;
            nt_vec3 a = in_camera(&s.camera, s.cones[which].axis);
            nt_vec3 h = in_camera(&s.camera, nt_vec3_normalize(s.sample.h));
            if (k == 0) {
                first = a;
                first_h = h;
            }
            cone_moved = fmax(cone_moved, nt_vec3_angle(a, first));
            h_moved = fmax(h_moved, nt_vec3_angle(h, first_h));
            if (cam == 1) /* looking straight down h */
                ENSURE_NEAR(nt_vec3_angle(h, (nt_vec3){ 0, 0, 1 }), 0.0, 1e-9);
        }
        /* The body cone's axis is the spin axis, fixed in the body: it holds to the
         * integration's drift of the pose (1e-9 rad over 9 s at the presets' tolerances). */
        ENSURE_MSG(cone_moved < 1e-7, "camera %d: the cone's axis moved %.3g rad on screen", cam, cone_moved);
        if (cam == 0) /* h circles the spin axis at theta = 35 degrees: it moves on screen */
            ENSURE_MSG(h_moved > 0.3, "body camera: h moved only %.3g rad", h_moved);
    }
    nt_scene_destroy(&s);
    fixture_run_close(&run);
}

/* view.theme = light: a white background and the light palette in every coloured part. */
static void test_scene_light_theme(void)
{
    fixture_run run;
    ENSURE(fixture_run_open(&run, "retrograde", 2.0, 10.0));
    if (!run.model)
        return;
    run.sc.view.theme = NT_THEME_LIGHT;
    nt_error err = { 0 };
    nt_scene_layout lay;
    nt_scene s = { 0 };
    ENSURE_OK(nt_scene_layout_compute(&run.sc, run.model, &run.traj, 16.0 / 9.0, &lay, &err), &err);
    ENSURE_OK(nt_scene_build(&lay, &run.sc, &run.traj, 1.0, &s, &err), &err);
    const nt_palette *light = nt_palette_of(NT_THEME_LIGHT), *dark = nt_palette_of(NT_THEME_DARK);
    ENSURE(s.background_top.r == 1.0f && s.background_top.g == 1.0f && s.background_top.b == 1.0f);
    ENSURE(s.h_arrow >= 0 && s.arrows[s.h_arrow].color.r == light->h.r && s.arrows[s.h_arrow].color.g == light->h.g);
    ENSURE(s.cones[NT_CONE_BODY].color.b == light->cone[NT_CONE_BODY].b);
    /* Print-safe: every line colour at least 3:1 against white (relative luminance, WCAG). */
    const nt_color *cs[] = { &light->h,       &light->omega,   &light->axis[0], &light->axis[1], &light->axis[2],
                             &light->cone[0], &light->cone[1], &light->cone[2], &light->text };
    for (size_t i = 0; i < sizeof cs / sizeof cs[0]; i++) {
        double ch[3] = { cs[i]->r, cs[i]->g, cs[i]->b }, lum = 0.0;
        const double wgt[3] = { 0.2126, 0.7152, 0.0722 };
        for (int c = 0; c < 3; c++) {
            double v = ch[c] <= 0.04045 ? ch[c] / 12.92 : pow((ch[c] + 0.055) / 1.055, 2.4);
            lum += wgt[c] * v;
        }
        double contrast = 1.05 / (lum + 0.05);
        ENSURE_MSG(contrast >= 3.0, "light colour %zu: contrast %.2f on white", i, contrast);
    }
    ENSURE(dark->background_top.r < 0.2f);
    nt_scene_destroy(&s);
    fixture_run_close(&run);
}

/* view.camera = orbit: the satellite's hull sits at r(t), the orbit drawn is the circle of
 * [orbit] radius (the preset's orbit is circular), and the Earth is a sphere of its radius. */
static void test_scene_orbit_camera(void)
{
    fixture_run run;
    ENSURE(fixture_run_open(&run, "gravity-gradient", 600.0, 0.1));
    if (!run.model)
        return;
    run.sc.view.camera = NT_VIEW_CAMERA_ORBIT;
    nt_error err = { 0 };
    nt_scene_layout lay;
    nt_scene s = { 0 };
    ENSURE_OK(nt_scene_layout_compute(&run.sc, run.model, &run.traj, 16.0 / 9.0, &lay, &err), &err);
    ENSURE(!lay.lvlh && lay.camera_kind == NT_VIEW_CAMERA_ORBIT);
    ENSURE_OK(nt_scene_build(&lay, &run.sc, &run.traj, 500.0, &s, &err), &err);
    ENSURE(s.mesh_count >= 2 && s.line_count >= 2);
    /* The hull: the first mesh, at the sample's position (m, inertial). */
    ENSURE_NEAR(nt_vec3_norm(nt_vec3_sub(s.meshes[0].position, s.sample.r)), 0.0, 1e-6 * nt_vec3_norm(s.sample.r));
    double worst = 0.0;
    const nt_scene_line_set *path = &s.lines[1];
    for (int i = 0; i < path->count; i++)
        worst = fmax(worst, fabs(nt_vec3_norm(path->points[i]) / run.sc.physics.orbit.radius - 1.0));
    ENSURE_MSG(path->count > 100 && worst < 1e-12, "orbit path: %d points, radius off by %.3g", path->count, worst);
    /* The camera sees the whole orbit: every path point projects inside the pane. */
    int outside = 0;
    for (int i = 0; i < path->count; i++) {
        double x, y;
        if (!nt_camera_project(&s.camera, 1280, 720, path->points[i], &x, &y) || x < 0 || y < 0 || x > 1280 || y > 720)
            outside++;
    }
    ENSURE_MSG(outside == 0, "%d orbit points outside the pane", outside);
    nt_scene_destroy(&s);
    /* Without an orbit the lvlh and orbit cameras are refused, naming the key. */
    nt_scenario plain;
    ENSURE_OK(nt_scenario_load(&plain, "direct", &err), &err);
    plain.view.camera = NT_VIEW_CAMERA_ORBIT;
    ENSURE(nt_scenario_validate(&plain, &err) == NT_ERR_INPUT && strstr(err.message, "view.camera") != NULL);
    fixture_run_close(&run);
}

int main(void)
{
    RUN(test_scene_orbit_camera);
    RUN(test_scene_cones_direct);
    RUN(test_scene_cones_retrograde);
    RUN(test_scene_cameras_body_and_momentum);
    RUN(test_scene_light_theme);
    return nt_test_finish();
}
