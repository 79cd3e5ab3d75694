/* nutate — the gyrostat model: a rigid hull with balanced reaction wheels, a viscous spherical
 * damper, two-body orbital motion of the system CM, the gravity-gradient torque and the
 * Lyapunov controller. Every vector below is in body components unless it says inertial.
 *
 * Derivation (about the system CM, which is fixed in the hull since balanced wheels and the
 * centred damper sphere do not move mass relative to it).
 *
 * Parts. J_rigid: the inertia of hull + wheels as if the wheels were frozen to the hull (the
 * whole system's tensor from nt_system_mass_props minus the damper sphere's J_d E). Wheel k,
 * axisymmetric about e_k with axial moment Ia_k, turns at Omega_k relative to the hull, so its
 * absolute axial rate is e_k·omega + Omega_k. The sphere (scalar J_d, centred) turns at its own
 * absolute rate omega_s.
 *
 * Angular momentum:  H = J_rigid omega + h_w + J_d omega_s,   h_w = sum_k Ia_k Omega_k e_k.
 *
 * Hull + wheels (everything but the sphere), d/dt|inertial = d/dt|body + omega x:
 *   J_rigid omega' + sum_k Ia_k Omega_k' e_k = -omega x (J_rigid omega + h_w) + tau_ext + tau_d,
 * with the damper's viscous torque on the hull tau_d = c (omega_s - omega).
 * Wheel k alone, axial component of its Euler equation about its own CM: with
 * h_k = It_k (omega - (e_k·omega) e_k) + Ia_k (e_k·omega + Omega_k) e_k and e_k fixed in the
 * body, e_k·(omega x h_k) = It_k e_k·(omega x omega) ... = 0, hence
 *   Ia_k (e_k·omega' + Omega_k') = u_k,   u_k = motor_k + control_k - friction_k Omega_k.
 * (The gravity-gradient torque on an axisymmetric wheel about its own axis is zero too.)
 * Sphere: J_d (omega_s' + omega x omega_s) = -tau_d (only the viscous torque acts on it).
 *
 * Solving the coupled linear system. From the wheel rows Omega_k' = u_k/Ia_k - e_k·omega';
 * substituting into the first row,
 *   J_eff omega' = -omega x (J_rigid omega + h_w) - sum_k u_k e_k + tau_ext + tau_d,
 *   J_eff = J_rigid - sum_k Ia_k e_k e_kᵀ
 * (the inertia with the wheels' axial moments taken out: positive definite, constant), whose
 * inverse is precomputed once: the whole "factorisation" of the (3 + n) x (3 + n) system.
 *
 * Kinetic energy relative to the CM:
 *   T = 1/2 omegaᵀ J_eff omega + sum_k 1/2 Ia_k (e_k·omega + Omega_k)^2 + 1/2 J_d |omega_s|^2,
 * and from the equations T' = sum_k u_k Omega_k - c |omega_s - omega|^2 + omega·tau_ext: the
 * state carries both integrals (work, loss) so tests can close the energy balance.
 *
 * Kinematics: q' = 1/2 q ⊗ (0, omega), integrated unconstrained (the exact flow keeps |q| = 1;
 * the integrator's error control keeps the drift at the tolerance); q is normalised wherever it
 * rotates a vector and in every sample. Renormalising after each step was not chosen: it would
 * make the state jump between a step's end and the dense output built from it.
 *
 * Orbit: r' = v, v' = -mu r / |r|^3 (the system's CM; the attitude's effect on the orbit is
 * of order (size/r)^2 and left out). Gravity gradient on the whole system, to first order in
 * size/r: tau_gg = 3 mu / |r|^3 o3 x (J o3), o3 the unit nadir vector -r/|r| in body axes (the
 * damper sphere, isotropic, feels none; J_rigid gives the same torque as the full J).
 *
 * Step size: balanced wheels need no max_step however fast they spin. Their angle appears in
 * no right-hand side (it is a quadrature, theta_k' = Omega_k) and their speed enters only
 * through h_w, which changes as slowly as the hull's motion; the step is set by the hull. An
 * imbalanced wheel forces the hull at Omega_k, and only then must the step resolve it. */
#include <string.h>

#include "model.h"
#include "nutate/attitude.h"

void nt_gyrostat_setup(nt_model *m)
{
    const nt_physics_def *p = &m->physics;
    m->nw = p->wheel_count;
    m->j_rigid = m->mp.inertia;
    m->has_damper = p->damper.enabled;
    if (m->has_damper) {
        m->damper_j = p->damper.inertia;
        m->damper_c = p->damper.damping;
        for (int i = 0; i < 3; i++)
            m->j_rigid.m[i][i] -= m->damper_j;
    }
    nt_mat3 j_eff = m->j_rigid;
    for (int k = 0; k < m->nw; k++) {
        const nt_wheel_def *w = &p->wheels[k];
        m->wheel_axis[k] = nt_vec3_normalize(w->axis);
        m->wheel_ia[k] = w->axial_inertia;
        m->wheel_friction[k] = w->friction;
        m->wheel_motor[k] = w->motor_torque;
        j_eff = nt_mat3_add(j_eff, nt_mat3_scale(nt_mat3_outer(m->wheel_axis[k], m->wheel_axis[k]), -w->axial_inertia));
    }
    m->j_eff = j_eff;
    nt_mat3_inverse(j_eff, &m->j_eff_inv);
    m->has_orbit = p->orbit.enabled;
    m->gravity_gradient = p->orbit.enabled && p->orbit.gravity_gradient;
    m->mu = p->orbit.mu;
    m->control = p->control.law == NT_CONTROL_LYAPUNOV && m->nw > 0;
    m->k_omega = p->control.k_omega;
    m->k_q = p->control.k_q;
    m->target = nt_quat_normalize(p->control.target);
    m->target_lvlh = m->control && m->has_orbit && p->control.target_frame == NT_FRAME_LVLH;
    if (m->control)
        nt_control_setup(m);

    nt_state_layout *l = &m->lay;
    int n = 0;
    l->q = n;
    n += 4;
    l->omega = n;
    n += 3;
    l->wheel_speed = l->wheel_angle = l->damper = l->r = l->v = l->work = l->loss = -1;
    if (m->nw > 0) {
        l->wheel_speed = n;
        n += m->nw;
        l->wheel_angle = n;
        n += m->nw;
    }
    if (m->has_damper) {
        l->damper = n;
        n += 3;
    }
    if (m->has_orbit) {
        l->r = n;
        n += 3;
        l->v = n;
        n += 3;
    }
    if (m->nw > 0) {
        l->work = n;
        n += 1;
    }
    if (m->has_damper) {
        l->loss = n;
        n += 1;
    }
    l->n = n;
    m->rhs = nt_gyrostat_rhs;
    m->observe = nt_gyrostat_observe;
}

#define get3 nt_get3
#define put3 nt_put3

/* Internal torque on each wheel's axis, N m: motor + control - friction Omega. */
static void wheel_torques(const nt_model *m, const double *y, nt_quat q, nt_vec3 omega, nt_vec3 h, double *u)
{
    if (m->control)
        nt_control_wheel_torques(m, y, q, omega, h, m->j_rigid, u);
    else
        for (int k = 0; k < m->nw; k++)
            u[k] = 0.0;
    for (int k = 0; k < m->nw; k++)
        u[k] += m->wheel_motor[k] - m->wheel_friction[k] * y[m->lay.wheel_speed + k];
}

nt_vec3 nt_model_gg_torque(const nt_model *m, nt_quat q, nt_vec3 r, nt_mat3 j)
{
    double rr = nt_vec3_norm(r);
    nt_vec3 o3 = nt_quat_rotate_inv(nt_quat_normalize(q), nt_vec3_scale(r, -1.0 / rr));
    return nt_vec3_scale(nt_vec3_cross(o3, nt_mat3_mulv(j, o3)), 3.0 * m->mu / (rr * rr * rr));
}

nt_vec3 nt_model_shared_rhs(const nt_model *m, const double *y, nt_quat q, nt_vec3 w, nt_mat3 j, double *dy)
{
    const nt_state_layout *l = &m->lay;
    nt_quat qd = nt_quat_mul(q, (nt_quat){ 0.0, w.x, w.y, w.z });
    dy[l->q] = 0.5 * qd.w;
    dy[l->q + 1] = 0.5 * qd.x;
    dy[l->q + 2] = 0.5 * qd.y;
    dy[l->q + 3] = 0.5 * qd.z;
    nt_vec3 tau = nt_vec3_zero();
    if (m->has_damper) {
        nt_vec3 ws = get3(y, l->damper);
        nt_vec3 slip = nt_vec3_sub(ws, w);
        nt_vec3 td = nt_vec3_scale(slip, m->damper_c);
        tau = nt_vec3_add(tau, td);
        put3(dy, l->damper, nt_vec3_sub(nt_vec3_scale(td, -1.0 / m->damper_j), nt_vec3_cross(w, ws)));
        dy[l->loss] = m->damper_c * nt_vec3_dot(slip, slip);
    }
    if (m->has_orbit) {
        nt_vec3 r = get3(y, l->r);
        double rr = nt_vec3_norm(r);
        double k = m->mu / (rr * rr * rr);
        put3(dy, l->r, get3(y, l->v));
        put3(dy, l->v, nt_vec3_scale(r, -k));
        if (m->gravity_gradient)
            tau = nt_vec3_add(tau, nt_model_gg_torque(m, q, r, j));
    }
    return tau;
}

void nt_gyrostat_rhs(double t, const double *y, double *dy, void *model)
{
    (void)t;
    const nt_model *m = model;
    const nt_state_layout *l = &m->lay;
    nt_quat q = { y[l->q], y[l->q + 1], y[l->q + 2], y[l->q + 3] };
    nt_vec3 w = get3(y, l->omega);

    nt_vec3 h = nt_mat3_mulv(m->j_rigid, w); /* hull + wheels, N m s */
    nt_vec3 tau = nt_vec3_zero();
    double u[NT_MAX_WHEELS];
    if (m->nw > 0) {
        for (int k = 0; k < m->nw; k++)
            h = nt_vec3_madd(h, m->wheel_axis[k], m->wheel_ia[k] * y[l->wheel_speed + k]);
        wheel_torques(m, y, q, w, h, u);
        double power = 0.0;
        for (int k = 0; k < m->nw; k++) {
            double om = y[l->wheel_speed + k];
            tau = nt_vec3_madd(tau, m->wheel_axis[k], -u[k]);
            dy[l->wheel_angle + k] = om;
            power += u[k] * om;
        }
        dy[l->work] = power;
    }
    tau = nt_vec3_sub(tau, nt_vec3_cross(w, h));
    tau = nt_vec3_add(tau, nt_model_shared_rhs(m, y, q, w, m->j_rigid, dy));
    nt_vec3 wd = nt_mat3_mulv(m->j_eff_inv, tau);
    put3(dy, l->omega, wd);
    for (int k = 0; k < m->nw; k++)
        dy[l->wheel_speed + k] = u[k] / m->wheel_ia[k] - nt_vec3_dot(m->wheel_axis[k], wd);
}

void nt_model_shared_observe(const nt_model *m, double t, const double *y, nt_vec3 h, double energy, nt_sample *s)
{
    const nt_state_layout *l = &m->lay;
    s->t = t;
    s->q = nt_quat_normalize((nt_quat){ y[l->q], y[l->q + 1], y[l->q + 2], y[l->q + 3] });
    s->omega = get3(y, l->omega);
    s->wheel_count = m->nw;
    for (int k = 0; k < m->nw; k++) {
        s->wheel_speed[k] = y[l->wheel_speed + k];
        s->wheel_angle[k] = y[l->wheel_angle + k];
    }
    if (m->nw > 0)
        s->wheel_work = y[l->work];
    if (m->has_damper) {
        nt_vec3 ws = get3(y, l->damper);
        h = nt_vec3_madd(h, ws, m->damper_j);
        energy += 0.5 * m->damper_j * nt_vec3_dot(ws, ws);
        s->damper_loss = y[l->loss];
    }
    s->h = nt_quat_rotate(s->q, h);
    s->energy = energy;
    nt_vec3 spin = nt_quat_rotate(s->q, m->spin_axis);
    s->nutation = nt_vec3_norm(s->h) > 0.0 ? nt_vec3_angle(s->h, spin) : 0.0;
    if (m->has_orbit) {
        s->has_orbit = true;
        s->r = get3(y, l->r);
        s->v = get3(y, l->v);
        s->p = nt_vec3_scale(s->v, m->mp.mass);
        nt_quat q_il = nt_orbit_lvlh_quat(s->r, s->v);
        nt_euler_seq seq123 = { 0, 1, 2 };
        s->rpy = nt_euler_from_quat(seq123, nt_quat_mul(nt_quat_conj(q_il), s->q));
    }
}

void nt_gyrostat_observe(const nt_model *m, double t, const double *y, nt_sample *s)
{
    const nt_state_layout *l = &m->lay;
    memset(s, 0, sizeof *s);
    nt_vec3 w = get3(y, l->omega);
    nt_vec3 jw = nt_mat3_mulv(m->j_rigid, w);
    nt_vec3 h = jw;
    double energy = 0.5 * nt_vec3_dot(w, jw);
    for (int k = 0; k < m->nw; k++) {
        double om = y[l->wheel_speed + k];
        double ew = nt_vec3_dot(m->wheel_axis[k], w);
        h = nt_vec3_madd(h, m->wheel_axis[k], m->wheel_ia[k] * om);
        /* 1/2 Ia (e·w + Omega)^2 replaces the frozen-wheel 1/2 Ia (e·w)^2 inside 1/2 wᵀ J_rigid w */
        energy += 0.5 * m->wheel_ia[k] * ((ew + om) * (ew + om) - ew * ew);
    }
    nt_model_shared_observe(m, t, y, h, energy, s);
    s->hull_cm = nt_quat_rotate(s->q, nt_vec3_neg(m->mp.cm)); /* fixed in the body: balanced wheels */
}
