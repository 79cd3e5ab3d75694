/* nutate — the export's keyframes (export_internal.h): greedy, from the first sample on, each
 * key as far as the interpolation from the previous key stays within the tolerance of every
 * sample between them. */
#include <math.h>

#include "export_internal.h"

void nt_export_slerp(const double *a, const double *b, double f, double *dest)
{
    double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    double s = d < 0.0 ? -1.0 : 1.0;
    d = fabs(d);
    double wa = 1.0 - f, wb = f;
    if (d < 1.0 - 1e-12) {
        double th = acos(d), sn = sin(th);
        wa = sin((1.0 - f) * th) / sn;
        wb = sin(f * th) / sn;
    }
    double n = 0.0;
    for (int i = 0; i < 4; i++) {
        dest[i] = wa * a[i] + s * wb * b[i];
        n += dest[i] * dest[i];
    }
    n = sqrt(n);
    for (int i = 0; i < 4; i++)
        dest[i] /= n;
}

/* Deviation at sample k of the interpolation between samples a and b. */
static double deviation(const double *t, const double *v, int width, int a, int b, int k)
{
    double f = t[b] > t[a] ? (t[k] - t[a]) / (t[b] - t[a]) : 0.0;
    const double *va = v + (size_t)a * width, *vb = v + (size_t)b * width, *vk = v + (size_t)k * width;
    if (width == 4) {
        double q[4];
        nt_export_slerp(va, vb, f, q);
        /* The angle of q* vk: 2 atan2(|vector part|, |scalar part|), exact near 0 where acos is not. */
        double w = q[3] * vk[3] + q[0] * vk[0] + q[1] * vk[1] + q[2] * vk[2];
        double x = q[3] * vk[0] - q[0] * vk[3] - (q[1] * vk[2] - q[2] * vk[1]);
        double y = q[3] * vk[1] - q[1] * vk[3] - (q[2] * vk[0] - q[0] * vk[2]);
        double z = q[3] * vk[2] - q[2] * vk[3] - (q[0] * vk[1] - q[1] * vk[0]);
        return 2.0 * atan2(sqrt(x * x + y * y + z * z), fabs(w));
    }
    double e = 0.0;
    for (int i = 0; i < width; i++) {
        double x = va[i] + f * (vb[i] - va[i]) - vk[i];
        e += x * x;
    }
    return sqrt(e);
}

static bool segment_ok(const double *t, const double *v, int width, int a, int b, double tol)
{
    for (int k = a + 1; k < b; k++)
        if (!(deviation(t, v, width, a, b, k) <= tol))
            return false;
    return true;
}

/* Segments are grown one sample at a time up to this many samples: the check is quadratic. */
#define MAX_SPAN 512

int nt_export_keys(const double *t, const double *v, int count, int width, double tol, int *keys)
{
    if (count < 1)
        return 0;
    bool constant = true;
    for (int k = 1; k < count && constant; k++)
        constant = deviation(t, v, width, 0, 0, k) <= tol;
    keys[0] = 0;
    if (constant)
        return 1;
    int n = 1, a = 0;
    while (a < count - 1) {
        int b = a + 1;
        while (b + 1 < count && b + 1 - a <= MAX_SPAN && segment_ok(t, v, width, a, b + 1, tol))
            b++;
        keys[n++] = b;
        a = b;
    }
    return n;
}

double nt_export_keys_error(const double *t, const double *v, int count, int width, const int *keys, int nkeys)
{
    double worst = 0.0;
    if (nkeys == 1) {
        for (int k = 1; k < count; k++)
            worst = fmax(worst, deviation(t, v, width, keys[0], keys[0], k));
        return worst;
    }
    for (int i = 0; i + 1 < nkeys; i++)
        for (int k = keys[i] + 1; k < keys[i + 1]; k++)
            worst = fmax(worst, deviation(t, v, width, keys[i], keys[i + 1], k));
    return worst;
}
