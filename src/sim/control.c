/* nutate — the Lyapunov attitude controller (inertial stabilisation by the wheels).
 *
 * Law. With the error quaternion q_e = target* ⊗ q (body relative to the target) taken the
 * short way (q_e,w >= 0), the commanded torque on the hull is
 *   tau_c = -k_omega omega - k_q q_e,vec + omega x (J omega + h_w).
 * The last term cancels the gyroscopic torque. It changes nothing in the Lyapunov argument
 * below (it does no work), but without it fast wheels (h_w >> J omega) turn the closed loop
 * into a gyrostat whose slow precession mode decays at only ~ k_omega k_q / h_w^2: for the
 * paper's cubesat at 5000 rpm that is a ~1500 s time constant instead of ~16 s.
 * Why it is stable: the hull equation with the wheels eliminated (gyrostat.c) reads
 *   J_eff omega' = -omega x (J omega + h_w) - sum_k u_k e_k + tau_ext,
 * so the wheels put tau_w = -E u on the hull (E = [e_1 .. e_n]). Choosing u = -E^+ tau_c gives
 * tau_w = tau_c whenever E has rank 3. Take V = 1/2 omegaᵀ J_eff omega + 2 k_q (1 - q_e,w) >= 0:
 * since q_e' = 1/2 q_e ⊗ (0, omega), q_e,w' = -1/2 q_e,vec · omega and
 *   V' = omega · (-omega x (...) + tau_c) + k_q q_e,vec · omega = -k_omega |omega|^2 <= 0
 * (the gyroscopic terms do no work; with the compensation the loop is J_eff omega' =
 * -k_omega omega - k_q q_e,vec, the rigid body's). By LaSalle the motion tends to omega = 0, and then
 * omega' = 0 forces q_e,vec = 0: the target attitude (w > 0 branch) is asymptotically stable.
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

void nt_control_wheel_torques(const nt_model *m, nt_quat q, nt_vec3 omega, nt_vec3 h, double *u)
{
    nt_quat qe = nt_quat_mul(nt_quat_conj(m->target), nt_quat_normalize(q));
    double sign = qe.w < 0.0 ? -1.0 : 1.0;
    nt_vec3 qv = { sign * qe.x, sign * qe.y, sign * qe.z };
    nt_vec3 tau = nt_vec3_add(nt_vec3_scale(omega, -m->k_omega), nt_vec3_scale(qv, -m->k_q));
    tau = nt_vec3_add(tau, nt_vec3_cross(omega, h));
    for (int k = 0; k < m->nw; k++)
        u[k] = -(m->wheel_pinv[k][0] * tau.x + m->wheel_pinv[k][1] * tau.y + m->wheel_pinv[k][2] * tau.z);
}
