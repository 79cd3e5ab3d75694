/* nutate — the per-pane layout: hull size, arrow scales, precession kind and a camera that
 * frames everything the run will ever draw (so the framing is steady for the whole video). */
#include <math.h>
#include <string.h>

#include "nutate/attitude.h"
#include "nutate/massprops.h"
#include "nutate/scene.h"
#include "scene_internal.h"

const nt_color nt_color_h = { 1.00f, 0.76f, 0.18f, 1.0f };
const nt_color nt_color_omega = { 0.20f, 0.88f, 0.95f, 1.0f };
const nt_color nt_color_axis[3] = { { 0.92f, 0.26f, 0.24f, 1.0f },
                                    { 0.30f, 0.80f, 0.32f, 1.0f },
                                    { 0.30f, 0.52f, 1.00f, 1.0f } };
const nt_color nt_color_hull = { 0.72f, 0.75f, 0.80f, 1.0f };
const nt_color nt_color_wheel = { 0.85f, 0.55f, 0.25f, 1.0f };
const nt_color nt_color_trace_omega = { 0.20f, 0.88f, 0.95f, 0.85f };
const nt_color nt_color_trace_spin = { 0.95f, 0.45f, 0.85f, 0.85f };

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
    case NT_SHAPE_BOX:
        dest->half_extent = nt_vec3_scale(size, 0.5);
        break;
    case NT_SHAPE_SPHERE:
        dest->half_extent = (nt_vec3){ radius, radius, radius };
        break;
    default: /* cylinder, shell */
        dest->half_extent = (nt_vec3){ radius, radius, 0.5 * length };
        break;
    }
    dest->radius = radius;
    dest->length = length;
    dest->size = size;
    nt_vec3 e = dest->half_extent;
    dest->bound_radius = shape == NT_SHAPE_BOX ? nt_vec3_norm(e)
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
    return fmin(fmax(r, 0.06 * body_size), 0.22 * body_size);
}

static nt_vec3 omega_tip_dir(const nt_sample *s)
{
    return nt_quat_rotate(s->q, s->omega);
}

/* Horizontal reference direction perpendicular to up: inertial x projected, else y. */
static nt_vec3 horizontal_ref(nt_vec3 up)
{
    nt_vec3 x = { 1, 0, 0 };
    nt_vec3 e = nt_vec3_sub(x, nt_vec3_scale(up, nt_vec3_dot(up, x)));
    if (nt_vec3_norm(e) < 0.3) {
        nt_vec3 y = { 0, 1, 0 };
        e = nt_vec3_sub(y, nt_vec3_scale(up, nt_vec3_dot(up, y)));
    }
    return nt_vec3_normalize(e);
}

static void precession_of(const nt_mass_props *mp, nt_vec3 spin, nt_scene_layout *dest)
{
    int k = 0;
    double best = -1.0;
    for (int i = 0; i < 3; i++) {
        double d = fabs(nt_vec3_dot(nt_mat3_row(mp->principal_axes, i), spin));
        if (d > best) { best = d; k = i; }
    }
    double c = nt_vec3_get(mp->principal_moments, k);
    double a1 = nt_vec3_get(mp->principal_moments, (k + 1) % 3);
    double a2 = nt_vec3_get(mp->principal_moments, (k + 2) % 3);
    /* Axisymmetric when the two transverse moments agree to 1e-6 relative (exact shapes
     * give equality to rounding; anything looser is a deliberate asymmetry). */
    dest->axisymmetric = fabs(a1 - a2) <= 1e-6 * fmax(a1, a2);
    double a = 0.5 * (a1 + a2);
    dest->ratio = dest->axisymmetric && a > 0.0 ? c / a : 0.0;
    dest->precession = !dest->axisymmetric || fabs(c - a) <= 1e-9 * a ? NT_PRECESSION_NONE
                     : (c > a ? NT_PRECESSION_RETROGRADE : NT_PRECESSION_DIRECT);
}

static nt_vec3 spin_axis_from_props(const nt_mass_props *mp, nt_vec3 omega0)
{
    int k = 2;
    double best = -1.0;
    for (int i = 0; i < 3; i++) {
        double d = fabs(nt_vec3_dot(nt_mat3_row(mp->principal_axes, i), omega0));
        if (d > best + 1e-12) { best = d; k = i; }
    }
    return nt_mat3_row(mp->principal_axes, k);
}

typedef struct bounds {
    nt_vec3 e1, e2, up;
    double lo[3], hi[3];
    int n;
} bounds;

static void bounds_add(bounds *b, nt_vec3 p)
{
    double c[3] = { nt_vec3_dot(p, b->e1), nt_vec3_dot(p, b->e2), nt_vec3_dot(p, b->up) };
    for (int i = 0; i < 3; i++) {
        if (b->n == 0 || c[i] < b->lo[i]) b->lo[i] = c[i];
        if (b->n == 0 || c[i] > b->hi[i]) b->hi[i] = c[i];
    }
    b->n++;
}

nt_result nt_scene_layout_compute(const nt_scenario *sc, const nt_model *model,
                                  const nt_trajectory *traj, double aspect,
                                  nt_scene_layout *dest, nt_error *err)
{
    if (!sc || !traj || traj->count < 1 || !traj->samples || !dest)
        return nt_error_set(err, NT_ERR_INTERNAL, "scene layout: missing scenario or empty trajectory");
    if (!(aspect > 0.0))
        aspect = 16.0 / 9.0;
    memset(dest, 0, sizeof *dest);

    nt_scene_hull hull;
    nt_scene_hull_shape(&sc->body, &hull);
    dest->body_size = hull.body_size;
    dest->body_radius = hull.bound_radius;
    dest->h_length = 1.5 * hull.body_size;
    dest->omega_length = 1.2 * hull.body_size;

    nt_mass_props mp;
    if (model) {
        mp = *nt_model_mass_props(model);
        dest->spin_axis = nt_model_spin_axis(model);
    } else {
        nt_system_mass_props(sc, &mp);
        dest->spin_axis = spin_axis_from_props(&mp, sc->initial.omega);
    }
    precession_of(&mp, dest->spin_axis, dest);
    nt_vec3 sa = dest->spin_axis;
    dest->spin_length = fabs(sa.x) * hull.axis_extent.x + fabs(sa.y) * hull.axis_extent.y
                      + fabs(sa.z) * hull.axis_extent.z + 0.3 * hull.body_size;

    /* Screen-up is h(0): precession diagrams draw h vertical. */
    const nt_sample *s0 = &traj->samples[0];
    double h0 = nt_vec3_norm(s0->h);
    double hmax = 0.0;
    for (int i = 0; i < traj->count; i++)
        hmax = fmax(hmax, nt_vec3_norm(traj->samples[i].h));
    if (h0 > 1e-9 * fmax(hmax, 1e-300) && h0 > 0.0) {
        dest->h_dir0 = nt_vec3_scale(s0->h, 1.0 / h0);
        dest->up = dest->h_dir0;
    } else {
        dest->up = (nt_vec3){ 0, 0, 1 };
    }

    double wmax = 0.0;
    for (int i = 0; i < traj->count; i++)
        wmax = fmax(wmax, nt_vec3_norm(traj->samples[i].omega));
    dest->omega_max = wmax;

    double dur = traj->dt * (traj->count - 1);
    dest->trace_seconds = sc->view.trace_seconds > 0.0 ? sc->view.trace_seconds : fmin(6.0, fmax(dur, 0.0));

    /* Bounding box, in the display basis, of everything any frame draws. */
    bounds b = { .up = dest->up };
    b.e1 = horizontal_ref(dest->up);
    b.e2 = nt_vec3_cross(dest->up, b.e1);
    nt_vec3 dirs[3] = { b.e1, b.e2, b.up };
    double grid_r = nt_scene_grid_radius(dest);
    double grid_z = -nt_scene_grid_drop(dest);
    for (int i = 0; i < 3; i++) {
        bounds_add(&b, nt_vec3_scale(dirs[i], dest->body_radius));
        bounds_add(&b, nt_vec3_scale(dirs[i], -dest->body_radius));
    }
    for (int k = 0; k < 8; k++) {
        double a = k * NT_PI / 4.0;
        nt_vec3 p = nt_vec3_add(nt_vec3_scale(b.e1, grid_r * cos(a)), nt_vec3_scale(b.e2, grid_r * sin(a)));
        bounds_add(&b, nt_vec3_madd(p, b.up, grid_z));
    }
    int stride = traj->count > 4000 ? traj->count / 4000 : 1;
    for (int i = 0; i < traj->count; i += stride) {
        const nt_sample *s = &traj->samples[i];
        double hn = nt_vec3_norm(s->h);
        if (hn > 0.0)
            bounds_add(&b, nt_vec3_scale(s->h, dest->h_length / hn));
        if (wmax > 0.0)
            bounds_add(&b, nt_vec3_scale(omega_tip_dir(s), dest->omega_length / wmax));
        bounds_add(&b, nt_quat_rotate(s->q, nt_vec3_scale(dest->spin_axis, dest->spin_length)));
        for (int a = 0; a < 3; a++) {
            nt_vec3 e = { 0, 0, 0 };
            nt_vec3_set(&e, a, nt_vec3_get(hull.axis_extent, a) + 0.3 * hull.body_size);
            bounds_add(&b, nt_quat_rotate(s->q, e));
        }
    }
    double c[3];
    for (int i = 0; i < 3; i++)
        c[i] = 0.5 * (b.lo[i] + b.hi[i]);
    nt_vec3 center = nt_vec3_add(nt_vec3_add(nt_vec3_scale(b.e1, c[0]), nt_vec3_scale(b.e2, c[1])),
                                 nt_vec3_scale(b.up, c[2]));
    double hx = 0.5 * (b.hi[0] - b.lo[0]), hy = 0.5 * (b.hi[1] - b.lo[1]), hz = 0.5 * (b.hi[2] - b.lo[2]);
    /* 1.12: room for the arrow heads' width and the labels beside the tips. */
    double radius = 1.12 * sqrt(hx * hx + hy * hy + hz * hz);
    dest->frame_center = center;
    dest->frame_radius = radius;

    /* Camera: azimuth about up from e1, elevation above the horizontal plane (the scenario's
     * defaults, 30 and 20 degrees, look slightly down, so cones and traces read as ellipses). */
    double az = sc->view.azimuth, el = sc->view.elevation;
    nt_vec3 dir = nt_vec3_add(nt_vec3_scale(nt_vec3_add(nt_vec3_scale(b.e1, cos(az)), nt_vec3_scale(b.e2, sin(az))), cos(el)),
                              nt_vec3_scale(b.up, sin(el)));
    nt_camera *cam = &dest->camera;
    cam->fov_y = 30.0 * NT_PI / 180.0;
    double half_x = atan(aspect * tan(0.5 * cam->fov_y));
    double half = fmin(0.5 * cam->fov_y, half_x);
    double dist = sc->view.camera_distance > 0.0 ? sc->view.camera_distance : radius / sin(half);
    cam->target = center;
    cam->eye = nt_vec3_madd(center, dir, dist);
    /* up must not be parallel to the view direction: at el = ±90° fall back to e2. */
    cam->up = fabs(sin(el)) > 0.999 ? b.e2 : b.up;
    cam->near_plane = fmax(dist - 2.0 * radius, 0.01 * dist);
    cam->far_plane = dist + 2.0 * radius;
    return NT_OK;
}
