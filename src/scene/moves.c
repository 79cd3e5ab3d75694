/* nutate — camera moves and annotations (scenario.h's [camera.N] and [annotation.N]): the
 * camera eased between keyframes, and the points annotations follow. */
#include <math.h>

#include "nutate/scene.h"
#include "scene_internal.h"

typedef struct cam_state {
    double az, el, dist; /* rad, rad, m */
    int target;          /* nt_camera_target */
} cam_state;

static nt_vec3 target_point(const nt_scene_layout *l, const nt_sample *smp, int target)
{
    switch (target) {
    case NT_CAMERA_TARGET_H: {
        double hn = nt_vec3_norm(smp->h);
        return hn > 0.0 ? nt_vec3_scale(smp->h, l->h_length / hn) : nt_vec3_zero();
    }
    case NT_CAMERA_TARGET_BODY: return nt_vec3_zero(); /* the hull is drawn about the display origin */
    default: return l->camera.target;
    }
}

static double ease(double u)
{
    u = fmin(1.0, fmax(0.0, u));
    return u * u * (3.0 - 2.0 * u);
}

nt_result nt_scene_camera_at(const nt_scene_layout *l, const nt_scenario *sc, const nt_sample *smp, double t,
                             nt_camera *dest, nt_error *err)
{
    if (!l || !sc || !smp || !dest)
        return nt_error_set(err, NT_ERR_INPUT, "camera: NULL layout, scenario, sample or destination");
    *dest = l->camera;
    bool free_camera = l->camera_kind == NT_VIEW_CAMERA_INERTIAL || l->camera_kind == NT_VIEW_CAMERA_MOMENTUM;
    int n = sc->camera_key_count < NT_MAX_CAMERA_KEYS ? sc->camera_key_count : NT_MAX_CAMERA_KEYS;
    if (!free_camera || l->lvlh || n <= 0)
        return NT_OK;
    /* The view's own camera is keyframe 0 at t = 0; each keyframe's missing values hold. */
    double fit = nt_vec3_norm(nt_vec3_sub(l->camera.eye, l->camera.target));
    cam_state prev = { sc->view.azimuth, l->camera_kind == NT_VIEW_CAMERA_MOMENTUM ? 0.5 * NT_PI : sc->view.elevation,
                       fit, NT_CAMERA_TARGET_ORIGIN };
    cam_state next = prev;
    double t0 = 0.0, t1 = 0.0;
    for (int i = 0; i < n; i++) {
        const nt_camera_key_def *k = &sc->camera_keys[i];
        cam_state c = next;
        if (!isnan(k->azimuth))
            c.az = k->azimuth;
        if (!isnan(k->elevation))
            c.el = k->elevation;
        if (!isnan(k->distance))
            c.dist = k->distance > 0.0 ? k->distance : fit;
        if (k->target >= 0)
            c.target = k->target;
        prev = next;
        next = c;
        t0 = t1;
        t1 = k->t;
        if (t <= k->t)
            break;
        prev = next; /* past this keyframe: it holds until the next one takes over */
        t0 = t1;
    }
    double u = t1 > t0 ? ease((t - t0) / (t1 - t0)) : 1.0;
    if (t >= t1)
        u = 1.0;
    double az = prev.az + u * (next.az - prev.az), el = prev.el + u * (next.el - prev.el);
    double dist = prev.dist + u * (next.dist - prev.dist);
    nt_vec3 a = target_point(l, smp, prev.target), b = target_point(l, smp, next.target);
    nt_vec3 target = nt_vec3_add(a, nt_vec3_scale(nt_vec3_sub(b, a), u));
    nt_vec3 e1 = nt_vec3_perpendicular(l->up, (nt_vec3){ 1, 0, 0 }), e2 = nt_vec3_cross(l->up, e1);
    nt_vec3 flat = nt_vec3_add(nt_vec3_scale(e1, cos(az)), nt_vec3_scale(e2, sin(az)));
    nt_vec3 dir = nt_vec3_add(nt_vec3_scale(flat, cos(el)), nt_vec3_scale(l->up, sin(el)));
    dest->target = target;
    dest->eye = nt_vec3_madd(target, dir, dist);
    /* Screen-up: the tangent of increasing elevation, continuous through the pole. */
    dest->up = nt_vec3_normalize(nt_vec3_sub(nt_vec3_scale(l->up, cos(el)), nt_vec3_scale(flat, sin(el))));
    double reach = l->frame_radius + nt_vec3_norm(nt_vec3_sub(target, l->frame_center));
    dest->near_plane = fmax(dist - 1.5 * reach, 0.01 * dist);
    dest->far_plane = dist + 1.5 * reach;
    return NT_OK;
}
