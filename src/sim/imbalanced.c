/* nutate — the imbalanced-wheel model: a rigid hull with n reaction wheels whose centre of mass
 * sits off their axis (static imbalance) and whose principal axes are tilted from it (dynamic
 * imbalance), both turning with the wheel; fully coupled (hull translation and rotation, one
 * angle per wheel: 6 + n degrees of freedom), with the damper sphere, the orbit of the system
 * CM, the gravity-gradient torque and the Lyapunov controller of the gyrostat (gyrostat.c).
 * Every vector is in body components, origin the hull CM, unless it says inertial.
 * docs/imbalance.md has the same derivation with the jitter estimates built on it.
 *
 * Geometry. Wheel k: unit axis e_k through the point rho_k (the axis point nearest its CM),
 * mass m_k, axial and transverse moments Ia_k, It_k, angle theta_k (the state's wheel angle,
 * phase_deg at t = 0), static offset sigma_k = static_imbalance / m_k, dynamic imbalance d_k.
 * Its frame turns about e_k: x_w = u_k = cos(theta) a_k + sin(theta) b_k, y_w = w_k = e_k x u_k
 * (= du_k/dtheta), z_w = e_k (a_k, b_k from nt_wheel_frame). Its CM is at p_k = rho_k + s_k,
 * s_k = sigma_k u_k, and its inertia about its CM, the wheel-frame [[It 0 d] [0 It 0] [d 0 Ia]]
 * in body axes, is I_k = It E + (Ia - It) e eᵀ + d (u eᵀ + e uᵀ). Write g_k = ds_k/dtheta =
 * e_k x s_k = sigma_k w_k (the CM's velocity per unit wheel rate).
 *
 * Eliminating the translation. The system CM c = c0 + sum_k (m_k / M) s_k (c0 with every
 * offset on its axis, M the total mass) moves only under the external forces, so with r_c, v_c
 * (the orbit's state) the hull's own position follows from the attitude and the wheel angles:
 * the hull CM is at r_c - q(c). The generalised coordinates are r_c, the attitude and the
 * theta_k; the velocities nu = (omega, Omega_1 .. Omega_n). Relative to the CM the parts sit at
 * x_s = -c (hull) and x_k = p_k - c, and move at x' + omega x x with x_k' = Omega_k g_k - c',
 * c' = sum_j (m_j / M) Omega_j g_j. The relative kinetic energy is T = 1/2 nuᵀ A(theta) nu:
 *   A_ww = J = J_O + sum_k [d_k (u eᵀ + e uᵀ) + m_k (S(p_k) - S(rho_k))] - M S(c),
 *          S(x) = |x|² E - x xᵀ, J_O hull + balanced wheels about the hull CM (constant);
 *   A_wk = b_k = I_k e_k + m_k x_k x g_k = Ia e_k + d u_k + m_k x_k x g_k;
 *   A_kk = Ia_k + m_k sigma_k² - m_k² sigma_k² / M,  A_kj = -mu_kj g_k·g_j,  mu_kj = m_k m_j / M,
 * and the angular momentum about the CM is the first block row, H = J omega + sum_k b_k Omega_k
 * (Σ m x = 0 removes c' from it).
 *
 * Equations. Rotation: dH/dt|inertial = tau_ext (about the CM, valid though the CM accelerates),
 *   H' + omega x H = tau_ext,  H' = J omega' + sum b_k Omega_k' + J' omega + sum_k b_k' Omega_k.
 * Wheel k: omega depends on the attitude alone, so theta_k's Lagrange equation has no Hamel
 * terms: d/dt (dT/dOmega_k) - dT/dtheta_k = u_k (the motor + control - friction torque on the
 * axis; its reaction acts on the hull, and it does the work u_k Omega_k). With D_l = d/dtheta_l:
 *   D_k u_k = w_k, D_k w_k = -u_k, D_k s_k = g_k, D_k g_k = -s_k, D_l c = (m_l / M) g_l,
 *   D_l J = d_l (w_l e_lᵀ + e_l w_lᵀ) + m_l dS(x_l; g_l),  dS(x; g) = 2 (x·g) E - g xᵀ - x gᵀ,
 *   D_k b_k = d_k w_k - m_k x_k x s_k,  D_l b_k = -mu_kl g_l x g_k (l != k),
 *   D_k A_kj = mu_kj s_k·g_j,  D_j A_kj = mu_kj g_k·s_j (j != k).
 * Collecting, A nu' = f with
 *   f_w = tau_ext - omega x H - sum_l Omega_l D_l J omega - sum_k Omega_k beta_k,
 *         beta_k = sum_l Omega_l D_l b_k = Omega_k (d_k w_k - m_k x_k x s_k) - sum_{l!=k} Omega_l mu_kl g_l x g_k,
 *   f_k = u_k + d_k (w_k·omega)(e_k·omega) + m_k ((x_k·g_k) |omega|² - (g_k·omega)(x_k·omega))
 *         - sum_{j!=k} mu_kj (2 Omega_j omega·(g_k x g_j) + Omega_j² g_k·s_j)
 * (the Omega_k omega·D_k b_k terms of dT/dtheta_k and of d/dt(b_k)·omega cancel). The last sum
 * is how wheels talk through the moving CM: wheel j's offset mass swings the hull, which pulls
 * on wheel k's. A is symmetric positive definite (a kinetic energy) and changes with theta:
 * each evaluation builds it and solves by Cholesky, (3 + n)² / 2 entries, n <= 16.
 *
 * Checks (tests/test_sim_imbalance.c): with no torques, H (inertial), the linear momentum
 * sum of every part's m v, and T are conserved; with torques T' = sum u_k Omega_k (the work
 * state) + omega·tau_ext; with zero imbalance s = g = 0, d = 0 and the equations are the
 * gyrostat's (A = [[J, Ia e_k], [Ia e_kᵀ, Ia]], f_w = tau - omega x H, f_k = u_k).
 *
 * Left out, as in the gyrostat: the attitude's effect on the orbit, and the gravity gradient's
 * generalised force on the wheel angles (mu / r³ times an imbalance: ~1e-20 N m for the paper's
 * cubesat, against motor torques of 1e-6 N m). The gravity-gradient torque on the system uses the
 * current J(theta). The damper sphere (centred at the hull CM, isotropic, massless in the shift
 * as in massprops.c) adds J_d omega_s to H and its viscous torque to f_w, as in the gyrostat.
 *
 * Step size: the wheels force the hull at Omega_k, so the step must resolve the fastest
 * imbalanced wheel's revolution; nt_jitter_step_estimate (analytic_jitter.c) says how small. */
#include <math.h>
#include <string.h>

#include "model.h"
#include "nutate/analytic.h"
#include "nutate/attitude.h"

void nt_wheel_frame(nt_vec3 e, nt_vec3 *a, nt_vec3 *b)
{
    if (!a || !b)
        return;
    double c[3] = { fabs(e.x), fabs(e.y), fabs(e.z) };
    int j = 0;
    for (int i = 1; i < 3; i++)
        if (c[i] < c[j])
            j = i;
    nt_vec3 ref = nt_vec3_make(j == 0, j == 1, j == 2);
    *a = nt_vec3_normalize(nt_vec3_madd(ref, e, -nt_vec3_dot(ref, e)));
    *b = nt_vec3_cross(e, *a);
}

bool nt_physics_has_imbalance(const nt_physics_def *p)
{
    if (!p)
        return false;
    for (int k = 0; k < p->wheel_count && k < NT_MAX_WHEELS; k++)
        if (p->wheels[k].static_imbalance != 0.0 || p->wheels[k].dynamic_imbalance != 0.0)
            return true;
    return false;
}

void nt_imbalanced_setup(nt_model *m)
{
    const nt_physics_def *p = &m->physics;
    nt_gyrostat_setup(m); /* shared constants, controller and the state layout */
    m->mass = p->body.mass;
    nt_vec3 moment = nt_vec3_zero();
    nt_mat3 jo = nt_body_inertia(&p->body);
    for (int k = 0; k < m->nw; k++) {
        const nt_wheel_def *w = &p->wheels[k];
        nt_vec3 e = m->wheel_axis[k];
        m->wheel_mass[k] = w->mass;
        m->wheel_pos[k] = w->position;
        nt_wheel_frame(e, &m->wheel_a[k], &m->wheel_b[k]);
        m->wheel_sigma[k] = w->mass > 0.0 ? w->static_imbalance / w->mass : 0.0;
        m->wheel_d[k] = w->dynamic_imbalance;
        m->mass += w->mass;
        moment = nt_vec3_madd(moment, w->position, w->mass);
        nt_mat3 ik = nt_mat3_add(nt_mat3_scale(nt_mat3_identity(), w->transverse_inertia),
                                 nt_mat3_scale(nt_mat3_outer(e, e), w->axial_inertia - w->transverse_inertia));
        jo = nt_mat3_add(jo, nt_inertia_shift(ik, w->mass, w->position));
    }
    m->cm0 = m->mass > 0.0 ? nt_vec3_scale(moment, 1.0 / m->mass) : nt_vec3_zero();
    m->j_hull_o = jo;
    m->kind = NT_MODEL_IMBALANCED;
    m->rhs = nt_imbalanced_rhs;
    m->observe = nt_imbalanced_observe;
}

/* The configuration at one set of wheel angles: everything A, H, T and f need. */
typedef struct config {
    nt_vec3 u[NT_MAX_WHEELS], w[NT_MAX_WHEELS]; /* wheel-frame x and y axes */
    nt_vec3 s[NT_MAX_WHEELS], g[NT_MAX_WHEELS]; /* m: CM offset and its d/dtheta */
    nt_vec3 x[NT_MAX_WHEELS];                   /* m: wheel CM from the system CM */
    nt_vec3 b[NT_MAX_WHEELS];                   /* kg m^2: the omega-Omega_k block of A */
    nt_vec3 c;                                  /* m: system CM from the hull CM */
    nt_mat3 j;                                  /* kg m^2: hull + wheels about the system CM */
} config;

/* x·x E - x xᵀ scaled by f, added to a */
static void add_s(nt_mat3 *a, nt_vec3 x, double f)
{
    double xx = nt_vec3_dot(x, x);
    double v[3] = { x.x, x.y, x.z };
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            a->m[i][j] += f * ((i == j ? xx : 0.0) - v[i] * v[j]);
}

static void configure(const nt_model *m, const double *y, config *cf)
{
    const nt_state_layout *l = &m->lay;
    nt_vec3 c = m->cm0;
    nt_mat3 j = m->j_hull_o;
    for (int k = 0; k < m->nw; k++) {
        double th = y[l->wheel_angle + k], ct = cos(th), st = sin(th);
        nt_vec3 a = m->wheel_a[k], bb = m->wheel_b[k], e = m->wheel_axis[k];
        nt_vec3 u = nt_vec3_add(nt_vec3_scale(a, ct), nt_vec3_scale(bb, st));
        nt_vec3 w = nt_vec3_sub(nt_vec3_scale(bb, ct), nt_vec3_scale(a, st));
        cf->u[k] = u;
        cf->w[k] = w;
        cf->s[k] = nt_vec3_scale(u, m->wheel_sigma[k]);
        cf->g[k] = nt_vec3_scale(w, m->wheel_sigma[k]);
        c = nt_vec3_madd(c, cf->s[k], m->wheel_mass[k] / m->mass);
        /* d (u eᵀ + e uᵀ) + m (S(rho + s) - S(rho)), the last written without the cancellation:
         * m [(2 rho·s + s·s) E - rho sᵀ - s rhoᵀ - s sᵀ] */
        double d = m->wheel_d[k], mk = m->wheel_mass[k];
        nt_vec3 rho = m->wheel_pos[k], s = cf->s[k];
        double ev[3] = { e.x, e.y, e.z }, uv[3] = { u.x, u.y, u.z };
        double rv[3] = { rho.x, rho.y, rho.z }, sv[3] = { s.x, s.y, s.z };
        double diag = mk * (2.0 * nt_vec3_dot(rho, s) + nt_vec3_dot(s, s));
        for (int p = 0; p < 3; p++)
            for (int q = 0; q < 3; q++)
                j.m[p][q] += d * (uv[p] * ev[q] + ev[p] * uv[q]) + (p == q ? diag : 0.0) -
                             mk * (rv[p] * sv[q] + sv[p] * rv[q] + sv[p] * sv[q]);
    }
    add_s(&j, c, -m->mass);
    cf->c = c;
    cf->j = j;
    for (int k = 0; k < m->nw; k++) {
        cf->x[k] = nt_vec3_sub(nt_vec3_add(m->wheel_pos[k], cf->s[k]), c);
        nt_vec3 bk = nt_vec3_madd(nt_vec3_scale(m->wheel_axis[k], m->wheel_ia[k]), cf->u[k], m->wheel_d[k]);
        cf->b[k] = nt_vec3_madd(bk, nt_vec3_cross(cf->x[k], cf->g[k]), m->wheel_mass[k]);
    }
}

/* Hull + wheels angular momentum about the system CM, body frame, N m s (no damper sphere). */
static nt_vec3 momentum(const nt_model *m, const config *cf, nt_vec3 w, const double *om)
{
    nt_vec3 h = nt_mat3_mulv(cf->j, w);
    for (int k = 0; k < m->nw; k++)
        h = nt_vec3_madd(h, cf->b[k], om[k]);
    return h;
}

static double mu(const nt_model *m, int k, int j)
{
    return m->wheel_mass[k] * m->wheel_mass[j] / m->mass;
}

/* The wheel-wheel block of A. */
static double a_kj(const nt_model *m, const config *cf, int k, int j)
{
    if (k == j) {
        double s2 = m->wheel_sigma[k] * m->wheel_sigma[k];
        return m->wheel_ia[k] + m->wheel_mass[k] * s2 - m->wheel_mass[k] * m->wheel_mass[k] * s2 / m->mass;
    }
    return -mu(m, k, j) * nt_vec3_dot(cf->g[k], cf->g[j]);
}

/* Solves A z = f in place (f becomes z) for the symmetric positive-definite A (row-major,
 * n x n, overwritten by its Cholesky factor). Returns false when A is not positive definite. */
static bool cholesky_solve(double *a, double *f, int n)
{
    for (int j = 0; j < n; j++) {
        double d = a[j * n + j];
        for (int p = 0; p < j; p++)
            d -= a[j * n + p] * a[j * n + p];
        if (!(d > 0.0))
            return false;
        d = sqrt(d);
        a[j * n + j] = d;
        for (int i = j + 1; i < n; i++) {
            double v = a[i * n + j];
            for (int p = 0; p < j; p++)
                v -= a[i * n + p] * a[j * n + p];
            a[i * n + j] = v / d;
        }
    }
    for (int i = 0; i < n; i++) {
        double v = f[i];
        for (int p = 0; p < i; p++)
            v -= a[i * n + p] * f[p];
        f[i] = v / a[i * n + i];
    }
    for (int i = n - 1; i >= 0; i--) {
        double v = f[i];
        for (int p = i + 1; p < n; p++)
            v -= a[p * n + i] * f[p];
        f[i] = v / a[i * n + i];
    }
    return true;
}

void nt_imbalanced_rhs(double t, const double *y, double *dy, void *model)
{
    (void)t;
    const nt_model *m = model;
    const nt_state_layout *l = &m->lay;
    const int nw = m->nw, n = 3 + nw;
    nt_quat q = { y[l->q], y[l->q + 1], y[l->q + 2], y[l->q + 3] };
    nt_vec3 w = nt_get3(y, l->omega);

    config cf;
    configure(m, y, &cf);
    const double *om = y + l->wheel_speed;
    nt_vec3 h = momentum(m, &cf, w, om);

    double u[NT_MAX_WHEELS];
    if (m->control)
        nt_control_wheel_torques(m, y, q, w, h, cf.j, u);
    else
        for (int k = 0; k < nw; k++)
            u[k] = 0.0;
    double power = 0.0;
    for (int k = 0; k < nw; k++) {
        u[k] += m->wheel_motor[k] - m->wheel_friction[k] * om[k];
        dy[l->wheel_angle + k] = om[k];
        power += u[k] * om[k];
    }
    if (nw > 0)
        dy[l->work] = power;

    /* f_w: external torques, gyroscopic term, and the d/dt of A's omega rows (J' omega,
     * sum_k beta_k Omega_k) */
    nt_vec3 tau = nt_vec3_sub(nt_model_shared_rhs(m, y, q, w, cf.j, dy), nt_vec3_cross(w, h));
    double f[3 + NT_MAX_WHEELS];
    double ww = nt_vec3_dot(w, w);
    for (int k = 0; k < nw; k++) {
        nt_vec3 e = m->wheel_axis[k], x = cf.x[k], g = cf.g[k];
        double mk = m->wheel_mass[k], d = m->wheel_d[k], ok = om[k];
        double ew = nt_vec3_dot(e, w), wwk = nt_vec3_dot(cf.w[k], w);
        double xg = nt_vec3_dot(x, g), xw = nt_vec3_dot(x, w), gw = nt_vec3_dot(g, w);
        /* - Omega_k D_k J omega */
        nt_vec3 djw = nt_vec3_add(nt_vec3_scale(cf.w[k], d * ew), nt_vec3_scale(e, d * wwk));
        djw = nt_vec3_add(djw, nt_vec3_scale(nt_vec3_sub(nt_vec3_scale(w, 2.0 * xg),
                                                         nt_vec3_add(nt_vec3_scale(g, xw), nt_vec3_scale(x, gw))),
                                             mk));
        tau = nt_vec3_madd(tau, djw, -ok);
        /* - Omega_k beta_k */
        nt_vec3 beta = nt_vec3_scale(
            nt_vec3_sub(nt_vec3_scale(cf.w[k], d), nt_vec3_scale(nt_vec3_cross(x, cf.s[k]), mk)), ok);
        double fk = u[k] + d * wwk * ew + mk * (xg * ww - gw * xw);
        for (int j = 0; j < nw; j++) {
            if (j == k || m->wheel_sigma[j] == 0.0 || m->wheel_sigma[k] == 0.0)
                continue;
            double mkj = mu(m, k, j);
            nt_vec3 gkj = nt_vec3_cross(g, cf.g[j]);
            beta = nt_vec3_madd(beta, gkj, mkj * om[j]); /* - Omega_j mu g_j x g_k */
            fk -= mkj * (2.0 * om[j] * nt_vec3_dot(w, gkj) + om[j] * om[j] * nt_vec3_dot(g, cf.s[j]));
        }
        tau = nt_vec3_madd(tau, beta, -ok);
        f[3 + k] = fk;
    }
    f[0] = tau.x;
    f[1] = tau.y;
    f[2] = tau.z;

    double a[(3 + NT_MAX_WHEELS) * (3 + NT_MAX_WHEELS)];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            a[i * n + j] = cf.j.m[i][j];
    for (int k = 0; k < nw; k++) {
        double bv[3] = { cf.b[k].x, cf.b[k].y, cf.b[k].z };
        for (int i = 0; i < 3; i++)
            a[i * n + 3 + k] = a[(3 + k) * n + i] = bv[i];
        for (int j = 0; j < nw; j++)
            a[(3 + k) * n + 3 + j] = a_kj(m, &cf, k, j);
    }
    if (!cholesky_solve(a, f, n)) {
        /* A kinetic energy is positive definite: this is a state the integrator made up in a
         * rejected trial; a NaN makes it reject the step (ode.c checks finiteness). */
        for (int i = 0; i < n; i++)
            f[i] = NAN;
    }
    dy[l->omega] = f[0];
    dy[l->omega + 1] = f[1];
    dy[l->omega + 2] = f[2];
    for (int k = 0; k < nw; k++)
        dy[l->wheel_speed + k] = f[3 + k];
}

void nt_imbalanced_observe(const nt_model *m, double t, const double *y, nt_sample *s)
{
    const nt_state_layout *l = &m->lay;
    memset(s, 0, sizeof *s);
    nt_vec3 w = nt_get3(y, l->omega);
    config cf;
    configure(m, y, &cf);
    const double *om = y + l->wheel_speed;
    nt_vec3 h = momentum(m, &cf, w, om);
    /* T = 1/2 nuᵀ A nu = 1/2 omega·H + 1/2 sum_k Omega_k (b_k·omega + sum_j A_kj Omega_j) */
    double energy = 0.5 * nt_vec3_dot(w, h);
    for (int k = 0; k < m->nw; k++) {
        double pk = nt_vec3_dot(cf.b[k], w);
        for (int j = 0; j < m->nw; j++)
            pk += a_kj(m, &cf, k, j) * om[j];
        energy += 0.5 * om[k] * pk;
    }
    nt_model_shared_observe(m, t, y, h, energy, s);

    /* Linear momentum: each part's m v summed, from its own velocity relative to the CM
     * (x' + omega x x, x_s = -c for the hull), plus M v_c (shared_observe's p with an orbit).
     * What cancels here is the CM bookkeeping of the model, computed part by part; the hull
     * CM moves (hull_cm) while the sum stays M v_c. */
    nt_vec3 cdot = nt_vec3_zero();
    for (int k = 0; k < m->nw; k++)
        cdot = nt_vec3_madd(cdot, cf.g[k], om[k] * m->wheel_mass[k] / m->mass);
    double hull_mass = m->mass;
    nt_vec3 p = nt_vec3_zero();
    for (int k = 0; k < m->nw; k++) {
        hull_mass -= m->wheel_mass[k];
        nt_vec3 vk = nt_vec3_add(nt_vec3_sub(nt_vec3_scale(cf.g[k], om[k]), cdot), nt_vec3_cross(w, cf.x[k]));
        p = nt_vec3_madd(p, vk, m->wheel_mass[k]);
    }
    nt_vec3 xs = nt_vec3_neg(cf.c);
    p = nt_vec3_madd(p, nt_vec3_sub(nt_vec3_cross(w, xs), cdot), hull_mass);
    s->p = nt_vec3_add(s->p, nt_quat_rotate(s->q, p));
    s->hull_cm = nt_quat_rotate(s->q, xs);
}
