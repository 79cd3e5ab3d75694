/* nutate — one sweep point (see nutate/sweep.h): its scenario loaded from points/NNNNN.ini, the
 * closed-form analysis of `info --json`, a run sampled finely enough to resolve the fastest
 * wheel, the figures measured over its last half, and the result written atomically. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "nutate/analysis.h"
#include "nutate/analytic.h"
#include "nutate/atomic_file.h"
#include "nutate/events.h"
#include "nutate/json.h"
#include "nutate/sim.h"
#include "sweep_internal.h"

/* Samples a run: 32 a turn of the fastest wheel (amplitudes within 0.5 % of the peak), 24 a
 * turn of the hull, at least 2001, at most 400001. */
static int sample_count(const nt_physics_def *p)
{
    double rate = nt_vec3_norm(p->initial.omega);
    double n = p->duration * rate / (2.0 * NT_PI) * 24.0;
    for (int k = 0; k < p->wheel_count; k++)
        n = fmax(n, p->duration * fabs(p->wheels[k].speed) / (2.0 * NT_PI) * 32.0);
    return (int)fmax(2001.0, fmin(400001.0, n + 1.0));
}

/* What the run shows, per body axis over the samples of its last half: the jitter (half the
 * peak-to-peak of omega and of the attitude, both relative to the controller's reference:
 * nt_jitter_omega_error_at, nt_jitter_attitude_error_at, the target, turning with LVLH for
 * target_frame = lvlh, else the initial attitude; once the running mean over one turn of the slowest
 * imbalanced wheel is taken out: what the closed form predicts, without the slow transient of
 * the controller settling), the range (half the peak-to-peak as it is, transient included), and
 * the largest relative change of |h| and of the energy over the whole run. Without an imbalanced
 * wheel the jitter is the range. */
typedef struct measured {
    double t_from, t_to, window;
    int samples;
    nt_vec3 omega_jitter, attitude_jitter, omega_range, attitude_range;
    double h_drift, energy_drift;
    nt_event_list events;
    /* With an imbalanced wheel: the jitter as the linear estimate predicts it, the first
     * harmonic at the wheel rates fitted beside a slow part over the same last half
     * (nt_jitter_fit_harmonics), and its worst relative difference from the linear response
     * fitted alike (evaluated at the run's wheel angles) over the axes carrying at least 1 % of
     * the largest. */
    bool has_fit;
    nt_jitter_fit fit;
    double omega_error, attitude_error;
} measured;

/* Half the peak-to-peak of x[0..n) less its running mean over w samples (w <= 1: as it is). */
static double half_range(const double *x, int n, int w)
{
    double lo = INFINITY, hi = -INFINITY, sum = 0.0;
    if (w <= 1 || w >= n) {
        for (int i = 0; i < n; i++)
            lo = fmin(lo, x[i]), hi = fmax(hi, x[i]);
        return n > 0 ? 0.5 * (hi - lo) : 0.0;
    }
    for (int i = 0; i < w; i++)
        sum += x[i];
    for (int i = 0; i + w <= n; i++) {
        double r = x[i + w / 2] - sum / w;
        lo = fmin(lo, r);
        hi = fmax(hi, r);
        if (i + w < n)
            sum += x[i + w] - x[i];
    }
    return 0.5 * (hi - lo);
}

static nt_result measure(const nt_physics_def *p, const nt_jitter_estimate *est, const nt_trajectory *tr, measured *m,
                         nt_error *err)
{
    double h0 = nt_vec3_norm(tr->samples[0].h), e0 = tr->samples[0].energy;
    int first = tr->count / 2, n = tr->count - first;
    m->t_from = tr->samples[first].t;
    m->t_to = tr->samples[tr->count - 1].t;
    m->samples = n;
    for (int i = 0; i < tr->count; i++) {
        const nt_sample *s = &tr->samples[i];
        if (h0 > 0.0)
            m->h_drift = fmax(m->h_drift, fabs(nt_vec3_norm(s->h) / h0 - 1.0));
        if (e0 > 0.0)
            m->energy_drift = fmax(m->energy_drift, fabs(s->energy / e0 - 1.0));
    }
    double slowest = INFINITY;
    for (int k = 0; k < p->wheel_count; k++)
        if ((p->wheels[k].static_imbalance != 0.0 || p->wheels[k].dynamic_imbalance != 0.0) &&
            p->wheels[k].speed != 0.0)
            slowest = fmin(slowest, fabs(p->wheels[k].speed));
    m->window = isfinite(slowest) ? 2.0 * NT_PI / slowest : 0.0;
    int w = m->window > 0.0 ? (int)lround(m->window / tr->dt) : 0;
    double *col = calloc((size_t)n * 6, sizeof *col);
    if (!col)
        return nt_error_set(err, NT_ERR_NOMEM, "sweep: out of memory (%d samples)", n);
    for (int i = 0; i < n; i++) {
        const nt_sample *s = &tr->samples[first + i];
        nt_vec3 a = nt_jitter_attitude_error_at(p, s), wr = nt_jitter_omega_error_at(p, s);
        for (int k = 0; k < 3; k++) {
            col[k * n + i] = nt_vec3_get(wr, k);
            col[(3 + k) * n + i] = nt_vec3_get(a, k);
        }
    }
    double v[4][3];
    for (int k = 0; k < 3; k++) {
        v[0][k] = half_range(col + k * n, n, w);
        v[1][k] = half_range(col + (3 + k) * n, n, w);
        v[2][k] = half_range(col + k * n, n, 0);
        v[3][k] = half_range(col + (3 + k) * n, n, 0);
    }
    free(col);
    m->omega_jitter = (nt_vec3){ v[0][0], v[0][1], v[0][2] };
    m->attitude_jitter = (nt_vec3){ v[1][0], v[1][1], v[1][2] };
    m->omega_range = (nt_vec3){ v[2][0], v[2][1], v[2][2] };
    m->attitude_range = (nt_vec3){ v[3][0], v[3][1], v[3][2] };
    /* A fit that cannot be made (too few samples, singular) leaves the fields out; the point's
     * other figures stand. No wheel turned a whole turn: nothing to compare either. */
    if (est->present && nt_jitter_fit_harmonics(p, est, tr->samples + first, n, &m->fit, NULL) == NT_OK) {
        m->has_fit = m->fit.frequencies > 0;
        m->omega_error = nt_jitter_relative_error(m->fit.est_omega_harmonic, m->fit.omega_harmonic);
        m->attitude_error = nt_jitter_relative_error(m->fit.est_attitude_harmonic, m->fit.attitude_harmonic);
    }
    return NT_OK;
}

static nt_result simulate(const nt_scenario *sc, const nt_jitter_estimate *est, measured *m, nt_error *err)
{
    nt_model *model = NULL;
    nt_trajectory tr = { 0 };
    int n = sample_count(&sc->physics);
    nt_result r = nt_model_create(&sc->physics, &model, err);
    if (r == NT_OK)
        r = nt_trajectory_compute(model, sc->physics.duration / (n - 1), n, &tr, err);
    if (r == NT_OK)
        r = measure(&sc->physics, est, &tr, m, err);
    if (r == NT_OK)
        r = nt_events_find(model, &tr, &m->events, err);
    nt_trajectory_destroy(&tr);
    nt_model_destroy(model);
    return r;
}

static void write_values(nt_json *j, const nt_json_doc *manifest, int index)
{
    char prefix[64];
    int n = snprintf(prefix, sizeof prefix, "points/%d/values/", index);
    nt_json_open(j, "values", '{');
    for (int i = 0; i < manifest->count; i++) {
        const nt_json_leaf *l = &manifest->leaves[i];
        if (strncmp(l->path, prefix, (size_t)n) != 0)
            continue;
        double x;
        if (!l->is_string && sscanf(l->value, "%lf", &x) == 1)
            nt_json_num(j, l->path + n, x);
        else
            nt_json_str(j, l->path + n, l->value);
    }
    nt_json_close(j, '}');
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Runs point `index` and writes its result (whatever the outcome but an interruption).
 * Returns the point's own result; err gets its message. */
nt_result nt_sweep_point_run(const char *dir, const nt_json_doc *manifest, int index, nt_sweep_render render,
                             nt_error *err)
{
    double started = now_s();
    char path[NT_PATH_MAX + 64], label[64];
    nt_sweep_path(path, sizeof path, dir, "points", index, ".ini");
    snprintf(label, sizeof label, "points/%05d.ini", index);
    nt_error perr = { 0 };
    nt_scenario *sc = malloc(sizeof *sc);
    nt_analysis an = { 0 };
    measured m = { 0 };
    char *text = NULL;
    nt_result r = sc ? nt_sweep_read_file(path, 16u << 20, &text, &perr)
                     : nt_error_set(&perr, NT_ERR_NOMEM, "out of memory");
    if (r == NT_OK) {
        nt_scenario_default(sc);
        r = nt_scenario_parse(sc, label, text, &perr);
    }
    if (r == NT_OK)
        r = nt_scenario_validate(sc, &perr);
    if (r == NT_OK)
        r = nt_analysis_compute(sc, false, &an, &perr);
    if (r == NT_OK)
        r = simulate(sc, &an.jitter_lr, &m, &perr);
    if (r == NT_OK && render != NT_SWEEP_RENDER_NONE)
        r = nt_sweep_point_render(dir, index, render, &perr);
    free(text);
    if (r == NT_ERR_INTERRUPTED) {
        nt_event_list_destroy(&m.events);
        nt_analysis_destroy(&an);
        free(sc);
        return nt_error_set(err, r, "%s", perr.message);
    }
    nt_sweep_path(path, sizeof path, dir, "results", index, ".json");
    nt_atomic_file af = { 0 };
    nt_error werr = { 0 };
    if (nt_atomic_file_open(&af, path, &werr) == NT_OK) {
        nt_json j = nt_json_def_default(af.fp);
        nt_json_open(&j, NULL, '{');
        nt_json_int(&j, "index", index);
        write_values(&j, manifest, index);
        nt_json_str(&j, "status", r == NT_OK ? "ok" : "failed");
        nt_json_int(&j, "exit_status", r == NT_OK ? 0 : r == NT_ERR_INPUT ? 2 : 3);
        nt_json_str(&j, "message", r == NT_OK ? "" : perr.message);
        if (r == NT_OK) {
            nt_json_open(&j, "estimate", '{');
            nt_analysis_write_json(&j, &an);
            nt_json_close(&j, '}');
            nt_json_open(&j, "measured", '{');
            nt_json_num(&j, "t_from", m.t_from);
            nt_json_num(&j, "t_to", m.t_to);
            nt_json_int(&j, "samples", m.samples);
            nt_json_num(&j, "mean_window", m.window);
            nt_json_vec(&j, "omega_amplitude", m.omega_jitter);
            nt_json_vec(&j, "attitude_amplitude", m.attitude_jitter);
            nt_json_vec(&j, "omega_range", m.omega_range);
            nt_json_vec(&j, "attitude_range", m.attitude_range);
            nt_json_num(&j, "h_drift", m.h_drift);
            nt_json_num(&j, "energy_drift", m.energy_drift);
            nt_json_open(&j, "events", '[');
            for (int e = 0; e < m.events.count; e++) {
                nt_json_open(&j, NULL, '{');
                nt_json_num(&j, "t", m.events.events[e].t);
                nt_json_str(&j, "kind", nt_event_kind_name(m.events.events[e].kind));
                nt_json_close(&j, '}');
            }
            nt_json_close(&j, ']');
            if (m.has_fit) { /* after the first set: readers of the first keep their fields */
                nt_json_vec(&j, "omega_harmonic", m.fit.omega_harmonic);
                nt_json_vec(&j, "attitude_harmonic", m.fit.attitude_harmonic);
                nt_json_vec(&j, "omega_slow", m.fit.omega_slow);
                nt_json_vec(&j, "attitude_slow", m.fit.attitude_slow);
                nt_json_vec(&j, "est_omega_harmonic", m.fit.est_omega_harmonic);
                nt_json_vec(&j, "est_attitude_harmonic", m.fit.est_attitude_harmonic);
                nt_json_num(&j, "omega_harmonic_error", m.omega_error);
                nt_json_num(&j, "attitude_harmonic_error", m.attitude_error);
                nt_json_vec(&j, "attitude_acceleration", m.fit.attitude_acceleration);
                nt_json_vec(&j, "est_mean_acceleration", an.jitter_lr.mean_acceleration);
            }
            nt_json_close(&j, '}');
            if (render != NT_SWEEP_RENDER_NONE) {
                char picture[32];
                snprintf(picture, sizeof picture, "%05d.%s", index, render == NT_SWEEP_RENDER_STILL ? "png" : "mp4");
                nt_json_str(&j, "picture", picture);
            }
        }
        /* Last, on a line of its own: the one field that differs between two runs. */
        nt_json_num(&j, "wall_s", now_s() - started);
        nt_json_close(&j, '}');
        fputc('\n', af.fp);
        nt_atomic_file_commit(&af, &werr);
    }
    nt_event_list_destroy(&m.events);
    nt_analysis_destroy(&an);
    free(sc);
    if (werr.code != NT_OK)
        return nt_error_set(err, werr.code, "point %d: %s", index, werr.message);
    if (r != NT_OK)
        return nt_error_set(err, r, "point %d: %s", index, perr.message);
    return NT_OK;
}
