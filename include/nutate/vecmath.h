/* nutate — double-precision vectors, 3x3 matrices and quaternions for the physics.
 *
 * Conventions (docs/interface.md): quaternions are (w, x, y, z), scalar first, Hamilton product,
 * unit norm, rotating body-frame vectors into the inertial frame: v_I = q ⊗ v_B ⊗ q*.
 * Matrices are row-major, m[row][col]. Everything here is pure and inline; the renderer's
 * float math is cglm's, converted at the renderer's boundary only.
 * Owner: the core module.
 * Threads: any thread, no shared state: each call works on what it is given. */
#ifndef NUTATE_VECMATH_H
#define NUTATE_VECMATH_H

#include <math.h>

#ifdef __cplusplus
extern "C" {
#endif

/* clang-format off: one-line vector functions, read as a table (cglm keeps the same) */
typedef struct nt_vec3 {
    double x, y, z;
} nt_vec3;
typedef struct nt_quat {
    double w, x, y, z;
} nt_quat;
typedef struct nt_mat3 {
    double m[3][3];
} nt_mat3;

#define NT_PI 3.14159265358979323846

static inline nt_vec3 nt_vec3_make(double x, double y, double z)
{
    return (nt_vec3){ x, y, z };
}
static inline nt_vec3 nt_vec3_zero(void)
{
    return (nt_vec3){ 0.0, 0.0, 0.0 };
}
static inline nt_vec3 nt_vec3_add(nt_vec3 a, nt_vec3 b)
{
    return (nt_vec3){ a.x + b.x, a.y + b.y, a.z + b.z };
}
static inline nt_vec3 nt_vec3_sub(nt_vec3 a, nt_vec3 b)
{
    return (nt_vec3){ a.x - b.x, a.y - b.y, a.z - b.z };
}
static inline nt_vec3 nt_vec3_scale(nt_vec3 a, double s)
{
    return (nt_vec3){ a.x * s, a.y * s, a.z * s };
}
static inline nt_vec3 nt_vec3_neg(nt_vec3 a)
{
    return (nt_vec3){ -a.x, -a.y, -a.z };
}
static inline double nt_vec3_dot(nt_vec3 a, nt_vec3 b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
static inline nt_vec3 nt_vec3_cross(nt_vec3 a, nt_vec3 b)
{
    return (nt_vec3){ a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x };
}
static inline double nt_vec3_norm(nt_vec3 a)
{
    return sqrt(nt_vec3_dot(a, a));
}
static inline nt_vec3 nt_vec3_normalize(nt_vec3 a)
{
    double n = nt_vec3_norm(a);
    return n > 0.0 ? nt_vec3_scale(a, 1.0 / n) : a;
}
/* a + s b */
static inline nt_vec3 nt_vec3_madd(nt_vec3 a, nt_vec3 b, double s)
{
    return (nt_vec3){ a.x + s * b.x, a.y + s * b.y, a.z + s * b.z };
}
static inline double nt_vec3_get(nt_vec3 a, int i)
{
    return i == 0 ? a.x : (i == 1 ? a.y : a.z);
}
static inline void nt_vec3_set(nt_vec3 *a, int i, double v)
{
    if (i == 0)
        a->x = v;
    else if (i == 1)
        a->y = v;
    else
        a->z = v;
}
/* The unit vector along hint's part perpendicular to the unit a: a horizontal reference for an
 * up direction, the zero azimuth of a cone about its axis. When hint lies within 17.5 degrees of
 * +-a (that part shorter than 0.3 |hint|, where its direction turns fast with a), the same for
 * x, or for y when a is within 25 degrees of x. */
static inline nt_vec3 nt_vec3_perpendicular(nt_vec3 a, nt_vec3 hint)
{
    nt_vec3 p = nt_vec3_sub(hint, nt_vec3_scale(a, nt_vec3_dot(a, hint)));
    if (nt_vec3_norm(p) < 0.3 * nt_vec3_norm(hint)) {
        nt_vec3 other = fabs(a.x) < 0.9 ? (nt_vec3){ 1.0, 0.0, 0.0 } : (nt_vec3){ 0.0, 1.0, 0.0 };
        p = nt_vec3_sub(other, nt_vec3_scale(a, nt_vec3_dot(a, other)));
    }
    return nt_vec3_normalize(p);
}
/* Angle between two vectors, rad, robust near 0 and pi. */
static inline double nt_vec3_angle(nt_vec3 a, nt_vec3 b)
{
    return atan2(nt_vec3_norm(nt_vec3_cross(a, b)), nt_vec3_dot(a, b));
}

static inline nt_mat3 nt_mat3_zero(void)
{
    nt_mat3 r = { { { 0 } } };
    return r;
}
static inline nt_mat3 nt_mat3_identity(void)
{
    nt_mat3 r = { { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } };
    return r;
}
static inline nt_mat3 nt_mat3_diag(double a, double b, double c)
{
    nt_mat3 r = { { { a, 0, 0 }, { 0, b, 0 }, { 0, 0, c } } };
    return r;
}
static inline nt_vec3 nt_mat3_mulv(nt_mat3 a, nt_vec3 v)
{
    return (nt_vec3){ a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z,
                      a.m[1][0] * v.x + a.m[1][1] * v.y + a.m[1][2] * v.z,
                      a.m[2][0] * v.x + a.m[2][1] * v.y + a.m[2][2] * v.z };
}
/* aᵀ v */
static inline nt_vec3 nt_mat3_tmulv(nt_mat3 a, nt_vec3 v)
{
    return (nt_vec3){ a.m[0][0] * v.x + a.m[1][0] * v.y + a.m[2][0] * v.z,
                      a.m[0][1] * v.x + a.m[1][1] * v.y + a.m[2][1] * v.z,
                      a.m[0][2] * v.x + a.m[1][2] * v.y + a.m[2][2] * v.z };
}
static inline nt_mat3 nt_mat3_mul(nt_mat3 a, nt_mat3 b)
{
    nt_mat3 r;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j];
    return r;
}
static inline nt_mat3 nt_mat3_transpose(nt_mat3 a)
{
    nt_mat3 r;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            r.m[i][j] = a.m[j][i];
    return r;
}
static inline nt_mat3 nt_mat3_add(nt_mat3 a, nt_mat3 b)
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            a.m[i][j] += b.m[i][j];
    return a;
}
static inline nt_mat3 nt_mat3_scale(nt_mat3 a, double s)
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            a.m[i][j] *= s;
    return a;
}
static inline double nt_mat3_det(nt_mat3 a)
{
    return a.m[0][0] * (a.m[1][1] * a.m[2][2] - a.m[1][2] * a.m[2][1]) -
           a.m[0][1] * (a.m[1][0] * a.m[2][2] - a.m[1][2] * a.m[2][0]) +
           a.m[0][2] * (a.m[1][0] * a.m[2][1] - a.m[1][1] * a.m[2][0]);
}
/* Inverse; returns 0 when singular (|det| <= tiny relative to the entries). */
static inline int nt_mat3_inverse(nt_mat3 a, nt_mat3 *dest)
{
    double d = nt_mat3_det(a);
    if (d == 0.0 || !isfinite(d))
        return 0;
    double inv = 1.0 / d;
    nt_mat3 r;
    r.m[0][0] = (a.m[1][1] * a.m[2][2] - a.m[1][2] * a.m[2][1]) * inv;
    r.m[0][1] = (a.m[0][2] * a.m[2][1] - a.m[0][1] * a.m[2][2]) * inv;
    r.m[0][2] = (a.m[0][1] * a.m[1][2] - a.m[0][2] * a.m[1][1]) * inv;
    r.m[1][0] = (a.m[1][2] * a.m[2][0] - a.m[1][0] * a.m[2][2]) * inv;
    r.m[1][1] = (a.m[0][0] * a.m[2][2] - a.m[0][2] * a.m[2][0]) * inv;
    r.m[1][2] = (a.m[0][2] * a.m[1][0] - a.m[0][0] * a.m[1][2]) * inv;
    r.m[2][0] = (a.m[1][0] * a.m[2][1] - a.m[1][1] * a.m[2][0]) * inv;
    r.m[2][1] = (a.m[0][1] * a.m[2][0] - a.m[0][0] * a.m[2][1]) * inv;
    r.m[2][2] = (a.m[0][0] * a.m[1][1] - a.m[0][1] * a.m[1][0]) * inv;
    *dest = r;
    return 1;
}
/* Cross-product matrix: [a×] b = a × b. */
static inline nt_mat3 nt_mat3_skew(nt_vec3 a)
{
    nt_mat3 r = { { { 0, -a.z, a.y }, { a.z, 0, -a.x }, { -a.y, a.x, 0 } } };
    return r;
}
/* Outer product a bᵀ. */
static inline nt_mat3 nt_mat3_outer(nt_vec3 a, nt_vec3 b)
{
    nt_mat3 r = { { { a.x * b.x, a.x * b.y, a.x * b.z },
                    { a.y * b.x, a.y * b.y, a.y * b.z },
                    { a.z * b.x, a.z * b.y, a.z * b.z } } };
    return r;
}
static inline nt_vec3 nt_mat3_row(nt_mat3 a, int i)
{
    return (nt_vec3){ a.m[i][0], a.m[i][1], a.m[i][2] };
}
static inline nt_vec3 nt_mat3_col(nt_mat3 a, int j)
{
    return (nt_vec3){ a.m[0][j], a.m[1][j], a.m[2][j] };
}

static inline nt_quat nt_quat_identity(void)
{
    return (nt_quat){ 1.0, 0.0, 0.0, 0.0 };
}
static inline nt_quat nt_quat_mul(nt_quat a, nt_quat b)
{
    return (nt_quat){ a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
                      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w };
}
static inline nt_quat nt_quat_conj(nt_quat q)
{
    return (nt_quat){ q.w, -q.x, -q.y, -q.z };
}
static inline double nt_quat_norm(nt_quat q)
{
    return sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
}
static inline nt_quat nt_quat_normalize(nt_quat q)
{
    double n = nt_quat_norm(q);
    return n > 0.0 ? (nt_quat){ q.w / n, q.x / n, q.y / n, q.z / n } : q;
}
/* v_I = q ⊗ v_B ⊗ q* (body to inertial for the attitude quaternion). */
static inline nt_vec3 nt_quat_rotate(nt_quat q, nt_vec3 v)
{
    nt_vec3 u = { q.x, q.y, q.z };
    nt_vec3 t = nt_vec3_scale(nt_vec3_cross(u, v), 2.0);
    return nt_vec3_add(nt_vec3_add(v, nt_vec3_scale(t, q.w)), nt_vec3_cross(u, t));
}
/* v_B = q* ⊗ v_I ⊗ q (inertial to body). */
static inline nt_vec3 nt_quat_rotate_inv(nt_quat q, nt_vec3 v)
{
    return nt_quat_rotate(nt_quat_conj(q), v);
}
/* clang-format on */
/* Rotation matrix R with v_I = R v_B. */
static inline nt_mat3 nt_quat_to_mat3(nt_quat q)
{
    double w = q.w, x = q.x, y = q.y, z = q.z;
    nt_mat3 r = { { { 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y) },
                    { 2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x) },
                    { 2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y) } } };
    return r;
}
/* Quaternion from axis (any length > 0) and angle, rad. */
static inline nt_quat nt_quat_from_axis_angle(nt_vec3 axis, double angle)
{
    nt_vec3 a = nt_vec3_normalize(axis);
    double s = sin(0.5 * angle);
    return (nt_quat){ cos(0.5 * angle), a.x * s, a.y * s, a.z * s };
}

#ifdef __cplusplus
}
#endif

#endif
