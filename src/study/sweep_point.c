/* nutate — one sweep point (see nutate/sweep.h): its scenario loaded from points/NNNNN.ini, the
 * closed-form analysis of `info --json`, a run sampled finely enough to resolve the fastest
 * wheel, the figures measured over its last half, and the result written atomically. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "nutate/analysis.h"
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

/* What the run shows: per body axis, half the peak-to-peak of omega and of the attitude, both
 * relative to the controller's reference (nt_jitter_omega_error_at, nt_jitter_attitude_error_at:
 * the target, turning with LVLH for target_frame = lvlh; else the initial attitude) over the
 * samples of the last half; the largest relative change of |h| and of the energy. */
typedef struct measured {
    double t_from, t_to;
    int samples;
    nt_vec3 omega_amplitude, attitude_amplitude;
    double h_drift, energy_drift;
    nt_event_list events;
} measured;

static void measure(const nt_physics_def *p, const nt_trajectory *tr, measured *m)
{
    double lo_w[3] = { INFINITY, INFINITY, INFINITY }, hi_w[3] = { -INFINITY, -INFINITY, -INFINITY };
    double lo_a[3] = { INFINITY, INFINITY, INFINITY }, hi_a[3] = { -INFINITY, -INFINITY, -INFINITY };
    double h0 = nt_vec3_norm(tr->samples[0].h), e0 = tr->samples[0].energy;
    int first = tr->count / 2;
    m->t_from = tr->samples[first].t;
    m->t_to = tr->samples[tr->count - 1].t;
    m->samples = tr->count - first;
    for (int i = 0; i < tr->count; i++) {
        const nt_sample *s = &tr->samples[i];
        if (h0 > 0.0)
            m->h_drift = fmax(m->h_drift, fabs(nt_vec3_norm(s->h) / h0 - 1.0));
        if (e0 > 0.0)
            m->energy_drift = fmax(m->energy_drift, fabs(s->energy / e0 - 1.0));
        if (i < first)
            continue;
        nt_vec3 a = nt_jitter_attitude_error_at(p, s), wr = nt_jitter_omega_error_at(p, s);
        for (int k = 0; k < 3; k++) {
            double w = nt_vec3_get(wr, k), x = nt_vec3_get(a, k);
            lo_w[k] = fmin(lo_w[k], w);
            hi_w[k] = fmax(hi_w[k], w);
            lo_a[k] = fmin(lo_a[k], x);
            hi_a[k] = fmax(hi_a[k], x);
        }
    }
    m->omega_amplitude = (nt_vec3){ 0.5 * (hi_w[0] - lo_w[0]), 0.5 * (hi_w[1] - lo_w[1]), 0.5 * (hi_w[2] - lo_w[2]) };
    m->attitude_amplitude = (nt_vec3){ 0.5 * (hi_a[0] - lo_a[0]), 0.5 * (hi_a[1] - lo_a[1]), 0.5 * (hi_a[2] - lo_a[2]) };
}

static nt_result simulate(const nt_scenario *sc, measured *m, nt_error *err)
{
    nt_model *model = NULL;
    nt_trajectory tr = { 0 };
    int n = sample_count(&sc->physics);
    nt_result r = nt_model_create(&sc->physics, &model, err);
    if (r == NT_OK)
        r = nt_trajectory_compute(model, sc->physics.duration / (n - 1), n, &tr, err);
    if (r == NT_OK) {
        measure(&sc->physics, &tr, m);
        r = nt_events_find(model, &tr, &m->events, err);
    }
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
        r = simulate(sc, &m, &perr);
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
            nt_json_vec(&j, "omega_amplitude", m.omega_amplitude);
            nt_json_vec(&j, "attitude_amplitude", m.attitude_amplitude);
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
