/* nutate — attitude representations and conversions (Shuster's survey), double precision.
 *
 * Quaternions are (w, x, y, z) and rotate body vectors into the reference frame (vecmath.h).
 * An Euler sequence "ijk" (axes 1, 2, 3) with angles (a, b, c) means: from the reference frame,
 * rotate by a about axis i, then by b about the new axis j, then by c about the newest axis k;
 * the result is the body frame. So q = q_i(a) ⊗ q_j(b) ⊗ q_k(c).
 * All 12 sequences are supported: 6 symmetric (121 131 212 232 313 323), 6 asymmetric
 * (123 132 213 231 312 321).
 * Owner: the sim module.
 * Threads: any thread, no shared state: each call works on what it is given. */
#ifndef NUTATE_ATTITUDE_H
#define NUTATE_ATTITUDE_H

#include <stdbool.h>

#include "nutate/export.h"
#include "nutate/vecmath.h"

#ifdef __cplusplus
extern "C" {
#endif

/* An Euler sequence as three axis indices 0..2 (axis 1 is index 0). */
typedef struct nt_euler_seq {
    int i, j, k;
} nt_euler_seq;

/* Parses "313", "123", ...; returns false for anything that is not one of the 12 valid sequences. */
/* The rotation taking +z onto the unit vector a (a mesh's axis onto a direction): about z x a
 * by acos(a.z); the identity within 1e-12 of +z, a half turn about x within 1e-12 of -z. */
NT_API nt_quat nt_quat_z_to(nt_vec3 a);
NT_API bool nt_euler_seq_parse(int digits, nt_euler_seq *dest);

/* Body-to-reference quaternion from Euler angles, rad. */
NT_API nt_quat nt_euler_to_quat(nt_euler_seq seq, nt_vec3 angles);

/* Euler angles, rad, from a body-to-reference quaternion. The middle angle is in [0, pi] for
 * symmetric sequences and [-pi/2, pi/2] for asymmetric ones; at the singularity the first
 * angle is set to 0. */
NT_API nt_vec3 nt_euler_from_quat(nt_euler_seq seq, nt_quat q);

/* Kinematic matrix S(angles): omega_body = S(angles) * d(angles)/dt, rad/s. */
NT_API nt_mat3 nt_euler_rate_matrix(nt_euler_seq seq, nt_vec3 angles);

/* Quaternion from a proper rotation matrix R (v_ref = R v_body), Shepperd's method, w >= 0. */
NT_API nt_quat nt_quat_from_mat3(nt_mat3 r);

/* Euler axis (unit) and angle in [0, pi], rad. Identity gives axis (1, 0, 0), angle 0. */
NT_API void nt_quat_to_axis_angle(nt_quat q, nt_vec3 *axis, double *angle);

#ifdef __cplusplus
}
#endif

#endif
