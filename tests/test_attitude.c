/* Attitude representations: all 12 Euler sequences round-trip through quaternions and
 * matrices, the kinematic matrix S matches a finite difference, Shepperd's method inverts
 * nt_quat_to_mat3. */
#include "nt_test.h"
#include "nutate/attitude.h"

static const int sequences[12] = { 121, 131, 212, 232, 313, 323, 123, 132, 213, 231, 312, 321 };

/* A small deterministic generator (tests must not depend on the libc rand). */
static unsigned long long rng_state = 0x9e3779b97f4a7c15ULL;
static double uniform(double a, double b)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return a + (b - a) * (double)(rng_state >> 11) / 9007199254740992.0;
}

static bool symmetric(nt_euler_seq s)
{
    return s.i == s.k;
}

/* Angles in the principal range of each sequence, kept away from the singular middle angles. */
static nt_vec3 random_angles(nt_euler_seq s)
{
    double b = symmetric(s) ? uniform(0.01, NT_PI - 0.01) : uniform(-NT_PI / 2 + 0.01, NT_PI / 2 - 0.01);
    return (nt_vec3){ uniform(-NT_PI, NT_PI), b, uniform(-NT_PI, NT_PI) };
}

static double quat_distance(nt_quat a, nt_quat b)
{
    double d = fabs(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z);
    return 1.0 - fmin(1.0, d); /* 0 when equal up to sign */
}

static nt_mat3 elementary(int axis, double angle)
{
    double c = cos(angle), s = sin(angle);
    nt_mat3 r = nt_mat3_identity();
    int a = (axis + 1) % 3, b = (axis + 2) % 3;
    r.m[a][a] = c;
    r.m[a][b] = -s;
    r.m[b][a] = s;
    r.m[b][b] = c;
    return r;
}

static void test_parse_accepts_exactly_the_12_sequences(void)
{
    int valid = 0;
    for (int d = 100; d <= 999; d++)
        valid += nt_euler_seq_parse(d, NULL);
    ENSURE(valid == 12);
    for (int i = 0; i < 12; i++)
        ENSURE(nt_euler_seq_parse(sequences[i], NULL));
    ENSURE(!nt_euler_seq_parse(113, NULL));
    ENSURE(!nt_euler_seq_parse(1234, NULL));
}

/* The quaternion equals the product of elementary rotation matrices Ri(a) Rj(b) Rk(c) (the
 * definition in attitude.h), to rounding: 1e-14 on entries of size 1. */
static void test_euler_to_quat_matches_matrix_product(void)
{
    for (int n = 0; n < 12; n++) {
        nt_euler_seq s;
        nt_euler_seq_parse(sequences[n], &s);
        for (int trial = 0; trial < 50; trial++) {
            nt_vec3 a = random_angles(s);
            nt_mat3 r = nt_mat3_mul(nt_mat3_mul(elementary(s.i, a.x), elementary(s.j, a.y)), elementary(s.k, a.z));
            nt_mat3 rq = nt_quat_to_mat3(nt_euler_to_quat(s, a));
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++)
                    ENSURE_NEAR(rq.m[i][j], r.m[i][j], 1e-14);
        }
    }
}

/* euler -> quat -> euler gives the same angles (they are in the principal range) to 1e-12 rad,
 * and quat -> euler -> quat the same attitude, over 200 random attitudes per sequence. */
static void test_euler_round_trip_all_sequences(void)
{
    for (int n = 0; n < 12; n++) {
        nt_euler_seq s;
        nt_euler_seq_parse(sequences[n], &s);
        int bad = 0;
        for (int trial = 0; trial < 200; trial++) {
            nt_vec3 a = random_angles(s);
            nt_quat q = nt_euler_to_quat(s, a);
            nt_vec3 b = nt_euler_from_quat(s, q);
            if (fabs(a.x - b.x) > 1e-12 || fabs(a.y - b.y) > 1e-12 || fabs(a.z - b.z) > 1e-12) {
                if (bad++ == 0)
                    fprintf(stderr, "seq %d: (%.15g %.15g %.15g) -> (%.15g %.15g %.15g)\n", sequences[n], a.x, a.y, a.z,
                            b.x, b.y, b.z);
            }
            /* a random unit quaternion (not from angles) also round-trips */
            nt_quat r = nt_quat_normalize((nt_quat){ uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1) });
            nt_quat r2 = nt_euler_to_quat(s, nt_euler_from_quat(s, r));
            ENSURE_NEAR(quat_distance(r, r2), 0.0, 1e-14);
            /* the middle angle lies in its documented range */
            nt_vec3 e = nt_euler_from_quat(s, r);
            if (symmetric(s))
                ENSURE(e.y >= 0.0 && e.y <= NT_PI);
            else
                ENSURE(e.y >= -NT_PI / 2 && e.y <= NT_PI / 2);
        }
        ENSURE_MSG(bad == 0, "sequence %d: %d of 200 angle triples did not round-trip", sequences[n], bad);
    }
}

/* At the singular middle angle (0 or pi for symmetric, +-pi/2 for asymmetric) the attitude
 * still round-trips (only a combination of a and c is defined); 1e-12 in quaternion distance
 * (distance ~ angle^2/8, so this is ~3e-6 rad at worst: the conditioning at gimbal lock). */
static void test_euler_singular_attitudes_round_trip(void)
{
    for (int n = 0; n < 12; n++) {
        nt_euler_seq s;
        nt_euler_seq_parse(sequences[n], &s);
        double mids[2] = { symmetric(s) ? 0.0 : NT_PI / 2, symmetric(s) ? NT_PI : -NT_PI / 2 };
        for (int m = 0; m < 2; m++)
            for (int trial = 0; trial < 20; trial++) {
                nt_vec3 a = { uniform(-NT_PI, NT_PI), mids[m], uniform(-NT_PI, NT_PI) };
                nt_quat q = nt_euler_to_quat(s, a);
                nt_quat q2 = nt_euler_to_quat(s, nt_euler_from_quat(s, q));
                ENSURE_MSG(quat_distance(q, q2) < 1e-12, "seq %d mid %g: distance %g", sequences[n], mids[m],
                           quat_distance(q, q2));
            }
    }
}

/* omega_body = S(angles) d(angles)/dt against omega = 2 vec(q* ⊗ dq/dt) with dq/dt by a
 * central difference (h = 1e-6: truncation ~h^2 = 1e-12, rounding ~1e-16/h = 1e-10), 1e-8. */
static void test_rate_matrix_matches_finite_difference(void)
{
    for (int n = 0; n < 12; n++) {
        nt_euler_seq s;
        nt_euler_seq_parse(sequences[n], &s);
        for (int trial = 0; trial < 20; trial++) {
            nt_vec3 a = random_angles(s);
            nt_vec3 rate = { uniform(-1, 1), uniform(-1, 1), uniform(-1, 1) };
            double h = 1e-6;
            nt_quat qp = nt_euler_to_quat(s, nt_vec3_madd(a, rate, h));
            nt_quat qm = nt_euler_to_quat(s, nt_vec3_madd(a, rate, -h));
            nt_quat q = nt_euler_to_quat(s, a);
            nt_quat qd = { (qp.w - qm.w) / (2 * h), (qp.x - qm.x) / (2 * h), (qp.y - qm.y) / (2 * h),
                           (qp.z - qm.z) / (2 * h) };
            nt_quat wq = nt_quat_mul(nt_quat_conj(q), qd);
            nt_vec3 w_fd = { 2 * wq.x, 2 * wq.y, 2 * wq.z };
            nt_vec3 w_s = nt_mat3_mulv(nt_euler_rate_matrix(s, a), rate);
            ENSURE_NEAR(w_s.x, w_fd.x, 1e-8);
            ENSURE_NEAR(w_s.y, w_fd.y, 1e-8);
            ENSURE_NEAR(w_s.z, w_fd.z, 1e-8);
        }
    }
}

/* Shepperd's method inverts nt_quat_to_mat3 for random attitudes, including rotations near pi
 * about each axis (where the trace branch would lose accuracy), to 1e-15 in distance. */
static void test_quat_from_matrix_inverts_to_matrix(void)
{
    for (int trial = 0; trial < 500; trial++) {
        nt_quat q = nt_quat_normalize((nt_quat){ uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1) });
        if (trial < 30) {
            nt_vec3 axis = { trial % 3 == 0, trial % 3 == 1, trial % 3 == 2 };
            q = nt_quat_from_axis_angle(nt_vec3_madd(axis, nt_vec3_make(1, 1, 1), 1e-3 * uniform(-1, 1)),
                                        NT_PI - 1e-4 * trial);
        }
        nt_quat q2 = nt_quat_from_mat3(nt_quat_to_mat3(q));
        ENSURE_NEAR(quat_distance(q, q2), 0.0, 1e-15);
        ENSURE(q2.w >= 0.0);
    }
}

static void test_axis_angle(void)
{
    nt_vec3 axis;
    double angle;
    nt_quat q = nt_quat_from_axis_angle(nt_vec3_make(0, 3, 4), 2.5);
    nt_quat_to_axis_angle(q, &axis, &angle);
    ENSURE_NEAR(angle, 2.5, 1e-14);
    ENSURE_NEAR(axis.y, 0.6, 1e-14);
    ENSURE_NEAR(axis.z, 0.8, 1e-14);
    /* -q is the same rotation: same axis and angle in [0, pi] */
    nt_quat_to_axis_angle((nt_quat){ -q.w, -q.x, -q.y, -q.z }, &axis, &angle);
    ENSURE_NEAR(angle, 2.5, 1e-14);
    ENSURE_NEAR(axis.z, 0.8, 1e-14);
    nt_quat_to_axis_angle(nt_quat_identity(), &axis, &angle);
    ENSURE(angle == 0.0 && axis.x == 1.0);
}

int main(void)
{
    RUN(test_parse_accepts_exactly_the_12_sequences);
    RUN(test_euler_to_quat_matches_matrix_product);
    RUN(test_euler_round_trip_all_sequences);
    RUN(test_euler_singular_attitudes_round_trip);
    RUN(test_rate_matrix_matches_finite_difference);
    RUN(test_quat_from_matrix_inverts_to_matrix);
    RUN(test_axis_angle);
    return nt_test_finish();
}
