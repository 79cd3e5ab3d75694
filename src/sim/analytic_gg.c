/* nutate — gravity gradient, linear theory about the LVLH frame (docs/physics.md).
 *
 * LVLH axes: 1 along-track, 2 negative orbit normal, 3 nadir. Linearised about the body's axes
 * along LVLH's (small angles, principal axes aligned), pitch (about 2) decouples:
 *   theta2'' + 3 omega_c^2 (I1 - I3)/I2 theta2 = 0,
 * stable for I1 > I3 with period 2 pi / (omega_c sqrt(3 (I1 - I3)/I2)); roll and yaw couple
 * through k1 = (I2 - I3)/I1, k3 = (I2 - I1)/I3 and are stable where k1 > k3, k1 k3 > 0,
 * 1 + 3 k1 + k1 k3 > 0 and (1 + 3 k1 + k1 k3)^2 - 16 k1 k3 > 0: the characteristic polynomial
 * s^4 + omega_c^2 (1 + 3 k1 + k1 k3) s^2 + 4 k1 k3 omega_c^4 must have two negative real roots
 * in s^2 (coefficients positive, discriminant positive); k1 > k3 is the pitch condition. */
#include "nutate/analytic.h"
#include "nutate/orbit.h"

#include <math.h>

const char *nt_gg_region_name(nt_gg_region r)
{
    switch (r) {
    case NT_GG_LAGRANGE: return "lagrange";
    case NT_GG_DEBRA_DELP: return "debra-delp";
    case NT_GG_UNSTABLE: break;
    }
    return "unstable";
}

nt_gg_region nt_gg_classify(double k1, double k3, nt_gg_conditions *cond)
{
    nt_gg_conditions c;
    double lin = 1.0 + 3.0 * k1 + k1 * k3;
    c.k1_gt_k3 = k1 > k3;
    c.product_positive = k1 * k3 > 0.0;
    c.linear_positive = lin > 0.0;
    c.discriminant_positive = lin * lin - 16.0 * k1 * k3 > 0.0;
    if (cond)
        *cond = c;
    if (!(c.k1_gt_k3 && c.product_positive && c.linear_positive && c.discriminant_positive))
        return NT_GG_UNSTABLE;
    /* k1 k3 > 0: both positive (Lagrange) or both negative (DeBra-Delp). */
    return k3 > 0.0 ? NT_GG_LAGRANGE : NT_GG_DEBRA_DELP;
}

void nt_gg_analyze(nt_mat3 inertia, nt_quat body_to_lvlh, const nt_orbit_def *orbit, nt_gg_analysis *dest)
{
    if (!orbit || !dest)
        return;
    /* I_L = R I_B R^T with v_L = R v_B. */
    nt_mat3 r = nt_quat_to_mat3(nt_quat_normalize(body_to_lvlh));
    nt_mat3 il = nt_mat3_mul(nt_mat3_mul(r, inertia), nt_mat3_transpose(r));
    dest->inertia_lvlh = il;
    double i1 = il.m[0][0], i2 = il.m[1][1], i3 = il.m[2][2];
    dest->moments = nt_vec3_make(i1, i2, i3);
    double big = fmax(fabs(i1), fmax(fabs(i2), fabs(i3)));
    double prod = fmax(fabs(il.m[0][1]), fmax(fabs(il.m[0][2]), fabs(il.m[1][2])));
    dest->misalignment = big > 0.0 ? prod / big : 0.0;

    dest->k1 = (i2 - i3) / i1;
    dest->k3 = (i2 - i1) / i3;
    dest->pitch_stable = i1 > i3;
    dest->region = nt_gg_classify(dest->k1, dest->k3, &dest->cond);
    dest->roll_yaw_stable = dest->cond.k1_gt_k3 && dest->cond.product_positive && dest->cond.linear_positive &&
                            dest->cond.discriminant_positive;

    dest->elliptic = orbit->eccentricity > 0.0;
    dest->orbital_rate = nt_orbit_mean_motion(orbit);
    if (dest->pitch_stable && i2 > 0.0 && dest->orbital_rate > 0.0) {
        dest->pitch_frequency = dest->orbital_rate * sqrt(3.0 * (i1 - i3) / i2);
        dest->pitch_period = 2.0 * NT_PI / dest->pitch_frequency;
    } else {
        dest->pitch_frequency = 0.0;
        dest->pitch_period = INFINITY;
    }
}
