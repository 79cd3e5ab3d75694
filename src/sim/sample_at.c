/* nutate — a trajectory's state at any time t (nt_trajectory_sample_at, include/nutate/sim.h):
 * between samples, the interpolation every frame and figure reads. */
#include <math.h>

#include "nutate/sim.h"

static double wrap_pi(double a)
{
    return a - 2.0 * NT_PI * floor((a + NT_PI) / (2.0 * NT_PI));
}

void nt_trajectory_sample_at(const nt_trajectory *traj, double t, nt_sample *dest)
{
    if (!traj || !dest || traj->count < 1 || !traj->samples)
        return;
    int n = traj->count;
    double u = traj->dt > 0.0 ? t / traj->dt : 0.0;
    if (!(u > 0.0)) {
        *dest = traj->samples[0];
        return;
    }
    if (u >= (double)(n - 1)) {
        *dest = traj->samples[n - 1];
        return;
    }
    double k = floor(u);
    double f = u - k;
    int i = (int)k;
    /* Frame times are usually sample times up to rounding: take the sample itself. */
    if (f < 1e-9) {
        *dest = traj->samples[i];
        return;
    }
    if (f > 1.0 - 1e-9) {
        *dest = traj->samples[i + 1];
        return;
    }
    const nt_sample *a = &traj->samples[i], *b = &traj->samples[i + 1];
    *dest = *a;
    dest->t = t;
    /* Normalised lerp on the shorter arc: between samples a frame apart the difference from
     * slerp is far below a pixel. */
    double sgn = a->q.w * b->q.w + a->q.x * b->q.x + a->q.y * b->q.y + a->q.z * b->q.z < 0.0 ? -1.0 : 1.0;
    nt_quat q = { a->q.w + f * (sgn * b->q.w - a->q.w), a->q.x + f * (sgn * b->q.x - a->q.x),
                  a->q.y + f * (sgn * b->q.y - a->q.y), a->q.z + f * (sgn * b->q.z - a->q.z) };
    dest->q = nt_quat_normalize(q);
    dest->omega = nt_vec3_madd(a->omega, nt_vec3_sub(b->omega, a->omega), f);
    dest->h = nt_vec3_madd(a->h, nt_vec3_sub(b->h, a->h), f);
    dest->p = nt_vec3_madd(a->p, nt_vec3_sub(b->p, a->p), f);
    dest->energy = a->energy + f * (b->energy - a->energy);
    dest->nutation = a->nutation + f * (b->nutation - a->nutation);
    for (int w = 0; w < a->wheel_count && w < NT_MAX_WHEELS; w++) {
        dest->wheel_speed[w] = a->wheel_speed[w] + f * (b->wheel_speed[w] - a->wheel_speed[w]);
        dest->wheel_angle[w] = a->wheel_angle[w] + f * wrap_pi(b->wheel_angle[w] - a->wheel_angle[w]);
    }
    dest->r = nt_vec3_madd(a->r, nt_vec3_sub(b->r, a->r), f);
    dest->v = nt_vec3_madd(a->v, nt_vec3_sub(b->v, a->v), f);
    dest->rpy = nt_vec3_madd(a->rpy, nt_vec3_sub(b->rpy, a->rpy), f);
}
