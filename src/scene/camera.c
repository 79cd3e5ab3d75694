/* nutate — camera matrices in double precision, OpenGL conventions (column-major, right-handed
 * eye space looking down -z, clip z in [-1, 1]); the renderer converts them to float. */
#include <math.h>

#include "nutate/scene.h"

void nt_camera_view_matrix(const nt_camera *cam, double m[16])
{
    if (!cam || !m)
        return;
    nt_vec3 f = nt_vec3_normalize(nt_vec3_sub(cam->target, cam->eye));
    nt_vec3 s = nt_vec3_normalize(nt_vec3_cross(f, cam->up));
    nt_vec3 u = nt_vec3_cross(s, f);
    m[0] = s.x;
    m[4] = s.y;
    m[8] = s.z;
    m[12] = -nt_vec3_dot(s, cam->eye);
    m[1] = u.x;
    m[5] = u.y;
    m[9] = u.z;
    m[13] = -nt_vec3_dot(u, cam->eye);
    m[2] = -f.x;
    m[6] = -f.y;
    m[10] = -f.z;
    m[14] = nt_vec3_dot(f, cam->eye);
    m[3] = 0.0;
    m[7] = 0.0;
    m[11] = 0.0;
    m[15] = 1.0;
}

void nt_camera_projection_matrix(const nt_camera *cam, double aspect, double m[16])
{
    if (!cam || !m)
        return;
    double f = 1.0 / tan(0.5 * cam->fov_y);
    double n = cam->near_plane, fa = cam->far_plane;
    for (int i = 0; i < 16; i++)
        m[i] = 0.0;
    m[0] = f / aspect;
    m[5] = f;
    m[10] = (fa + n) / (n - fa);
    m[11] = -1.0;
    m[14] = 2.0 * fa * n / (n - fa);
}

static void mul_point(const double m[16], const double p[4], double out[4])
{
    for (int r = 0; r < 4; r++)
        out[r] = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r] * p[3];
}

bool nt_camera_project(const nt_camera *cam, double w, double h, nt_vec3 p, double *x, double *y)
{
    if (!cam || !x || !y)
        return false;
    double view[16], proj[16];
    nt_camera_view_matrix(cam, view);
    nt_camera_projection_matrix(cam, w / h, proj);
    double in[4] = { p.x, p.y, p.z, 1.0 }, e[4], c[4];
    mul_point(view, in, e);
    mul_point(proj, e, c);
    if (c[3] <= 1e-12)
        return false;
    *x = (c[0] / c[3] + 1.0) * 0.5 * w;
    *y = (1.0 - c[1] / c[3]) * 0.5 * h;
    return true;
}
