/* nutate — torque-free axisymmetric body: the closed forms of docs/physics.md.
 *
 * With A = B (transverse) and C (axial, body z), Euler's equations give n = omega_z constant
 * and, for omega_x + i omega_y, the rotation at lambda = (C - A)/A n: omega traces the body cone
 * about e_z at the half-angle gamma, tan gamma = omega_t / n. h = (A omega_x, A omega_y, C n) is
 * fixed in inertial space; e_z makes the angle theta with it, tan theta = A omega_t / (C n), and
 * circles it at phi' = |h| / A (omega = phi' h/|h| + psi' e_z with psi' = -lambda: the z part
 * gives phi' cos theta - lambda = C n/A - (C - A) n/A = n). omega lies in the plane of e_z and
 * h, at gamma from e_z and theta from it for h, so the space cone's half-angle is |gamma - theta|.
 * C > A: gamma > theta, retrograde; C < A: gamma < theta, direct. */
#include "nutate/analytic.h"

#include <math.h>

/* "Equal moments" for the precession type: the same 1e-9 relative tolerance as an
 * axisymmetric body everywhere else (nt_body_equivalent_shape). */
#define EQUAL_RTOL 1e-9

const char *nt_precession_name(nt_precession p)
{
    switch (p) {
    case NT_PRECESSION_DIRECT: return "direct";
    case NT_PRECESSION_RETROGRADE: return "retrograde";
    case NT_PRECESSION_NONE: break;
    }
    return "none";
}

nt_precession nt_precession_from_moments(double transverse, double axial)
{
    if (fabs(axial - transverse) <= EQUAL_RTOL * fmax(fabs(axial), fabs(transverse)))
        return NT_PRECESSION_NONE;
    return axial > transverse ? NT_PRECESSION_RETROGRADE : NT_PRECESSION_DIRECT;
}

/* Per unit mass: solid cylinder C = r^2/2, A = (3 r^2 + l^2)/12, so C > A iff l^2 < 3 r^2;
 * thin shell C = r^2, A = r^2/2 + l^2/12, so C > A iff l^2 < 6 r^2. */
nt_precession nt_shape_precession(nt_shape shape, double radius, double length)
{
    double r2 = radius * radius, l2 = length * length;
    switch (shape) {
    case NT_SHAPE_CYLINDER: return nt_precession_from_moments((3.0 * r2 + l2) / 12.0, 0.5 * r2);
    case NT_SHAPE_SHELL: return nt_precession_from_moments(0.5 * r2 + l2 / 12.0, r2);
    case NT_SHAPE_SPHERE:
    case NT_SHAPE_BOX:
    case NT_SHAPE_AUTO: break;
    }
    return NT_PRECESSION_NONE;
}

double nt_shape_critical_aspect(nt_shape shape)
{
    switch (shape) {
    case NT_SHAPE_CYLINDER: return sqrt(3.0);
    case NT_SHAPE_SHELL: return sqrt(6.0);
    case NT_SHAPE_SPHERE:
    case NT_SHAPE_BOX:
    case NT_SHAPE_AUTO: break;
    }
    return 0.0;
}

void nt_axisym_analyze(double a, double c, nt_vec3 omega, nt_axisym_motion *dest)
{
    if (!dest)
        return;
    double n = omega.z;
    double wt = hypot(omega.x, omega.y);
    dest->spin = n;
    dest->omega_t = wt;
    dest->body_rate = (c - a) / a * n;
    dest->h = hypot(a * wt, c * n);
    dest->precession_rate = dest->h / a;
    /* atan2 keeps the angles right for n <= 0 too (spin against e_z: angles past 90 deg). */
    dest->nutation = atan2(a * wt, c * n);
    dest->gamma = atan2(wt, n);
    dest->body_cone = dest->gamma;
    dest->space_cone = fabs(dest->gamma - dest->nutation);
    dest->type = nt_precession_from_moments(a, c);
}
