/* nutate — the orbit's geometry: the LVLH frame (docs/interface.md: 3 nadir, 2 negative orbit
 * normal, 1 = 2 x 3, along-track for a circular orbit), its rate, the initial state, and the
 * orbital rate and period. The one owner of these rules: the simulation, the gravity-gradient
 * analysis, the scene and the figures call them. Owner: the sim module (src/sim/orbit.c). */
#ifndef NUTATE_ORBIT_H
#define NUTATE_ORBIT_H

#include "nutate/export.h"
#include "nutate/physics.h"
#include "nutate/vecmath.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The LVLH -> inertial rotation for inertial position r (m) and velocity v (m/s): columns of
 * R_IL are the LVLH axes in inertial components (not renormalised: a caller that composes it
 * many times may normalise it). r x v must not vanish. */
NT_API nt_quat nt_orbit_lvlh_quat(nt_vec3 r, nt_vec3 v);
/* The LVLH frame's angular velocity, inertial frame, rad/s: (r x v) / |r|^2. */
NT_API nt_vec3 nt_orbit_lvlh_rate(nt_vec3 r, nt_vec3 v);
/* Position (m) and velocity (m/s) at periapsis, t = 0: periapsis along inertial x, the orbit
 * plane tilted by the inclination about x. */
NT_API void nt_orbit_initial(const nt_orbit_def *orbit, nt_vec3 *r, nt_vec3 *v);
/* The semi-major axis a = r_p / (1 - e), m (orbit.radius is the periapsis radius). */
NT_API double nt_orbit_semi_major_axis(const nt_orbit_def *orbit);
/* The mean motion n = sqrt(mu / a^3), rad/s: the orbital rate of linear gravity-gradient
 * theory and the mean rate of an elliptic orbit; 0 without a usable orbit. */
NT_API double nt_orbit_mean_motion(const nt_orbit_def *orbit);
/* The orbital period 2 pi sqrt(a^3 / mu), s; 0 without a usable orbit (e >= 1 or mu <= 0). */
NT_API double nt_orbit_period(const nt_orbit_def *orbit);

#ifdef __cplusplus
}
#endif

#endif
