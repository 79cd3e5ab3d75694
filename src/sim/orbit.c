/* nutate — the orbit's frames: the LVLH frame of docs/interface.md and the initial state.
 *
 * Two-body motion r'' = -mu r / |r|^3 is integrated with the attitude (gyrostat.c); here are
 * only the geometric pieces. */
#include <math.h>
#include "model.h"
#include "nutate/attitude.h"
#include "nutate/orbit.h"

/* Columns of R_IL (v_I = R_IL v_L) are the LVLH axes in inertial components:
 *   o3 = -r/|r| (nadir), o2 = -(r x v)/|r x v| (negative orbit normal), o1 = o2 x o3,
 * which is along v for a circular orbit (o2 x o3 = (h x r)/(|h||r|) = v_perp / |v_perp|). */
nt_quat nt_orbit_lvlh_quat(nt_vec3 r, nt_vec3 v)
{
    nt_vec3 o3 = nt_vec3_neg(nt_vec3_normalize(r));
    nt_vec3 o2 = nt_vec3_neg(nt_vec3_normalize(nt_vec3_cross(r, v)));
    nt_vec3 o1 = nt_vec3_cross(o2, o3);
    nt_mat3 m = { { { o1.x, o2.x, o3.x }, { o1.y, o2.y, o3.y }, { o1.z, o2.z, o3.z } } };
    return nt_quat_from_mat3(m);
}

/* The LVLH frame turns about the orbit normal n = (r x v)/|r x v| at the true anomaly's rate
 * dnu/dt = |r x v| / |r|^2 (two-body: the normal is fixed, and o3 follows r). Exact for
 * elliptic orbits too. Inertial frame, rad/s: omega_L = (r x v) / |r|^2. */
nt_vec3 nt_orbit_lvlh_rate(nt_vec3 r, nt_vec3 v)
{
    return nt_vec3_scale(nt_vec3_cross(r, v), 1.0 / nt_vec3_dot(r, r));
}

/* At periapsis r = r_p x̂ and v is normal to it with the vis-viva speed
 * |v| = sqrt(mu (1 + e) / r_p), in the plane tilted by i about x̂: v̂ = (0, cos i, sin i),
 * so the orbit normal is (0, -sin i, cos i) (z for i = 0: prograde about inertial z). */
void nt_orbit_initial(const nt_orbit_def *orbit, nt_vec3 *r, nt_vec3 *v)
{
    if (!orbit || !r || !v)
        return;
    double rp = orbit->radius;
    double speed = sqrt(orbit->mu * (1.0 + orbit->eccentricity) / rp);
    *r = nt_vec3_make(rp, 0.0, 0.0);
    *v = nt_vec3_make(0.0, speed * cos(orbit->inclination), speed * sin(orbit->inclination));
}

/* Kepler's third law. Every orbit a scenario can describe is elliptic or circular (0 <= e < 1,
 * validated): a from the periapsis radius. */
double nt_orbit_semi_major_axis(const nt_orbit_def *orbit)
{
    if (!orbit)
        return NAN;
    double e = orbit->eccentricity;
    return e > 0.0 && e < 1.0 ? orbit->radius / (1.0 - e) : orbit->radius;
}

double nt_orbit_mean_motion(const nt_orbit_def *orbit)
{
    if (!orbit)
        return NAN;
    double a = nt_orbit_semi_major_axis(orbit);
    return a > 0.0 && orbit->mu > 0.0 ? sqrt(orbit->mu / (a * a * a)) : 0.0;
}

double nt_orbit_period(const nt_orbit_def *orbit)
{
    if (!orbit)
        return NAN;
    if (!(orbit->mu > 0.0) || !(orbit->eccentricity < 1.0))
        return 0.0;
    double a = nt_orbit_semi_major_axis(orbit);
    return 2.0 * NT_PI * sqrt(a * a * a / orbit->mu);
}
