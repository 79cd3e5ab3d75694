/* Mass properties: each shape against its formula, the parallel-axis theorem, principal axes
 * (orthonormal, right-handed, reconstructing the tensor), the inertia check, the whole system
 * with wheels and damper, and the equivalent shape of a hull given only by its inertia. */
#include <string.h>

#include "nt_test.h"
#include "nutate/massprops.h"
#include "nutate/scenario.h"

/* Formulas evaluated in a different order than the library: agreement to 1e-12 relative is
 * rounding (a few ulps), anything else is a wrong formula. */
#define FORMULA_RTOL 1e-12

static void ensure_mat_near(nt_mat3 a, nt_mat3 b, double tol)
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            ENSURE_NEAR(a.m[i][j], b.m[i][j], tol);
}

static void test_box_inertia_matches_formula(void)
{
    double m = 3.2, a = 0.1, b = 0.2, c = 0.34;
    nt_mat3 i = nt_inertia_box(m, nt_vec3_make(a, b, c));
    ENSURE_REL(i.m[0][0], m / 12.0 * (b * b + c * c), FORMULA_RTOL);
    ENSURE_REL(i.m[1][1], m / 12.0 * (a * a + c * c), FORMULA_RTOL);
    ENSURE_REL(i.m[2][2], m / 12.0 * (a * a + b * b), FORMULA_RTOL);
    ENSURE(i.m[0][1] == 0.0 && i.m[0][2] == 0.0 && i.m[1][2] == 0.0);
}

static void test_cylinder_inertia_matches_formula(void)
{
    double m = 100.0, r = 1.0, l = 0.6;
    nt_mat3 i = nt_inertia_cylinder(m, r, l);
    ENSURE_REL(i.m[2][2], m * r * r / 2.0, FORMULA_RTOL);
    ENSURE_REL(i.m[0][0], m * (3.0 * r * r + l * l) / 12.0, FORMULA_RTOL);
    ENSURE_REL(i.m[1][1], m * (3.0 * r * r + l * l) / 12.0, FORMULA_RTOL);
}

static void test_shell_inertia_matches_formula(void)
{
    double m = 7.0, r = 0.4, l = 2.5;
    nt_mat3 i = nt_inertia_shell(m, r, l);
    ENSURE_REL(i.m[2][2], m * r * r, FORMULA_RTOL);
    ENSURE_REL(i.m[0][0], m * (r * r / 2.0 + l * l / 12.0), FORMULA_RTOL);
    ENSURE_REL(i.m[1][1], m * (r * r / 2.0 + l * l / 12.0), FORMULA_RTOL);
}

static void test_sphere_inertia_matches_formula(void)
{
    nt_mat3 i = nt_inertia_sphere(5.0, 0.3);
    for (int k = 0; k < 3; k++)
        ENSURE_REL(i.m[k][k], 2.0 / 5.0 * 5.0 * 0.09, FORMULA_RTOL);
}

/* A point mass m at d from the origin: I = m (|d|² E − d dᵀ), entry by entry by hand. */
static void test_parallel_axis_shift(void)
{
    nt_mat3 i0 = nt_mat3_diag(1.0, 2.0, 3.0);
    double m = 2.0;
    nt_vec3 d = nt_vec3_make(0.5, -1.0, 2.0);
    nt_mat3 i = nt_inertia_shift(i0, m, d);
    ENSURE_REL(i.m[0][0], 1.0 + m * (1.0 + 4.0), FORMULA_RTOL);
    ENSURE_REL(i.m[1][1], 2.0 + m * (0.25 + 4.0), FORMULA_RTOL);
    ENSURE_REL(i.m[2][2], 3.0 + m * (0.25 + 1.0), FORMULA_RTOL);
    ENSURE_REL(i.m[0][1], -m * 0.5 * -1.0, FORMULA_RTOL);
    ENSURE_REL(i.m[0][2], -m * 0.5 * 2.0, FORMULA_RTOL);
    ENSURE_REL(i.m[1][2], -m * -1.0 * 2.0, FORMULA_RTOL);
    ENSURE(i.m[1][0] == i.m[0][1] && i.m[2][0] == i.m[0][2] && i.m[2][1] == i.m[1][2]);
    /* A rod of two point masses about its middle vs about its end: the classic 1/12 vs 1/3. */
    double l = 2.0, mp = 0.5;
    nt_mat3 mid = nt_mat3_add(nt_inertia_shift(nt_mat3_zero(), mp, nt_vec3_make(0, 0, l / 2)),
                              nt_inertia_shift(nt_mat3_zero(), mp, nt_vec3_make(0, 0, -l / 2)));
    ENSURE_REL(mid.m[0][0], 2.0 * mp * l * l / 4.0, FORMULA_RTOL);
    nt_mat3 end = nt_inertia_shift(mid, 2.0 * mp, nt_vec3_make(0, 0, l / 2));
    ENSURE_REL(end.m[0][0], 2.0 * mp * l * l / 2.0, FORMULA_RTOL);
}

/* A general tensor: a diagonal one rotated by a known rotation. */
static nt_mat3 rotated_tensor(nt_vec3 moments, nt_quat q)
{
    nt_mat3 r = nt_quat_to_mat3(nt_quat_normalize(q));
    return nt_mat3_mul(nt_mat3_mul(r, nt_mat3_diag(moments.x, moments.y, moments.z)), nt_mat3_transpose(r));
}

static void check_decomposition(nt_mat3 t)
{
    nt_vec3 mom;
    nt_mat3 ax;
    nt_inertia_principal(t, &mom, &ax);
    ENSURE(mom.x <= mom.y && mom.y <= mom.z);
    /* Orthonormal rows: Gram matrix is E to rounding (1e-12: GSL's QR iteration converges to
     * machine precision, a few ulps per entry). */
    ensure_mat_near(nt_mat3_mul(ax, nt_mat3_transpose(ax)), nt_mat3_identity(), 1e-12);
    ENSURE_NEAR(nt_mat3_det(ax), 1.0, 1e-12);
    /* Reconstruction: I = Rᵀ diag R with R's rows the axes, to 1e-12 of the largest moment. */
    nt_mat3 back = nt_mat3_mul(nt_mat3_mul(nt_mat3_transpose(ax), nt_mat3_diag(mom.x, mom.y, mom.z)), ax);
    ensure_mat_near(back, t, 1e-12 * mom.z);
    /* Each row an eigenvector: I e = λ e. */
    for (int i = 0; i < 3; i++) {
        nt_vec3 e = nt_mat3_row(ax, i);
        nt_vec3 r = nt_vec3_sub(nt_mat3_mulv(t, e), nt_vec3_scale(e, nt_vec3_get(mom, i)));
        ENSURE(nt_vec3_norm(r) <= 1e-12 * mom.z);
        /* Sign convention: the largest component is positive (the first two axes; the third
         * one is fixed by handedness). */
        if (i < 2) {
            double c[3] = { e.x, e.y, e.z };
            int k = 0;
            for (int j = 1; j < 3; j++)
                if (fabs(c[j]) > fabs(c[k]) + 1e-12)
                    k = j;
            ENSURE(c[k] > 0.0);
        }
    }
}

static void test_principal_axes_orthonormal_right_handed(void)
{
    check_decomposition(rotated_tensor(nt_vec3_make(0.027, 0.03, 0.01), (nt_quat){ 0.9, 0.2, -0.3, 0.25 }));
    check_decomposition(rotated_tensor(nt_vec3_make(5.0, 1.0, 4.5), (nt_quat){ 0.1, 0.7, 0.5, -0.4 }));
    /* Two equal moments: any pair in that plane is right, the checks above still hold. */
    check_decomposition(rotated_tensor(nt_vec3_make(10.0, 10.0, 18.0), (nt_quat){ 0.8, 0.3, 0.4, 0.1 }));
    check_decomposition(nt_mat3_diag(3.0, 1.0, 2.0));
    /* A diagonal tensor keeps the body axes exactly (sorted). */
    nt_vec3 mom;
    nt_mat3 ax;
    nt_inertia_principal(nt_mat3_diag(3.0, 1.0, 2.0), &mom, &ax);
    ENSURE(mom.x == 1.0 && mom.y == 2.0 && mom.z == 3.0);
    ENSURE(ax.m[0][1] == 1.0 && ax.m[1][2] == 1.0 && ax.m[2][0] == 1.0);
    nt_inertia_principal(nt_mat3_diag(10.0, 10.0, 18.0), &mom, &ax);
    ensure_mat_near(ax, nt_mat3_identity(), 0.0);
    /* The known rotation's moments come back. */
    nt_inertia_principal(rotated_tensor(nt_vec3_make(0.027, 0.03, 0.01), (nt_quat){ 0.9, 0.2, -0.3, 0.25 }), &mom, &ax);
    ENSURE_REL(mom.x, 0.01, 1e-12);
    ENSURE_REL(mom.y, 0.027, 1e-12);
    ENSURE_REL(mom.z, 0.03, 1e-12);
}

static void test_inertia_check(void)
{
    char why[128];
    ENSURE(nt_inertia_check(nt_mat3_diag(10, 10, 18), why, sizeof why));
    /* A flat plate is on the boundary I1 + I2 = I3 and exists. */
    ENSURE(nt_inertia_check(nt_inertia_box(2.0, nt_vec3_make(0.3, 0.7, 0.0)), why, sizeof why));
    /* 1 + 1 < 3: no body has these moments, in any orientation. */
    ENSURE(!nt_inertia_check(nt_mat3_diag(1, 1, 3), why, sizeof why));
    ENSURE(strstr(why, "triangle") != NULL);
    ENSURE(
        !nt_inertia_check(rotated_tensor(nt_vec3_make(3, 1, 1), (nt_quat){ 0.9, 0.2, -0.3, 0.25 }), why, sizeof why));
    ENSURE(!nt_inertia_check(nt_mat3_diag(1, 1, 2.0000001), why, sizeof why));
    ENSURE(!nt_inertia_check(nt_mat3_diag(1, -1, 1), why, sizeof why));
    ENSURE(strstr(why, "positive definite") != NULL);
    ENSURE(!nt_inertia_check(nt_mat3_diag(1, 0, 1), why, sizeof why));
    nt_mat3 a = nt_mat3_diag(10, 10, 18);
    a.m[0][1] = 0.1;
    ENSURE(!nt_inertia_check(a, why, sizeof why));
    ENSURE(strstr(why, "symmetric") != NULL);
    a.m[1][0] = 0.1;
    ENSURE(nt_inertia_check(a, why, sizeof why));
    a.m[2][2] = NAN;
    ENSURE(!nt_inertia_check(a, why, sizeof why));
    ENSURE(!nt_inertia_check(nt_mat3_diag(1, 1, INFINITY), NULL, 0));
}

static void test_body_inertia_from_shape_or_tensor(void)
{
    nt_body_def b;
    memset(&b, 0, sizeof b);
    b.shape = NT_SHAPE_CYLINDER;
    b.mass = 100.0;
    b.radius = 1.0;
    b.length = 0.6;
    nt_mat3 i = nt_body_inertia(&b);
    ENSURE_REL(i.m[2][2], 50.0, FORMULA_RTOL);
    b.has_inertia = true;
    b.inertia = nt_mat3_diag(10, 10, 18);
    i = nt_body_inertia(&b);
    ENSURE(i.m[0][0] == 10.0 && i.m[2][2] == 18.0);
    b.shape = NT_SHAPE_AUTO;
    b.has_inertia = false;
    i = nt_body_inertia(&b);
    ENSURE(!nt_inertia_check(i, NULL, 0));
}

static void fill_scenario(nt_scenario *sc)
{
    memset(sc, 0, sizeof *sc);
    sc->physics.body.shape = NT_SHAPE_AUTO;
    sc->physics.body.mass = 3.2;
    sc->physics.body.has_inertia = true;
    sc->physics.body.inertia = nt_mat3_diag(0.027, 0.03, 0.01);
}

/* Hull + one wheel off the CM + damper, against a hand computation. */
static void test_system_mass_props_hand_computed(void)
{
    nt_scenario sc;
    fill_scenario(&sc);
    sc.physics.wheel_count = 1;
    nt_wheel_def *w = &sc.physics.wheels[0];
    w->axis = nt_vec3_make(0, 0, 2); /* not unit: normalised */
    w->position = nt_vec3_make(0.02, 0.0, 0.05);
    w->mass = 0.119;
    w->axial_inertia = 1.67e-4;
    w->transverse_inertia = 1.0e-4;
    sc.physics.damper.enabled = true;
    sc.physics.damper.inertia = 0.2;
    nt_mass_props mp;
    nt_system_mass_props(&sc.physics, &mp);
    double mt = 3.2 + 0.119;
    ENSURE_REL(mp.mass, mt, FORMULA_RTOL);
    ENSURE_REL(mp.cm.x, 0.119 * 0.02 / mt, FORMULA_RTOL);
    ENSURE(mp.cm.y == 0.0);
    ENSURE_REL(mp.cm.z, 0.119 * 0.05 / mt, FORMULA_RTOL);
    /* Two point masses about their common CM: reduced mass μ = m1 m2 / (m1 + m2) times the
     * separation's parallel-axis term. */
    double mu = 3.2 * 0.119 / mt;
    double dx = 0.02, dz = 0.05;
    ENSURE_REL(mp.inertia.m[0][0], 0.027 + 1.0e-4 + 0.2 + mu * dz * dz, FORMULA_RTOL);
    ENSURE_REL(mp.inertia.m[1][1], 0.03 + 1.0e-4 + 0.2 + mu * (dx * dx + dz * dz), FORMULA_RTOL);
    ENSURE_REL(mp.inertia.m[2][2], 0.01 + 1.67e-4 + 0.2 + mu * dx * dx, FORMULA_RTOL);
    ENSURE_REL(mp.inertia.m[0][2], -mu * dx * dz, FORMULA_RTOL);
    ENSURE_NEAR(mp.inertia.m[0][1], 0.0, 1e-18);
    ENSURE(mp.principal_moments.x <= mp.principal_moments.y);
    /* A wheel along a skew axis: J = J_t E + (J_a − J_t) a aᵀ, e.g. the xy entry. */
    fill_scenario(&sc);
    sc.physics.wheel_count = 1;
    w = &sc.physics.wheels[0];
    w->axis = nt_vec3_make(1, 1, 1);
    w->axial_inertia = 2.0e-4;
    w->transverse_inertia = 1.0e-4;
    nt_system_mass_props(&sc.physics, &mp);
    ENSURE_REL(mp.inertia.m[0][1], 1.0e-4 / 3.0, FORMULA_RTOL);
    ENSURE_REL(mp.inertia.m[0][0], 0.027 + 1.0e-4 + 1.0e-4 / 3.0, FORMULA_RTOL);
}

static void test_equivalent_shape(void)
{
    nt_body_def b;
    memset(&b, 0, sizeof b);
    /* A given shape keeps its own dimensions. */
    b.shape = NT_SHAPE_SHELL;
    b.radius = 0.5;
    b.length = 2.0;
    b.mass = 1.0;
    nt_equivalent_shape e;
    nt_body_equivalent_shape(&b, &e);
    ENSURE(e.shape == NT_SHAPE_SHELL && e.radius == 0.5 && e.length == 2.0);
    /* An asymmetric inertia becomes the box whose inertia it is. */
    b.shape = NT_SHAPE_AUTO;
    b.mass = 3.2;
    b.has_inertia = true;
    b.inertia = nt_inertia_box(3.2, nt_vec3_make(0.1, 0.2, 0.34));
    nt_body_equivalent_shape(&b, &e);
    ENSURE(e.shape == NT_SHAPE_BOX);
    /* Principal order is ascending moment: the longest extent (z, 0.34) has the smallest
     * moment, so the shape's axes are body z, y, x (x negated for handedness). */
    ENSURE_REL(e.size.x, 0.34, 1e-12);
    ENSURE_REL(e.size.y, 0.2, 1e-12);
    ENSURE_REL(e.size.z, 0.1, 1e-12);
    ENSURE(e.axes.m[0][2] == 1.0 && e.axes.m[1][1] == 1.0 && e.axes.m[2][0] == -1.0);
    /* An oblate axisymmetric inertia becomes the solid cylinder with it, axis z. */
    b.inertia = nt_inertia_cylinder(100.0, 1.0, 0.6);
    b.mass = 100.0;
    nt_body_equivalent_shape(&b, &e);
    ENSURE(e.shape == NT_SHAPE_CYLINDER);
    ENSURE_REL(e.radius, 1.0, 1e-12);
    ENSURE_REL(e.length, 0.6, 1e-12);
    ENSURE_NEAR(e.axes.m[2][2], 1.0, 1e-15);
    /* A prolate one along x: the shape's z axis is body x. */
    b.inertia = nt_mat3_diag(0.5, 2.0, 2.0);
    b.mass = 1.0;
    nt_body_equivalent_shape(&b, &e);
    ENSURE(e.shape == NT_SHAPE_CYLINDER);
    ENSURE_NEAR(e.axes.m[2][0], 1.0, 1e-15);
    ENSURE_NEAR(nt_mat3_det(e.axes), 1.0, 1e-15);
    nt_body_def c = b;
    c.shape = NT_SHAPE_CYLINDER;
    c.radius = e.radius;
    c.length = e.length;
    c.has_inertia = false;
    nt_mat3 ic = nt_body_inertia(&c);
    ENSURE_REL(ic.m[2][2], 0.5, 1e-12);
    ENSURE_REL(ic.m[0][0], 2.0, 1e-12);
    /* A rotated box: the axes are its principal axes. */
    b.inertia = rotated_tensor(nt_vec3_make(1.0, 2.0, 2.5), (nt_quat){ 0.9, 0.2, -0.3, 0.25 });
    nt_body_equivalent_shape(&b, &e);
    ENSURE(e.shape == NT_SHAPE_BOX);
    ENSURE_NEAR(nt_mat3_det(e.axes), 1.0, 1e-12);
    nt_mat3 ib = nt_inertia_box(1.0, e.size);
    nt_mat3 back = nt_mat3_mul(nt_mat3_mul(nt_mat3_transpose(e.axes), ib), e.axes);
    ensure_mat_near(back, b.inertia, 1e-12 * 2.5);
}

int main(void)
{
    RUN(test_box_inertia_matches_formula);
    RUN(test_cylinder_inertia_matches_formula);
    RUN(test_shell_inertia_matches_formula);
    RUN(test_sphere_inertia_matches_formula);
    RUN(test_parallel_axis_shift);
    RUN(test_principal_axes_orthonormal_right_handed);
    RUN(test_inertia_check);
    RUN(test_body_inertia_from_shape_or_tensor);
    RUN(test_system_mass_props_hand_computed);
    RUN(test_equivalent_shape);
    return nt_test_finish();
}
