/* nutate — closed-form jitter of imbalanced reaction wheels (the paper IAC-21-C1.9.12, section
 * 3, in this model's conventions; docs/imbalance.md has the derivation at length).
 *
 * Linearisation. Expand the equations of src/sim/imbalanced.c about the nominal state: the hull
 * at rest (omega = 0) at the target attitude, each wheel at its initial rate Omega_k, first
 * order in the imbalances (sigma_k, d_k) and in the hull's response (omega, the small rotation
 * alpha from the target, alpha' = omega). Terms of A' nu that are an imbalance times omega, the
 * wheel-wheel coupling through the CM (sigma_k sigma_j) and the imbalances' part of b_k times
 * the wheels' accelerations are second order and drop. What is left: the wheel rows say
 * Ia_k (e_k·omega' + Omega_k') = u_k, and the omega rows, with those substituted,
 *   J_eff omega' = -omega x h_w - sum_k e_k u_k + F(t),   J_eff = J - sum_k Ia_k e_k e_kᵀ,
 *   F(t) = -sum_k Omega_k² (d_k w_k(theta_k) - r_k x S_k(theta_k)),
 * h_w = sum Ia_k Omega_k e_k, r_k the wheel's axis point from the nominal system CM, S_k =
 * static_imbalance u_k (kg m): the rotating dynamic-imbalance torque and the static offset's
 * centripetal force acting at r_k. Under the Lyapunov law (src/sim/control.c) the wheels put
 * -E u = P tau_c on the hull, P = E E⁺ (the identity for axes that span 3-D), tau_c = -k_omega
 * omega - k_q q_e,vec + omega x h with q_e,vec = alpha / 2 to first order:
 *   J_eff alpha'' + [k_omega P - (E - P) [h_w]x] alpha' + (k_q / 2) P alpha = F(t)
 * (E here the identity; [h]x the cross-product matrix). Without control P = 0.
 *
 * Particular solution. With u_k = Re[(a_k - i b_k) e^{i theta}], w_k = Re[(b_k + i a_k) e^{i
 * theta}] and theta_k = Omega_k t + phase, each wheel forces at its own signed rate with the
 * phasor F_k = -Omega_k² d_k (b_k + i a_k) + Omega_k² r_k x S (a_k - i b_k); then
 *   alpha_k = (K - Omega_k² J_eff + i Omega_k D)^-1 F_k,  omega_k = i Omega_k alpha_k,
 * a complex 3 x 3 solve (done as a real 6 x 6). The homogeneous part decays (the controller's
 * damping), so this is the steady state. Per axis the amplitude is the phasor's modulus; the
 * static and the dynamic parts share the frequency and add as phasors; wheels at different
 * rates drift in phase, so the total is the sum of the wheels' amplitudes (the paper's (10)).
 * For a fast wheel and a free rigid hull this is |omega| ~ d Omega / J (dynamic) and
 * s Omega rho / J (static, rho the distance from the system CM): the forcing's amplitude
 * Omega² d or Omega² s rho over J Omega.
 *
 * Step estimate: DOP853 at its default tolerance takes about NT_STEPS_PER_REV steps per
 * revolution of the fastest imbalanced wheel (measured: docs/benchmarks.md). */
#include <math.h>
#include <string.h>

#include "model.h"
#include "nutate/analytic.h"

/* Accepted DOP853 steps per revolution of the fastest imbalanced wheel at the model's default
 * tolerance (rtol 1e-10): 38 254 steps for 60 s at 5000 rpm, 7.65 a revolution (docs/benchmarks.md). */
#define NT_STEPS_PER_REV 7.6

/* Gaussian elimination with partial pivoting, a (n x n, row-major) x = b in place; false when
 * singular (a zero or non-finite pivot). */
bool nt_dense_solve(double *a, double *b, int n)
{
    for (int c = 0; c < n; c++) {
        int p = c;
        for (int r = c + 1; r < n; r++)
            if (fabs(a[r * n + c]) > fabs(a[p * n + c]))
                p = r;
        if (!(fabs(a[p * n + c]) > 0.0) || !isfinite(a[p * n + c]))
            return false;
        if (p != c) {
            for (int k = 0; k < n; k++) {
                double t = a[c * n + k];
                a[c * n + k] = a[p * n + k];
                a[p * n + k] = t;
            }
            double t = b[c];
            b[c] = b[p];
            b[p] = t;
        }
        for (int r = c + 1; r < n; r++) {
            double f = a[r * n + c] / a[c * n + c];
            for (int k = c; k < n; k++)
                a[r * n + k] -= f * a[c * n + k];
            b[r] -= f * b[c];
        }
    }
    for (int r = n - 1; r >= 0; r--) {
        double v = b[r];
        for (int k = r + 1; k < n; k++)
            v -= a[r * n + k] * b[k];
        b[r] = v / a[r * n + r];
    }
    return true;
}

static nt_vec3 modulus(nt_vec3 re, nt_vec3 im)
{
    return nt_vec3_make(hypot(re.x, im.x), hypot(re.y, im.y), hypot(re.z, im.z));
}

/* alpha = (K - W² J + i W D)^-1 (fr + i fi), omega = i W alpha, into part. */
static bool respond(nt_mat3 kmat, nt_mat3 j, nt_mat3 d, double w, nt_vec3 fr, nt_vec3 fi, nt_jitter_part *part)
{
    double a[36], b[6] = { fr.x, fr.y, fr.z, fi.x, fi.y, fi.z };
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) {
            double re = kmat.m[r][c] - w * w * j.m[r][c], im = w * d.m[r][c];
            a[r * 6 + c] = re;
            a[r * 6 + 3 + c] = -im;
            a[(3 + r) * 6 + c] = im;
            a[(3 + r) * 6 + 3 + c] = re;
        }
    if (!nt_dense_solve(a, b, 6))
        return false;
    part->attitude_re = nt_vec3_make(b[0], b[1], b[2]);
    part->attitude_im = nt_vec3_make(b[3], b[4], b[5]);
    /* i W (x + i y) = -W y + i W x */
    part->omega_re = nt_vec3_scale(part->attitude_im, -w);
    part->omega_im = nt_vec3_scale(part->attitude_re, w);
    part->omega_amplitude = modulus(part->omega_re, part->omega_im);
    part->attitude_amplitude = modulus(part->attitude_re, part->attitude_im);
    return true;
}

const char *nt_jitter_method_name(nt_jitter_method m)
{
    return m == NT_JITTER_LINEAR_RESPONSE ? "linear_response" : "closed_form";
}

/* |sum_k Re[(re_k + i im_k) e^{i m theta_k(t)}]| per axis, both harmonics, at the wheel angles
 * theta_k = Omega_k t + phase_k. */
static void add_part(const nt_jitter_part *p, double c, double s, nt_vec3 *w, nt_vec3 *a)
{
    *w = nt_vec3_add(*w, nt_vec3_sub(nt_vec3_scale(p->omega_re, c), nt_vec3_scale(p->omega_im, s)));
    *a = nt_vec3_add(*a, nt_vec3_sub(nt_vec3_scale(p->attitude_re, c), nt_vec3_scale(p->attitude_im, s)));
}

static nt_vec3 vabs_max(nt_vec3 m, nt_vec3 v)
{
    return nt_vec3_make(fmax(m.x, fabs(v.x)), fmax(m.y, fabs(v.y)), fmax(m.z, fabs(v.z)));
}

/* The integration step the fastest imbalanced wheel needs, and the phasor total over the run:
 * sampled at 64 points a revolution of the fastest wheel over the duration (at most 2e6
 * samples; the largest of a sum of sinusoids sampled so is within 1 - cos(pi/64) = 0.12 % of
 * the true one), or over one revolution when every imbalanced wheel turns at the same rate
 * (the sum is then periodic with it). */
void nt_jitter_step_and_phasor(const nt_physics_def *p, nt_jitter_estimate *e)
{
    double fastest = 0.0, common = NAN;
    bool one_rate = true;
    for (int k = 0; k < e->wheel_count; k++) {
        const nt_wheel_def *wd = &p->wheels[k];
        if (wd->static_imbalance == 0.0 && wd->dynamic_imbalance == 0.0)
            continue;
        fastest = fmax(fastest, fabs(wd->speed));
        if (isnan(common))
            common = wd->speed;
        else if (wd->speed != common)
            one_rate = false;
    }
    e->step = e->fastest_rpm = 0.0;
    e->omega_phasor = e->attitude_phasor = nt_vec3_zero();
    if (!(fastest > 0.0))
        return;
    e->step = 2.0 * NT_PI / (fastest * NT_STEPS_PER_REV);
    e->fastest_rpm = fastest * 60.0 / (2.0 * NT_PI);
    double rev = 2.0 * NT_PI / fastest;
    double span = one_rate || !(p->duration > rev) ? rev : p->duration;
    double n = fmin(2e6, ceil(64.0 * span / rev));
    for (long i = 0; i <= (long)n; i++) {
        double t = span * (double)i / n;
        nt_vec3 w = nt_vec3_zero(), a = nt_vec3_zero();
        for (int k = 0; k < e->wheel_count; k++) {
            double th = p->wheels[k].speed * t + p->wheels[k].phase;
            add_part(&e->wheels[k].total, cos(th), sin(th), &w, &a);
            add_part(&e->wheels[k].second, cos(2.0 * th), sin(2.0 * th), &w, &a);
        }
        e->omega_phasor = vabs_max(e->omega_phasor, w);
        e->attitude_phasor = vabs_max(e->attitude_phasor, a);
    }
}

nt_result nt_jitter_estimate_compute(const nt_physics_def *def, nt_jitter_estimate *dest, nt_error *err)
{
    if (!dest)
        return nt_error_set(err, NT_ERR_INPUT, "jitter: nowhere to put the estimate (dest is NULL)");
    memset(dest, 0, sizeof *dest);
    if (!def)
        return nt_error_set(err, NT_ERR_INPUT, "jitter: no physics (p is NULL)");
    if (!nt_physics_has_imbalance(def) ||
        (def->control.law != NT_CONTROL_NONE && def->control.target_frame == NT_FRAME_LVLH))
        return NT_OK;
    nt_model *m;
    nt_physics_def own = *def;
    own.initial.omega_steady = own.initial.attitude_target = false; /* the estimate needs no start */
    nt_result r = nt_model_create_kind(&own, NT_MODEL_IMBALANCED, &m, err);
    if (r != NT_OK)
        return r;
    dest->present = true;
    dest->controlled = m->control;
    dest->wheel_count = m->nw;

    /* J_eff, the projection P, the wheels' momentum h_w (body frame) */
    nt_mat3 jeff = m->mp.inertia;
    if (m->has_damper)
        for (int i = 0; i < 3; i++)
            jeff.m[i][i] -= m->damper_j;
    nt_mat3 p = nt_mat3_zero();
    nt_vec3 hw = nt_vec3_zero();
    for (int k = 0; k < m->nw; k++) {
        nt_vec3 e = m->wheel_axis[k];
        jeff = nt_mat3_add(jeff, nt_mat3_scale(nt_mat3_outer(e, e), -m->wheel_ia[k]));
        hw = nt_vec3_madd(hw, e, m->wheel_ia[k] * def->wheels[k].speed);
        if (m->control)
            p = nt_mat3_add(
                p, nt_mat3_outer(e, nt_vec3_make(m->wheel_pinv[k][0], m->wheel_pinv[k][1], m->wheel_pinv[k][2])));
    }
    nt_mat3 free_part = nt_mat3_add(nt_mat3_identity(), nt_mat3_scale(p, -1.0));
    nt_mat3 damp = nt_mat3_add(nt_mat3_scale(p, m->control ? m->k_omega : 0.0),
                               nt_mat3_scale(nt_mat3_mul(free_part, nt_mat3_skew(hw)), -1.0));
    nt_mat3 stiff = nt_mat3_scale(p, m->control ? 0.5 * m->k_q : 0.0);

    for (int k = 0; k < m->nw; k++) {
        const nt_wheel_def *wd = &def->wheels[k];
        nt_jitter_wheel *jw = &dest->wheels[k];
        double w = wd->speed;
        jw->rate = w;
        if (wd->static_imbalance == 0.0 && wd->dynamic_imbalance == 0.0)
            continue;
        if (w == 0.0)
            continue; /* a wheel at rest forces nothing */
        nt_vec3 a = m->wheel_a[k], b = m->wheel_b[k];
        nt_vec3 rk = nt_vec3_sub(m->wheel_pos[k], m->mp.cm);
        double w2 = w * w;
        /* dynamic: -W² d (b + i a); static: W² r x S (a - i b) */
        nt_vec3 dr = nt_vec3_scale(b, -w2 * wd->dynamic_imbalance), di = nt_vec3_scale(a, -w2 * wd->dynamic_imbalance);
        nt_vec3 sr = nt_vec3_scale(nt_vec3_cross(rk, a), w2 * wd->static_imbalance);
        nt_vec3 si = nt_vec3_scale(nt_vec3_cross(rk, b), -w2 * wd->static_imbalance);
        if (!respond(stiff, jeff, damp, w, sr, si, &jw->stat) || !respond(stiff, jeff, damp, w, dr, di, &jw->dyn) ||
            !respond(stiff, jeff, damp, w, nt_vec3_add(sr, dr), nt_vec3_add(si, di), &jw->total)) {
            nt_model_destroy(m);
            memset(dest, 0, sizeof *dest);
            return nt_error_set(err, NT_ERR_INPUT, "jitter: the linearised motion is singular at wheel.%d's rate",
                                k + 1);
        }
        dest->omega_amplitude = nt_vec3_add(dest->omega_amplitude, jw->total.omega_amplitude);
        dest->attitude_amplitude = nt_vec3_add(dest->attitude_amplitude, jw->total.attitude_amplitude);
    }
    nt_jitter_step_and_phasor(def, dest);
    nt_model_destroy(m);
    return NT_OK;
}

void nt_jitter_evaluate(const nt_jitter_estimate *est, const double *theta, nt_vec3 *omega, nt_vec3 *attitude)
{
    if (!est || !theta)
        return;
    nt_vec3 w = nt_vec3_zero(), a = nt_vec3_zero();
    for (int k = 0; est && theta && k < est->wheel_count; k++) {
        add_part(&est->wheels[k].total, cos(theta[k]), sin(theta[k]), &w, &a);
        add_part(&est->wheels[k].second, cos(2.0 * theta[k]), sin(2.0 * theta[k]), &w, &a);
    }
    if (omega)
        *omega = w;
    if (attitude)
        *attitude = a;
}

static nt_vec3 error_from(nt_quat nominal, nt_quat q)
{
    nt_quat qe = nt_quat_mul(nt_quat_conj(nt_quat_normalize(nominal)), nt_quat_normalize(q));
    double f = qe.w < 0.0 ? -2.0 : 2.0;
    return nt_vec3_make(f * qe.x, f * qe.y, f * qe.z);
}

nt_vec3 nt_jitter_attitude_error(const nt_physics_def *p, nt_quat q)
{
    if (!p)
        return nt_vec3_zero();
    return error_from(p->control.law == NT_CONTROL_LYAPUNOV ? p->control.target : p->initial.attitude, q);
}

nt_vec3 nt_jitter_attitude_error_at(const nt_physics_def *p, const nt_sample *s)
{
    if (!p || !s)
        return nt_vec3_zero();
    if (p->control.law != NT_CONTROL_LYAPUNOV)
        return nt_jitter_attitude_error(p, s->q);
    return error_from(nt_control_reference(p, s), s->q);
}

nt_vec3 nt_jitter_omega_error_at(const nt_physics_def *p, const nt_sample *s)
{
    if (!p || !s)
        return nt_vec3_zero();
    return nt_vec3_sub(s->omega,
                       p->control.law == NT_CONTROL_LYAPUNOV ? nt_control_reference_rate(p, s) : nt_vec3_zero());
}
