/* The torque-free asymmetric body's Jacobi elliptic solution: it starts at the given omega,
 * satisfies Euler's equations, conserves h^2 and 2T, has the period an independent RK4
 * integration measures, and its herpolhode matches an RK4 integration of the attitude. */
#include <string.h>

#include "nt_test.h"
#include "nutate/analytic.h"

/* Euler's equations, full tensor: w' = I^-1 (-w x I w), body frame. */
static nt_vec3 euler_rhs(nt_mat3 inertia, nt_mat3 inv, nt_vec3 w)
{
    return nt_mat3_mulv(inv, nt_vec3_neg(nt_vec3_cross(w, nt_mat3_mulv(inertia, w))));
}

static nt_vec3 rk4_step(nt_mat3 inertia, nt_mat3 inv, nt_vec3 w, double dt)
{
    nt_vec3 k1 = euler_rhs(inertia, inv, w);
    nt_vec3 k2 = euler_rhs(inertia, inv, nt_vec3_madd(w, k1, dt / 2));
    nt_vec3 k3 = euler_rhs(inertia, inv, nt_vec3_madd(w, k2, dt / 2));
    nt_vec3 k4 = euler_rhs(inertia, inv, nt_vec3_madd(w, k3, dt));
    return nt_vec3_madd(w, nt_vec3_add(nt_vec3_add(k1, k4), nt_vec3_scale(nt_vec3_add(k2, k3), 2.0)), dt / 6);
}

static nt_mat3 rotated(nt_vec3 m, nt_quat q)
{
    nt_mat3 r = nt_quat_to_mat3(nt_quat_normalize(q));
    return nt_mat3_mul(nt_mat3_mul(r, nt_mat3_diag(m.x, m.y, m.z)), nt_mat3_transpose(r));
}

/* Checks of the closed form alone, for one body and initial omega (body frame). */
static void check_solution(nt_mat3 inertia, nt_vec3 w0, nt_polhode_kind kind)
{
    nt_elliptic_motion m;
    nt_error err_store, *err = &err_store;
    ENSURE_OK(nt_elliptic_from_state(inertia, w0, &m, err), err);
    ENSURE_MSG(m.kind == kind, "kind %s, expected %s", nt_polhode_kind_name(m.kind), nt_polhode_kind_name(kind));
    double wn = nt_vec3_norm(w0);
    /* Starts where it was told: the phase u0 comes from GSL's F(phi|m), 1e-13 of |omega|. */
    nt_vec3 s = nt_elliptic_omega_body(&m, 0.0);
    ENSURE(nt_vec3_norm(nt_vec3_sub(s, w0)) <= 1e-13 * wn);
    double h2 = nt_vec3_dot(nt_mat3_mulv(inertia, w0), nt_mat3_mulv(inertia, w0));
    double t2 = nt_vec3_dot(w0, nt_mat3_mulv(inertia, w0));
    nt_mat3 inv;
    ENSURE(nt_mat3_inverse(inertia, &inv));
    double span = isfinite(m.period) && m.period > 0.0 ? m.period : 20.0;
    double max_res = 0.0, max_h = 0.0, max_t = 0.0;
    for (int i = 0; i <= 200; i++) {
        double t = span * 1.37 * i / 200.0;
        nt_vec3 w = nt_elliptic_omega_body(&m, t);
        nt_vec3 hw = nt_mat3_mulv(inertia, w);
        max_h = fmax(max_h, fabs(nt_vec3_dot(hw, hw) - h2) / h2);
        max_t = fmax(max_t, fabs(nt_vec3_dot(w, hw) - t2) / t2);
        /* Central difference at step d: truncation d^2 |w'''|/6 ~ 1e-10 |w| rate^3 and rounding
         * 1e-16 |w|/d ~ 1e-11 |w|: a residual under 1e-8 of |w| rate is Euler's equations. */
        double d = 1e-5 / fmax(m.rate, 1e-3);
        nt_vec3 fd = nt_vec3_scale(nt_vec3_sub(nt_elliptic_omega_body(&m, t + d), nt_elliptic_omega_body(&m, t - d)),
                                   0.5 / d);
        nt_vec3 ex = euler_rhs(inertia, inv, w);
        max_res = fmax(max_res, nt_vec3_norm(nt_vec3_sub(fd, ex)) / (wn * wn));
    }
    /* Conservation to 1e-12: sn^2 + cn^2 = 1, dn^2 = 1 - k^2 sn^2 hold to rounding in GSL. */
    ENSURE_MSG(max_h <= 1e-12, "h^2 drift %.3g", max_h);
    ENSURE_MSG(max_t <= 1e-12, "2T drift %.3g", max_t);
    ENSURE_MSG(max_res <= 1e-8, "Euler residual %.3g", max_res);
}

static void test_solution_satisfies_euler_and_conserves(void)
{
    nt_mat3 diag = nt_mat3_diag(1.0, 2.0, 3.0);
    check_solution(diag, nt_vec3_make(0.3, 0.2, 1.0), NT_POLHODE_MAJOR);
    check_solution(diag, nt_vec3_make(-0.3, 0.2, -1.0), NT_POLHODE_MAJOR);
    check_solution(diag, nt_vec3_make(1.0, 0.2, 0.3), NT_POLHODE_MINOR);
    check_solution(diag, nt_vec3_make(-1.0, -0.7, 0.3), NT_POLHODE_MINOR);
    /* Near the separatrix: k^2 close to 1. */
    check_solution(diag, nt_vec3_make(0.01, 1.0, 0.0), NT_POLHODE_MINOR);
    check_solution(diag, nt_vec3_make(0.0, 1.0, 0.01), NT_POLHODE_MAJOR);
    /* A nearly pure spin about the major axis: small amplitudes stay accurate. */
    check_solution(diag, nt_vec3_make(1e-6, -2e-6, 2.0), NT_POLHODE_MAJOR);
    /* The paper's cubesat, rotated: the body frame is not principal. */
    nt_mat3 cube = rotated(nt_vec3_make(0.027, 0.03, 0.01), (nt_quat){ 0.9, 0.2, -0.3, 0.25 });
    check_solution(cube, nt_vec3_make(0.1, 0.5, -0.2), NT_POLHODE_MINOR);
    check_solution(cube, nt_vec3_make(0.4, -0.1, 0.05), NT_POLHODE_MAJOR);
}

/* Exactly on the separatrix (I = 1, 2, 3: -w1^2 + 3 w3^2 = 0): no period, and omega tends to
 * the intermediate axis. */
static void test_separatrix_reported(void)
{
    nt_mat3 diag = nt_mat3_diag(1.0, 2.0, 3.0);
    nt_vec3 w0 = nt_vec3_make(0.4, 0.5, 0.4 / sqrt(3.0));
    nt_elliptic_motion m;
    nt_error err_store, *err = &err_store;
    ENSURE_OK(nt_elliptic_from_state(diag, w0, &m, err), err);
    ENSURE(m.kind == NT_POLHODE_SEPARATRIX);
    ENSURE(isinf(m.period) && m.k2 == 1.0);
    check_solution(diag, w0, NT_POLHODE_SEPARATRIX);
    nt_vec3 late = nt_elliptic_omega(&m, 40.0);
    ENSURE(fabs(late.x) < 1e-6 && fabs(late.z) < 1e-6);
    nt_vec3 pts[4];
    ENSURE(nt_elliptic_polhode(&m, 4, pts, err) == NT_ERR_INPUT);
    /* Spin exactly about the intermediate axis: the (unstable) equilibrium. */
    ENSURE_OK(nt_elliptic_from_state(diag, nt_vec3_make(0, 1.5, 0), &m, err), err);
    ENSURE(m.kind == NT_POLHODE_STEADY);
    ENSURE(nt_elliptic_omega(&m, 3.0).y == 1.5);
}

/* Independent period: integrate Euler's equations by RK4 (step T/40000, global error ~1e-17
 * relative) and time successive upward zero crossings of omega2, located by cubic Hermite
 * interpolation with the known derivative (error ~ step^4). Asserted to 1e-6 relative. */
static double measured_period(nt_mat3 inertia, nt_vec3 w0, double guess)
{
    nt_mat3 inv;
    nt_mat3_inverse(inertia, &inv);
    double dt = guess / 40000.0;
    nt_vec3 w = w0;
    double first = -1.0, t = 0.0;
    int crossings = 0;
    for (long i = 0; i < 40000L * 4; i++) {
        nt_vec3 n = rk4_step(inertia, inv, w, dt);
        if (w.y < 0.0 && n.y >= 0.0) {
            /* Hermite cubic on [0, 1] through (w.y, n.y) with slopes dt * w2'. */
            double p0 = w.y, p1 = n.y, m0 = dt * euler_rhs(inertia, inv, w).y, m1 = dt * euler_rhs(inertia, inv, n).y;
            double s = -p0 / (p1 - p0);
            for (int it = 0; it < 20; it++) {
                double s2 = s * s, s3 = s2 * s;
                double f = (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * p1 +
                           (s3 - s2) * m1;
                double df = (6 * s2 - 6 * s) * p0 + (3 * s2 - 4 * s + 1) * m0 + (-6 * s2 + 6 * s) * p1 +
                            (3 * s2 - 2 * s) * m1;
                s -= f / df;
            }
            double tc = t + s * dt;
            if (crossings == 0)
                first = tc;
            crossings++;
            if (crossings == 3)
                return (tc - first) / 2.0;
        }
        w = n;
        t += dt;
    }
    return NAN;
}

static void test_period_matches_integration(void)
{
    nt_mat3 diag = nt_mat3_diag(1.0, 2.0, 3.0);
    nt_vec3 cases[3] = { { 0.3, 0.2, 1.0 }, { 1.0, 0.2, 0.3 }, { 0.05, 1.0, 0.1 } };
    for (int i = 0; i < 3; i++) {
        nt_elliptic_motion m;
        nt_error err_store, *err = &err_store;
        ENSURE_OK(nt_elliptic_from_state(diag, cases[i], &m, err), err);
        double p = measured_period(diag, cases[i], m.period);
        ENSURE_REL(p, m.period, 1e-6);
        /* The period formula of docs/physics.md, by hand. */
        double h2 = 0, t2 = 0, I[3] = { 1, 2, 3 }, w[3] = { cases[i].x, cases[i].y, cases[i].z };
        for (int j = 0; j < 3; j++) {
            h2 += I[j] * I[j] * w[j] * w[j];
            t2 += I[j] * w[j] * w[j];
        }
        if (h2 < t2 * I[1]) {
            double tmp = I[0];
            I[0] = I[2];
            I[2] = tmp;
        }
        double k2 = (I[1] - I[0]) * (t2 * I[2] - h2) / ((I[2] - I[1]) * (h2 - t2 * I[0]));
        ENSURE_REL(m.k2, k2, 1e-12);
        double tp = 4.0 * m.quarter * sqrt(I[0] * I[1] * I[2] / ((I[2] - I[1]) * (h2 - t2 * I[0])));
        ENSURE_REL(m.period, tp, 1e-12);
        /* From the invariants: the same period and modulus. */
        nt_elliptic_motion mi;
        ENSURE_OK(nt_elliptic_from_invariants(nt_vec3_make(3, 1, 2), h2, t2, &mi, err), err);
        ENSURE(mi.kind == m.kind);
        ENSURE_REL(mi.period, m.period, 1e-12);
        ENSURE_REL(mi.k2, m.k2, 1e-10);
    }
    nt_elliptic_motion bad;
    nt_error err_store, *err = &err_store;
    ENSURE(nt_elliptic_from_invariants(nt_vec3_make(1, 2, 3), 10.0, 1.0, &bad, err) == NT_ERR_INPUT);
}

/* Polhode: a closed loop on both ellipsoids, starting at omega0. */
static void test_polhode_points(void)
{
    nt_mat3 cube = rotated(nt_vec3_make(0.027, 0.03, 0.01), (nt_quat){ 0.9, 0.2, -0.3, 0.25 });
    nt_vec3 w0 = nt_vec3_make(0.1, 0.5, -0.2);
    nt_elliptic_motion m;
    nt_error err_store, *err = &err_store;
    ENSURE_OK(nt_elliptic_from_state(cube, w0, &m, err), err);
    nt_vec3 pts[64];
    ENSURE_OK(nt_elliptic_polhode(&m, 64, pts, err), err);
    ENSURE(nt_vec3_norm(nt_vec3_sub(pts[0], w0)) <= 1e-13);
    double h2 = nt_vec3_dot(nt_mat3_mulv(cube, w0), nt_mat3_mulv(cube, w0));
    for (int i = 0; i < 64; i++) {
        nt_vec3 h = nt_mat3_mulv(cube, pts[i]);
        ENSURE_REL(nt_vec3_dot(h, h), h2, 1e-12);
    }
    /* Closed: omega one period on is omega0 again. */
    ENSURE(nt_vec3_norm(nt_vec3_sub(nt_elliptic_omega_body(&m, m.period), w0)) <= 1e-12);
}

/* Herpolhode and attitude against RK4 of q' = 1/2 q (0, omega(t)) with omega from the closed
 * form (step 1e-4 s: global error ~1e-14); the attitude's only quadrature is Simpson's on 64
 * substeps (error ~ (dt/64)^4/180 |phi''''| t ~ 1e-11 rad here), so they agree to 1e-9 rad. Also: h is fixed in inertial space and omega . h/|h| =
 * 2T/|h| (the invariable plane). */
static nt_quat q_rate(nt_quat q, nt_vec3 w)
{
    nt_quat d = nt_quat_mul(q, (nt_quat){ 0.0, w.x, w.y, w.z });
    return (nt_quat){ 0.5 * d.w, 0.5 * d.x, 0.5 * d.y, 0.5 * d.z };
}

static nt_quat q_madd(nt_quat a, nt_quat b, double s)
{
    return (nt_quat){ a.w + s * b.w, a.x + s * b.x, a.y + s * b.y, a.z + s * b.z };
}

static void check_herpolhode(nt_mat3 inertia, nt_vec3 w0, nt_quat q0)
{
    q0 = nt_quat_normalize(q0);
    nt_elliptic_motion m;
    nt_error err_store, *err = &err_store;
    ENSURE_OK(nt_elliptic_from_state(inertia, w0, &m, err), err);
    enum { N = 41 };
    double dt = 0.25;
    nt_vec3 pts[N];
    nt_quat att[N];
    ENSURE_OK(nt_elliptic_herpolhode(&m, q0, dt, N, 64, pts, att, err), err);
    nt_vec3 h0 = nt_quat_rotate(q0, nt_mat3_mulv(inertia, w0));
    double hn = nt_vec3_norm(h0);
    double t2 = nt_vec3_dot(w0, nt_mat3_mulv(inertia, w0));
    nt_quat q = nt_quat_normalize(q0);
    double h = 1e-4;
    int per = (int)lround(dt / h);
    double max_q = 0.0, max_w = 0.0, max_h = 0.0, max_plane = 0.0;
    for (int i = 0; i < N; i++) {
        if (i > 0) {
            for (int s = 0; s < per; s++) {
                double t = (i - 1) * dt + s * h;
                nt_vec3 wa = nt_elliptic_omega_body(&m, t);
                nt_vec3 wb = nt_elliptic_omega_body(&m, t + h / 2);
                nt_vec3 wc = nt_elliptic_omega_body(&m, t + h);
                nt_quat k1 = q_rate(q, wa);
                nt_quat k2 = q_rate(q_madd(q, k1, h / 2), wb);
                nt_quat k3 = q_rate(q_madd(q, k2, h / 2), wb);
                nt_quat k4 = q_rate(q_madd(q, k3, h), wc);
                q = q_madd(q, q_madd(q_madd(k1, k4, 1.0), q_madd(k2, k3, 1.0), 2.0), h / 6);
            }
            q = nt_quat_normalize(q);
        }
        /* The rotation angle between the two attitudes, from q_rk4* (x) q (atan2: exact near 0). */
        nt_quat d = nt_quat_mul(nt_quat_conj(q), att[i]);
        max_q = fmax(max_q, 2.0 * atan2(sqrt(d.x * d.x + d.y * d.y + d.z * d.z), fabs(d.w)));
        nt_vec3 wb = nt_elliptic_omega_body(&m, i * dt);
        nt_vec3 wi = nt_quat_rotate(q, wb);
        max_w = fmax(max_w, nt_vec3_norm(nt_vec3_sub(wi, pts[i])) / nt_vec3_norm(w0));
        nt_vec3 hi = nt_quat_rotate(att[i], nt_mat3_mulv(inertia, wb));
        max_h = fmax(max_h, nt_vec3_norm(nt_vec3_sub(hi, h0)) / hn);
        max_plane = fmax(max_plane, fabs(nt_vec3_dot(pts[i], h0) / hn - t2 / hn) / (t2 / hn));
    }
    ENSURE_MSG(max_q <= 1e-9, "attitude vs RK4 %.3g", max_q);
    ENSURE_MSG(max_w <= 1e-9, "omega vs RK4 %.3g", max_w);
    printf("     herpolhode: attitude vs RK4 %.3g rad, omega %.3g, h %.3g, plane %.3g\n", max_q, max_w, max_h,
           max_plane);
    ENSURE_MSG(max_h <= 1e-12, "h not fixed %.3g", max_h);
    ENSURE_MSG(max_plane <= 1e-12, "off the invariable plane %.3g", max_plane);
}

static void test_herpolhode_matches_attitude_integration(void)
{
    nt_mat3 diag = nt_mat3_diag(1.0, 2.0, 3.0);
    check_herpolhode(diag, nt_vec3_make(0.3, 0.2, 1.0), nt_quat_identity());
    check_herpolhode(diag, nt_vec3_make(1.0, -0.2, 0.3), (nt_quat){ 0.7, 0.1, 0.5, -0.2 });
    nt_mat3 cube = rotated(nt_vec3_make(0.027, 0.03, 0.01), (nt_quat){ 0.9, 0.2, -0.3, 0.25 });
    check_herpolhode(cube, nt_vec3_make(0.4, -0.1, 0.05), (nt_quat){ 0.3, -0.5, 0.1, 0.8 });
}

int main(void)
{
    RUN(test_solution_satisfies_euler_and_conserves);
    RUN(test_separatrix_reported);
    RUN(test_period_matches_integration);
    RUN(test_polhode_points);
    RUN(test_herpolhode_matches_attitude_integration);
    return nt_test_finish();
}
