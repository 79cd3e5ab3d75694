/* nutate — spin analysis of a general body: which principal axis it spins about, and the
 * axisymmetric closed forms (analytic_axisym.c) with the transverse moment taken as the mean
 * of the other two. For an axisymmetric system the rates are exact; for an asymmetric one they
 * are the usual first estimate (the exact motion is elliptic: analytic_elliptic.c), and the
 * angles (nutation, omega angle) are always measured on the actual h and omega. */
#include "nutate/analytic.h"

#include <math.h>

/* Same "equal moments" tolerance as the precession type and the equivalent shape. */
#define EQUAL_RTOL 1e-9

nt_vec3 nt_spin_axis(const nt_mass_props *mp, nt_vec3 omega, int *index)
{
    if (!mp)
        return (nt_vec3){ 0 };
    int best = 2; /* omega = 0: the axis of the largest moment (principal rows are ascending) */
    double wn = nt_vec3_norm(omega);
    if (wn > 0.0 && isfinite(wn)) {
        /* Nearest axis: largest |cos| with omega. A strict comparison with a rounding margin
         * makes ties go to the lower index, the same way on every machine. */
        double best_c = -1.0;
        for (int i = 0; i < 3; i++) {
            double c = fabs(nt_vec3_dot(nt_mat3_row(mp->principal_axes, i), omega)) / wn;
            if (c > best_c + 1e-12) {
                best_c = c;
                best = i;
            }
        }
    }
    nt_vec3 axis = nt_vec3_normalize(nt_mat3_row(mp->principal_axes, best));
    if (nt_vec3_dot(axis, omega) < 0.0)
        axis = nt_vec3_neg(axis);
    if (index)
        *index = best;
    return axis;
}

void nt_spin_analyze(const nt_mass_props *mp, nt_vec3 omega, nt_vec3 h_wheels, nt_spin_analysis *dest)
{
    if (!mp || !dest)
        return;
    int k;
    nt_vec3 axis = nt_spin_axis(mp, omega, &k);
    double m[3] = { mp->principal_moments.x, mp->principal_moments.y, mp->principal_moments.z };
    double o1 = m[(k + 1) % 3], o2 = m[(k + 2) % 3];
    double c = m[k], a = 0.5 * (o1 + o2);

    dest->axis = axis;
    dest->axis_index = k;
    dest->axial_inertia = c;
    dest->transverse_inertia = a;
    dest->transverse_equal = fabs(o1 - o2) <= EQUAL_RTOL * fmax(fabs(o1), fabs(o2));
    dest->ratio = a > 0.0 ? c / a : NAN;
    dest->precession = nt_precession_from_moments(a, c);

    double n = nt_vec3_dot(omega, axis);
    dest->spin = n;
    dest->omega_t = nt_vec3_norm(nt_vec3_madd(omega, axis, -n));
    nt_vec3 h = nt_vec3_add(nt_mat3_mulv(mp->inertia, omega), h_wheels);
    dest->h = h;
    dest->h_norm = nt_vec3_norm(h);
    dest->energy = 0.5 * nt_vec3_dot(omega, nt_mat3_mulv(mp->inertia, omega));
    dest->nutation = dest->h_norm > 0.0 ? nt_vec3_angle(h, axis) : 0.0;
    dest->omega_angle = nt_vec3_norm(omega) > 0.0 ? nt_vec3_angle(omega, axis) : 0.0;
    /* Gyrostat with wheel momentum h_w along the axis: A omega_t' = -omega_t ((C - A) n + h_w),
     * so omega circles the axis at ((C - A) n + h_w) / A; h_w = 0 gives lambda. The spin axis
     * circles h at |h| / A with or without wheels (omega x e = h x e / A). */
    dest->body_rate = ((c - a) * n + nt_vec3_dot(h_wheels, axis)) / a;
    dest->inertial_rate = dest->h_norm / a;
}

nt_vec3 nt_wheels_momentum(const nt_physics_def *p)
{
    if (!p)
        return (nt_vec3){ 0 };
    nt_vec3 h = nt_vec3_zero();
    int nw = p->wheel_count < 0 ? 0 : (p->wheel_count > NT_MAX_WHEELS ? NT_MAX_WHEELS : p->wheel_count);
    for (int i = 0; i < nw; i++) {
        const nt_wheel_def *w = &p->wheels[i];
        h = nt_vec3_madd(h, nt_vec3_normalize(w->axis), w->axial_inertia * w->speed);
    }
    return h;
}
