/* nutate — events of a run (see include/nutate/events.h). Each detector turns the samples
 * into a scalar g_i whose sign change is the event, brackets it between samples i-1 and i,
 * and finds the root on the cubic through g at samples i-2 .. i+1 by bisection. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nutate/events.h"

#define DEG (NT_PI / 180.0)
/* A flip goes from spinning about +e2 to -e2 (or back): the spin axis within 37 deg of the
 * intermediate axis on both sides. A wobble about the major or minor axis, however large,
 * keeps h's e2 component below this, or crosses zero without reaching it on both sides. */
#define FLIP_LEVEL 0.8

const char *nt_event_kind_name(nt_event_kind k)
{
    switch (k) {
    case NT_EVENT_FLIP: return "flip";
    case NT_EVENT_NUTATION_45: return "nutation_45";
    case NT_EVENT_FLAT_SPIN: return "flat_spin";
    case NT_EVENT_CAPTION: return "caption";
    case NT_EVENT_WHEEL_FULL_SPEED: return "wheel_full_speed";
    }
    return "?";
}

void nt_event_list_destroy(nt_event_list *list)
{
    if (!list)
        return;
    free(list->events);
    list->events = NULL;
    list->count = 0;
}

static nt_result push(nt_event_list *l, int *cap, double t, nt_event_kind kind, const char *text, nt_error *err)
{
    if (l->count == *cap) {
        int n = *cap ? 2 * *cap : 8;
        nt_event *e = realloc(l->events, (size_t)n * sizeof *e);
        if (!e)
            return nt_error_set(err, NT_ERR_NOMEM, "events: out of memory");
        l->events = e;
        *cap = n;
    }
    nt_event *e = &l->events[l->count++];
    memset(e, 0, sizeof *e);
    e->t = t;
    e->kind = kind;
    snprintf(e->text, sizeof e->text, "%s", text);
    return NT_OK;
}

/* The root in [t[i-1], t[i]] of the Lagrange cubic through (t[j], g[j]), j = i-2 .. i+1 (the
 * nearest four inside the run), by bisection to 1e-12 of the step. g[i-1] and g[i] differ in
 * sign. For smooth g the root is off by O(dt^4). */
static double root(const double *t, const double *g, int n, int i)
{
    int j0 = i - 2 < 0 ? 0 : i - 2;
    if (j0 + 3 >= n)
        j0 = n - 4 < 0 ? 0 : n - 4;
    int m = n < 4 ? n : 4;
    double a = t[i - 1], b = t[i], ga = g[i - 1];
    for (int it = 0; it < 60 && b - a > 1e-12 * (t[i] - t[i - 1]); it++) {
        double x = 0.5 * (a + b), gx = 0.0;
        for (int p = 0; p < m; p++) {
            double w = g[j0 + p];
            for (int q = 0; q < m; q++)
                if (q != p)
                    w *= (x - t[j0 + q]) / (t[j0 + p] - t[j0 + q]);
            gx += w;
        }
        if ((gx < 0.0) == (ga < 0.0)) {
            a = x;
            ga = gx;
        } else
            b = x;
    }
    return 0.5 * (a + b);
}

/* Flips: c = (h_body . e2) / |h|, e2 the intermediate principal axis. A sign change counts
 * when |c| was >= 0.8 on the side it leaves and reaches 0.8 on the other before the next
 * change: the spin axis went from one side of the separatrix's plane to the other. */
static nt_result find_flips(const nt_model *model, const nt_trajectory *traj, const double *t, double *g,
                            nt_event_list *l, int *cap, nt_error *err)
{
    const nt_mass_props *mp = nt_model_mass_props(model);
    nt_vec3 m = mp->principal_moments;
    double gap = fmin(m.y - m.x, m.z - m.y) / m.z;
    if (!(gap > 1e-6)) /* two equal moments: no intermediate axis, no separatrix to cross */
        return NT_OK;
    nt_vec3 e2 = nt_mat3_row(mp->principal_axes, 1);
    int n = traj->count;
    for (int i = 0; i < n; i++) {
        const nt_sample *s = &traj->samples[i];
        nt_vec3 hb = nt_quat_rotate_inv(s->q, s->h);
        double hn = nt_vec3_norm(hb);
        g[i] = hn > 0.0 ? nt_vec3_dot(hb, e2) / hn : 0.0;
    }
    int armed = 0;    /* the side (+1, -1) where |c| >= 0.8 was last seen; 0: none yet */
    int crossed = -1; /* the last sign change: c changes sign between samples crossed-1 and crossed */
    for (int i = 0; i < n; i++) {
        if (i > 0 && (g[i] < 0.0) != (g[i - 1] < 0.0))
            crossed = i;
        int side = g[i] >= FLIP_LEVEL ? 1 : (g[i] <= -FLIP_LEVEL ? -1 : 0);
        if (side != 0 && armed != 0 && side != armed && crossed > 0) {
            nt_result r = push(l, cap, root(t, g, n, crossed), NT_EVENT_FLIP, "spin axis crosses the separatrix", err);
            if (r != NT_OK)
                return r;
        }
        if (side != 0)
            armed = side;
    }
    return NT_OK;
}

static nt_result find_nutation(const nt_model *model, const nt_trajectory *traj, const double *t, double *g,
                               nt_event_list *l, int *cap, nt_error *err)
{
    const nt_mass_props *mp = nt_model_mass_props(model);
    nt_vec3 m = mp->principal_moments;
    nt_vec3 spin = nt_model_spin_axis(model);
    bool distinct = fmin(m.y - m.x, m.z - m.y) / m.z > 1e-6;
    if (distinct && fabs(nt_vec3_dot(spin, nt_mat3_row(mp->principal_axes, 1))) > 0.99)
        return NT_OK; /* a spin about the intermediate axis: its nutation is the flip's */
    int n = traj->count;
    for (int i = 0; i < n; i++)
        g[i] = traj->samples[i].nutation - 45.0 * DEG;
    bool armed = g[0] < -5.0 * DEG;
    for (int i = 1; i < n; i++) {
        if (armed && g[i - 1] < 0.0 && g[i] >= 0.0) {
            nt_result r = push(l, cap, root(t, g, n, i), NT_EVENT_NUTATION_45, "nutation passes 45\xc2\xb0", err);
            if (r != NT_OK)
                return r;
            armed = false;
        }
        if (g[i] < -5.0 * DEG)
            armed = true;
    }
    /* Flat spin: the last entry into [85, 95] deg after which the nutation stays there. */
    int first = n;
    while (first > 0 && fabs(traj->samples[first - 1].nutation - 90.0 * DEG) <= 5.0 * DEG)
        first--;
    double duration = t[n - 1] - t[0];
    if (first > 0 && first < n && t[n - 1] - t[first] >= 0.05 * duration) {
        double sgn = traj->samples[first - 1].nutation < 90.0 * DEG ? 1.0 : -1.0;
        for (int i = 0; i < n; i++)
            g[i] = sgn * (traj->samples[i].nutation - 90.0 * DEG) + 5.0 * DEG;
        nt_result r = push(l, cap, root(t, g, n, first), NT_EVENT_FLAT_SPIN,
                           "flat spin: the nutation settles near 90\xc2\xb0", err);
        if (r != NT_OK)
            return r;
    }
    return NT_OK;
}

/* Each wheel with a rated top speed: |speed| rising through it, re-armed below 95 % of it. */
static nt_result find_full_speed(const nt_physics_def *p, const nt_trajectory *traj, const double *t, double *g,
                                 nt_event_list *l, int *cap, nt_error *err)
{
    int n = traj->count;
    for (int k = 0; k < p->wheel_count && k < NT_MAX_WHEELS; k++) {
        double top = p->wheels[k].max_speed;
        if (!(top > 0.0))
            continue;
        for (int i = 0; i < n; i++)
            g[i] = k < traj->samples[i].wheel_count ? fabs(traj->samples[i].wheel_speed[k]) - top : -top;
        bool armed = g[0] < 0.0;
        for (int i = 1; i < n; i++) {
            if (armed && g[i - 1] < 0.0 && g[i] >= 0.0) {
                char text[NT_EVENT_TEXT_MAX];
                snprintf(text, sizeof text, "wheel %d at full speed (%.0f rpm)", k + 1, top * 60.0 / (2.0 * NT_PI));
                nt_result r = push(l, cap, root(t, g, n, i), NT_EVENT_WHEEL_FULL_SPEED, text, err);
                if (r != NT_OK)
                    return r;
                armed = false;
            }
            if (g[i] < -0.05 * top)
                armed = true;
        }
    }
    return NT_OK;
}

static int by_time(const void *a, const void *b)
{
    const nt_event *x = a, *y = b;
    if (x->t != y->t)
        return x->t < y->t ? -1 : 1;
    return (int)x->kind - (int)y->kind;
}

nt_result nt_events_find(const nt_model *model, const nt_trajectory *traj, nt_event_list *dest, nt_error *err)
{
    if (!model || !traj || !dest)
        return nt_error_set(err, NT_ERR_INPUT, "nt_events_find: %s is NULL",
                            !model  ? "model"
                            : !traj ? "traj"
                                    : "dest");
    dest->count = 0;
    dest->events = NULL;
    int n = traj->count, cap = 0;
    if (n < 2)
        return NT_OK;
    double *t = malloc((size_t)n * sizeof *t), *g = malloc((size_t)n * sizeof *g);
    if (!t || !g) {
        free(t);
        free(g);
        return nt_error_set(err, NT_ERR_NOMEM, "events: out of memory (%d samples)", n);
    }
    for (int i = 0; i < n; i++)
        t[i] = traj->samples[i].t;
    nt_result r = find_flips(model, traj, t, g, dest, &cap, err);
    if (r == NT_OK)
        r = find_nutation(model, traj, t, g, dest, &cap, err);
    if (r == NT_OK)
        r = find_full_speed(nt_model_physics(model), traj, t, g, dest, &cap, err);
    free(t);
    free(g);
    if (r != NT_OK) {
        nt_event_list_destroy(dest);
        return r;
    }
    if (dest->count > 1)
        qsort(dest->events, (size_t)dest->count, sizeof *dest->events, by_time);
    return NT_OK;
}

nt_result nt_event_list_add(nt_event_list *list, double t, nt_event_kind kind, const char *text, nt_error *err)
{
    if (!list || !text)
        return nt_error_set(err, NT_ERR_INPUT, "events: %s is NULL", list ? "the text" : "the list");
    int cap = list->count;
    return push(list, &cap, t, kind, text, err);
}

void nt_event_list_sort(nt_event_list *list)
{
    if (list && list->count > 1)
        qsort(list->events, (size_t)list->count, sizeof *list->events, by_time);
}

nt_result nt_events_compute(const nt_physics_def *p, nt_event_list *dest, nt_error *err)
{
    if (!p || !dest)
        return nt_error_set(err, NT_ERR_INPUT, "nt_events_compute: %s is NULL", !p ? "p" : "dest");
    dest->count = 0;
    dest->events = NULL;
    double w = nt_vec3_norm(p->initial.omega);
    double n = p->duration * w / (2.0 * NT_PI) * 24.0 + 1.0;
    n = fmax(2001.0, fmin(200001.0, n));
    nt_model *model = NULL;
    nt_trajectory traj = { 0 };
    nt_result r = nt_model_create(p, &model, err);
    if (r == NT_OK)
        r = nt_trajectory_compute(model, p->duration / (n - 1.0), (int)n, &traj, err);
    if (r == NT_OK)
        r = nt_events_find(model, &traj, dest, err);
    nt_trajectory_destroy(&traj);
    nt_model_destroy(model);
    return r;
}
