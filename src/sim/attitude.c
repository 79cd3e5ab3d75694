/* nutate — Euler sequences, rotation matrices, axis-angle (Shuster, "A survey of attitude
 * representations", 1993), in the body-to-reference convention of vecmath.h. */
#include "nutate/attitude.h"

bool nt_euler_seq_parse(int digits, nt_euler_seq *dest)
{
    int i = digits / 100, j = (digits / 10) % 10, k = digits % 10;
    if (digits < 100 || digits > 999 || i < 1 || i > 3 || j < 1 || j > 3 || k < 1 || k > 3)
        return false;
    if (i == j || j == k)
        return false;
    if (dest)
        *dest = (nt_euler_seq){ i - 1, j - 1, k - 1 };
    return true;
}

static nt_vec3 unit_axis(int i)
{
    return (nt_vec3){ i == 0 ? 1.0 : 0.0, i == 1 ? 1.0 : 0.0, i == 2 ? 1.0 : 0.0 };
}

nt_quat nt_euler_to_quat(nt_euler_seq seq, nt_vec3 angles)
{
    nt_quat qa = nt_quat_from_axis_angle(unit_axis(seq.i), angles.x);
    nt_quat qb = nt_quat_from_axis_angle(unit_axis(seq.j), angles.y);
    nt_quat qc = nt_quat_from_axis_angle(unit_axis(seq.k), angles.z);
    return nt_quat_mul(nt_quat_mul(qa, qb), qc);
}

/* Derivation: with R = Ri(a) Rj(b) Rk(c) (active element rotations, v_ref = R v_body), the
 * extraction is written once for every sequence through index permutations.
 *
 * Asymmetric sequences (i, j, k distinct): let s = +1 when (i, j, k) is a cyclic order of
 * (0, 1, 2), else -1. Multiplying out (e.g. 1-2-3: R = Rx(a) Ry(b) Rz(c)) gives
 *   R[i][k] = s sin b,
 *   R[j][k] = -s sin a cos b,  R[k][k] = cos a cos b,
 *   R[i][j] = -s cos b sin c,  R[i][i] = cos b cos c.
 * b is taken with atan2 against cos b = hypot(R[i][i], R[i][j]) rather than asin(R[i][k]),
 * which loses half the digits near b = +-pi/2. At the singularity (cos b = 0) only a + s c or
 * a - s c is defined; with a = 0, R = Rj(b) Rk(c) and row j of that is row j of Rk(c):
 *   R[j][i] = s sin c, R[j][j] = cos c.
 *
 * Symmetric sequences (k == i), m the third axis, s = +1 when (i, j, m) is cyclic. From
 * R = Ri(a) Rj(b) Ri(c) (e.g. 3-1-3):
 *   R[i][i] = cos b,
 *   R[j][i] = sin a sin b,  R[m][i] = -s cos a sin b,
 *   R[i][j] = sin b sin c,  R[i][m] =  s sin b cos c.
 * b = atan2(hypot(R[i][j], R[i][m]), R[i][i]) in [0, pi]. At the singularity (sin b = 0) set
 * a = 0: R = Rj(b) Ri(c); Rj(0 or pi) keeps axis j and multiplies axes i and m by cos b, so
 *   R[j][j] = cos c, R[m][j] = s cos b sin c.
 * (The hurried first version dropped the cos b factor there, so b = pi came out with c of
 * the wrong sign, and used asin/acos for b.) */
nt_vec3 nt_euler_from_quat(nt_euler_seq seq, nt_quat q)
{
    /* Below this |cos b| (asymmetric) or |sin b| (symmetric) the first and third axes are
     * taken as aligned: the angles' sum is then all that the matrix still determines to
     * better than ~1e-7 rad. */
    const double singular = 1e-10;
    nt_mat3 r = nt_quat_to_mat3(nt_quat_normalize(q));
    int i = seq.i, j = seq.j, k = seq.k;
    double a, b, c;
    if (i != k) {
        double s = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
        double cb = hypot(r.m[i][i], r.m[i][j]);
        b = atan2(s * r.m[i][k], cb);
        if (cb > singular) {
            a = atan2(-s * r.m[j][k], r.m[k][k]);
            c = atan2(-s * r.m[i][j], r.m[i][i]);
        } else {
            a = 0.0;
            c = atan2(s * r.m[j][i], r.m[j][j]);
        }
    } else {
        int m = 3 - i - j;
        double s = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
        double sb = hypot(r.m[i][j], r.m[i][m]);
        b = atan2(sb, r.m[i][i]);
        if (sb > singular) {
            a = atan2(r.m[j][i], -s * r.m[m][i]);
            c = atan2(r.m[i][j], s * r.m[i][m]);
        } else {
            double cb = r.m[i][i] >= 0.0 ? 1.0 : -1.0;
            a = 0.0;
            c = atan2(s * cb * r.m[m][j], r.m[j][j]);
        }
    }
    return (nt_vec3){ a, b, c };
}

/* omega_body = Rk(c)ᵀ Rj(b)ᵀ ȧ e_i + Rk(c)ᵀ ḃ e_j + ċ e_k: the columns of S are those axes. */
nt_mat3 nt_euler_rate_matrix(nt_euler_seq seq, nt_vec3 angles)
{
    nt_quat qb = nt_quat_from_axis_angle(unit_axis(seq.j), angles.y);
    nt_quat qc = nt_quat_from_axis_angle(unit_axis(seq.k), angles.z);
    nt_vec3 col0 = nt_quat_rotate_inv(nt_quat_mul(qb, qc), unit_axis(seq.i));
    nt_vec3 col1 = nt_quat_rotate_inv(qc, unit_axis(seq.j));
    nt_vec3 col2 = unit_axis(seq.k);
    nt_mat3 s = { { { col0.x, col1.x, col2.x }, { col0.y, col1.y, col2.y }, { col0.z, col1.z, col2.z } } };
    return s;
}

nt_quat nt_quat_from_mat3(nt_mat3 r)
{
    double tr = r.m[0][0] + r.m[1][1] + r.m[2][2];
    nt_quat q;
    if (tr >= r.m[0][0] && tr >= r.m[1][1] && tr >= r.m[2][2]) {
        double s = 2.0 * sqrt(1.0 + tr);
        q = (nt_quat){ 0.25 * s, (r.m[2][1] - r.m[1][2]) / s, (r.m[0][2] - r.m[2][0]) / s,
                       (r.m[1][0] - r.m[0][1]) / s };
    } else if (r.m[0][0] >= r.m[1][1] && r.m[0][0] >= r.m[2][2]) {
        double s = 2.0 * sqrt(1.0 + r.m[0][0] - r.m[1][1] - r.m[2][2]);
        q = (nt_quat){ (r.m[2][1] - r.m[1][2]) / s, 0.25 * s, (r.m[0][1] + r.m[1][0]) / s,
                       (r.m[0][2] + r.m[2][0]) / s };
    } else if (r.m[1][1] >= r.m[2][2]) {
        double s = 2.0 * sqrt(1.0 - r.m[0][0] + r.m[1][1] - r.m[2][2]);
        q = (nt_quat){ (r.m[0][2] - r.m[2][0]) / s, (r.m[0][1] + r.m[1][0]) / s, 0.25 * s,
                       (r.m[1][2] + r.m[2][1]) / s };
    } else {
        double s = 2.0 * sqrt(1.0 - r.m[0][0] - r.m[1][1] + r.m[2][2]);
        q = (nt_quat){ (r.m[1][0] - r.m[0][1]) / s, (r.m[0][2] + r.m[2][0]) / s, (r.m[1][2] + r.m[2][1]) / s,
                       0.25 * s };
    }
    if (q.w < 0.0)
        q = (nt_quat){ -q.w, -q.x, -q.y, -q.z };
    return nt_quat_normalize(q);
}

void nt_quat_to_axis_angle(nt_quat q, nt_vec3 *axis, double *angle)
{
    q = nt_quat_normalize(q);
    if (q.w < 0.0)
        q = (nt_quat){ -q.w, -q.x, -q.y, -q.z };
    nt_vec3 v = { q.x, q.y, q.z };
    double s = nt_vec3_norm(v);
    double a = 2.0 * atan2(s, q.w);
    if (angle)
        *angle = a;
    if (axis)
        *axis = s > 0.0 ? nt_vec3_scale(v, 1.0 / s) : nt_vec3_make(1.0, 0.0, 0.0);
}

nt_quat nt_quat_z_to(nt_vec3 a)
{
    double c = a.z; /* z . a */
    if (c > 1.0 - 1e-12)
        return nt_quat_identity();
    if (c < -1.0 + 1e-12)
        return (nt_quat){ 0.0, 1.0, 0.0, 0.0 };
    return nt_quat_from_axis_angle(nt_vec3_cross((nt_vec3){ 0, 0, 1 }, a), acos(c));
}
