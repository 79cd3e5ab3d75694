/* nutate — the Lyapunov attitude controller: inertial or orbital (LVLH) stabilisation by the wheels.
 *
 * Law. The controller tracks a reference attitude q_r(t) (body to inertial) turning at the
 * reference rate omega_r (body axes): for target_frame = inertial q_r = target and omega_r = 0;
 * for lvlh q_r = q_L(t) ⊗ target, q_L the LVLH frame of the orbit (nt_orbit_lvlh_quat), whose
 * inertial rate is w_L = (r x v) / |r|^2, so omega_r = q* w_L q in body axes. With the error
 * quaternion q_e = q_r* ⊗ q (body relative to the reference) taken the short way (q_e,w >= 0) and
 * the rate error omega_e = omega - omega_r, the commanded torque on the hull is
 *   tau_c = -k_omega omega_e - k_q q_e,vec + omega x (J omega + h_w) + J_eff omega_r'|_B - tau_gg,
 * the last two only for lvlh: omega_r'|_B = q* w_L' q - omega x omega_r is the reference rate's
 * derivative as seen in the body, w_L' = -2 (r·v)/|r|^2 w_L on a two-body orbit (r x r'' = 0;
 * zero on a circular one), and tau_gg the gravity-gradient torque with the model's inertia.
 * The gyroscopic term cancels the gyroscopic torque. For inertial holding it changes nothing
 * in the Lyapunov argument below (it does no work), but without it fast wheels (h_w >> J omega)
 * turn the closed loop into a gyrostat whose slow precession mode decays at only
 * ~ k_omega k_q / h_w^2: for the paper's cubesat at 5000 rpm that is a ~1500 s time constant
 * instead of ~16 s. For lvlh it is needed outright: the hull turns at the orbital rate n, and
 * n |h_w| (~1e-4 N m at 5000 rpm) against k_q would hold the hull ~0.1 rad off the target.
 *
 * Why it is stable: the hull equation with the wheels eliminated (gyrostat.c) reads
 *   J_eff omega' = -omega x (J omega + h_w) - sum_k u_k e_k + tau_gg + tau_ext,
 * so the wheels put tau_w = -E u on the hull (E = [e_1 .. e_n]). Choosing u = -E^+ tau_c gives
 * tau_w = tau_c whenever E has rank 3, and the loop becomes, exactly (no linearisation),
 *   J_eff omega_e'|_B = -k_omega omega_e - k_q q_e,vec (+ tau_ext, here the damper's, if any),
 * since omega' - omega_r'|_B = omega_e'. The error quaternion obeys q_e' = 1/2 q_e ⊗ (0, omega_e)
 * (q_r' = 1/2 (0, w_L) ⊗ q_r in inertial terms gives q_e' = 1/2 q_e ⊗ (0, omega - q* w_L q)).
 * The error system in (omega_e, q_e) is therefore autonomous and the same for both frames. Take
 *   V = 1/2 omega_eᵀ J_eff omega_e + 2 k_q (1 - q_e,w) >= 0:
 * q_e,w' = -1/2 q_e,vec · omega_e, so V' = omega_e · (-k_omega omega_e - k_q q_e,vec) +
 * k_q q_e,vec · omega_e = -k_omega |omega_e|^2 <= 0. By LaSalle the motion tends to omega_e = 0,
 * and then omega_e' = 0 forces q_e,vec = 0: the reference (w > 0 branch) is asymptotically
 * stable, and the held state is an exact equilibrium: with balanced wheels the attitude error
 * against LVLH decays to the integrator's tolerance (tests/test_linear_response.c). Near it
 * the loop is J_eff alpha'' + k_omega alpha' + k_q/2 alpha = 0 (alpha = 2 q_e,vec): time
 * constants ~ J/k_omega and 2 k_omega/k_q. The wheels take the momentum the held hull must
 * shed: the total momentum is fixed in inertial space while the body turns once an orbit, so
 * the wheel speeds trade momentum sinusoidally over the orbit. In the imbalanced-wheel model
 * J_eff and J vary with the wheel angles; the feed-forward uses the nominal J_eff (its error is
 * the imbalance times omega_r', zero on a circular orbit) and the current J for tau_gg.
 * The sign flip at q_e,w < 0 makes the controller turn the short way (the quaternions q and -q
 * are one attitude).
 *
 * Mapping to the wheels: E^+ = Eᵀ (E Eᵀ)^+, the Moore-Penrose pseudo-inverse, with (E Eᵀ)^+ from
 * the symmetric eigen-decomposition (eigenvalues below 1e-9 of the largest dropped), so one or
 * two wheels get the least-squares share of the torque they can make. For three orthogonal
 * wheels E^+ = Eᵀ: u_k = -e_k · tau_c. */
#include "model.h"

void nt_control_setup(nt_model *m)
{
    nt_mat3 eet = nt_mat3_zero();
    for (int k = 0; k < m->nw; k++)
        eet = nt_mat3_add(eet, nt_mat3_outer(m->wheel_axis[k], m->wheel_axis[k]));
    nt_vec3 lam;
    nt_mat3 axes;
    nt_inertia_principal(eet, &lam, &axes);
    double lmax = fmax(fabs(lam.x), fmax(fabs(lam.y), fabs(lam.z)));
    nt_mat3 pinv = nt_mat3_zero();
    for (int i = 0; i < 3; i++) {
        double l = nt_vec3_get(lam, i);
        if (lmax > 0.0 && l > 1e-9 * lmax) {
            nt_vec3 a = nt_mat3_row(axes, i);
            pinv = nt_mat3_add(pinv, nt_mat3_scale(nt_mat3_outer(a, a), 1.0 / l));
        }
    }
    for (int k = 0; k < m->nw; k++) {
        nt_vec3 row = nt_mat3_tmulv(pinv, m->wheel_axis[k]); /* e_kᵀ (E Eᵀ)^+ (symmetric) */
        m->wheel_pinv[k][0] = row.x;
        m->wheel_pinv[k][1] = row.y;
        m->wheel_pinv[k][2] = row.z;
    }
}

/* The reference at the state y: attitude (body to inertial), rate and its body-seen derivative
 * (rad/s, rad/s^2, body axes). */
static void reference(const nt_model *m, const double *y, nt_quat q, nt_vec3 omega, nt_quat *qr, nt_vec3 *wr,
                      nt_vec3 *wrd)
{
    if (!m->target_lvlh) {
        *qr = m->target;
        *wr = *wrd = nt_vec3_zero();
        return;
    }
    nt_vec3 r = nt_get3(y, m->lay.r), v = nt_get3(y, m->lay.v);
    nt_vec3 wl = nt_orbit_lvlh_rate(r, v);
    nt_vec3 wld = nt_vec3_scale(wl, -2.0 * nt_vec3_dot(r, v) / nt_vec3_dot(r, r));
    *qr = nt_quat_mul(nt_orbit_lvlh_quat(r, v), m->target);
    *wr = nt_quat_rotate_inv(q, wl);
    *wrd = nt_vec3_sub(nt_quat_rotate_inv(q, wld), nt_vec3_cross(omega, *wr));
}

void nt_control_wheel_torques(const nt_model *m, const double *y, nt_quat q, nt_vec3 omega, nt_vec3 h, nt_mat3 j,
                              double *u)
{
    q = nt_quat_normalize(q);
    nt_quat qr;
    nt_vec3 wr, wrd;
    reference(m, y, q, omega, &qr, &wr, &wrd);
    nt_quat qe = nt_quat_mul(nt_quat_conj(qr), q);
    double sign = qe.w < 0.0 ? -1.0 : 1.0;
    nt_vec3 qv = { sign * qe.x, sign * qe.y, sign * qe.z };
    nt_vec3 tau = nt_vec3_add(nt_vec3_scale(nt_vec3_sub(omega, wr), -m->k_omega), nt_vec3_scale(qv, -m->k_q));
    tau = nt_vec3_add(tau, nt_vec3_cross(omega, h));
    if (m->target_lvlh) {
        tau = nt_vec3_add(tau, nt_mat3_mulv(m->j_eff, wrd));
        if (m->gravity_gradient)
            tau = nt_vec3_sub(tau, nt_model_gg_torque(m, q, nt_get3(y, m->lay.r), j));
    }
    for (int k = 0; k < m->nw; k++)
        u[k] = -(m->wheel_pinv[k][0] * tau.x + m->wheel_pinv[k][1] * tau.y + m->wheel_pinv[k][2] * tau.z);
}

nt_quat nt_control_reference(const nt_physics_def *p, const nt_sample *s)
{
    if (!p || !s)
        return nt_quat_identity();
    nt_quat t = nt_quat_normalize(p->control.target);
    if (p->control.target_frame != NT_FRAME_LVLH || !s->has_orbit || !(nt_vec3_norm(nt_vec3_cross(s->r, s->v)) > 0.0))
        return t;
    return nt_quat_normalize(nt_quat_mul(nt_orbit_lvlh_quat(s->r, s->v), t));
}

nt_vec3 nt_control_reference_rate(const nt_physics_def *p, const nt_sample *s)
{
    if (!p || !s || p->control.target_frame != NT_FRAME_LVLH || !s->has_orbit ||
        !(nt_vec3_norm(nt_vec3_cross(s->r, s->v)) > 0.0))
        return nt_vec3_zero();
    return nt_quat_rotate_inv(s->q, nt_orbit_lvlh_rate(s->r, s->v));
}

double nt_control_transient(const nt_physics_def *p)
{
    if (!p || p->control.law != NT_CONTROL_LYAPUNOV || !(p->control.k_omega > 0.0))
        return 0.0;
    /* the loop near the reference, per principal axis: J s² + k_omega s + k_q / 2 = 0; the
     * slowest decay is the largest moment's slow root */
    nt_mass_props mp;
    nt_system_mass_props(p, &mp);
    double j = mp.principal_moments.z, c = p->control.k_omega, k = 0.5 * p->control.k_q;
    double disc = c * c - 4.0 * j * k;
    double rate = disc > 0.0 ? (c - sqrt(disc)) / (2.0 * j) : c / (2.0 * j);
    if (!(rate > 0.0)) /* k_q = 0: the attitude drifts; the rate settles in J / k_omega */
        rate = c / j;
    return 1.0 / rate;
}
