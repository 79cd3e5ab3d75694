/* nutate — running a model: one integrator, advanced on demand, sampled by dense output. */
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "model.h"

/* Steps between checks of the work estimate: long enough that a short transient of small
 * steps (a start, a wheel's spin-up) does not count as the run's pace, short enough (tens of
 * ms) that a hopeless run stops at once. */
#define WORK_WINDOW 16384L

struct nt_sim {
    const nt_model *model;
    nt_ode *ode;
    double t_last;          /* s, the last time asked for */
    double y[NT_STATE_MAX]; /* scratch: the state at the asked time */
    long window_steps;      /* accepted steps at the start of the current window */
    double window_t;        /* s, simulated time at the start of the current window */
};

/* The cancel callback and its argument, set and read as a pair under one lock (any thread may
 * set it while others integrate); nt_sim_advance reads it once per call. */
static nt_sim_cancel_fn g_should_stop;
static void *g_cancel_user;
static pthread_mutex_t g_cancel_lock = PTHREAD_MUTEX_INITIALIZER;

void nt_sim_set_cancel(nt_sim_cancel_fn should_stop, void *user)
{
    pthread_mutex_lock(&g_cancel_lock);
    g_should_stop = should_stop;
    g_cancel_user = user;
    pthread_mutex_unlock(&g_cancel_lock);
}

bool nt_sim_cancel_requested(void)
{
    return g_should_stop && g_should_stop(g_cancel_user);
}

/* The keys that set the step: rk4's own step, else the physics (a stiff body, a damper, a
 * wheel) and the tolerances. */
static nt_result too_much_work(const nt_sim *s, double t_end, double estimate, nt_error *err)
{
    const nt_model *m = s->model;
    double h = nt_ode_t(s->ode) - nt_ode_t_old(s->ode);
    const char *keys = m->ode.method == NT_METHOD_RK4
                           ? "raise integrator.step"
                           : "the motion is too fast or stiff for the duration: check body.inertia (a very thin "
                             "or very flat body), damper.inertia and damper.damping, wheel speeds; or loosen "
                             "integrator.rtol / integrator.atol, or shorten scenario.duration";
    return nt_error_set(err, NT_ERR_NUMERIC,
                        "integrator: the step fell to %.3g s at t = %.6g s of %.6g s: finishing would take about "
                        "%.2g steps, more than the limit of %.0e (docs/scenario.md, \"Limits\"): %s",
                        h, nt_ode_t(s->ode), t_end, estimate, (double)NT_SIM_MAX_STEPS, keys);
}

nt_result nt_sim_create(const nt_model *model, nt_sim **out, nt_error *err)
{
    if (!model || !out)
        return nt_error_set(err, NT_ERR_INPUT, "nt_sim_create: %s is NULL", !model ? "model" : "out");
    *out = NULL;
    nt_sim *s = calloc(1, sizeof *s);
    if (!s)
        return nt_error_set(err, NT_ERR_NOMEM, "sim: out of memory");
    s->model = model;
    s->ode = nt_ode_create(model->lay.n, model->rhs, (void *)model);
    if (!s->ode) {
        free(s);
        return nt_error_set(err, NT_ERR_NOMEM, "sim: out of memory");
    }
    nt_result r = nt_ode_init(s->ode, &model->ode, 0.0, model->y0, err);
    if (r != NT_OK) {
        nt_sim_destroy(s);
        return r;
    }
    *out = s;
    return NT_OK;
}

void nt_sim_destroy(nt_sim *s)
{
    if (!s)
        return;
    nt_ode_destroy(s->ode);
    free(s);
}

nt_result nt_sim_advance(nt_sim *s, double t, nt_sample *out, nt_error *err)
{
    if (!s)
        return nt_error_set(err, NT_ERR_INPUT, "nt_sim_advance: %s is NULL", "s");
    if (!(t >= s->t_last) || !isfinite(t))
        return nt_error_set(err, NT_ERR_INPUT, "sim: time %.17g s is before the last time reached (%.17g s)", t,
                            s->t_last);
    /* Step until the step in hand covers t (it may end past t), then interpolate. Each step
     * first asks whether to stop (nt_sim_set_cancel); every WORK_WINDOW steps the pace of the last window
     * (simulated s per step) estimates the steps still needed to the scenario's end. */
    double t_end = fmax(t, s->model->physics.duration);
    pthread_mutex_lock(&g_cancel_lock);
    nt_sim_cancel_fn should_stop = g_should_stop;
    void *cancel_user = g_cancel_user;
    pthread_mutex_unlock(&g_cancel_lock);
    while (nt_ode_t(s->ode) < t) {
        if (should_stop && should_stop(cancel_user))
            return nt_error_set(err, NT_ERR_INTERRUPTED, "interrupted at t = %g s", nt_ode_t(s->ode));
        nt_result r = nt_ode_step(s->ode, err);
        if (r != NT_OK)
            return r;
        long steps = nt_ode_steps(s->ode);
        if (steps - s->window_steps >= WORK_WINDOW) {
            double now = nt_ode_t(s->ode);
            double pace = (now - s->window_t) / (double)(steps - s->window_steps);
            double estimate = (double)steps + (t_end - now) / pace;
            /* One window of slack: a fixed step that validation let through (duration / step
             * <= the bound) lands within rounding of the bound, and must finish. */
            if (!(estimate <= (double)(NT_SIM_MAX_STEPS + WORK_WINDOW)))
                return too_much_work(s, t_end, estimate, err);
            s->window_steps = steps;
            s->window_t = now;
        }
    }
    nt_ode_dense(s->ode, t, s->y);
    s->t_last = t;
    if (out)
        s->model->observe(s->model, t, s->y, out);
    return NT_OK;
}

nt_sim_stats nt_sim_get_stats(const nt_sim *s)
{
    if (!s)
        return (nt_sim_stats){ 0 };
    return (nt_sim_stats){ .steps = nt_ode_steps(s->ode),
                           .rejected = nt_ode_rejected(s->ode),
                           .rhs_evals = nt_ode_evals(s->ode) };
}

nt_result nt_trajectory_compute(const nt_model *model, double dt, int count, nt_trajectory *dest, nt_error *err)
{
    if (!model || !dest)
        return nt_error_set(err, NT_ERR_INPUT, "nt_trajectory_compute: %s is NULL", !model ? "model" : "dest");
    memset(dest, 0, sizeof *dest);
    if (count < 1 || !(dt > 0.0) || !isfinite(dt))
        return nt_error_set(err, NT_ERR_INPUT, "trajectory: needs count >= 1 and dt > 0 (got %d, %g s)", count, dt);
    nt_sample *samples = malloc((size_t)count * sizeof *samples);
    if (!samples)
        return nt_error_set(err, NT_ERR_NOMEM, "trajectory: out of memory for %d samples", count);
    nt_sim *sim;
    nt_result r = nt_sim_create(model, &sim, err);
    for (int k = 0; r == NT_OK && k < count; k++)
        r = nt_sim_advance(sim, k * dt, &samples[k], err);
    nt_sim_destroy(sim);
    if (r != NT_OK) {
        free(samples);
        return r;
    }
    dest->count = count;
    dest->dt = dt;
    dest->samples = samples;
    return NT_OK;
}

void nt_trajectory_destroy(nt_trajectory *traj)
{
    if (!traj)
        return;
    free(traj->samples);
    traj->samples = NULL;
    traj->count = 0;
}
