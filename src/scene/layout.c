/* nutate — the per-pane layout: hull size, arrow scales, precession kind and a camera that
 * frames everything the run will ever draw (so the framing is steady for the whole video). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nutate/attitude.h"
#include "nutate/pane.h"
#include "nutate/massprops.h"
#include "nutate/orbit.h"
#include "nutate/scene.h"
#include "scene_internal.h"

void nt_scene_hull_shape(const nt_body_def *body, nt_scene_hull *dest)
{
    memset(dest, 0, sizeof *dest);
    dest->axes = nt_quat_identity();
    nt_shape shape = body->shape;
    double radius = body->radius, length = body->length;
    nt_vec3 size = body->size;
    if (shape == NT_SHAPE_AUTO) {
        nt_equivalent_shape eq;
        nt_body_equivalent_shape(body, &eq);
        shape = eq.shape;
        radius = eq.radius;
        length = eq.length;
        size = eq.size;
        /* eq.axes rows are the shape axes in the body frame, so v_B = axesᵀ v_S. */
        dest->axes = nt_quat_normalize(nt_quat_from_mat3(nt_mat3_transpose(eq.axes)));
    }
    dest->shape = shape;
    switch (shape) {
    case NT_SHAPE_BOX: dest->half_extent = nt_vec3_scale(size, 0.5); break;
    case NT_SHAPE_SPHERE: dest->half_extent = (nt_vec3){ radius, radius, radius }; break;
    default: /* cylinder, shell */ dest->half_extent = (nt_vec3){ radius, radius, 0.5 * length }; break;
    }
    dest->radius = radius;
    dest->length = length;
    dest->size = size;
    nt_vec3 e = dest->half_extent;
    dest->bound_radius = shape == NT_SHAPE_BOX      ? nt_vec3_norm(e)
                         : shape == NT_SHAPE_SPHERE ? radius
                                                    : sqrt(radius * radius + e.z * e.z);
    double d = 2.0 * fmax(e.x, fmax(e.y, e.z));
    dest->body_size = d > 0.0 ? d : 1.0;
    /* Support extent of the hull along each body axis: |R| applied to the half extents. */
    nt_mat3 r = nt_quat_to_mat3(dest->axes);
    for (int i = 0; i < 3; i++) {
        double s = fabs(r.m[i][0]) * e.x + fabs(r.m[i][1]) * e.y + fabs(r.m[i][2]) * e.z;
        nt_vec3_set(&dest->axis_extent, i, s);
    }
}

double nt_scene_wheel_radius(const nt_wheel_def *w, double body_size)
{
    /* A disc's axial moment is m r^2 / 2; drawn no larger than a quarter of the hull. */
    double r = w->mass > 0.0 && w->axial_inertia > 0.0 ? sqrt(2.0 * w->axial_inertia / w->mass) : 0.1 * body_size;
    /* At least 0.13 of the hull so it reads through the see-through hull. */
    return fmin(fmax(r, 0.13 * body_size), 0.22 * body_size);
}

static nt_vec3 omega_tip_dir(const nt_sample *s)
{
    return nt_quat_rotate(s->q, s->omega);
}

nt_quat nt_scene_display_q(const nt_scene_layout *l, const nt_sample *s)
{
    if (!l->lvlh || !s->has_orbit || !(nt_vec3_norm(nt_vec3_cross(s->r, s->v)) > 0.0))
        return nt_quat_identity();
    return nt_quat_normalize(nt_orbit_lvlh_quat(s->r, s->v)); /* the display pose, unit */
}

static nt_quat drawn_about(const nt_scene_layout *l, nt_quat nominal, nt_quat q)
{
    if (!l)
        return (nt_quat){ 0 };
    if (!(l->magnify > 0.0) || l->magnify == 1.0)
        return q;
    /* q = q_n dq; the drawn deviation turns about dq's axis by magnify times its angle (the
     * shorter arc, kept to relative precision at micro-radians: nt_quat_to_axis_angle). */
    nt_quat dq = nt_quat_mul(nt_quat_conj(nominal), q);
    nt_vec3 axis;
    double phi;
    nt_quat_to_axis_angle(dq, &axis, &phi);
    if (!(phi > 0.0))
        return q;
    return nt_quat_normalize(nt_quat_mul(nominal, nt_quat_from_axis_angle(axis, l->magnify * phi)));
}

nt_quat nt_scene_drawn_attitude(const nt_scene_layout *l, nt_quat q)
{
    if (!l)
        return q;
    return drawn_about(l, l->nominal, q);
}

nt_quat nt_scene_body_pose(const nt_scene_layout *l, const nt_sample *s)
{
    nt_quat nominal = l->nominal;
    if (l->nominal_lvlh && s->has_orbit && nt_vec3_norm(nt_vec3_cross(s->r, s->v)) > 0.0)
        nominal = nt_quat_normalize(nt_quat_mul(nt_orbit_lvlh_quat(s->r, s->v), l->nominal));
    nt_quat q = drawn_about(l, nominal, s->q);
    if (!l->lvlh)
        return q;
    return nt_quat_normalize(nt_quat_mul(nt_quat_conj(nt_scene_display_q(l, s)), q));
}

static void wheel_marks(const nt_scenario *sc, const nt_trajectory *traj, nt_scene_layout *dest)
{
    for (int w = 0; w < sc->physics.wheel_count && w < NT_MAX_WHEELS; w++) {
        double wmax = 0.0, sign = 0.0;
        for (int i = 0; i < traj->count; i++) {
            const nt_sample *s = &traj->samples[i];
            if (w < s->wheel_count && fabs(s->wheel_speed[w]) > wmax) {
                wmax = fabs(s->wheel_speed[w]);
                sign = s->wheel_speed[w] >= 0.0 ? 1.0 : -1.0;
            }
        }
        /* Turns per video second at the fastest: above 1.5 the mark strobes (at 30 fps a
         * wheel at 12000 rpm turns 6.7 times a frame), so it is drawn at a steady 0.75. */
        double turns = wmax * dest->time_scale / (2.0 * NT_PI);
        dest->wheel_mark_true[w] = turns <= 1.5;
        dest->wheel_mark_rate[w] = dest->wheel_mark_true[w] ? 0.0 : sign * 0.75 * 2.0 * NT_PI / dest->time_scale;
    }
}

/* Axisymmetry, C/A and the precession kind of the spin axis, from the analytic module. The
 * drawing calls a body axisymmetric when its transverse moments agree to 1e-6 relative (exact
 * shapes agree to rounding; anything looser is a deliberate asymmetry). */
static void precession_of(const nt_mass_props *mp, nt_vec3 omega0, nt_scene_layout *dest)
{
    nt_spin_analysis sa;
    nt_spin_analyze(mp, omega0, nt_vec3_zero(), &sa);
    double a1 = nt_vec3_get(mp->principal_moments, (sa.axis_index + 1) % 3);
    double a2 = nt_vec3_get(mp->principal_moments, (sa.axis_index + 2) % 3);
    dest->axisymmetric = fabs(a1 - a2) <= 1e-6 * fmax(a1, a2);
    dest->ratio = dest->axisymmetric ? sa.ratio : 0.0;
    dest->precession = dest->axisymmetric ? sa.precession : NT_PRECESSION_NONE;
    if (dest->axisymmetric) {
        /* omega in axes with z along the spin axis: (omega_t, 0, n) is all the closed form uses. */
        dest->has_motion = true;
        dest->moment_transverse = sa.transverse_inertia;
        dest->moment_axial = sa.axial_inertia;
        nt_axisym_analyze(sa.transverse_inertia, sa.axial_inertia, (nt_vec3){ sa.omega_t, 0.0, sa.spin },
                          &dest->motion);
    }
}

/* Where the camera rides (scene.h): the scenario's choice, AUTO resolved; lvlh needs an orbit. */
static nt_view_camera camera_kind_of(const nt_scenario *sc, bool lvlh)
{
    nt_view_camera k = sc->view.camera;
    if (lvlh)
        return NT_VIEW_CAMERA_LVLH; /* the display frame is LVLH: only that camera fits it */
    if (k == NT_VIEW_CAMERA_ORBIT)
        return sc->physics.orbit.enabled ? k : NT_VIEW_CAMERA_INERTIAL;
    return k == NT_VIEW_CAMERA_AUTO || k == NT_VIEW_CAMERA_LVLH ? NT_VIEW_CAMERA_INERTIAL : k;
}

nt_quat nt_scene_camera_turn(const nt_scene_layout *l, const nt_sample *s)
{
    if (l->camera_kind != NT_VIEW_CAMERA_BODY)
        return nt_quat_identity();
    return nt_quat_normalize(nt_quat_mul(s->q, nt_quat_conj(l->q0)));
}

typedef struct point_set {
    nt_vec3 *p;
    int n, cap;
} point_set;

static void points_add(point_set *ps, nt_vec3 p)
{
    if (ps->n < ps->cap)
        ps->p[ps->n++] = p;
}

/* The orbit camera (scene.h): inertial, the orbit normal up, looking at the Earth's centre
 * from view.azimuth about the normal (from the initial position) and 75 degrees above the
 * orbit plane (whatever view.elevation says): a low orbit, 1.08 Earth radii at 500 km, then
 * projects to an ellipse whose near and far sides both clear the Earth's disc (1.08 sin 75 >
 * 1), so the satellite is never hidden, and pitch, about the orbit normal, is seen nearly face
 * on. Far enough that the apoapsis circle fits the pane. */
static nt_result orbit_camera(const nt_scenario *sc, const nt_sample *s0, double aspect, nt_scene_layout *dest)
{
    nt_vec3 nrm = nt_vec3_normalize(nt_vec3_cross(s0->r, s0->v));
    nt_vec3 e1 = nt_vec3_normalize(s0->r), e2 = nt_vec3_cross(nrm, e1);
    double apo = sc->physics.orbit.radius * (1.0 + sc->physics.orbit.eccentricity) /
                 (1.0 - sc->physics.orbit.eccentricity);
    double R = 1.12 * apo; /* room for the enlarged satellite and its triad */
    double az = sc->view.azimuth, el = 75.0 * NT_PI / 180.0;
    nt_vec3 dir = nt_vec3_add(
        nt_vec3_scale(nt_vec3_add(nt_vec3_scale(e1, cos(az)), nt_vec3_scale(e2, sin(az))), cos(el)),
        nt_vec3_scale(nrm, sin(el)));
    nt_camera *cam = &dest->camera;
    cam->fov_y = 30.0 * NT_PI / 180.0;
    double half = 0.5 * cam->fov_y, half_x = atan(aspect * tan(half));
    double dist = R / sin(fmin(half, half_x) * 0.80);
    /* view.camera_distance is the hull views' distance (a metre or so in the presets): here it
     * would put the eye inside the Earth and show nothing. It is taken only where it keeps the
     * whole of this frame (the Earth, the orbit, the enlarged satellite) in front of the eye. */
    if (sc->view.camera_distance >= 1.5 * R)
        dist = sc->view.camera_distance;
    dest->up = nrm;
    dest->frame_center = nt_vec3_zero();
    dest->frame_radius = R;
    cam->target = nt_vec3_zero();
    cam->up = nrm;
    cam->eye = nt_vec3_scale(dir, dist);
    cam->near_plane = fmax(dist - 1.5 * R, 0.01 * dist);
    cam->far_plane = dist + 1.5 * R;
    return NT_OK;
}

nt_result nt_scene_layout_compute(const nt_scenario *sc, const nt_model *model, const nt_trajectory *traj,
                                  double aspect, nt_scene_layout *dest, nt_error *err)
{
    return nt_scene_layout_compute_safe(sc, model, traj, aspect, NULL, 0.0, dest, err);
}

/* Camera-frame coordinates of the fitted points: x right, y up, z towards the camera. With the
 * camera at distance d from the centre and shifted by s along screen-up, a point's NDC height is
 * (y - s) / ((d - z) tan(fov/2)); keeping it in [ylo, yhi] for every point bounds s to
 * [max(y - yhi (d - z) T), min(y - ylo (d - z) T)], an interval that widens as d grows. */
static bool shift_range(const nt_vec3 *c, int n, double d, double T, double ylo, double yhi, double *smin, double *smax)
{
    double a = -1e300, b = 1e300;
    for (int i = 0; i < n; i++) {
        double depth = (d - c[i].z) * T;
        a = fmax(a, c[i].y - yhi * depth);
        b = fmin(b, c[i].y - ylo * depth);
    }
    *smin = a;
    *smax = b;
    return a <= b;
}

/* The layout with h and omega drawn h_scale and w_scale times their usual lengths. */
static nt_result layout_fit(const nt_scenario *sc, const nt_model *model, const nt_trajectory *traj, double aspect,
                            const nt_scene_safe_area *safe, double time_scale, double h_scale, double w_scale,
                            nt_scene_layout *dest, nt_error *err)
{
    if (!sc || !traj || traj->count < 1 || !traj->samples || !dest)
        return nt_error_set(err, NT_ERR_INTERNAL, "scene layout: missing scenario or empty trajectory");
    if (!(aspect > 0.0))
        aspect = 16.0 / 9.0;
    memset(dest, 0, sizeof *dest);

    nt_scene_hull hull;
    nt_scene_hull_shape(&sc->physics.body, &hull);
    dest->body_size = hull.body_size;
    dest->body_radius = hull.bound_radius;
    dest->h_length = 1.5 * hull.body_size * h_scale;
    dest->omega_length = 1.2 * hull.body_size * w_scale;

    nt_mass_props mp;
    if (model) {
        mp = *nt_model_mass_props(model);
        dest->spin_axis = nt_model_spin_axis(model);
    } else {
        nt_system_mass_props(&sc->physics, &mp);
        dest->spin_axis = nt_spin_axis(&mp, sc->physics.initial.omega, NULL);
    }
    precession_of(&mp, sc->physics.initial.omega, dest);
    dest->moments = mp.principal_moments;
    dest->principal_axes = mp.principal_axes;
    dest->two_t = nt_vec3_dot(sc->physics.initial.omega, nt_mat3_mulv(mp.inertia, sc->physics.initial.omega));
    nt_vec3 sa = dest->spin_axis;
    dest->spin_length = fabs(sa.x) * hull.axis_extent.x + fabs(sa.y) * hull.axis_extent.y +
                        fabs(sa.z) * hull.axis_extent.z + 0.3 * hull.body_size;
    dest->trace_axis = dest->spin_axis;
    dest->trace_length = dest->spin_length;

    const nt_sample *s0 = &traj->samples[0];
    double dur = traj->dt * (traj->count - 1);
    /* the clock (nutate/plot_video.h): the wheel mark's apparent rate is chosen per video s */
    nt_pane self = { .scenario = sc, .model = model, .trajectory = traj };
    dest->time_scale = time_scale > 0.0 ? time_scale : nt_video_clock_of(&self, 1).time_scale;
    dest->magnify = sc->physics.control.law != NT_CONTROL_NONE && sc->view.magnify > 0.0 ? sc->view.magnify : 1.0;
    dest->nominal = nt_quat_normalize(sc->physics.control.target);
    dest->nominal_lvlh = sc->physics.control.law != NT_CONTROL_NONE &&
                         sc->physics.control.target_frame == NT_FRAME_LVLH;
    wheel_marks(sc, traj, dest);
    dest->lvlh = sc->physics.orbit.enabled && s0->has_orbit && nt_vec3_norm(nt_vec3_cross(s0->r, s0->v)) > 0.0 &&
                 (sc->view.camera == NT_VIEW_CAMERA_AUTO || sc->view.camera == NT_VIEW_CAMERA_LVLH);
    dest->theme = sc->view.theme == NT_THEME_LIGHT ? NT_THEME_LIGHT : NT_THEME_DARK;
    dest->camera_kind = camera_kind_of(sc, dest->lvlh);
    dest->q0 = s0->q;
    if (sc->physics.orbit.enabled)
        dest->orbit_period = nt_orbit_period(&sc->physics.orbit);

    double h0 = nt_vec3_norm(s0->h);
    double hmax = 0.0;
    for (int i = 0; i < traj->count; i++)
        hmax = fmax(hmax, nt_vec3_norm(traj->samples[i].h));
    if (dest->lvlh) {
        /* Zenith up: nadir (+3) points down the screen. */
        dest->up = (nt_vec3){ 0, 0, -1 };
        if (h0 > 0.0)
            dest->h_dir0 = nt_vec3_scale(s0->h, 1.0 / h0);
        /* The traced axis: the principal axis nearest nadir at t = 0, pointing nadir-wards
         * (the long axis of a gravity-gradient boom), so the trace draws the swing's arc. */
        nt_vec3 nadir_b = nt_quat_rotate_inv(nt_scene_body_pose(dest, s0), (nt_vec3){ 0, 0, 1 });
        double best = -1.0;
        for (int k = 0; k < 3; k++) {
            nt_vec3 ax = { mp.principal_axes.m[k][0], mp.principal_axes.m[k][1], mp.principal_axes.m[k][2] };
            double c = nt_vec3_dot(ax, nadir_b);
            if (fabs(c) > best) {
                best = fabs(c);
                dest->trace_axis = c < 0.0 ? nt_vec3_neg(ax) : ax;
            }
        }
        nt_vec3 ta = dest->trace_axis;
        dest->trace_length = fabs(ta.x) * hull.axis_extent.x + fabs(ta.y) * hull.axis_extent.y +
                             fabs(ta.z) * hull.axis_extent.z + 0.3 * hull.body_size;
    } else if (dest->camera_kind == NT_VIEW_CAMERA_BODY) {
        /* Riding with the hull: its spin axis is up, so the body cone stands upright and h and
         * omega circle it. */
        if (h0 > 0.0)
            dest->h_dir0 = nt_vec3_scale(s0->h, 1.0 / h0);
        dest->up = nt_vec3_normalize(nt_quat_rotate(s0->q, dest->spin_axis));
    } else if (h0 > 1e-9 * fmax(hmax, 1e-300) && h0 > 0.0) {
        /* Screen-up is h(0): precession diagrams draw h vertical. */
        dest->h_dir0 = nt_vec3_scale(s0->h, 1.0 / h0);
        dest->up = dest->h_dir0;
    } else {
        dest->up = (nt_vec3){ 0, 0, 1 };
    }

    double wmax = 0.0;
    for (int i = 0; i < traj->count; i++)
        wmax = fmax(wmax, nt_vec3_norm(traj->samples[i].omega));
    dest->omega_max = wmax;

    dest->trace_seconds = sc->view.trace_seconds > 0.0 ? sc->view.trace_seconds : fmin(6.0, fmax(dur, 0.0));
    if (dest->lvlh && !(sc->view.trace_seconds > 0.0))
        /* A libration period is 1/sqrt(3) orbit: keep about one swing. */
        dest->trace_seconds = fmin(dur, dest->orbit_period > 0.0 ? 0.6 * dest->orbit_period : 6.0 * dest->time_scale);

    /* Every point any frame draws far from the CM: the hull's bounding sphere, the ground
     * circle, and the tips of h, omega, the body axes and the spin axis at every sample; in
     * LVLH the body axes and traced axis as seen in LVLH, and the furniture below and above. */
    nt_vec3 e1 = dest->lvlh ? (nt_vec3){ 1, 0, 0 } : nt_vec3_perpendicular(dest->up, (nt_vec3){ 1, 0, 0 });
    nt_vec3 e2 = nt_vec3_cross(dest->up, e1);
    nt_vec3 dirs[3] = { e1, e2, dest->up };
    int stride = traj->count > 4000 ? traj->count / 4000 : 1;
    bool cones = !dest->lvlh && sc->view.show_cones && dest->axisymmetric && wmax > 0.0;
    int cone_stride = traj->count > 400 ? traj->count / 400 : 1;
    point_set ps = {
        NULL, 0, 12 + 16 + 16 + 6 * (traj->count / stride + 1) + (cones ? 17 * (traj->count / cone_stride + 1) : 0)
    };
    ps.p = malloc((size_t)ps.cap * sizeof *ps.p);
    if (!ps.p)
        return nt_error_set(err, NT_ERR_NOMEM, "scene layout: out of memory");
    for (int i = 0; i < 3; i++) {
        points_add(&ps, nt_vec3_scale(dirs[i], dest->body_radius));
        points_add(&ps, nt_vec3_scale(dirs[i], -dest->body_radius));
    }
    if (dest->lvlh) {
        double reach = dest->body_radius;
        for (int i = 0; i < traj->count; i += stride) {
            nt_quat pose = nt_scene_body_pose(dest, &traj->samples[i]);
            nt_vec3 tip = nt_quat_rotate(pose, nt_vec3_scale(dest->trace_axis, dest->trace_length));
            points_add(&ps, tip);
            reach = fmax(reach, nt_vec3_norm(tip));
            for (int a = 0; a < 3 && sc->view.show_axes; a++) {
                nt_vec3 e = { 0, 0, 0 };
                nt_vec3_set(&e, a, nt_vec3_get(hull.axis_extent, a) + 0.3 * hull.body_size);
                nt_vec3 p = nt_quat_rotate(pose, e);
                points_add(&ps, p);
                reach = fmax(reach, nt_vec3_norm(p));
            }
        }
        dest->reach = reach;
        nt_scene_lvlh_geom g = nt_scene_lvlh_geometry(dest);
        double D = hull.body_size;
        points_add(&ps, (nt_vec3){ 0, 0, g.nadir_z1 });
        points_add(&ps, (nt_vec3){ 0, 0, g.limb_z + 0.15 * D });
        points_add(&ps, (nt_vec3){ 0, 0, g.vertical_top });
        points_add(&ps, (nt_vec3){ -g.along_half, 0, g.along_z });
        /* Room for the "along-track" label to the right of the arrow's tip. */
        points_add(&ps, (nt_vec3){ g.along_half + 1.1 * D, 0, g.along_z });
        points_add(&ps, (nt_vec3){ -g.along_half - 1.1 * D, 0, g.along_z }); /* keeps nadir centred */
        points_add(&ps, (nt_vec3){ 0.9 * D, 0, 0.5 * (g.nadir_z0 + g.nadir_z1) });
    } else {
        double grid_r = nt_scene_grid_radius(dest);
        double grid_z = -nt_scene_grid_drop(dest);
        for (int k = 0; k < 16; k++) {
            double a = k * NT_PI / 8.0;
            nt_vec3 p = nt_vec3_add(nt_vec3_scale(e1, grid_r * cos(a)), nt_vec3_scale(e2, grid_r * sin(a)));
            points_add(&ps, nt_vec3_madd(p, dest->up, grid_z));
        }
        /* Under the body camera the scene turns with the hull (nt_scene_camera_turn): the
         * points are fitted as that camera sees them, turned back by the same rotation. */
        for (int i = 0; i < traj->count; i += stride) {
            const nt_sample *s = &traj->samples[i];
            nt_quat back = nt_quat_conj(nt_scene_camera_turn(dest, s));
            double hn = nt_vec3_norm(s->h);
            if (hn > 0.0)
                points_add(&ps, nt_quat_rotate(back, nt_vec3_scale(s->h, dest->h_length / hn)));
            if (wmax > 0.0)
                points_add(&ps, nt_quat_rotate(back, nt_vec3_scale(omega_tip_dir(s), dest->omega_length / wmax)));
            points_add(&ps,
                       nt_quat_rotate(back, nt_quat_rotate(s->q, nt_vec3_scale(dest->spin_axis, dest->spin_length))));
            for (int a = 0; a < 3; a++) {
                nt_vec3 e = { 0, 0, 0 };
                nt_vec3_set(&e, a, nt_vec3_get(hull.axis_extent, a) + 0.3 * hull.body_size);
                points_add(&ps, nt_quat_rotate(back, nt_quat_rotate(s->q, e)));
            }
        }
    }
    /* The body cone's base circle (the space cone's is the omega tip's path, already in). */
    for (int i = 0; cones && i < traj->count; i += cone_stride) {
        const nt_sample *s = &traj->samples[i];
        nt_quat back = nt_quat_conj(nt_scene_camera_turn(dest, s));
        nt_vec3 w = nt_quat_rotate(back, nt_vec3_scale(omega_tip_dir(s), dest->omega_length / wmax));
        nt_vec3 ax = nt_quat_rotate(back, nt_quat_rotate(s->q, dest->spin_axis));
        if (nt_vec3_dot(ax, w) < 0.0)
            ax = nt_vec3_neg(ax);
        points_add(&ps, nt_vec3_scale(ax, nt_scene_nutation_slant(dest))); /* the nutation cone's rim */
        nt_vec3 c = nt_vec3_scale(ax, nt_vec3_dot(ax, w));
        nt_vec3 r1 = nt_vec3_sub(w, c);
        nt_vec3 r2 = nt_vec3_cross(ax, r1);
        for (int k = 0; k < 16; k++) {
            double a = k * NT_PI / 8.0;
            points_add(&ps, nt_vec3_add(c, nt_vec3_add(nt_vec3_scale(r1, cos(a)), nt_vec3_scale(r2, sin(a)))));
        }
    }
    /* Poinsot's ellipsoid, whichever way it turns: a sphere of its largest semi-axis. */
    if (sc->view.show_ellipsoid && !dest->lvlh && wmax > 0.0 && dest->two_t > 0.0 && dest->moments.x > 0.0) {
        double r = sqrt(dest->two_t / dest->moments.x) * dest->omega_length / wmax;
        for (int i = 0; i < 3; i++) {
            points_add(&ps, nt_vec3_scale(dirs[i], r));
            points_add(&ps, nt_vec3_scale(dirs[i], -r));
        }
    }
    /* Centre: the middle of their box in the display basis. */
    double lo[3] = { 0, 0, 0 }, hi[3] = { 0, 0, 0 };
    for (int i = 0; i < ps.n; i++)
        for (int k = 0; k < 3; k++) {
            double c = nt_vec3_dot(ps.p[i], dirs[k]);
            if (i == 0 || c < lo[k])
                lo[k] = c;
            if (i == 0 || c > hi[k])
                hi[k] = c;
        }
    nt_vec3 center = nt_vec3_zero();
    double radius = 0.0;
    for (int k = 0; k < 3; k++)
        center = nt_vec3_madd(center, dirs[k], 0.5 * (lo[k] + hi[k]));
    for (int i = 0; i < ps.n; i++)
        radius = fmax(radius, nt_vec3_norm(nt_vec3_sub(ps.p[i], center)));
    dest->frame_center = center;
    dest->frame_radius = radius;
    if (dest->camera_kind == NT_VIEW_CAMERA_ORBIT) {
        free(ps.p);
        return orbit_camera(sc, s0, aspect, dest);
    }

    /* Camera: azimuth about up from e1, elevation above the horizontal plane (the scenario's
     * defaults, 30 and 20 degrees, look slightly down, so cones and traces read as ellipses). */
    double az = sc->view.azimuth, el = sc->view.elevation;
    if (dest->camera_kind == NT_VIEW_CAMERA_MOMENTUM)
        el = 0.5 * NT_PI; /* straight down h: the space cone is a ring that holds still */
    if (dest->lvlh) {
        /* From the negative orbit normal side (az -90 degrees puts +1 to the right), turned
         * 8 degrees ahead and 10 degrees above the orbit plane: pitch, the libration that
         * matters, is seen almost face on, roll and yaw still read in depth. */
        az = -0.5 * NT_PI + 8.0 * NT_PI / 180.0;
        el = 10.0 * NT_PI / 180.0;
    }
    nt_vec3 dir = nt_vec3_add(
        nt_vec3_scale(nt_vec3_add(nt_vec3_scale(e1, cos(az)), nt_vec3_scale(e2, sin(az))), cos(el)),
        nt_vec3_scale(dest->up, sin(el)));
    nt_camera *cam = &dest->camera;
    cam->fov_y = 30.0 * NT_PI / 180.0;
    cam->target = center;
    /* up must not be parallel to the view direction: at el = ±90° fall back to e2. */
    cam->up = fabs(sin(el)) > 0.999 ? e2 : dest->up;
    /* Distance: the nearest at which every point projects inside the safe band (the overlay's
     * header above, its legend or progress bar below; 12 % each by default) and inside 6 % at
     * the sides. Horizontally a point at (x, z) needs d >= z + |x| / tan(half_x); vertically
     * the band need not be centred, so the camera also slides along screen-up by s (see
     * shift_range) and d is the smallest for which some s fits every point. */
    double top = 0.12, bottom = 0.12;
    if (safe) {
        top = fmin(fmax(safe->top, 0.0), 0.6);
        bottom = fmin(fmax(safe->bottom, 0.0), 0.6);
        if (top + bottom > 0.8) { /* a pane too short for its text: keep a fifth for geometry */
            double f = 0.8 / (top + bottom);
            top *= f;
            bottom *= f;
        }
    }
    double ylo = -1.0 + 2.0 * bottom, yhi = 1.0 - 2.0 * top; /* NDC band */
    nt_vec3 right = nt_vec3_normalize(nt_vec3_cross(nt_vec3_neg(dir), cam->up));
    nt_vec3 cup = nt_vec3_cross(right, nt_vec3_neg(dir));
    double T = tan(0.5 * cam->fov_y), tx = aspect * T * 0.88;
    double dist = 0.0, zmax = 0.0;
    for (int i = 0; i < ps.n; i++) {
        nt_vec3 d = nt_vec3_sub(ps.p[i], center);
        double x = nt_vec3_dot(d, right), y = nt_vec3_dot(d, cup), z = nt_vec3_dot(d, dir);
        ps.p[i] = (nt_vec3){ x, y, z };
        dist = fmax(dist, z + fabs(x) / tx);
        zmax = fmax(zmax, z);
    }
    /* Never inside the geometry: at least 1.5 radii away. */
    dist = fmax(dist, zmax + 0.5 * radius);
    double smin, smax;
    if (!shift_range(ps.p, ps.n, dist, T, ylo, yhi, &smin, &smax)) {
        double d0 = dist, d1 = 2.0 * dist + radius;
        for (int it = 0; it < 200 && !shift_range(ps.p, ps.n, d1, T, ylo, yhi, &smin, &smax); it++)
            d1 *= 2.0;
        for (int it = 0; it < 60; it++) { /* bisection to 2^-60 of the bracket */
            double mid = 0.5 * (d0 + d1);
            if (shift_range(ps.p, ps.n, mid, T, ylo, yhi, &smin, &smax))
                d1 = mid;
            else
                d0 = mid;
        }
        dist = d1;
    }
    if (sc->view.camera_distance > 0.0)
        dist = sc->view.camera_distance;
    shift_range(ps.p, ps.n, dist, T, ylo, yhi, &smin, &smax);
    free(ps.p);
    double shift = ps.n > 0 ? 0.5 * (smin + smax) : 0.0; /* m, along cup: the slack split evenly */
    if (!isfinite(shift) || fabs(shift) > radius)
        shift = fmax(-radius, fmin(radius, isfinite(shift) ? shift : 0.0));
    cam->target = nt_vec3_madd(center, cup, shift);
    cam->eye = nt_vec3_madd(cam->target, dir, dist);
    cam->near_plane = fmax(dist - 1.5 * radius, 0.01 * dist);
    cam->far_plane = dist + 1.5 * radius;
    return NT_OK;
}

/* The NDC band the fit keeps geometry in (nt_scene_layout_compute_safe's rule). */
static void safe_band(const nt_scene_safe_area *safe, double *ylo, double *yhi)
{
    double top = 0.12, bottom = 0.12;
    if (safe) {
        top = fmin(fmax(safe->top, 0.0), 0.6);
        bottom = fmin(fmax(safe->bottom, 0.0), 0.6);
        if (top + bottom > 0.8) {
            double f = 0.8 / (top + bottom);
            top *= f;
            bottom *= f;
        }
    }
    *ylo = -1.0 + 2.0 * bottom;
    *yhi = 1.0 - 2.0 * top;
}

/* Whether the point (display frame, m) projects inside the band and 0.88 of the half width. */
static bool in_band(const nt_camera *cam, double aspect, double ylo, double yhi, nt_vec3 p)
{
    double x, y, w = 1000.0 * aspect, h = 1000.0;
    if (!nt_camera_project(cam, w, h, p, &x, &y))
        return false;
    double nx = 2.0 * x / w - 1.0, ny = 1.0 - 2.0 * y / h;
    return fabs(nx) <= 0.88 && ny >= ylo && ny <= yhi;
}

/* The largest f in [0.2, 1] (to 1 %) with f p in the band, or 1 when p is already in it. */
static double room_along(const nt_camera *cam, double aspect, double ylo, double yhi, nt_vec3 p)
{
    if (in_band(cam, aspect, ylo, yhi, p))
        return 1.0;
    double lo = 0.2, hi = 1.0;
    if (!in_band(cam, aspect, ylo, yhi, nt_vec3_scale(p, lo)))
        return lo;
    while (hi - lo > 0.01) {
        double mid = 0.5 * (lo + hi);
        if (in_band(cam, aspect, ylo, yhi, nt_vec3_scale(p, mid)))
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

/* With the camera set (view.camera_distance), how far h's and omega's tips (omega's are also
 * its trace) may reach over the run: the factors on their lengths that keep every tip in the
 * band (1 for one not drawn: h hidden, or omega with its trace, cones and ellipsoid), and the
 * factor on the traced axis's length that keeps its trace's tip in the band. */
static void arrow_room(const nt_scene_layout *l, const nt_scenario *sc, const nt_trajectory *traj, double aspect,
                       const nt_scene_safe_area *safe, double *fh, double *fw, double *ft)
{
    double ylo, yhi;
    safe_band(safe, &ylo, &yhi);
    *fh = *fw = *ft = 1.0;
    const nt_view_def *v = &sc->view;
    bool h_drawn = v->show_h, w_drawn = v->show_omega || v->show_trace || v->show_cones || v->show_ellipsoid;
    int stride = traj->count > 2000 ? traj->count / 2000 : 1;
    for (int i = 0; i < traj->count; i += stride) {
        const nt_sample *s = &traj->samples[i];
        nt_quat back = nt_quat_conj(nt_scene_camera_turn(l, s));
        double hn = nt_vec3_norm(s->h);
        if (h_drawn && hn > 0.0)
            *fh = fmin(*fh, room_along(&l->camera, aspect, ylo, yhi,
                                       nt_quat_rotate(back, nt_vec3_scale(s->h, l->h_length / hn))));
        if (v->show_trace)
            *ft = fmin(*ft,
                       room_along(&l->camera, aspect, ylo, yhi,
                                  nt_quat_rotate(back, nt_quat_rotate(nt_scene_body_pose(l, s),
                                                                      nt_vec3_scale(l->trace_axis, l->trace_length)))));
        if (w_drawn && l->omega_max > 0.0)
            *fw = fmin(
                *fw, room_along(&l->camera, aspect, ylo, yhi,
                                nt_quat_rotate(back, nt_vec3_scale(omega_tip_dir(s), l->omega_length / l->omega_max))));
    }
}

nt_result nt_scene_layout_compute_safe(const nt_scenario *sc, const nt_model *model, const nt_trajectory *traj,
                                       double aspect, const nt_scene_safe_area *safe, double time_scale,
                                       nt_scene_layout *dest, nt_error *err)
{
    nt_result res = layout_fit(sc, model, traj, aspect, safe, time_scale, 1.0, 1.0, dest, err);
    if (res != NT_OK || !(sc->view.camera_distance > 0.0) || dest->lvlh || dest->camera_kind == NT_VIEW_CAMERA_ORBIT)
        return res;
    if (!(aspect > 0.0))
        aspect = 16.0 / 9.0;
    /* A camera set by the scenario (view.camera_distance) frames what it frames: where h's or
     * omega's tips (and so omega's trace and the cones on it) would leave the frame from there,
     * those arrows, whose lengths are only a drawing scale, are drawn shorter (to a fifth at
     * most), and the framing is fitted again around them; the spin axis's trace likewise. */
    double sh = 1.0, sw = 1.0, ft = 1.0;
    for (int it = 0; it < 3; it++) {
        double fh, fw;
        arrow_room(dest, sc, traj, aspect, safe, &fh, &fw, &ft);
        if (fh >= 0.995 && fw >= 0.995)
            break;
        sh = fmax(0.2, sh * fh);
        sw = fmax(0.2, sw * fw);
        res = layout_fit(sc, model, traj, aspect, safe, time_scale, sh, sw, dest, err);
        if (res != NT_OK)
            return res;
        double fh2, fw2;
        arrow_room(dest, sc, traj, aspect, safe, &fh2, &fw2, &ft);
    }
    /* The spin axis's trace is a point on the axis drawn: nearer the hull where its tip would
     * leave the frame (the framing stays as it is). */
    dest->trace_length *= ft;
    return NT_OK;
}
