/* nutate — mass properties: homogeneous shapes, the parallel-axis theorem, principal axes (GSL's
 * symmetric eigen-solver) and the whole system's mass and inertia about its centre of mass.
 * SI units, body frame throughout. */
#include "nutate/massprops.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_eigen.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_vector.h>

#include "gsl_quiet.h"

/* Relative tolerances of nt_inertia_check. Symmetry: a tensor typed in or built from sums is
 * symmetric to rounding, 1e-12 of its largest entry leaves ~4 orders of margin above that.
 * Triangle inequality: a flat plate sits exactly on I1 + I2 = I3, which rounding can push a few
 * ulps below; 1e-9 of I3 accepts it and still rejects any body that is really impossible. */
#define SYMMETRY_RTOL 1e-12
#define TRIANGLE_RTOL 1e-9

/* Box of extents a, b, c (x, y, z): Ixx = m (b² + c²) / 12, and cyclically. */
nt_mat3 nt_inertia_box(double mass, nt_vec3 size)
{
    double a2 = size.x * size.x, b2 = size.y * size.y, c2 = size.z * size.z;
    return nt_mat3_diag(mass * (b2 + c2) / 12.0, mass * (a2 + c2) / 12.0, mass * (a2 + b2) / 12.0);
}

/* Solid cylinder, axis z: C = m r² / 2, A = m (3 r² + l²) / 12. */
nt_mat3 nt_inertia_cylinder(double mass, double radius, double length)
{
    double c = 0.5 * mass * radius * radius;
    double a = mass * (3.0 * radius * radius + length * length) / 12.0;
    return nt_mat3_diag(a, a, c);
}

/* Thin-walled cylinder (no end caps), axis z: all mass at radius r, so C = m r²; a ring's
 * diametral moment m r² / 2 plus the rod-like m l² / 12 along the axis: A = m (r²/2 + l²/12). */
nt_mat3 nt_inertia_shell(double mass, double radius, double length)
{
    double c = mass * radius * radius;
    double a = mass * (0.5 * radius * radius + length * length / 12.0);
    return nt_mat3_diag(a, a, c);
}

/* Solid homogeneous sphere: 2/5 m r² about every axis. */
nt_mat3 nt_inertia_sphere(double mass, double radius)
{
    double i = 0.4 * mass * radius * radius;
    return nt_mat3_diag(i, i, i);
}

/* I_P = I_cm + m (|d|² E − d dᵀ), d the displacement between the CM and the point. */
nt_mat3 nt_inertia_shift(nt_mat3 inertia_cm, double mass, nt_vec3 d)
{
    nt_mat3 e = nt_mat3_scale(nt_mat3_identity(), nt_vec3_dot(d, d));
    nt_mat3 s = nt_mat3_add(e, nt_mat3_scale(nt_mat3_outer(d, d), -1.0));
    return nt_mat3_add(inertia_cm, nt_mat3_scale(s, mass));
}

static bool mat3_finite(nt_mat3 a)
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            if (!isfinite(a.m[i][j]))
                return false;
    return true;
}

/* Sign convention for an eigenvector: its largest-magnitude component is positive (the first
 * one of those within rounding of the largest, so that ties are decided the same way always). */
static nt_vec3 canonical_sign(nt_vec3 v)
{
    double c[3] = { v.x, v.y, v.z };
    double big = fmax(fabs(c[0]), fmax(fabs(c[1]), fabs(c[2])));
    for (int i = 0; i < 3; i++) {
        if (fabs(c[i]) >= big - 1e-12) {
            return c[i] < 0.0 ? nt_vec3_neg(v) : v;
        }
    }
    return v;
}

/* Diagonal input (the common case: a shape or an `inertia = a b c` line): the axes are the body
 * axes exactly, sorted by a stable sort so equal moments keep x, y, z order. */
static void principal_diagonal(nt_mat3 inertia, nt_vec3 *moments, nt_mat3 *axes)
{
    int idx[3] = { 0, 1, 2 };
    for (int i = 1; i < 3; i++)
        for (int j = i; j > 0 && inertia.m[idx[j]][idx[j]] < inertia.m[idx[j - 1]][idx[j - 1]]; j--) {
            int t = idx[j];
            idx[j] = idx[j - 1];
            idx[j - 1] = t;
        }
    nt_mat3 r = nt_mat3_zero();
    for (int i = 0; i < 3; i++) {
        nt_vec3_set(moments, i, inertia.m[idx[i]][idx[i]]);
        r.m[i][idx[i]] = 1.0;
    }
    if (nt_mat3_det(r) < 0.0)
        for (int j = 0; j < 3; j++)
            r.m[2][j] = -r.m[2][j];
    *axes = r;
}

void nt_inertia_principal(nt_mat3 inertia, nt_vec3 *moments, nt_mat3 *axes)
{
    nt_vec3 mom = nt_vec3_zero();
    nt_mat3 ax = nt_mat3_identity();
    if (!mat3_finite(inertia)) {
        /* Nothing meaningful to decompose; NaN moments make any later check fail loudly. */
        mom = nt_vec3_make(NAN, NAN, NAN);
        ax = nt_mat3_identity();
    } else if (inertia.m[0][1] == 0.0 && inertia.m[0][2] == 0.0 && inertia.m[1][2] == 0.0 && inertia.m[1][0] == 0.0 &&
               inertia.m[2][0] == 0.0 && inertia.m[2][1] == 0.0) {
        principal_diagonal(inertia, &mom, &ax);
    } else {
        /* Decompose the symmetric part (the lower triangle is what GSL reads). */
        double a[9], vec[9], val[3];
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                a[3 * i + j] = 0.5 * (inertia.m[i][j] + inertia.m[j][i]);
        gsl_matrix_view av = gsl_matrix_view_array(a, 3, 3);
        gsl_matrix_view vv = gsl_matrix_view_array(vec, 3, 3);
        gsl_vector_view lv = gsl_vector_view_array(val, 3);
        nt_gsl_quiet(); /* a failed allocation must return NULL here, not abort() */
        gsl_eigen_symmv_workspace *w = gsl_eigen_symmv_alloc(3);
        if (!w) {
            mom = nt_vec3_make(NAN, NAN, NAN);
            ax = nt_mat3_identity();
        } else {
            gsl_eigen_symmv(&av.matrix, &lv.vector, &vv.matrix, w);
            gsl_eigen_symmv_free(w);
            gsl_eigen_symmv_sort(&lv.vector, &vv.matrix, GSL_EIGEN_SORT_VAL_ASC);
            for (int i = 0; i < 3; i++) {
                nt_vec3_set(&mom, i, val[i]);
                /* GSL returns eigenvectors as columns; nutate wants rows. */
                nt_vec3 e = canonical_sign(
                    nt_vec3_normalize(nt_vec3_make(vec[0 * 3 + i], vec[1 * 3 + i], vec[2 * 3 + i])));
                ax.m[i][0] = e.x;
                ax.m[i][1] = e.y;
                ax.m[i][2] = e.z;
            }
            /* Right-handed: the third axis is fixed by the first two. */
            if (nt_mat3_det(ax) < 0.0)
                for (int j = 0; j < 3; j++)
                    ax.m[2][j] = -ax.m[2][j];
        }
    }
    if (moments)
        *moments = mom;
    if (axes)
        *axes = ax;
}

static void set_why(char *why, size_t why_size, const char *text)
{
    if (why && why_size > 0)
        snprintf(why, why_size, "%s", text);
}

bool nt_inertia_check(nt_mat3 inertia, char *why, size_t why_size)
{
    if (!mat3_finite(inertia)) {
        set_why(why, why_size, "not finite");
        return false;
    }
    double big = 0.0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            big = fmax(big, fabs(inertia.m[i][j]));
    for (int i = 0; i < 3; i++)
        for (int j = i + 1; j < 3; j++)
            if (fabs(inertia.m[i][j] - inertia.m[j][i]) > SYMMETRY_RTOL * big) {
                set_why(why, why_size, "not symmetric");
                return false;
            }
    nt_vec3 mom;
    nt_inertia_principal(inertia, &mom, NULL);
    double p[3] = { mom.x, mom.y, mom.z };
    if (!(p[0] > 0.0)) {
        set_why(why, why_size, "not positive definite");
        return false;
    }
    for (int k = 0; k < 3; k++) {
        double s = p[(k + 1) % 3] + p[(k + 2) % 3];
        if (s < p[k] * (1.0 - TRIANGLE_RTOL)) {
            set_why(why, why_size,
                    "principal moments violate the triangle inequality (I1 + I2 >= I3): "
                    "no real body has them");
            return false;
        }
    }
    set_why(why, why_size, "");
    return true;
}

nt_mat3 nt_body_inertia(const nt_body_def *body)
{
    if (!body)
        return (nt_mat3){ 0 };
    if (body->has_inertia)
        return body->inertia;
    switch (body->shape) {
    case NT_SHAPE_BOX: return nt_inertia_box(body->mass, body->size);
    case NT_SHAPE_CYLINDER: return nt_inertia_cylinder(body->mass, body->radius, body->length);
    case NT_SHAPE_SHELL: return nt_inertia_shell(body->mass, body->radius, body->length);
    case NT_SHAPE_SPHERE: return nt_inertia_sphere(body->mass, body->radius);
    case NT_SHAPE_AUTO: break;
    }
    /* NT_SHAPE_AUTO without an inertia: validation rejects it; a zero tensor fails every check. */
    return nt_mat3_zero();
}

/* A balanced wheel about its own CM in body axes: transverse moment J_t about every axis normal
 * to the spin axis a, axial J_a along it: J = J_t E + (J_a − J_t) a aᵀ. This is the wheel-frame
 * diag(J_t, J_t, J_a) rotated into the body, for any choice of the wheel's transverse axes. The
 * imbalances rotate with the wheel and are the dynamics' business; the nominal mass properties
 * are those of the balanced wheel, CM on its axis at `position`. */
static nt_mat3 wheel_inertia_body(const nt_wheel_def *w)
{
    nt_vec3 a = nt_vec3_normalize(w->axis);
    nt_mat3 j = nt_mat3_scale(nt_mat3_identity(), w->transverse_inertia);
    return nt_mat3_add(j, nt_mat3_scale(nt_mat3_outer(a, a), w->axial_inertia - w->transverse_inertia));
}

void nt_system_mass_props(const nt_physics_def *p, nt_mass_props *dest)
{
    if (!p || !dest)
        return;
    int nw = p->wheel_count < 0 ? 0 : (p->wheel_count > NT_MAX_WHEELS ? NT_MAX_WHEELS : p->wheel_count);
    /* Centre of mass: the hull's CM is the body origin; the damper sphere sits at it. */
    double mass = p->body.mass;
    nt_vec3 moment = nt_vec3_zero();
    for (int k = 0; k < nw; k++) {
        mass += p->wheels[k].mass;
        moment = nt_vec3_madd(moment, p->wheels[k].position, p->wheels[k].mass);
    }
    nt_vec3 cm = mass > 0.0 ? nt_vec3_scale(moment, 1.0 / mass) : nt_vec3_zero();

    /* Each part about the system CM: its own inertia plus m (|d|² E − d dᵀ), d = part CM − cm. */
    nt_mat3 inertia = nt_inertia_shift(nt_body_inertia(&p->body), p->body.mass, nt_vec3_neg(cm));
    for (int k = 0; k < nw; k++) {
        const nt_wheel_def *w = &p->wheels[k];
        inertia = nt_mat3_add(inertia, nt_inertia_shift(wheel_inertia_body(w), w->mass, nt_vec3_sub(w->position, cm)));
    }
    /* The damper's inner sphere: scalar inertia, the same about any axis through any point for
     * a massless sphere (mass 0 in the shift), so it adds J E. */
    if (p->damper.enabled)
        inertia = nt_mat3_add(inertia, nt_mat3_scale(nt_mat3_identity(), p->damper.inertia));

    /* Symmetrise: the sum is symmetric to rounding, and downstream code assumes it exactly. */
    for (int i = 0; i < 3; i++)
        for (int j = i + 1; j < 3; j++) {
            double s = 0.5 * (inertia.m[i][j] + inertia.m[j][i]);
            inertia.m[i][j] = inertia.m[j][i] = s;
        }

    dest->mass = mass;
    dest->cm = cm;
    dest->inertia = inertia;
    nt_inertia_principal(inertia, &dest->principal_moments, &dest->principal_axes);
}

/* Relative tolerance for "two transverse moments are equal": a cylinder typed in with rounded
 * moments is still a cylinder, a measurably asymmetric body is not. */
#define AXISYM_RTOL 1e-9

static bool nearly_equal(double a, double b)
{
    return fabs(a - b) <= AXISYM_RTOL * fmax(fabs(a), fabs(b));
}

void nt_body_equivalent_shape(const nt_body_def *body, nt_equivalent_shape *dest)
{
    if (!body || !dest)
        return;
    memset(dest, 0, sizeof *dest);
    dest->shape = body->shape;
    dest->axes = nt_mat3_identity();
    if (body->shape != NT_SHAPE_AUTO) {
        dest->size = body->size;
        dest->radius = body->radius;
        dest->length = body->length;
        return;
    }
    nt_vec3 mom;
    nt_mat3 ax;
    nt_inertia_principal(body->inertia, &mom, &ax);
    double m = body->mass;
    dest->axes = ax;
    dest->shape = NT_SHAPE_BOX;
    if (!(m > 0.0) || !isfinite(mom.x) || !body->has_inertia)
        return;
    double i1 = mom.x, i2 = mom.y, i3 = mom.z;
    bool all_equal = nearly_equal(i1, i3);
    /* The unique moment of an axisymmetric body and the transverse pair's mean. */
    if (!all_equal && (nearly_equal(i1, i2) || nearly_equal(i2, i3))) {
        bool oblate = nearly_equal(i1, i2); /* unique axis is the largest, row 2 */
        double c = oblate ? i3 : i1;
        double a = oblate ? 0.5 * (i1 + i2) : 0.5 * (i2 + i3);
        /* C = m r²/2 and A = m (3 r² + l²)/12 solved for r and l. */
        double r2 = 2.0 * c / m;
        double l2 = 12.0 * a / m - 3.0 * r2;
        if (l2 >= 0.0) {
            dest->shape = NT_SHAPE_CYLINDER;
            dest->radius = sqrt(r2);
            dest->length = sqrt(l2);
            if (!oblate) {
                /* Unique axis e1 becomes the shape's z: rows (e2, e3, e1), a cyclic
                 * permutation, so still right-handed. */
                nt_mat3 r;
                for (int j = 0; j < 3; j++) {
                    r.m[0][j] = ax.m[1][j];
                    r.m[1][j] = ax.m[2][j];
                    r.m[2][j] = ax.m[0][j];
                }
                dest->axes = r;
            }
            return;
        }
    }
    /* Box: I1 = m (b² + c²)/12 and cyclically, so a² = 6 (I2 + I3 − I1)/m, etc. A valid body
     * has every bracket >= 0 (triangle inequality); clamp rounding at a flat plate. */
    dest->size = nt_vec3_make(sqrt(fmax(0.0, 6.0 * (i2 + i3 - i1) / m)), sqrt(fmax(0.0, 6.0 * (i1 + i3 - i2) / m)),
                              sqrt(fmax(0.0, 6.0 * (i1 + i2 - i3) / m)));
}
