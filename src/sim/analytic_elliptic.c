/* nutate — the torque-free asymmetric body in closed form (Landau & Lifshitz, Mechanics, §37).
 *
 * Principal moments I1 < I2 < I3, invariants h^2 and 2T. For h^2 > 2T I2 (the polhode circles
 * axis 3):
 *   omega1 = sqrt((2T I3 - h^2) / (I1 (I3 - I1))) cn u
 *   omega2 = sqrt((2T I3 - h^2) / (I2 (I3 - I2))) sn u
 *   omega3 = sqrt((h^2 - 2T I1) / (I3 (I3 - I1))) dn u
 *   u = t sqrt((I3 - I2)(h^2 - 2T I1) / (I1 I2 I3)) + u0,
 *   k^2 = (I2 - I1)(2T I3 - h^2) / ((I3 - I2)(h^2 - 2T I1)),
 * and omega's period is 4 K(k^2) / rate. For h^2 < 2T I2 (around axis 1) the same formulas hold
 * with the indices 1 and 3 exchanged: every ratio above keeps its sign because numerator and
 * denominator both change sign. Signs: substituting into Euler's equations
 * (I1 omega1' = (I2 - I3) omega2 omega3, ...) with cn' = -sn dn, sn' = cn dn, dn' = -k^2 sn cn
 * requires s1 s2 s3 = +1 for the components' signs, in both cases.
 *
 * The differences 2T I_c - h^2 = sum_i I_i (I_c - I_i) omega_i^2 and h^2 - 2T I_a =
 * sum_i I_i (I_i - I_a) omega_i^2 are formed from omega directly when it is known: no
 * cancellation, so a nearly pure spin keeps its small amplitudes accurate. */
#include "nutate/analytic.h"

#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_mode.h>
#include <gsl/gsl_sf_ellint.h>
#include <gsl/gsl_sf_elljac.h>

#include "nutate/attitude.h"
#include "gsl_quiet.h"

/* Moments equal within 1e-12 relative: treated as exactly equal (an axisymmetric or spherical
 * body, whose k^2 is 0 or whose motion is steady); h^2 within 1e-12 relative of 2T I2: on the
 * separatrix. Both are ~1e4 ulps: rounding in the inputs stays inside, a real difference out. */
#define MOMENT_RTOL 1e-12
#define SEPARATRIX_RTOL 1e-12

const char *nt_polhode_kind_name(nt_polhode_kind k)
{
    switch (k) {
    case NT_POLHODE_MINOR: return "minor";
    case NT_POLHODE_MAJOR: return "major";
    case NT_POLHODE_SEPARATRIX: return "separatrix";
    case NT_POLHODE_STEADY: break;
    }
    return "steady";
}

/* The state-independent part. d_major = 2T I3 - h^2 >= 0, d_minor = h^2 - 2T I1 >= 0,
 * d_mid = h^2 - 2T I2 (any sign). */
static void setup(nt_elliptic_motion *m, double d_major, double d_minor, double d_mid)
{
    const double *I = m->moments;
    double scale = fmax(fabs(m->h2), 1e-300);
    m->k2 = 0.0;
    m->quarter = 0.5 * NT_PI;
    m->rate = 0.0;
    m->u0 = 0.0;
    m->period = 0.0;
    for (int i = 0; i < 3; i++) {
        m->amp[i] = 0.0;
        m->sign[i] = 1.0;
    }
    if (I[2] - I[0] <= MOMENT_RTOL * I[2]) {
        m->kind = NT_POLHODE_STEADY;
        return;
    }
    if (I[1] - I[0] <= MOMENT_RTOL * I[2])
        m->kind = NT_POLHODE_MAJOR; /* I1 = I2: k^2 = 0, circles axis 3 */
    else if (I[2] - I[1] <= MOMENT_RTOL * I[2])
        m->kind = NT_POLHODE_MINOR; /* I2 = I3: circles axis 1 */
    else if (fabs(d_mid) <= SEPARATRIX_RTOL * scale)
        m->kind = NT_POLHODE_SEPARATRIX;
    else
        m->kind = d_mid > 0.0 ? NT_POLHODE_MAJOR : NT_POLHODE_MINOR;

    /* (a, b, c): the cn, sn and dn axes. dc = 2T I_c - h^2 and da = h^2 - 2T I_a, with the
     * signs they have for that choice (both negative for MINOR). */
    int a = m->kind == NT_POLHODE_MINOR ? 2 : 0, b = 1, c = 2 - a;
    double dc = a == 0 ? d_major : -d_minor;
    double da = a == 0 ? d_minor : -d_major;
    m->cn_axis = a;
    m->dn_axis = c;
    double ia = I[a], ib = I[b], ic = I[c];
    m->amp[a] = sqrt(fmax(0.0, dc / (ia * (ic - ia))));
    m->amp[b] = sqrt(fmax(0.0, dc / (ib * (ic - ib))));
    m->amp[c] = sqrt(fmax(0.0, da / (ic * (ic - ia))));
    m->rate = sqrt(fmax(0.0, (ic - ib) * da / (I[0] * I[1] * I[2])));
    if (!(m->rate > 0.0)) {
        m->kind = NT_POLHODE_STEADY;
        return;
    }
    if (m->kind == NT_POLHODE_SEPARATRIX) {
        m->k2 = 1.0;
        m->quarter = INFINITY;
        m->period = INFINITY;
        return;
    }
    /* k^2 -> 1 as h^2 -> 2T I2: 1 - k^2 = (I_c - I_a)(h^2 - 2T I2) / ((I_c - I_b) da). */
    double k2 = (ib - ia) * dc / ((ic - ib) * da);
    m->k2 = fmin(1.0, fmax(0.0, k2));
    double k = sqrt(m->k2);
    if (!(k < 1.0)) {
        m->kind = NT_POLHODE_SEPARATRIX;
        m->k2 = 1.0;
        m->quarter = INFINITY;
        m->period = INFINITY;
        return;
    }
    nt_gsl_quiet();
    m->quarter = gsl_sf_ellint_Kcomp(k, GSL_PREC_DOUBLE);
    m->period = 4.0 * m->quarter / m->rate;
}

static void sort_moments(nt_vec3 moments, double out[3])
{
    out[0] = moments.x;
    out[1] = moments.y;
    out[2] = moments.z;
    for (int i = 1; i < 3; i++)
        for (int j = i; j > 0 && out[j] < out[j - 1]; j--) {
            double t = out[j];
            out[j] = out[j - 1];
            out[j - 1] = t;
        }
}

nt_result nt_elliptic_from_invariants(nt_vec3 moments, double h2, double two_t, nt_elliptic_motion *dest, nt_error *err)
{
    if (!dest)
        return nt_error_set(err, NT_ERR_INPUT, "nt_elliptic_from_invariants: %s is NULL", "dest");
    memset(dest, 0, sizeof *dest);
    double I[3];
    sort_moments(moments, I);
    if (!(I[0] > 0.0) || !isfinite(I[2]))
        return nt_error_set(err, NT_ERR_INPUT, "elliptic solution: moments must be positive");
    if (!(two_t >= 0.0) || !(h2 >= 0.0) || !isfinite(h2) || !isfinite(two_t))
        return nt_error_set(err, NT_ERR_INPUT, "elliptic solution: h^2 and 2T must be finite and >= 0");
    /* h^2 = sum I_i^2 w_i^2 and 2T = sum I_i w_i^2 force 2T I1 <= h^2 <= 2T I3. */
    double tol = 1e-12 * h2;
    if (h2 < two_t * I[0] - tol || h2 > two_t * I[2] + tol)
        return nt_error_set(err, NT_ERR_INPUT,
                            "elliptic solution: no motion has h^2 = %g and 2T = %g (need 2T I1 <= h^2 <= 2T I3)", h2,
                            two_t);
    for (int i = 0; i < 3; i++)
        dest->moments[i] = I[i];
    dest->axes = nt_mat3_identity();
    dest->h2 = h2;
    dest->two_t = two_t;
    setup(dest, two_t * I[2] - h2, h2 - two_t * I[0], h2 - two_t * I[1]);
    if (dest->kind != NT_POLHODE_STEADY) {
        /* u0 = 0: omega_a = amp_a, omega_2 = 0, omega_c = amp_c at t = 0. */
        dest->omega0 = nt_elliptic_omega(dest, 0.0);
    } else {
        /* Steady: spin about one axis with these invariants (the largest moment's when h^2 =
         * 2T I3, otherwise about axis 1 or 2). */
        int ax = fabs(h2 - two_t * I[2]) <= tol ? 2 : (fabs(h2 - two_t * I[1]) <= tol ? 1 : 0);
        dest->omega0 = nt_vec3_zero();
        nt_vec3_set(&dest->omega0, ax, two_t > 0.0 ? sqrt(two_t / I[ax]) : 0.0);
    }
    return NT_OK;
}

/* Incomplete F(phi | m) for any phi in (-pi, pi], from GSL's on [-pi/2, pi/2] and
 * am(2K - u) = pi - am(u), am(u - 2K) = am(u) - pi. */
static double ellint_f(double phi, double k, double big_k)
{
    nt_gsl_quiet();
    if (phi > 0.5 * NT_PI)
        return 2.0 * big_k - gsl_sf_ellint_F(NT_PI - phi, k, GSL_PREC_DOUBLE);
    if (phi < -0.5 * NT_PI)
        return -2.0 * big_k + gsl_sf_ellint_F(NT_PI + phi, k, GSL_PREC_DOUBLE);
    return gsl_sf_ellint_F(phi, k, GSL_PREC_DOUBLE);
}

nt_result nt_elliptic_from_state(nt_mat3 inertia, nt_vec3 omega, nt_elliptic_motion *dest, nt_error *err)
{
    if (!dest)
        return nt_error_set(err, NT_ERR_INPUT, "nt_elliptic_from_state: %s is NULL", "dest");
    memset(dest, 0, sizeof *dest);
    nt_vec3 mom;
    nt_mat3 axes;
    nt_inertia_principal(inertia, &mom, &axes);
    if (!(mom.x > 0.0) || !isfinite(mom.z))
        return nt_error_set(err, NT_ERR_INPUT, "elliptic solution: inertia not positive definite");
    double wn = nt_vec3_norm(omega);
    if (!isfinite(wn))
        return nt_error_set(err, NT_ERR_INPUT, "elliptic solution: omega not finite");
    double I[3] = { mom.x, mom.y, mom.z };
    nt_vec3 wp = nt_mat3_mulv(axes, omega); /* components along the principal rows */
    double w[3] = { wp.x, wp.y, wp.z };
    for (int i = 0; i < 3; i++)
        dest->moments[i] = I[i];
    dest->axes = axes;
    dest->omega0 = wp;
    double h2 = 0.0, two_t = 0.0, d_major = 0.0, d_minor = 0.0, d_mid = 0.0;
    for (int i = 0; i < 3; i++) {
        double e = I[i] * w[i] * w[i];
        h2 += I[i] * e;
        two_t += e;
        d_major += (I[2] - I[i]) * e;
        d_minor += (I[i] - I[0]) * e;
        d_mid += (I[i] - I[1]) * e;
    }
    dest->h2 = h2;
    dest->two_t = two_t;
    setup(dest, d_major, d_minor, d_mid);
    if (dest->kind == NT_POLHODE_STEADY)
        return NT_OK;

    int a = dest->cn_axis, c = dest->dn_axis;
    /* dn > 0 (k < 1) fixes omega_c's sign; s_a = +1 then, and s_2 = s_a s_c. On the
     * separatrix cn = dn = sech > 0 too, so omega_a's sign is its own. */
    dest->sign[c] = w[c] < 0.0 ? -1.0 : 1.0;
    dest->sign[a] = dest->kind == NT_POLHODE_SEPARATRIX && w[a] < 0.0 ? -1.0 : 1.0;
    dest->sign[1] = dest->sign[a] * dest->sign[c];
    double y = dest->amp[1] > 0.0 ? dest->sign[1] * w[1] / dest->amp[1] : 0.0; /* sn u0 */
    double x = dest->amp[a] > 0.0 ? dest->sign[a] * w[a] / dest->amp[a] : 1.0; /* cn u0 */
    if (dest->kind == NT_POLHODE_SEPARATRIX) {
        /* sn = tanh u, cn = dn = sech u. |sn| = 1 is the unstable equilibrium: omega along
         * axis 2, steady (until perturbed). */
        if (!(fabs(y) < 1.0)) {
            dest->kind = NT_POLHODE_STEADY;
            dest->period = 0.0;
            return NT_OK;
        }
        dest->u0 = atanh(y);
        return NT_OK;
    }
    double phi = atan2(y, x);
    dest->u0 = ellint_f(phi, sqrt(dest->k2), dest->quarter);
    return NT_OK;
}

nt_vec3 nt_elliptic_omega(const nt_elliptic_motion *m, double t)
{
    if (!m)
        return (nt_vec3){ 0 };
    if (m->kind == NT_POLHODE_STEADY)
        return m->omega0;
    double u = m->rate * t + m->u0;
    if (!isfinite(u))
        return nt_vec3_make(NAN, NAN, NAN);
    /* Reduce u by whole periods 4K: the Jacobi functions' own period, keeps GSL's argument
     * small for long times. */
    if (m->kind != NT_POLHODE_SEPARATRIX && isfinite(m->quarter) && m->quarter > 0.0) {
        double p4 = 4.0 * m->quarter;
        u -= p4 * floor(u / p4);
    }
    double sn = 0.0, cn = 1.0, dn = 1.0;
    nt_gsl_quiet(); /* a hand-made m with k2 > 1 is a GSL domain error: NaN, not abort() */
    if (gsl_sf_elljac_e(u, m->k2, &sn, &cn, &dn) != GSL_SUCCESS)
        return nt_vec3_make(NAN, NAN, NAN);
    double out[3];
    out[m->cn_axis] = m->sign[m->cn_axis] * m->amp[m->cn_axis] * cn;
    out[1] = m->sign[1] * m->amp[1] * sn;
    out[m->dn_axis] = m->sign[m->dn_axis] * m->amp[m->dn_axis] * dn;
    return nt_vec3_make(out[0], out[1], out[2]);
}

nt_vec3 nt_elliptic_omega_body(const nt_elliptic_motion *m, double t)
{
    if (!m)
        return (nt_vec3){ 0 };
    return nt_mat3_tmulv(m->axes, nt_elliptic_omega(m, t));
}

nt_result nt_elliptic_polhode(const nt_elliptic_motion *m, int count, nt_vec3 *points, nt_error *err)
{
    if (!m)
        return nt_error_set(err, NT_ERR_INPUT, "nt_elliptic_polhode: m is NULL");
    if (count <= 0 || !points)
        return nt_error_set(err, NT_ERR_INPUT, "polhode: need at least one point");
    if (m->kind == NT_POLHODE_SEPARATRIX)
        return nt_error_set(err, NT_ERR_INPUT, "polhode: on the separatrix the polhode does not close");
    for (int i = 0; i < count; i++)
        points[i] = nt_elliptic_omega_body(m, m->period * i / count);
    return NT_OK;
}

/* Rate of the rotation about h, rad/s (header). At a pure spin about axis 3 (h along it, the
 * 3-1-3 angles degenerate) the whole rotation is about h at |h| / I3. */
static double phi_rate(const nt_elliptic_motion *m, nt_vec3 w)
{
    const double *I = m->moments;
    double num = I[0] * w.x * w.x + I[1] * w.y * w.y;
    double den = I[0] * I[0] * w.x * w.x + I[1] * I[1] * w.y * w.y;
    double h = sqrt(m->h2);
    return den > 0.0 ? h * num / den : h / I[2];
}

/* v_H = Rz(phi) Rx(theta) Rz(psi) v_P (3-1-3 from the h frame to principal axes), with theta and
 * psi from h in principal axes: h_P = |h| (sin theta sin psi, sin theta cos psi, cos theta). */
static nt_mat3 h_from_principal(const nt_elliptic_motion *m, nt_vec3 w, double phi)
{
    nt_vec3 hp = nt_vec3_make(m->moments[0] * w.x, m->moments[1] * w.y, m->moments[2] * w.z);
    double theta = atan2(hypot(hp.x, hp.y), hp.z);
    double psi = atan2(hp.x, hp.y);
    nt_quat q = nt_quat_mul(nt_quat_mul(nt_quat_from_axis_angle(nt_vec3_make(0, 0, 1), phi),
                                        nt_quat_from_axis_angle(nt_vec3_make(1, 0, 0), theta)),
                            nt_quat_from_axis_angle(nt_vec3_make(0, 0, 1), psi));
    return nt_quat_to_mat3(q);
}

nt_result nt_elliptic_herpolhode(const nt_elliptic_motion *m, nt_quat q0, double dt, int count, int substeps,
                                 nt_vec3 *points, nt_quat *attitudes, nt_error *err)
{
    if (count <= 0 || !points)
        return nt_error_set(err, NT_ERR_INPUT, "herpolhode: need at least one point");
    if (!(dt > 0.0) || !isfinite(dt))
        return nt_error_set(err, NT_ERR_INPUT, "herpolhode: the time step must be positive");
    if (substeps < 2 || substeps % 2 != 0)
        return nt_error_set(err, NT_ERR_INPUT, "herpolhode: substeps must be even and >= 2");
    /* R_IP(t) = R_IH R_HP(t), R_IH fixed by t = 0: R_IP(0) = R_IB(q0) R_BP, R_BP = axes^T. */
    nt_mat3 r_bp = nt_mat3_transpose(m->axes);
    nt_mat3 r_ip0 = nt_mat3_mul(nt_quat_to_mat3(nt_quat_normalize(q0)), r_bp);
    nt_vec3 w0 = nt_elliptic_omega(m, 0.0);
    nt_mat3 r_ih = nt_mat3_mul(r_ip0, nt_mat3_transpose(h_from_principal(m, w0, 0.0)));
    double phi = 0.0, hs = dt / substeps;
    nt_quat prev = nt_quat_normalize(q0);
    for (int i = 0; i < count; i++) {
        double t = dt * i;
        if (i > 0) {
            /* Simpson on [t - dt, t]. */
            double t0 = t - dt, sum = 0.0;
            for (int s = 0; s <= substeps; s++) {
                double wgt = (s == 0 || s == substeps) ? 1.0 : (s % 2 ? 4.0 : 2.0);
                sum += wgt * phi_rate(m, nt_elliptic_omega(m, t0 + s * hs));
            }
            phi += sum * hs / 3.0;
        }
        nt_vec3 w = nt_elliptic_omega(m, t);
        nt_mat3 r_ip = nt_mat3_mul(r_ih, h_from_principal(m, w, phi));
        points[i] = nt_mat3_mulv(r_ip, w);
        if (attitudes) {
            nt_quat q = nt_quat_from_mat3(nt_mat3_mul(r_ip, m->axes));
            /* Keep the sign continuous (q and -q are the same attitude). */
            if (q.w * prev.w + q.x * prev.x + q.y * prev.y + q.z * prev.z < 0.0)
                q = (nt_quat){ -q.w, -q.x, -q.y, -q.z };
            attitudes[i] = q;
            prev = q;
        }
    }
    return NT_OK;
}
