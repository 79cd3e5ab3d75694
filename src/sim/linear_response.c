/* nutate — the jitter of imbalanced wheels under any linear controller: the closed loop
 * linearised about its held state from the model itself, forced at each wheel's rate
 * (docs/imbalance.md, "The linear-response estimate").
 *
 * Held state. The hull at the controller's reference (src/sim/control.c): at the target with
 * omega_s = 0 for inertial holding; at q_s = q_L ⊗ target turning with the LVLH frame,
 * omega_s = q_s* w_L q_s (body axes), for lvlh; at rest in its initial attitude without control.
 * The wheels at their speeds Omega_k, the orbit at t = 0, the damper sphere turning with the hull.
 *
 * Coordinates. z = (alpha, domega, dOmega_1 .. dOmega_n, domega_sphere): q = q_s ⊗ exp(alpha)
 * (alpha the small rotation vector from the reference), omega = omega_s + domega, each wheel's
 * speed and the sphere's rate likewise. With q_s' = 1/2 q_s ⊗ (0, omega_s) the kinematics are, to
 * first order, alpha' = domega - omega_s x alpha (the error rate omega_e of control.c is
 * domega + alpha x omega_s, so alpha' = omega_e as there). The other rows come from the model's
 * own right-hand side (the imbalanced-wheel model with every imbalance zero, which is the
 * gyrostat exactly): column j of the Jacobian A is (f(z_s + h e_j) - f(z_s - h e_j)) / 2h,
 * exact for the quadratic terms (omega x J omega, omega x h_w) and within ~h² for the rest.
 * Whatever the law does (inertial or LVLH, gyroscopic and gravity-gradient feed-forward, none),
 * and whatever else the model has (gravity gradient, damper, friction), is in A.
 *
 * Forcing. Wheel k alone imbalanced (the others zeroed, so wheel-wheel terms, second order,
 * drop): g(theta) = f(z_s; theta_k = theta) - f_balanced(z_s), a periodic function of the wheel
 * angle, sampled at N = 16 angles and expanded in harmonics G_m = (2/N) sum_j g(theta_j)
 * e^{-i m theta_j}, m = 1, 2 (the 2 Omega terms arise at second order in the imbalance: the
 * offset mass's m s sᵀ inertia, products through the mass matrix; ~1e-7 of the first for the
 * paper's Table 1). The constant part (a bias, also second order) is left out here: the mean
 * that matters comes from wheels acting together (below).
 *
 * Response. theta_k = Omega_k t + phase, so harmonic m forces at m Omega_k and the steady state
 * is z_m = (i m Omega_k I - A)^-1 G_m, z(t) = Re sum_m z_m e^{i m theta_k(t)}: a complex solve
 * (as a real 2n system). The homogeneous part decays when the loop is stable. For inertial
 * holding A is the paper's linear system and this reproduces the closed forms
 * (analytic_jitter.c) per wheel to ~1e-7 (tests/test_linear_response.c); for LVLH holding it
 * is the only estimate nutate has. It fails where the linearisation does: forcing near a loop
 * mode (m Omega_k ~ sqrt(k_q / 2J), k_omega / J: a few rpm), a wheel speed that drifts over the
 * run (holding LVLH, the wheels trade momentum over the orbit), and imbalances large enough
 * that the response's own products matter (docs/imbalance.md has the measured map).
 *
 * Second order, the mean. Where imbalanced wheels turn at one rate, their first-order motions
 * share a frequency, and products of one wheel's forcing with the motion another causes (its
 * speed and angle relative to the hull modulated by the hull's jitter about its axis, the
 * response's own products through the mass matrix) have a mean: a constant angular
 * acceleration the first-order solution leaves out. It is computed from the model in the same
 * way: the mean over a turn of the rate rows of the all-imbalanced model along the first-order
 * motion of every wheel together (the wheel angles including their first-order modulation),
 * less the held state's. Under an attitude loop it settles at the offset the (alpha, omega) block
 * of A gives for it, as long as the wheels' phases stay locked (tests/test_linear_response.c:
 * rw-static-imbalance's measured drift within 2-5 %). */
#include <math.h>
#include <string.h>

#include "model.h"
#include "nutate/analytic.h"

#define LR_ANGLES 16
#define LR_MAX (6 + NT_MAX_WHEELS + 3)

typedef struct lr_ctx {
    const nt_model *bal;     /* every imbalance zero, imbalanced-model layout */
    double ys[NT_STATE_MAX]; /* the held state */
    nt_quat qs;              /* its attitude, unit */
    nt_vec3 ws;              /* its rate, rad/s, body */
    int nz;                  /* reduced size */
    double base[LR_MAX];     /* reduced derivative at the held state (balanced) */
} lr_ctx;

static void held_state(const nt_model *m, double *y, nt_quat *qs, nt_vec3 *ws)
{
    const nt_state_layout *l = &m->lay;
    memcpy(y, m->y0, sizeof m->y0);
    nt_quat q = nt_quat_normalize((nt_quat){ y[l->q], y[l->q + 1], y[l->q + 2], y[l->q + 3] });
    nt_vec3 w = nt_vec3_zero();
    if (m->control) {
        q = m->target;
        if (m->target_lvlh) {
            nt_vec3 r = nt_get3(y, l->r), v = nt_get3(y, l->v);
            q = nt_quat_normalize(nt_quat_mul(nt_orbit_lvlh_quat(r, v), m->target));
            w = nt_quat_rotate_inv(q, nt_orbit_lvlh_rate(r, v));
        }
    }
    y[l->q] = q.w;
    y[l->q + 1] = q.x;
    y[l->q + 2] = q.y;
    y[l->q + 3] = q.z;
    nt_put3(y, l->omega, w);
    if (l->damper >= 0)
        nt_put3(y, l->damper, w);
    *qs = q;
    *ws = w;
}

/* The state for the reduced coordinates z about the held state. */
static void to_state(const lr_ctx *c, const double *z, double *y)
{
    const nt_state_layout *l = &c->bal->lay;
    memcpy(y, c->ys, sizeof c->ys);
    nt_vec3 a = { z[0], z[1], z[2] };
    double an = nt_vec3_norm(a);
    nt_quat dq = an > 0.0 ? nt_quat_from_axis_angle(nt_vec3_scale(a, 1.0 / an), an) : nt_quat_identity();
    nt_quat q = nt_quat_mul(c->qs, dq);
    y[l->q] = q.w;
    y[l->q + 1] = q.x;
    y[l->q + 2] = q.y;
    y[l->q + 3] = q.z;
    for (int i = 0; i < 3; i++)
        y[l->omega + i] += z[3 + i];
    for (int k = 0; k < c->bal->nw; k++)
        y[l->wheel_speed + k] += z[6 + k];
    if (l->damper >= 0)
        for (int i = 0; i < 3; i++)
            y[l->damper + i] += z[6 + c->bal->nw + i];
}

/* The dynamic rows (rate, wheel speeds, sphere) of the model's derivative at y. */
static void dynamic_rows(const lr_ctx *c, const nt_model *m, double *y, double *g)
{
    const nt_state_layout *l = &m->lay;
    double dy[NT_STATE_MAX] = { 0 };
    m->rhs(0.0, y, dy, (void *)m);
    for (int i = 0; i < 3; i++)
        g[3 + i] = dy[l->omega + i];
    for (int k = 0; k < m->nw; k++)
        g[6 + k] = dy[l->wheel_speed + k];
    if (l->damper >= 0)
        for (int i = 0; i < 3; i++)
            g[6 + m->nw + i] = dy[l->damper + i];
    g[0] = g[1] = g[2] = 0.0;
    (void)c;
}

/* A (nz x nz, row-major) by central differences of the balanced model. */
static void jacobian(const lr_ctx *c, double *a)
{
    const int n = c->nz;
    memset(a, 0, sizeof(double) * (size_t)(n * n));
    for (int j = 0; j < n; j++) {
        double z[LR_MAX] = { 0 }, gp[LR_MAX], gm[LR_MAX], y[NT_STATE_MAX];
        double h = 1e-6;
        if (j >= 6 && j < 6 + c->bal->nw)
            h = 1e-6 * fmax(1.0, fabs(c->ys[c->bal->lay.wheel_speed + j - 6]));
        z[j] = h;
        to_state(c, z, y);
        dynamic_rows(c, c->bal, y, gp);
        z[j] = -h;
        to_state(c, z, y);
        dynamic_rows(c, c->bal, y, gm);
        for (int i = 3; i < n; i++)
            a[i * n + j] = (gp[i] - gm[i]) / (2.0 * h);
    }
    /* alpha' = domega - omega_s x alpha */
    nt_mat3 sk = nt_mat3_skew(c->ws);
    for (int i = 0; i < 3; i++) {
        a[i * n + 3 + i] = 1.0;
        for (int j = 0; j < 3; j++)
            a[i * n + j] = -sk.m[i][j];
    }
}

/* z = (i w I - A)^-1 (gr + i gi), into zr, zi. */
static bool solve(const double *a, int n, double w, const double *gr, const double *gi, double *zr, double *zi)
{
    double m[(2 * LR_MAX) * (2 * LR_MAX)], b[2 * LR_MAX];
    const int n2 = 2 * n;
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++) {
            double v = -a[i * n + j];
            m[i * n2 + j] = v;
            m[(n + i) * n2 + n + j] = v;
            m[i * n2 + n + j] = i == j ? -w : 0.0;
            m[(n + i) * n2 + j] = i == j ? w : 0.0;
        }
        b[i] = gr[i];
        b[n + i] = gi[i];
    }
    if (!nt_dense_solve(m, b, n2))
        return false;
    for (int i = 0; i < n; i++) {
        zr[i] = b[i];
        zi[i] = b[n + i];
    }
    return true;
}

static nt_vec3 modulus(nt_vec3 re, nt_vec3 im)
{
    return nt_vec3_make(hypot(re.x, im.x), hypot(re.y, im.y), hypot(re.z, im.z));
}

static void to_part(const lr_ctx *c, const double *zr, const double *zi, nt_jitter_part *p)
{
    p->attitude_re = nt_vec3_make(zr[0], zr[1], zr[2]);
    p->attitude_im = nt_vec3_make(zi[0], zi[1], zi[2]);
    /* the error rate omega_e = domega + alpha x omega_s */
    p->omega_re = nt_vec3_add(nt_vec3_make(zr[3], zr[4], zr[5]), nt_vec3_cross(p->attitude_re, c->ws));
    p->omega_im = nt_vec3_add(nt_vec3_make(zi[3], zi[4], zi[5]), nt_vec3_cross(p->attitude_im, c->ws));
    p->omega_amplitude = modulus(p->omega_re, p->omega_im);
    p->attitude_amplitude = modulus(p->attitude_re, p->attitude_im);
}

/* Wheel k's response (harmonics 1 and 2) to the imbalances that `which` keeps (1 static,
 * 2 dynamic, 3 both) of def. */
static nt_result wheel_response(const lr_ctx *c, const double *a, const nt_physics_def *def, int k, int which,
                                nt_jitter_part *first, nt_jitter_part *second, double *z0, double *z1r, double *z1i,
                                nt_error *err)
{
    nt_physics_def one = *def;
    for (int j = 0; j < one.wheel_count; j++) {
        if (j != k || !(which & 1))
            one.wheels[j].static_imbalance = 0.0;
        if (j != k || !(which & 2))
            one.wheels[j].dynamic_imbalance = 0.0;
    }
    memset(first, 0, sizeof *first);
    if (second)
        memset(second, 0, sizeof *second);
    if (one.wheels[k].static_imbalance == 0.0 && one.wheels[k].dynamic_imbalance == 0.0)
        return NT_OK;
    nt_model *m;
    nt_result r = nt_model_create_kind(&one, NT_MODEL_IMBALANCED, &m, err);
    if (r != NT_OK)
        return r;
    const int n = c->nz;
    double gr[2][LR_MAX] = { { 0 } }, gi[2][LR_MAX] = { { 0 } };
    for (int s = 0; s < LR_ANGLES; s++) {
        double th = 2.0 * NT_PI * s / LR_ANGLES, y[NT_STATE_MAX], g[LR_MAX];
        memcpy(y, c->ys, sizeof y);
        y[m->lay.wheel_angle + k] = th;
        dynamic_rows(c, m, y, g);
        for (int h = 0; h < 2; h++)
            for (int i = 3; i < n; i++) {
                double d = g[i] - c->base[i];
                gr[h][i] += 2.0 / LR_ANGLES * d * cos((h + 1) * th);
                gi[h][i] -= 2.0 / LR_ANGLES * d * sin((h + 1) * th);
            }
    }
    nt_model_destroy(m);
    double w = def->wheels[k].speed, zr[LR_MAX], zi[LR_MAX];
    for (int h = 0; h < (second ? 2 : 1); h++) {
        if (!solve(a, n, (h + 1) * w, gr[h], gi[h], zr, zi))
            return nt_error_set(err, NT_ERR_INPUT, "jitter: the linearised loop is singular at wheel.%d's rate", k + 1);
        to_part(c, zr, zi, h == 0 ? first : second);
        if (h == 0 && z1r && z1i)
            for (int i = 0; i < n; i++)
                z1r[i] = zr[i], z1i[i] = zi[i];
        /* the whole state's value at t = 0: Re[z e^{i m phase}] */
        double ph = (h + 1) * def->wheels[k].phase;
        for (int i = 0; z0 && i < n; i++)
            z0[i] += zr[i] * cos(ph) - zi[i] * sin(ph);
    }
    return NT_OK;
}

/* The second-order mean of the rate rows along the first-order motion of every wheel together:
 * the mean over one turn of f(z_s + z1(theta); all imbalances; the wheels' angles) less the held
 * state's f, z1 = sum_k Re[z_k e^{i theta_k}]. It exists (is not averaged away by the phases'
 * drift) only where the imbalanced wheels turn at one |rate|; elsewhere it is left zero. */
static nt_result mean_acceleration(const lr_ctx *c, const nt_physics_def *own, double z1r[][LR_MAX],
                                   double z1i[][LR_MAX], nt_vec3 *dest, nt_error *err)
{
    *dest = nt_vec3_zero();
    double rate = 0.0;
    for (int k = 0; k < own->wheel_count; k++) {
        const nt_wheel_def *w = &own->wheels[k];
        if ((w->static_imbalance == 0.0 && w->dynamic_imbalance == 0.0) || w->speed == 0.0)
            continue;
        if (rate == 0.0)
            rate = fabs(w->speed);
        else if (fabs(fabs(w->speed) - rate) > 1e-12 * rate)
            return NT_OK;
    }
    nt_model *m;
    nt_result r = nt_model_create_kind(own, NT_MODEL_IMBALANCED, &m, err);
    if (r != NT_OK)
        return r;
    enum { TURN = 64 };
    nt_vec3 sum = nt_vec3_zero();
    for (int s = 0; s < TURN; s++) {
        double th = 2.0 * NT_PI * s / TURN, z[LR_MAX] = { 0 }, y[NT_STATE_MAX], g[LR_MAX];
        for (int k = 0; k < own->wheel_count; k++) {
            double tk = (own->wheels[k].speed < 0.0 ? -th : th) + own->wheels[k].phase;
            for (int i = 0; i < c->nz; i++)
                z[i] += z1r[k][i] * cos(tk) - z1i[k][i] * sin(tk);
        }
        to_state(c, z, y);
        for (int k = 0; k < own->wheel_count; k++) {
            /* the wheel's angle, modulated by its first-order speed change: the integral of
             * Re[dOmega_k e^{i theta_j}] is Re[dOmega_k e^{i theta_j} / (i Omega_j)] */
            double d = 0.0;
            for (int j = 0; j < own->wheel_count; j++) {
                if (own->wheels[j].speed == 0.0)
                    continue;
                double tj = (own->wheels[j].speed < 0.0 ? -th : th) + own->wheels[j].phase;
                d += (z1r[j][6 + k] * sin(tj) + z1i[j][6 + k] * cos(tj)) / own->wheels[j].speed;
            }
            y[m->lay.wheel_angle + k] = (own->wheels[k].speed < 0.0 ? -th : th) + own->wheels[k].phase + d;
        }
        dynamic_rows(c, m, y, g);
        sum = nt_vec3_add(sum, nt_vec3_make(g[3] - c->base[3], g[4] - c->base[4], g[5] - c->base[5]));
    }
    nt_model_destroy(m);
    *dest = nt_vec3_scale(sum, 1.0 / TURN);
    return NT_OK;
}

/* The attitude the loop settles at under a constant angular acceleration d (rad/s², the rate
 * rows), the wheel speeds and the sphere left free: [A_aa A_aw; A_wa A_ww] (alpha, omega) =
 * -(0, d). Zero where that block is singular (no attitude loop: a free hull). */
static nt_vec3 held_offset(const double *a, int n, nt_vec3 d)
{
    double m[36], b[6] = { 0, 0, 0, -d.x, -d.y, -d.z };
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++)
            m[i * 6 + j] = a[i * n + j];
    if (!nt_dense_solve(m, b, 6))
        return nt_vec3_zero();
    return nt_vec3_make(b[0], b[1], b[2]);
}

static nt_physics_def balanced_of(const nt_physics_def *p)
{
    nt_physics_def b = *p;
    b.initial.omega_steady = false;
    b.initial.attitude_target = false;
    for (int k = 0; k < b.wheel_count; k++)
        b.wheels[k].static_imbalance = b.wheels[k].dynamic_imbalance = 0.0;
    return b;
}

nt_result nt_linear_response_state(const nt_physics_def *p, nt_jitter_estimate *dest, double *y_steady, nt_error *err)
{
    double z0[LR_MAX] = { 0 }, z1r[NT_MAX_WHEELS][LR_MAX] = { { 0 } }, z1i[NT_MAX_WHEELS][LR_MAX] = { { 0 } };
    memset(dest, 0, sizeof *dest);
    nt_physics_def bal = balanced_of(p), own = *p;
    own.initial.omega_steady = false;
    own.initial.attitude_target = false;
    nt_model *m;
    nt_result r = nt_model_create_kind(&bal, NT_MODEL_IMBALANCED, &m, err);
    if (r != NT_OK)
        return r;
    lr_ctx c = { .bal = m, .nz = 6 + m->nw + (m->lay.damper >= 0 ? 3 : 0) };
    held_state(m, c.ys, &c.qs, &c.ws);
    dynamic_rows(&c, m, c.ys, c.base);
    double a[LR_MAX * LR_MAX];
    jacobian(&c, a);
    dest->method = NT_JITTER_LINEAR_RESPONSE;
    dest->controlled = m->control;
    dest->lvlh = m->target_lvlh;
    dest->wheel_count = m->nw;
    dest->present = nt_physics_has_imbalance(p);
    for (int k = 0; k < m->nw && r == NT_OK; k++) {
        nt_jitter_wheel *jw = &dest->wheels[k];
        jw->rate = p->wheels[k].speed;
        if (jw->rate == 0.0)
            continue; /* a wheel at rest forces nothing */
        r = wheel_response(&c, a, &own, k, 1, &jw->stat, NULL, NULL, NULL, NULL, err);
        if (r == NT_OK)
            r = wheel_response(&c, a, &own, k, 2, &jw->dyn, NULL, NULL, NULL, NULL, err);
        if (r == NT_OK)
            r = wheel_response(&c, a, &own, k, 3, &jw->total, &jw->second, z0, z1r[k], z1i[k], err);
        dest->omega_amplitude = nt_vec3_add(dest->omega_amplitude,
                                            nt_vec3_add(jw->total.omega_amplitude, jw->second.omega_amplitude));
        dest->attitude_amplitude = nt_vec3_add(
            dest->attitude_amplitude, nt_vec3_add(jw->total.attitude_amplitude, jw->second.attitude_amplitude));
    }
    if (r == NT_OK && y_steady)
        to_state(&c, z0, y_steady);
    if (r == NT_OK && dest->present)
        r = mean_acceleration(&c, &own, z1r, z1i, &dest->mean_acceleration, err);
    if (r == NT_OK && m->control)
        dest->mean_offset = held_offset(a, c.nz, dest->mean_acceleration);
    nt_model_destroy(m);
    if (r != NT_OK) {
        memset(dest, 0, sizeof *dest);
        return r;
    }
    nt_jitter_step_and_phasor(p, dest);
    return NT_OK;
}

nt_result nt_jitter_linear_response(const nt_physics_def *p, nt_jitter_estimate *dest, nt_error *err)
{
    if (!dest)
        return nt_error_set(err, NT_ERR_INPUT, "jitter: nowhere to put the estimate (dest is NULL)");
    if (!p) {
        memset(dest, 0, sizeof *dest);
        return nt_error_set(err, NT_ERR_INPUT, "jitter: no physics (p is NULL)");
    }
    nt_jitter_estimate e;
    nt_result r = nt_linear_response_state(p, &e, NULL, err);
    if (r == NT_OK && !e.present)
        memset(&e, 0, sizeof e);
    *dest = e;
    return r;
}

void nt_linear_response_steady(const nt_model *m, double *y)
{
    /* the held state plus the whole linear response's value at t = 0 (every harmonic, every
     * wheel, the wheel speeds' and the sphere's share included) */
    nt_jitter_estimate e;
    double ys[NT_STATE_MAX];
    if (nt_linear_response_state(&m->physics, &e, ys, NULL) != NT_OK)
        return;
    const nt_state_layout *l = &m->lay;
    for (int i = 0; i < 4; i++)
        y[l->q + i] = ys[l->q + i];
    for (int i = 0; i < 3; i++)
        y[l->omega + i] = ys[l->omega + i];
    for (int k = 0; k < m->nw; k++)
        y[l->wheel_speed + k] = ys[l->wheel_speed + k];
    if (l->damper >= 0)
        for (int i = 0; i < 3; i++)
            y[l->damper + i] = ys[l->damper + i];
}
