/* nutate — the jitter a run shows, measured as the linear estimate predicts it: per body axis,
 * the first harmonic at the wheel rates, fitted by least squares beside a slow part.
 *
 * Why not half the peak-to-peak. The linear estimate is the steady response at the wheels'
 * rates. A run also carries a slow part the estimate does not describe: the controller's
 * settling when it starts off the steady state, and, started on it, a second-order mean torque
 * where imbalanced wheels turn at one rate with their phases locked (each wheel's forcing
 * modulated by the jitter the others cause: nt_jitter_estimate.mean_acceleration,
 * linear_response.c). Over a short window that slow part is a drift,
 * and a peak-based measure adds it to the axis it lands on: on an axis where the wheels'
 * phasors nearly cancel it is a large share (docs/imbalance.md). The fit separates the two.
 *
 * Model, per axis over the samples: x(t) = c0 + c1 tau + c2 tau² + sum_g [a_g cos theta_g(t) +
 * b_g sin theta_g(t)], tau = t centred and scaled to [-1, 1], theta_g the simulated angle of the
 * first wheel of group g. A group is the imbalanced, turning wheels whose speeds (measured over
 * the samples, |rate|: a wheel turning the other way forces at the same frequency) differ by less
 * than one turn over the window: their relative phase barely moves, so they cannot be told apart
 * and share one frequency, as their phasors add. The harmonic amplitude is the largest |sum_g
 * a_g cos theta_g + b_g sin theta_g| over the samples (for one group the modulus hypot(a, b)),
 * which is what the estimate's phasor total is (nt_jitter_estimate.omega_phasor); the slow
 * part's excursion is half the range of c0 + c1 tau + c2 tau² over the window.
 *
 * The estimate goes through the same fit, evaluated at the simulated wheel angles
 * (nt_jitter_evaluate): holding LVLH the wheels trade momentum as the hull turns with the orbit
 * (wheel 1 and 3 of rw-orbital-static drift apart by ~1 rad/s² of relative acceleration), so
 * their relative phase moves during the run and the phasor total at the initial speeds is no
 * longer what the run can show; at the simulated angles it is, and the two fits compare alike. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "model.h"
#include "nutate/analytic.h"

#define FIT_SLOW 3
#define FIT_MAX (FIT_SLOW + 2 * NT_MAX_WHEELS)
#define FIT_CHANNELS 12 /* the simulation's rate and attitude, the estimate's */

/* The groups: lead[g] the wheel whose angle group g uses. Returns the group count. */
static int wheel_groups(const nt_physics_def *p, const nt_sample *s, int count, int *lead)
{
    double span = s[count - 1].t - s[0].t, rate[NT_MAX_WHEELS];
    int groups = 0;
    for (int k = 0; k < p->wheel_count && k < s[0].wheel_count; k++) {
        const nt_wheel_def *w = &p->wheels[k];
        rate[k] = fabs(s[count - 1].wheel_angle[k] - s[0].wheel_angle[k]) / span;
        if ((w->static_imbalance == 0.0 && w->dynamic_imbalance == 0.0) || !(rate[k] * span > 2.0 * NT_PI))
            continue; /* balanced, or less than a turn in the window: no harmonic to fit */
        bool joined = false;
        for (int g = 0; g < groups && !joined; g++)
            joined = fabs(rate[k] - rate[lead[g]]) * span < 2.0 * NT_PI;
        if (!joined)
            lead[groups++] = k;
    }
    return groups;
}

static void regressors(const nt_sample *s, double t_mid, double half, const int *lead, int groups, double *reg)
{
    double tau = (s->t - t_mid) / half;
    reg[0] = 1.0;
    reg[1] = tau;
    reg[2] = tau * tau;
    for (int g = 0; g < groups; g++) {
        reg[FIT_SLOW + 2 * g] = cos(s->wheel_angle[lead[g]]);
        reg[FIT_SLOW + 2 * g + 1] = sin(s->wheel_angle[lead[g]]);
    }
}

nt_result nt_jitter_fit_harmonics(const nt_physics_def *p, const nt_jitter_estimate *est, const nt_sample *samples,
                                  int count, nt_jitter_fit *dest, nt_error *err)
{
    if (!p || !est || !samples || !dest)
        return nt_error_set(err, NT_ERR_INPUT, "nt_jitter_fit_harmonics: NULL argument");
    memset(dest, 0, sizeof *dest);
    if (count < 2 || !(samples[count - 1].t > samples[0].t))
        return nt_error_set(err, NT_ERR_INPUT, "nt_jitter_fit_harmonics: %d samples, need at least two times", count);
    int lead[NT_MAX_WHEELS];
    int groups = wheel_groups(p, samples, count, lead), nr = FIT_SLOW + 2 * groups;
    if (count < 4 * nr)
        return nt_error_set(err, NT_ERR_INPUT, "nt_jitter_fit_harmonics: %d samples for %d unknowns, need %d", count,
                            nr, 4 * nr);
    double t_mid = 0.5 * (samples[0].t + samples[count - 1].t), half = 0.5 * (samples[count - 1].t - samples[0].t);
    double ata[FIT_MAX * FIT_MAX] = { 0 }, atb[FIT_CHANNELS][FIT_MAX] = { { 0 } }, reg[FIT_MAX] = { 0 };
    for (int i = 0; i < count; i++) {
        const nt_sample *s = &samples[i];
        regressors(s, t_mid, half, lead, groups, reg);
        nt_vec3 w = nt_jitter_omega_error_at(p, s), a = nt_jitter_attitude_error_at(p, s), ew, ea;
        nt_jitter_evaluate(est, s->wheel_angle, &ew, &ea);
        double obs[FIT_CHANNELS] = { w.x, w.y, w.z, a.x, a.y, a.z, ew.x, ew.y, ew.z, ea.x, ea.y, ea.z };
        for (int r = 0; r < nr; r++) {
            for (int c = 0; c < nr; c++)
                ata[r * nr + c] += reg[r] * reg[c];
            for (int c = 0; c < FIT_CHANNELS; c++)
                atb[c][r] += reg[r] * obs[c];
        }
    }
    for (int c = 0; c < FIT_CHANNELS; c++) {
        double a[FIT_MAX * FIT_MAX];
        memcpy(a, ata, sizeof a);
        if (!nt_dense_solve(a, atb[c], nr))
            return nt_error_set(err, NT_ERR_INPUT,
                                "nt_jitter_fit_harmonics: the fit is singular (%d samples, %d wheel frequencies)",
                                count, groups);
    }
    /* The slow part's excursion: c0 + c1 tau + c2 tau² on [-1, 1] peaks at the ends or its vertex. */
    for (int c = 0; c < 6; c++) {
        double c1 = atb[c][1], c2 = atb[c][2], lo = fmin(c2 - c1, c2 + c1), hi = fmax(c2 - c1, c2 + c1);
        if (c2 != 0.0 && fabs(c1 / (2.0 * c2)) < 1.0) {
            double v = -c1 * c1 / (4.0 * c2);
            lo = fmin(lo, v);
            hi = fmax(hi, v);
        }
        nt_vec3_set(c < 3 ? &dest->omega_slow : &dest->attitude_slow, c % 3, 0.5 * (hi - lo));
        if (c >= 3)
            nt_vec3_set(&dest->attitude_acceleration, c - 3, 2.0 * c2 / (half * half));
    }
    /* The harmonic amplitude: the modulus for one frequency, else the largest over the samples. */
    nt_vec3 *harm[4] = { &dest->omega_harmonic, &dest->attitude_harmonic, &dest->est_omega_harmonic,
                         &dest->est_attitude_harmonic };
    for (int c = 0; c < FIT_CHANNELS; c++) {
        double amp = 0.0;
        if (groups == 1) {
            amp = hypot(atb[c][FIT_SLOW], atb[c][FIT_SLOW + 1]);
        } else {
            for (int i = 0; i < count && groups > 1; i++) {
                regressors(&samples[i], t_mid, half, lead, groups, reg);
                double v = 0.0;
                for (int r = FIT_SLOW; r < nr; r++)
                    v += reg[r] * atb[c][r];
                amp = fmax(amp, fabs(v));
            }
        }
        nt_vec3_set(harm[c / 3], c % 3, amp);
    }
    dest->frequencies = groups;
    return NT_OK;
}

double nt_jitter_relative_error(nt_vec3 estimate, nt_vec3 measured)
{
    double big = fmax(fabs(estimate.x), fmax(fabs(estimate.y), fabs(estimate.z))), worst = 0.0;
    for (int i = 0; i < 3; i++) {
        double e = fabs(nt_vec3_get(estimate, i)), m = nt_vec3_get(measured, i);
        if (e > 0.0 && e >= 1e-2 * big)
            worst = fmax(worst, fabs(m - e) / e);
    }
    return worst;
}
