/* nutate — the scene of one pane at one instant: hull, wheels, arrows, cones, traces, ground,
 * labels. Plain data, inertial frame, metres. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nutate/analytic.h"
#include "nutate/attitude.h"
#include "nutate/massprops.h"
#include "nutate/orbit.h"
#include "nutate/scene.h"
#include "scene_internal.h"

#define TRACE_MAX_POINTS 1200
#define GRID_SEGMENTS 96
#define GRID_SPOKES 12
#define GRID_POINTS (3 * GRID_SEGMENTS * 2 + GRID_SPOKES * 2)
#define LVLH_DASHES 64
#define LVLH_ARC_SEGMENTS 96
#define LVLH_POINTS (2 * LVLH_DASHES + 3 * 2 * LVLH_ARC_SEGMENTS)

static nt_scene_mesh *add_mesh(nt_scene *s, nt_mesh_kind kind, nt_vec3 pos, nt_quat rot, nt_vec3 scale, nt_color color,
                               nt_pattern pattern, bool translucent)
{
    if (s->mesh_count >= NT_SCENE_MAX_MESHES)
        return NULL;
    nt_scene_mesh *m = &s->meshes[s->mesh_count++];
    *m = (nt_scene_mesh){ kind, pos, rot, scale, color, pattern, translucent, "" };
    return m;
}

static int add_arrow(nt_scene *s, nt_vec3 origin, nt_vec3 tip, double radius, nt_color color)
{
    if (s->arrow_count >= NT_SCENE_MAX_ARROWS)
        return -1;
    s->arrows[s->arrow_count] = (nt_scene_arrow){ origin, tip, radius, color, 0.0, false, "" };
    return s->arrow_count++;
}

/* Names a mesh (NULL: the scene was full) for the exports that address its parts. */
static void name_mesh(nt_scene_mesh *m, const char *name, int index)
{
    if (!m)
        return;
    if (index > 0)
        snprintf(m->name, sizeof m->name, "%s.%d", name, index);
    else
        snprintf(m->name, sizeof m->name, "%s", name);
}

static void name_arrow(nt_scene *s, int arrow, const char *name)
{
    if (arrow >= 0)
        snprintf(s->arrows[arrow].name, sizeof s->arrows[arrow].name, "%s", name);
}

static void add_label(nt_scene *s, const char *text, nt_vec3 anchor, nt_color color)
{
    if (s->label_count >= NT_SCENE_MAX_LABELS)
        return;
    nt_scene_label *l = &s->labels[s->label_count++];
    snprintf(l->text, sizeof l->text, "%s", text);
    size_t n = sizeof l->text - 1;
    if (strlen(text) > n) { /* cut: at the start of a UTF-8 sequence, not inside one */
        while (n > 0 && ((unsigned char)text[n] & 0xC0) == 0x80)
            n--;
        l->text[n] = 0;
    }
    l->anchor = anchor;
    l->color = color;
    l->leader = false;
}

static nt_vec3 omega_tip(const nt_scene_layout *l, const nt_sample *smp);

/* The scenario's annotations shown at t: each a label set off from the point it follows, with
 * a leader line (drawn by the overlay). */
static void add_annotations(const nt_scene_layout *l, const nt_scenario *sc, const nt_sample *smp, double t,
                            nt_quat pose, nt_scene *s)
{
    const nt_palette *pal = nt_palette_of(l->theme);
    nt_scene_hull hull;
    nt_scene_hull_shape(&sc->physics.body, &hull);
    for (int i = 0; i < sc->annotation_count && i < NT_MAX_ANNOTATIONS; i++) {
        const nt_annotation_def *a = &sc->annotations[i];
        if (!(t >= a->t) || (a->duration > 0.0 && t > a->t + a->duration) || !a->text[0])
            continue;
        nt_annotation_anchor kind;
        int axis;
        nt_vec3 p;
        if (!nt_annotation_anchor_parse(a->at, &kind, &axis, &p))
            continue;
        nt_vec3 at = nt_quat_rotate(pose, p);
        if (kind == NT_ANCHOR_H) {
            double hn = nt_vec3_norm(smp->h);
            at = s->h_arrow >= 0 ? s->arrows[s->h_arrow].tip : hn > 0.0 ? nt_vec3_scale(smp->h, l->h_length / hn) : at;
        } else if (kind == NT_ANCHOR_OMEGA) {
            at = s->omega_arrow >= 0 ? s->arrows[s->omega_arrow].tip : omega_tip(l, smp);
        } else if (kind == NT_ANCHOR_AXIS) {
            nt_vec3 e = { 0, 0, 0 };
            nt_vec3_set(&e, axis, nt_vec3_get(hull.axis_extent, axis) + 0.3 * hull.body_size);
            at = nt_quat_rotate(pose, e);
        }
        int before = s->label_count;
        add_label(s, a->text, at, pal->text);
        if (s->label_count > before)
            s->labels[before].leader = true;
    }
}

static nt_scene_line_set *add_line_set(nt_scene *s, nt_vec3 *points, nt_color color)
{
    if (s->line_count >= NT_SCENE_MAX_LINE_SETS)
        return NULL;
    nt_scene_line_set *ls = &s->lines[s->line_count++];
    *ls = (nt_scene_line_set){ 0, points, color, false };
    return ls;
}

static nt_color with_alpha(nt_color c, float a)
{
    c.a = a;
    return c;
}

static nt_result ensure_storage(nt_scene *s, int points, nt_error *err)
{
    if (points <= s->storage_capacity)
        return NT_OK;
    nt_vec3 *p = realloc(s->storage, (size_t)points * sizeof *p);
    if (!p)
        return nt_error_set(err, NT_ERR_NOMEM, "scene: out of memory for %d trace points", points);
    s->storage = p;
    s->storage_capacity = points;
    return NT_OK;
}

static void add_hull(const nt_scene_layout *l, const nt_scenario *sc, const nt_sample *smp, nt_quat pose, nt_scene *s)
{
    const nt_palette *pal = nt_palette_of(l->theme);
    nt_scene_hull hull;
    nt_scene_hull_shape(&sc->physics.body, &hull);
    nt_quat rot = nt_quat_mul(pose, hull.axes);
    /* With wheels or a damper inside, the hull is see-through so that they show. */
    bool damper = sc->physics.damper.enabled;
    bool see_through = sc->physics.wheel_count > 0 || damper;
    nt_color c = pal->hull;
    if (see_through) /* fainter still where the wheels' imbalance marks are the point */
        c.a = nt_physics_has_imbalance(&sc->physics) ? 0.24f : 0.38f;
    nt_vec3 o = { 0, 0, 0 };
    switch (hull.shape) {
    case NT_SHAPE_BOX:
        name_mesh(add_mesh(s, NT_MESH_BOX, o, rot, hull.size, c, NT_PATTERN_PANELS, see_through), "hull", 0);
        break;
    case NT_SHAPE_SPHERE:
        name_mesh(add_mesh(s, NT_MESH_SPHERE, o, rot, (nt_vec3){ hull.radius, hull.radius, hull.radius }, c,
                           NT_PATTERN_HULL, see_through),
                  "hull", 0);
        break;
    case NT_SHAPE_SHELL: {
        nt_vec3 sc3 = { hull.radius, hull.radius, hull.length };
        name_mesh(add_mesh(s, NT_MESH_TUBE, o, rot, sc3, c, NT_PATTERN_HULL, see_through), "hull", 0);
        nt_color end = pal->hull;
        end.a = 0.18f;
        for (int k = -1; k <= 1; k += 2) {
            nt_vec3 p = nt_quat_rotate(rot, (nt_vec3){ 0, 0, 0.5 * k * hull.length });
            name_mesh(add_mesh(s, NT_MESH_DISC, p, rot, (nt_vec3){ hull.radius, hull.radius, 1.0 }, end,
                               NT_PATTERN_NONE, true),
                      "hull.end", k < 0 ? 1 : 2);
        }
        break;
    }
    default:
        name_mesh(add_mesh(s, NT_MESH_CYLINDER, o, rot, (nt_vec3){ hull.radius, hull.radius, hull.length }, c,
                           NT_PATTERN_HULL, see_through),
                  "hull", 0);
        break;
    }
    if (damper) {
        /* The spherical damper at the hull's CM (its fluid turns against the hull and takes
         * the energy): a copper ball, NT_SCENE_DAMPER_RADIUS of the hull's smallest half
         * extent, labelled. */
        double e = fmin(hull.half_extent.x, fmin(hull.half_extent.y, hull.half_extent.z));
        double r = NT_SCENE_DAMPER_RADIUS * e;
        name_mesh(add_mesh(s, NT_MESH_SPHERE, nt_quat_rotate(pose, nt_vec3_zero()), rot, (nt_vec3){ r, r, r },
                           pal->wheel, NT_PATTERN_NONE, false),
                  "damper", 0);
        if (sc->view.show_labels)
            add_label(s, "damper", nt_quat_rotate(rot, (nt_vec3){ r, 0, 0 }), pal->text_dim);
    }
    bool static_named = false, dynamic_named = false;
    for (int w = 0; w < sc->physics.wheel_count; w++) {
        const nt_wheel_def *wd = &sc->physics.wheels[w];
        double r = nt_scene_wheel_radius(wd, hull.body_size);
        double angle = nt_scene_wheel_mark_angle(l, sc, smp, w);
        nt_vec3 e = nt_vec3_normalize(wd->axis);
        bool imbalanced = wd->static_imbalance != 0.0 || wd->dynamic_imbalance != 0.0;
        /* An imbalanced wheel is drawn in the simulation's wheel frame (x_w = the static
         * offset's direction at angle 0), so its spoke points at its offset mass. */
        nt_quat align = nt_quat_z_to(e);
        nt_vec3 a = { 1, 0, 0 }, b = { 0, 1, 0 };
        if (imbalanced) {
            nt_wheel_frame(e, &a, &b);
            nt_mat3 m = { { { a.x, b.x, e.x }, { a.y, b.y, e.y }, { a.z, b.z, e.z } } };
            align = nt_quat_normalize(nt_quat_from_mat3(m));
        }
        nt_quat spin = nt_quat_from_axis_angle((nt_vec3){ 0, 0, 1 }, angle);
        nt_quat wr = nt_quat_mul(pose, nt_quat_mul(align, spin));
        nt_vec3 p = nt_quat_rotate(pose, wd->position);
        /* A thick disc (0.45 r) so it reads edge-on through the see-through hull. */
        name_mesh(
            add_mesh(s, NT_MESH_CYLINDER, p, wr, (nt_vec3){ r, r, 0.45 * r }, pal->wheel, NT_PATTERN_WHEEL, false),
            "wheel", w + 1);
        if (!imbalanced)
            continue;
        /* The imbalance, exaggerated (the true offset is micrometres, the true tilt
         * micro-radians): the offset mass a dot at 0.7 r ; on the wheel's face along x_w (the
         * sign of static_imbalance), the tilted principal axis a rod through the wheel tilted
         * NT_SCENE_TILT_DRAWN from e towards x_w, in the sense of the product of inertia's
         * tilt (d / (Ia - It), src/sim/imbalanced.c: I = It E + (Ia - It) e e^T + d (u e^T + e u^T)). */
        nt_vec3 u = nt_quat_rotate(wr, (nt_vec3){ 1, 0, 0 }), ed = nt_quat_rotate(wr, (nt_vec3){ 0, 0, 1 });
        nt_color mark = pal->imbalance;
        if (wd->static_imbalance != 0.0) {
            double sg = wd->static_imbalance > 0.0 ? 1.0 : -1.0;
            nt_vec3 dot = nt_vec3_add(
                p, nt_vec3_add(nt_vec3_scale(u, sg * NT_SCENE_MARK_RADIUS * r), nt_vec3_scale(ed, 0.26 * r)));
            double rs = 0.24 * r;
            nt_scene_mesh *m = add_mesh(s, NT_MESH_SPHERE, dot, wr, (nt_vec3){ rs, rs, rs }, mark, NT_PATTERN_NONE,
                                        false);
            if (m)
                snprintf(m->name, sizeof m->name, "wheel.%d.static", w + 1);
            if (!static_named && sc->view.show_labels) {
                add_label(s, "static imbalance", dot, mark);
                static_named = true;
            }
        }
        if (wd->dynamic_imbalance != 0.0) {
            double sg = wd->dynamic_imbalance * (wd->axial_inertia - wd->transverse_inertia) >= 0.0 ? 1.0 : -1.0;
            nt_vec3 dir = nt_vec3_add(nt_vec3_scale(ed, cos(NT_SCENE_TILT_DRAWN)),
                                      nt_vec3_scale(u, sg * sin(NT_SCENE_TILT_DRAWN)));
            double len = 2.8 * r, rr = 0.07 * r;
            nt_scene_mesh *m = add_mesh(s, NT_MESH_CYLINDER, p, nt_quat_z_to(dir), (nt_vec3){ rr, rr, len }, mark,
                                        NT_PATTERN_NONE, false);
            if (m)
                snprintf(m->name, sizeof m->name, "wheel.%d.dynamic", (w + 1) % 100); /* w < NT_MAX_WHEELS: 2 digits */
            if (!dynamic_named && sc->view.show_labels) {
                add_label(s, "dynamic imbalance", nt_vec3_madd(p, dir, 0.5 * len), mark);
                dynamic_named = true;
            }
        }
    }
    /* Body axes: from the CM, sticking out 0.3 body sizes beyond the hull. */
    for (int a = 0; a < 3 && sc->view.show_axes; a++) {
        nt_vec3 e = { 0, 0, 0 };
        nt_vec3_set(&e, a, nt_vec3_get(hull.axis_extent, a) + 0.3 * hull.body_size);
        name_arrow(s, add_arrow(s, o, nt_quat_rotate(pose, e), 0.011 * hull.body_size, pal->axis[a]),
                   (const char *const[]){ "axis.x", "axis.y", "axis.z" }[a]);
    }
}

double nt_scene_wheel_mark_angle(const nt_scene_layout *l, const nt_scenario *sc, const nt_sample *smp, int w)
{
    if (!l || !sc || !smp)
        return NAN;
    const nt_wheel_def *wd = &sc->physics.wheels[w];
    /* The true angle while it reads, else a steady apparent rate (scene.h). */
    bool truth = w >= NT_MAX_WHEELS || l->wheel_mark_true[w] || sc->physics.wheel_count > NT_MAX_WHEELS;
    return truth ? (w < smp->wheel_count ? smp->wheel_angle[w] : wd->phase)
                 : wd->phase + l->wheel_mark_rate[w] * smp->t;
}

/* The traced axis's tip, display frame (the body's pose in it). */
static nt_vec3 spin_tip(const nt_scene_layout *l, const nt_sample *smp)
{
    return nt_quat_rotate(nt_scene_body_pose(l, smp), nt_vec3_scale(l->trace_axis, l->trace_length));
}

static nt_vec3 omega_tip(const nt_scene_layout *l, const nt_sample *smp)
{
    if (!(l->omega_max > 0.0))
        return nt_vec3_zero();
    return nt_vec3_scale(nt_quat_rotate(smp->q, smp->omega), l->omega_length / l->omega_max);
}

/* The polhode: omega's tip in the body frame from t = 0 to t, carried by the pose drawn, so
 * that it lies on Poinsot's ellipsoid (add_poinsot) and turns with it. Unfaded (a line set of
 * up to POLHODE_POINTS points), since its shape, not its recent end, is the point. */
#define POLHODE_POINTS (TRACE_MAX_POINTS / 2)
static void add_polhode(const nt_scene_layout *l, const nt_trajectory *traj, const nt_sample *now, double t, bool label,
                        nt_scene *s, int used)
{
    int k1 = (int)floor(t / traj->dt + 1e-9);
    if (k1 > traj->count - 1)
        k1 = traj->count - 1;
    if (k1 < 1)
        return;
    const nt_palette *pal = nt_palette_of(l->theme);
    nt_scene_line_set *ls = add_line_set(s, s->storage + used, with_alpha(pal->trace_omega, 0.95f));
    if (!ls)
        return;
    ls->bold = true;
    int stride = k1 + 1 > POLHODE_POINTS ? (k1 + POLHODE_POINTS - 1) / (POLHODE_POINTS - 1) : 1;
    nt_quat pose = nt_scene_body_pose(l, now);
    double k = l->omega_length / l->omega_max;
    nt_vec3 prev = nt_vec3_zero();
    int n = 0;
    for (int i = k1 % stride; i <= k1; i += stride, n++) {
        nt_vec3 p = nt_quat_rotate(pose, nt_vec3_scale(traj->samples[i].omega, k));
        if (n > 0 && ls->count + 2 <= TRACE_MAX_POINTS) {
            ls->points[ls->count++] = prev;
            ls->points[ls->count++] = p;
        }
        prev = p;
    }
    if (label && ls->count > 0)
        add_label(s, "polhode", ls->points[ls->count / 4 * 2], pal->trace_omega);
}

static void add_traces(const nt_scene_layout *l, const nt_scenario *sc, const nt_trajectory *traj, const nt_sample *now,
                       double t, nt_scene *s, int *used)
{
    if (!sc->view.show_trace || l->trace_seconds <= 0.0 || traj->dt <= 0.0)
        return;
    double t0 = fmax(0.0, t - l->trace_seconds);
    int k0 = (int)ceil(t0 / traj->dt - 1e-9);
    int k1 = (int)floor(t / traj->dt + 1e-9);
    if (k1 > traj->count - 1)
        k1 = traj->count - 1;
    if (k0 < 0)
        k0 = 0;
    int n = k1 >= k0 ? k1 - k0 + 1 : 0;
    int stride = n > TRACE_MAX_POINTS - 1 ? (n + TRACE_MAX_POINTS - 2) / (TRACE_MAX_POINTS - 1) : 1;
    nt_scene_trace *tw = &s->traces[s->trace_count++];
    nt_scene_trace *ts = &s->traces[s->trace_count++];
    tw->points = s->storage + *used;
    tw->color = nt_palette_of(l->theme)->trace_omega;
    tw->count = 0;
    ts->points = tw->points + TRACE_MAX_POINTS;
    ts->color = nt_palette_of(l->theme)->trace_spin;
    ts->count = 0;
    /* Under the body camera the traces ride with the hull: omega's body-frame path carried by
     * the pose drawn (the polhode, as seen from the body), and no spin-axis trace (that axis
     * is fixed in the body: its tip would be a dot). The true attitude carries it, as it does
     * omega's arrow, so that under view.magnify the trace still ends at the arrow's tip and
     * stays where the layout framed it (the body camera turns with the true attitude). */
    bool riding = l->camera_kind == NT_VIEW_CAMERA_BODY;
    nt_quat pose_now = l->lvlh ? nt_scene_body_pose(l, now) : now->q;
    double wscale = l->omega_max > 0.0 ? l->omega_length / l->omega_max : 0.0;
    /* Keep the newest sample (k1) whatever the stride, so the trace reaches the arrow tip. */
    int start = k1 - ((k1 - k0) / stride) * stride;
    for (int k = start; k <= k1 && n > 0; k += stride) {
        const nt_sample *p = &traj->samples[k];
        if (l->omega_max > 0.0 && !l->lvlh)
            tw->points[tw->count++] = riding ? nt_quat_rotate(pose_now, nt_vec3_scale(p->omega, wscale))
                                             : omega_tip(l, p);
        if (!riding)
            ts->points[ts->count++] = spin_tip(l, p);
    }
    if (k1 < 0 || fabs(traj->samples[k1].t - t) > 1e-9 * fmax(1.0, t)) {
        if (l->omega_max > 0.0 && !l->lvlh && tw->count < TRACE_MAX_POINTS)
            tw->points[tw->count++] = omega_tip(l, now);
        if (ts->count < TRACE_MAX_POINTS && !riding)
            ts->points[ts->count++] = spin_tip(l, now);
    }
    *used += 2 * TRACE_MAX_POINTS;
    if (sc->view.show_ellipsoid && l->omega_max > 0.0 && !l->lvlh)
        add_polhode(l, traj, now, t, sc->view.show_labels, s, *used);
    *used += TRACE_MAX_POINTS;
}

static void add_grid(const nt_scene_layout *l, nt_scene *s, int used)
{
    nt_vec3 up = l->up;
    nt_vec3 x = { 1, 0, 0 };
    nt_vec3 e1 = nt_vec3_sub(x, nt_vec3_scale(up, nt_vec3_dot(up, x)));
    if (nt_vec3_norm(e1) < 0.3) {
        nt_vec3 y = { 0, 1, 0 };
        e1 = nt_vec3_sub(y, nt_vec3_scale(up, nt_vec3_dot(up, y)));
    }
    e1 = nt_vec3_normalize(e1);
    nt_vec3 e2 = nt_vec3_cross(up, e1);
    double R = nt_scene_grid_radius(l);
    nt_vec3 c = nt_vec3_scale(up, -nt_scene_grid_drop(l));
    nt_vec3 *p = s->storage + used;
    int n = 0;
    for (int ring = 1; ring <= 3; ring++) {
        double r = R * ring / 3.0;
        for (int k = 0; k < GRID_SEGMENTS; k++) {
            for (int j = 0; j < 2; j++) {
                double a = 2.0 * NT_PI * (k + j) / GRID_SEGMENTS;
                p[n++] = nt_vec3_add(c, nt_vec3_add(nt_vec3_scale(e1, r * cos(a)), nt_vec3_scale(e2, r * sin(a))));
            }
        }
    }
    for (int k = 0; k < GRID_SPOKES; k++) {
        double a = 2.0 * NT_PI * k / GRID_SPOKES;
        nt_vec3 d = nt_vec3_add(nt_vec3_scale(e1, cos(a)), nt_vec3_scale(e2, sin(a)));
        p[n++] = nt_vec3_madd(c, d, R / 3.0 * 0.15);
        p[n++] = nt_vec3_madd(c, d, R);
    }
    s->grid.points = p;
    s->grid.count = n;
    s->grid.color = nt_palette_of(l->theme)->grid;
}

/* ---- The cones (scene.h): fills, outlines, the line of contact, the angles' arcs ---------- */

#define CONE_RIM 72       /* segments of a rim circle */
#define CONE_GENERATORS 6 /* generator lines drawn on each cone */
#define ARC_SEGMENTS 24
#define CONE_POINTS (NT_CONE_COUNT * 2 * (CONE_RIM + CONE_GENERATORS) + 4 + 2 * 2 * ARC_SEGMENTS)

/* The point of cone c at azimuth phi (rad) from e1 about its axis, at distance f slant from the apex. */
static nt_vec3 cone_point(const nt_scene_cone *c, nt_vec3 e1, nt_vec3 e2, double phi, double f)
{
    nt_vec3 radial = nt_vec3_add(nt_vec3_scale(e1, cos(phi)), nt_vec3_scale(e2, sin(phi)));
    nt_vec3 dir = nt_vec3_add(nt_vec3_scale(c->axis, cos(c->half_angle)), nt_vec3_scale(radial, sin(c->half_angle)));
    return nt_vec3_scale(dir, f * c->slant);
}

/* The arc from unit u to unit v at radius r (a great-circle arc: slerp), as segments. */
static int arc_points(nt_vec3 u, nt_vec3 v, double r, nt_vec3 *p)
{
    double phi = nt_vec3_angle(u, v), sp = sin(phi);
    int n = 0;
    for (int i = 0; i < ARC_SEGMENTS; i++)
        for (int j = 0; j < 2; j++) {
            double f = (double)(i + j) / ARC_SEGMENTS;
            nt_vec3 d = sp > 1e-12 ? nt_vec3_add(nt_vec3_scale(u, sin((1.0 - f) * phi) / sp),
                                                 nt_vec3_scale(v, sin(f * phi) / sp))
                                   : u;
            p[n++] = nt_vec3_scale(d, r);
        }
    return n;
}

/* Angle labels, added after the arrows' so that h and omega keep their places (the overlay
 * places labels in order). */
typedef struct cone_angle_labels {
    int count;
    char text[2][40];
    nt_vec3 anchor[2];
    nt_color color[2];
} cone_angle_labels;

static void add_cones(const nt_scene_layout *l, const nt_sample *smp, nt_scene *s, nt_vec3 *p,
                      cone_angle_labels *labels)
{
    labels->count = 0;
    if (!l->has_motion || l->lvlh || !(l->omega_max > 0.0))
        return;
    const nt_palette *pal = nt_palette_of(l->theme);
    /* The closed form for the state drawn: n along the spin axis (signed so n >= 0), omega_t. */
    nt_vec3 ab = l->spin_axis;
    double n = nt_vec3_dot(smp->omega, ab);
    if (n < 0.0) {
        ab = nt_vec3_neg(ab);
        n = -n;
    }
    double wt = nt_vec3_norm(nt_vec3_sub(smp->omega, nt_vec3_scale(ab, n)));
    nt_axisym_motion m;
    nt_axisym_analyze(l->moment_transverse, l->moment_axial, (nt_vec3){ wt, 0.0, n }, &m);
    nt_vec3 w = omega_tip(l, smp);
    double wl = nt_vec3_norm(w), hn = nt_vec3_norm(smp->h);
    if (!(wl > 0.0) || !(hn > 0.0))
        return;
    nt_quat pose = nt_scene_body_pose(l, smp);
    nt_vec3 sd = nt_quat_rotate(pose, ab), hd = nt_vec3_scale(smp->h, 1.0 / hn);
    nt_vec3 hp = nt_vec3_sub(hd, nt_vec3_scale(sd, nt_vec3_dot(hd, sd)));
    if (nt_vec3_norm(hp) < 1e-12)
        return; /* pure spin: every cone is a line */
    /* h = A omega + (C - A) n e_s, so omega's part across e_s runs along h's: omega is e_s
     * turned by gamma towards h (beyond h when gamma > theta, short of it when gamma < theta). */
    nt_vec3 u = nt_vec3_normalize(hp);
    s->contact = nt_vec3_add(nt_vec3_scale(sd, cos(m.gamma)), nt_vec3_scale(u, sin(m.gamma)));
    const double min_angle = 0.3 * NT_PI / 180.0, max_angle = 85.0 * NT_PI / 180.0;
    s->cones[NT_CONE_BODY] = (nt_scene_cone){ true, sd, m.body_cone, wl, pal->cone[NT_CONE_BODY] };
    s->cones[NT_CONE_SPACE] = (nt_scene_cone){ true, hd, m.space_cone, wl, pal->cone[NT_CONE_SPACE] };
    s->cones[NT_CONE_NUTATION] = (nt_scene_cone){ true, hd, m.nutation, nt_scene_nutation_slant(l),
                                                  pal->cone[NT_CONE_NUTATION] };
    /* Generators start from a direction fixed where the cone is: the body's for the body cone
     * (they turn with the hull, so the rolling shows), inertial x for the other two. */
    nt_vec3 ref_body = nt_quat_rotate(pose, nt_vec3_perpendicular(ab, (nt_vec3){ 1, 0, 0 }));
    const float fill_alpha[NT_CONE_COUNT] = { 0.20f, 0.20f, 0.07f };
    for (int k = 0; k < NT_CONE_COUNT; k++) {
        nt_scene_cone *c = &s->cones[k];
        if (c->half_angle < min_angle || c->half_angle > max_angle) {
            c->shown = false;
            continue;
        }
        double height = c->slant * cos(c->half_angle), radius = c->slant * sin(c->half_angle);
        name_mesh(add_mesh(s, NT_MESH_CONE, nt_vec3_zero(), nt_quat_z_to(c->axis), (nt_vec3){ radius, radius, height },
                           with_alpha(c->color, fill_alpha[k]), NT_PATTERN_NONE, true),
                  (const char *const[]){ "cone.body", "cone.space", "cone.nutation" }[k], 0);
        nt_vec3 e1 = nt_vec3_perpendicular(c->axis, k == NT_CONE_BODY ? ref_body : (nt_vec3){ 1, 0, 0 });
        nt_vec3 e2 = nt_vec3_cross(c->axis, e1);
        nt_scene_line_set *rim = add_line_set(s, p, with_alpha(c->color, 0.95f));
        if (!rim)
            return;
        rim->bold = true;
        for (int i = 0; i < CONE_RIM; i++)
            for (int j = 0; j < 2; j++)
                p[rim->count++] = cone_point(c, e1, e2, 2.0 * NT_PI * (i + j) / CONE_RIM, 1.0);
        p += rim->count;
        nt_scene_line_set *gen = add_line_set(s, p, with_alpha(c->color, k == NT_CONE_NUTATION ? 0.35f : 0.55f));
        if (!gen)
            return;
        gen->bold = true;
        for (int i = 0; i < (k == NT_CONE_NUTATION ? CONE_GENERATORS / 2 : CONE_GENERATORS); i++) {
            p[gen->count++] = nt_vec3_zero();
            p[gen->count++] = cone_point(
                c, e1, e2, 2.0 * NT_PI * i / (k == NT_CONE_NUTATION ? CONE_GENERATORS / 2 : CONE_GENERATORS), 1.0);
        }
        p += gen->count;
    }
    /* The line of contact (omega's direction) from the apex to the rims, and the body cone's
     * axis (the spin axis), which the hull hides but for its tip. */
    nt_scene_line_set *lc = add_line_set(s, p, with_alpha(pal->omega, 1.0f));
    if (!lc)
        return;
    lc->bold = true;
    p[lc->count++] = nt_vec3_zero();
    p[lc->count++] = nt_vec3_scale(s->contact, wl);
    p += lc->count;
    if (s->cones[NT_CONE_BODY].shown) {
        nt_scene_line_set *ax = add_line_set(s, p, with_alpha(pal->cone[NT_CONE_BODY], 0.9f));
        if (!ax)
            return;
        ax->bold = true;
        p[ax->count++] = nt_vec3_zero();
        p[ax->count++] = nt_vec3_scale(sd, wl * cos(m.body_cone));
        p += ax->count;
    }
    /* theta between h and the spin axis, gamma between the spin axis and omega. */
    struct {
        nt_vec3 from, to;
        double r, angle;
        const char *name;
        nt_color color;
    } arcs[2] = {
        { hd, sd, 0.85 * nt_scene_nutation_slant(l), m.nutation, "\xce\xb8", pal->cone[NT_CONE_NUTATION] }, /* θ */
        { sd, s->contact, 0.80 * wl, m.gamma, "\xce\xb3", pal->cone[NT_CONE_BODY] },                        /* γ */
    };
    for (int a = 0; a < 2; a++) {
        if (arcs[a].angle < min_angle)
            continue;
        nt_scene_line_set *arc = add_line_set(s, p, with_alpha(arcs[a].color, 1.0f));
        if (!arc)
            return;
        arc->bold = true;
        arc->count = arc_points(arcs[a].from, arcs[a].to, arcs[a].r, p);
        p += arc->count;
        int i = labels->count++;
        snprintf(labels->text[i], sizeof labels->text[i], "%s = %.1f\xc2\xb0", arcs[a].name,
                 arcs[a].angle * 180.0 / NT_PI);
        nt_vec3 mid = nt_vec3_normalize(nt_vec3_add(arcs[a].from, arcs[a].to));
        labels->anchor[i] = nt_vec3_scale(mid, arcs[a].r);
        labels->color[i] = arcs[a].color;
    }
}

/* ---- Poinsot's construction (view.show_ellipsoid; scene.h) -------------------------------- */

#define POINSOT_RIM 72
#define POINSOT_POINTS (2 * 2 * POINSOT_RIM + 2 * POINSOT_RIM)

/* Principal axes to body: the rows of principal_axes are the axes in the body frame. */
static nt_vec3 principal_to_body(const nt_scene_layout *l, nt_vec3 v)
{
    return nt_mat3_mulv(nt_mat3_transpose(l->principal_axes), v);
}

/* The energy ellipsoid turning with the hull, its two separatrices (the polhodes through the
 * intermediate axis, where the motion changes from circling axis 1 to circling axis 3), and,
 * seen from inertial space, the invariable plane it rolls on, touching it at omega's tip. */
static void add_poinsot(const nt_scene_layout *l, const nt_sample *smp, nt_scene *s, nt_vec3 *p, bool labels)
{
    nt_vec3 I = l->moments;
    if (l->lvlh || !(l->omega_max > 0.0) || !(l->two_t > 0.0) || !(I.x > 0.0))
        return;
    const nt_palette *pal = nt_palette_of(l->theme);
    double k = l->omega_length / l->omega_max; /* m per rad/s */
    nt_vec3 semi = { k * sqrt(l->two_t / I.x), k * sqrt(l->two_t / I.y), k * sqrt(l->two_t / I.z) };
    nt_quat pose = nt_scene_body_pose(l, smp);
    nt_quat rot = nt_quat_normalize(nt_quat_mul(pose, nt_quat_from_mat3(nt_mat3_transpose(l->principal_axes))));
    name_mesh(add_mesh(s, NT_MESH_SPHERE, nt_vec3_zero(), rot, semi, with_alpha(pal->cone[NT_CONE_BODY], 0.13f),
                       NT_PATTERN_NONE, true),
              "ellipsoid", 0);
    /* Separatrices: on the ellipsoid and the sphere |I omega|^2 = 2T I2 at once, which leaves
     * I1 (I2 - I1) w1^2 = I3 (I3 - I2) w3^2: the planes w3 = +-c w1 through axis 2. */
    double c2 = I.z > I.y && I.y > I.x ? I.x * (I.y - I.x) / (I.z * (I.z - I.y)) : -1.0;
    nt_vec3 label_at = nt_vec3_zero();
    for (int sgn = -1; sgn <= 1 && c2 > 0.0; sgn += 2) {
        double c = sgn * sqrt(c2);
        double a1 = sqrt(l->two_t / (I.x + I.z * c * c)), a2 = sqrt(l->two_t / I.y);
        /* Thin, under the fill: the polhode (bold, over it) runs close beside it near the flip. */
        nt_scene_line_set *ls = add_line_set(s, p, with_alpha(pal->axis[0], 0.85f));
        if (!ls)
            return;
        for (int i = 0; i < POINSOT_RIM; i++)
            for (int j = 0; j < 2; j++) {
                double a = 2.0 * NT_PI * (i + j) / POINSOT_RIM;
                nt_vec3 w = { a1 * cos(a), a2 * sin(a), c * a1 * cos(a) };
                p[ls->count++] = nt_quat_rotate(pose, principal_to_body(l, nt_vec3_scale(w, k)));
            }
        label_at = p[POINSOT_RIM / 8 * 2];
        p += ls->count;
    }
    if (labels && c2 > 0.0)
        add_label(s, "separatrix", label_at, pal->axis[0]);
    double hn = nt_vec3_norm(smp->h);
    if (l->camera_kind == NT_VIEW_CAMERA_BODY || !(hn > 0.0))
        return;
    nt_vec3 hd = nt_vec3_scale(smp->h, 1.0 / hn);
    /* The invariable plane: normal h, 2T/|h| rad/s from the CM; a disc about where omega's tip
     * runs, wide enough for its path (the herpolhode, the omega trace). */
    double d = k * l->two_t / hn, r = 0.9 * l->omega_length;
    nt_vec3 centre = nt_vec3_scale(hd, d);
    name_mesh(add_mesh(s, NT_MESH_DISC, centre, nt_quat_z_to(hd), (nt_vec3){ r, r, 1.0 },
                       with_alpha(pal->text_dim, 0.10f), NT_PATTERN_NONE, true),
              "invariable_plane", 0);
    nt_scene_line_set *rim = add_line_set(s, p, with_alpha(pal->text_dim, 0.6f));
    if (!rim)
        return;
    nt_vec3 e1 = nt_vec3_perpendicular(hd, (nt_vec3){ 1, 0, 0 }), e2 = nt_vec3_cross(hd, e1);
    for (int i = 0; i < POINSOT_RIM; i++)
        for (int j = 0; j < 2; j++) {
            double a = 2.0 * NT_PI * (i + j) / POINSOT_RIM;
            p[rim->count++] = nt_vec3_add(centre,
                                          nt_vec3_add(nt_vec3_scale(e1, r * cos(a)), nt_vec3_scale(e2, r * sin(a))));
        }
    if (labels)
        add_label(s, "invariable plane", nt_vec3_add(centre, nt_vec3_scale(e1, r)), pal->text_dim);
}

/* LVLH furniture (scene.h): a "to Earth" arrow and the Earth's limb (an arc of a large circle
 * in the orbit plane, with two faint glow arcs above it) below the body, the local vertical
 * as a dashed line through the CM, and an along-track arrow above. */
static void add_lvlh(const nt_scene_layout *l, const nt_scenario *sc, nt_scene *s, int used)
{
    nt_scene_lvlh_geom g = nt_scene_lvlh_geometry(l);
    double D = l->body_size;
    nt_vec3 *p = s->storage + used;
    nt_color nadir_c = { 0.45f, 0.75f, 1.00f, 1.0f }, along_c = { 0.80f, 0.84f, 0.92f, 1.0f };
    s->nadir_arrow = add_arrow(s, (nt_vec3){ 0, 0, g.nadir_z0 }, (nt_vec3){ 0, 0, g.nadir_z1 }, 0.02 * D, nadir_c);
    s->along_arrow = add_arrow(s, (nt_vec3){ -g.along_half, 0, g.along_z }, (nt_vec3){ g.along_half, 0, g.along_z },
                               0.012 * D, along_c);
    name_arrow(s, s->nadir_arrow, "nadir");
    name_arrow(s, s->along_arrow, "along_track");
    if (sc->view.show_labels) {
        add_label(s, "to Earth", (nt_vec3){ 0, 0, 0.5 * (g.nadir_z0 + g.nadir_z1) }, nadir_c);
        add_label(s, "along-track", (nt_vec3){ g.along_half, 0, g.along_z }, along_c);
    }
    /* Dashed local vertical, zenith end to the nadir arrow: dashes 0.05 D, gaps 0.04 D. */
    nt_scene_line_set *v = add_line_set(s, p, (nt_color){ 0.70f, 0.78f, 0.92f, 0.45f });
    int n = 0;
    for (double z = g.vertical_top; z + 0.05 * D <= g.nadir_z0 && n < 2 * LVLH_DASHES; z += 0.09 * D) {
        p[n++] = (nt_vec3){ 0, 0, z };
        p[n++] = (nt_vec3){ 0, 0, z + 0.05 * D };
    }
    v->count = n;
    p += n;
    /* The limb: z(x) = limb_z + R - sqrt(R^2 - x^2), over |x| <= 0.9 R. */
    const nt_color limb_c[3] = { { 0.40f, 0.68f, 1.00f, 0.85f },
                                 { 0.40f, 0.68f, 1.00f, 0.30f },
                                 { 0.40f, 0.68f, 1.00f, 0.12f } };
    for (int k = 0; k < 3; k++) {
        nt_scene_line_set *ls = add_line_set(s, p, limb_c[k]);
        double R = g.limb_radius, z0 = g.limb_z - 0.05 * D * k;
        int m = 0;
        for (int i = 0; i < LVLH_ARC_SEGMENTS; i++)
            for (int j = 0; j < 2; j++) {
                double x = 0.9 * R * (2.0 * (i + j) / LVLH_ARC_SEGMENTS - 1.0);
                p[m++] = (nt_vec3){ x, 0, z0 + R - sqrt(R * R - x * x) };
            }
        ls->count = m;
        p += m;
    }
}

/* ---- The orbit camera (view.camera = orbit; scene.h) -------------------------------------- */

#define ORBIT_EARTH_RADIUS 6378137.0 /* m, WGS-84 equatorial (as src/scenario/keys.h's altitude) */
#define ORBIT_MERIDIANS 12
#define ORBIT_PARALLELS 5
#define ORBIT_GRID_SEGMENTS 72
#define ORBIT_PATH_POINTS 256

/* The Earth (shaded, a latitude-longitude grid), the orbit's path from the trajectory, the
 * satellite drawn `k` times its size at its position, and its LVLH triad (1 along-track,
 * 2 negative orbit normal, 3 nadir). Everything the hull adds is moved out to r and scaled. */
static void add_orbit_view(const nt_scene_layout *l, const nt_scenario *sc, const nt_trajectory *traj,
                           const nt_sample *smp, nt_scene *s)
{
    const nt_palette *pal = nt_palette_of(l->theme);
    double rn = nt_vec3_norm(smp->r);
    if (!smp->has_orbit || !(rn > 0.0))
        return;
    double k = 0.14 * rn / l->body_size;
    int m0 = s->mesh_count, a0 = s->arrow_count, l0 = s->label_count;
    add_hull(l, sc, smp, nt_scene_body_pose(l, smp), s); /* magnified as the caption says */
    for (int i = l0; i < s->label_count; i++)            /* the marks' names go with them */
        s->labels[i].anchor = nt_vec3_madd(smp->r, s->labels[i].anchor, k);
    for (int i = m0; i < s->mesh_count; i++) {
        s->meshes[i].position = nt_vec3_madd(smp->r, s->meshes[i].position, k);
        s->meshes[i].scale = nt_vec3_scale(s->meshes[i].scale, k);
    }
    for (int i = a0; i < s->arrow_count; i++) {
        nt_scene_arrow *a = &s->arrows[i];
        a->origin = nt_vec3_madd(smp->r, a->origin, k);
        a->tip = nt_vec3_madd(smp->r, a->tip, k);
        a->radius *= k;
    }
    /* The Earth, opaque and lit, with a grid just above its surface (the depth test hides the
     * far side's lines). Inertial z is the pole. */
    double Re = ORBIT_EARTH_RADIUS;
    nt_color earth = l->theme == NT_THEME_LIGHT ? (nt_color){ 0.55f, 0.70f, 0.90f, 1.0f }
                                                : (nt_color){ 0.18f, 0.38f, 0.72f, 1.0f };
    name_mesh(add_mesh(s, NT_MESH_SPHERE, nt_vec3_zero(), nt_quat_identity(), (nt_vec3){ Re, Re, Re }, earth,
                       NT_PATTERN_NONE, false),
              "earth", 0);
    nt_vec3 *p = s->storage;
    nt_scene_line_set *grid = add_line_set(s, p, with_alpha(pal->text, 0.35f));
    if (!grid)
        return;
    double rg = 1.004 * Re;
    for (int m = 0; m < ORBIT_MERIDIANS; m++) {
        double lon = 2.0 * NT_PI * m / ORBIT_MERIDIANS;
        for (int i = 0; i < ORBIT_GRID_SEGMENTS / 2; i++)
            for (int j = 0; j < 2; j++) {
                double lat = -0.5 * NT_PI + NT_PI * (i + j) / (0.5 * ORBIT_GRID_SEGMENTS);
                p[grid->count++] = (nt_vec3){ rg * cos(lat) * cos(lon), rg * cos(lat) * sin(lon), rg * sin(lat) };
            }
    }
    for (int q = 1; q <= ORBIT_PARALLELS; q++) {
        double lat = -0.5 * NT_PI + NT_PI * q / (ORBIT_PARALLELS + 1);
        for (int i = 0; i < ORBIT_GRID_SEGMENTS; i++)
            for (int j = 0; j < 2; j++) {
                double lon = 2.0 * NT_PI * (i + j) / ORBIT_GRID_SEGMENTS;
                p[grid->count++] = (nt_vec3){ rg * cos(lat) * cos(lon), rg * cos(lat) * sin(lon), rg * sin(lat) };
            }
    }
    p += grid->count;
    /* The orbit, whole: the Kepler ellipse r(f) = a (1 - e^2) / (1 + e cos f) in the plane of
     * r(0) and v(0), true anomaly from r(0) (the run starts at periapsis, [orbit] radius). */
    nt_scene_line_set *path = add_line_set(s, p, with_alpha(pal->h, 0.85f));
    if (!path)
        return;
    path->bold = true;
    const nt_sample *s0 = &traj->samples[0];
    nt_vec3 o1 = nt_vec3_normalize(s0->r);
    nt_vec3 o2 = nt_vec3_normalize(nt_vec3_cross(nt_vec3_cross(s0->r, s0->v), s0->r));
    double ecc = sc->physics.orbit.eccentricity, pr = sc->physics.orbit.radius * (1.0 + ecc); /* semi-latus rectum */
    for (int i = 0; i < ORBIT_PATH_POINTS; i++)
        for (int j = 0; j < 2; j++) {
            double f = 2.0 * NT_PI * (i + j) / ORBIT_PATH_POINTS, rr = pr / (1.0 + ecc * cos(f));
            p[path->count++] = nt_vec3_add(nt_vec3_scale(o1, rr * cos(f)), nt_vec3_scale(o2, rr * sin(f)));
        }
    /* The LVLH triad at the satellite. */
    nt_quat ql = nt_quat_normalize(nt_orbit_lvlh_quat(smp->r, smp->v));
    const char *names[3] = { "along-track", "-orbit normal", "nadir" };
    nt_color cols[3] = { pal->text, pal->axis[1], { 0.45f, 0.75f, 1.00f, 1.0f } };
    double len = 0.22 * rn;
    for (int a = 0; a < 3; a++) {
        nt_vec3 e = nt_quat_rotate(ql, (nt_vec3){ a == 0, a == 1, a == 2 });
        nt_vec3 from = smp->r, tip = nt_vec3_madd(smp->r, e, len), label_at = tip;
        if (a == 2) {
            /* Nadir points into the Earth, which would hide it: drawn on the zenith side
             * instead, pointing down at the satellite, labelled at its tail. */
            double gap = 0.1 * rn;
            from = nt_vec3_madd(smp->r, e, -(gap + 0.7 * len));
            tip = nt_vec3_madd(smp->r, e, -gap);
            label_at = from;
        }
        int id = add_arrow(s, from, tip, (a == 2 ? 0.011 : 0.006) * rn, cols[a]);
        if (a == 2)
            s->nadir_arrow = id;
        if (sc->view.show_labels && a != 1)
            add_label(s, names[a], label_at, cols[a]);
    }
}

nt_result nt_scene_build(const nt_scene_layout *l, const nt_scenario *sc, const nt_trajectory *traj, double t,
                         nt_scene *s, nt_error *err)
{
    if (!l || !sc || !traj || traj->count < 1 || !s)
        return nt_error_set(err, NT_ERR_INTERNAL, "scene: missing layout, scenario or trajectory");
    int extra = GRID_POINTS + CONE_POINTS + POINSOT_POINTS;
    nt_result r = ensure_storage(s, 3 * TRACE_MAX_POINTS + (extra > LVLH_POINTS ? extra : LVLH_POINTS), err);
    if (r != NT_OK)
        return r;
    s->t = t;
    s->mesh_count = s->arrow_count = s->trace_count = s->label_count = 0;
    s->grid.count = 0;
    s->line_count = 0;
    s->h_arrow = s->omega_arrow = s->nadir_arrow = s->along_arrow = -1;
    nt_trajectory_sample_at(traj, t, &s->sample);
    const nt_sample *smp = &s->sample;
    const nt_palette *pal = nt_palette_of(l->theme);
    s->background_top = pal->background_top;
    s->background_bottom = pal->background_bottom;
    for (int k = 0; k < NT_CONE_COUNT; k++)
        s->cones[k].shown = false;
    s->contact = nt_vec3_zero();
    /* The camera: the layout's, turned with the hull for the body camera (about the CM). */
    nt_quat turn = nt_scene_camera_turn(l, smp);
    s->camera = l->camera;
    s->camera.eye = nt_quat_rotate(turn, l->camera.eye);
    s->camera.target = nt_quat_rotate(turn, l->camera.target);
    s->camera.up = nt_quat_rotate(turn, l->camera.up);
    if (sc->camera_key_count > 0) /* keyframed moves (inertial and momentum cameras only) */
        nt_scene_camera_at(l, sc, smp, t, &s->camera, NULL);
    nt_vec3 o = nt_vec3_zero();
    s->display_q = nt_scene_display_q(l, smp);

    if (l->camera_kind == NT_VIEW_CAMERA_ORBIT) {
        add_orbit_view(l, sc, traj, smp, s);
        return NT_OK;
    }
    add_hull(l, sc, smp, nt_scene_body_pose(l, smp), s);
    int used = 0;
    add_traces(l, sc, traj, smp, t, s, &used);
    if (l->lvlh) {
        /* h and omega are not drawn in LVLH. h is the body's own angular momentum about its
         * CM (the orbit's is not in it): at the libration's scale it is the LVLH frame's turn
         * once per orbit, fixed in inertial space, so in LVLH it only sweeps round once per
         * orbit and says nothing about the swing. omega - omega_LVLH, what librates, lies along
         * the orbit normal for a pitch swing, which is this camera's line of sight: it would
         * be a dot flickering in and out of the screen. The pitch angle in the overlay and the
         * trace of the long axis show the swing better. */
        add_lvlh(l, sc, s, used);
        return NT_OK;
    }
    if (l->camera_kind != NT_VIEW_CAMERA_BODY) /* the ground is inertial: it would tumble */
        add_grid(l, s, used);
    cone_angle_labels angles = { 0 };
    if (sc->view.show_cones)
        add_cones(l, smp, s, s->storage + used + GRID_POINTS, &angles);

    double hn = nt_vec3_norm(smp->h);
    if (sc->view.show_h && hn > 0.0) {
        nt_vec3 tip = nt_vec3_scale(smp->h, l->h_length / hn);
        s->h_arrow = add_arrow(s, o, tip, 0.022 * l->body_size, pal->h);
        name_arrow(s, s->h_arrow, "h");
        if (sc->view.show_labels)
            add_label(s, "h", tip, pal->h);
    }
    nt_vec3 wt = omega_tip(l, smp);
    if (sc->view.show_omega && nt_vec3_norm(wt) > 1e-3 * l->body_size) {
        /* Thinner than h, with a dark rim, and lifted towards the camera by h's radius plus
         * its own: when omega is (nearly) along h it shows over h's shaft instead of inside.
         * When its tip lies within h's shaft (a flat spin, a pure spin: closer to h's axis than
         * NT_SCENE_OMEGA_HIDDEN hull sizes) it is also set beside that shaft, across the line of
         * sight, so that both arrows read whole; otherwise it stays on the cones' apex. */
        nt_vec3 wo = o;
        double off_axis = nt_vec3_norm(wt) * sin(nt_vec3_angle(wt, smp->h));
        if (s->h_arrow >= 0 && off_axis < NT_SCENE_OMEGA_HIDDEN * l->body_size) {
            nt_vec3 view = nt_vec3_sub(s->camera.target, s->camera.eye);
            nt_vec3 side = nt_vec3_cross(smp->h, view);
            if (nt_vec3_norm(side) > 0.0) {
                wo = nt_vec3_scale(nt_vec3_normalize(side), NT_SCENE_OMEGA_BESIDE * l->body_size);
                wt = nt_vec3_add(wt, wo);
            }
        }
        s->omega_arrow = add_arrow(s, wo, wt, 0.014 * l->body_size, pal->omega);
        name_arrow(s, s->omega_arrow, "omega");
        if (s->omega_arrow >= 0) {
            s->arrows[s->omega_arrow].outline = true;
            s->arrows[s->omega_arrow].lift = (0.022 + 0.014 * 1.6) * l->body_size; /* renderer.c: the rim */
        }
        if (sc->view.show_labels)
            add_label(s, "\xcf\x89", wt, pal->omega); /* ω */
    }
    add_annotations(l, sc, smp, t, nt_scene_body_pose(l, smp), s);
    /* After the arrows, so that their labels keep the first places. */
    if (sc->view.show_ellipsoid)
        add_poinsot(l, smp, s, s->storage + used + GRID_POINTS + CONE_POINTS, sc->view.show_labels);
    for (int i = 0; i < angles.count && sc->view.show_labels; i++)
        add_label(s, angles.text[i], angles.anchor[i], angles.color[i]);
    return NT_OK;
}

double nt_scene_arrow_head_length(double len, double radius)
{
    return fmin(0.35 * len, 6.5 * radius);
}

void nt_scene_destroy(nt_scene *s)
{
    if (!s)
        return;
    free(s->storage);
    s->storage = NULL;
    s->storage_capacity = 0;
}
