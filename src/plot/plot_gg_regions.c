/* nutate plot — exact outlines of the gravity-gradient stability regions in the k1-k3 square.
 *
 * The roll-yaw conditions (docs/physics.md) are k1 > k3, k1 k3 > 0, L = 1 + 3 k1 + k1 k3 > 0 and
 * L^2 > 16 k1 k3.
 *
 * Lagrange region (k1 > k3 > 0): L > 0 holds trivially, and L > 4 sqrt(k1 k3) because
 * sqrt(k1 k3) < k1 <= 1 gives L - 4 k1 = 1 - k1 + k1 k3 > 0: the region is the whole triangle
 * 0 < k3 < k1 <= 1.
 *
 * DeBra-Delp region (k1, k3 < 0): for a fixed k1 = a < 0, L^2 - 16 a b is a quadratic in b,
 *   a^2 b^2 + 2 a (3 a - 7) b + (1 + 3 a)^2,
 * with discriminant 4 a^2 * 48 (1 - a), so its roots are b = (7 - 3 a -+ 4 sqrt(3 (1 - a))) / a.
 * The larger one, k3_low(a) = (7 - 3 a - 4 sqrt(3 (1 - a))) / a, bounds the region from below
 * (below the smaller root L < 0). With k3 < k1 from above the region is the sliver
 *   k1* < k1 < 0, max(-1, k3_low(k1)) < k3 < k1,
 * where k3_low(k1*) = k1*: on k3 = k1, L = 4 |k1| gives k1^2 + 7 k1 + 1 = 0, k1* = (sqrt(45) - 7)/2;
 * and k3_low = -1 at k1^2 + 5 k1 + 1/4 = 0, k1 = (2 sqrt(6) - 5)/2.
 * Solving the same condition for k1 at a fixed k3 = b gives the inverse used for sampling the
 * steep part of the curve: (3 + b)^2 a^2 + (6 - 14 b) a + 1 = 0, the root nearer zero. */
#include <math.h>
#include <stdlib.h>

#include "nutate/plot.h"

double nt_plot_debra_delp_lower(double k1)
{
    return (7.0 - 3.0 * k1 - 4.0 * sqrt(3.0 * (1.0 - k1))) / k1;
}

double nt_plot_debra_delp_corner(void)
{
    return (sqrt(45.0) - 7.0) / 2.0;
}

/* k1 on the discriminant curve for a given k3 < 0 (the branch bounding the region). */
static double debra_delp_inverse(double k3)
{
    double q = 3.0 + k3, bq = 6.0 - 14.0 * k3;
    return (-bq + sqrt(bq * bq - 4.0 * q * q)) / (2.0 * q * q);
}

static int by_k1_descending(const void *pa, const void *pb)
{
    const double *a = pa, *b = pb;
    return a[0] < b[0] ? 1 : (a[0] > b[0] ? -1 : 0);
}

int nt_plot_gg_region_outline(nt_gg_region region, int samples, double *xy, int max_vertices)
{
    if (region == NT_GG_LAGRANGE) {
        if (max_vertices < 3)
            return 0;
        static const double tri[6] = { 0.0, 0.0, 1.0, 0.0, 1.0, 1.0 };
        for (int i = 0; i < 6; i++)
            xy[i] = tri[i];
        return 3;
    }
    if (region != NT_GG_DEBRA_DELP || samples < 2 || max_vertices < samples + 3)
        return 0;
    double corner = nt_plot_debra_delp_corner();
    double bottom = (2.0 * sqrt(6.0) - 5.0) / 2.0; /* k1 where k3_low = -1 */
    /* The straight edges: the diagonal to the origin, the k3 axis down to -1, the bottom. */
    double *p = xy;
    *p++ = corner;
    *p++ = corner;
    *p++ = 0.0;
    *p++ = 0.0;
    *p++ = 0.0;
    *p++ = -1.0;
    /* The curve from (bottom, -1) to (corner, corner): half the samples even in k1, half even
     * in k3 (the curve is steep near the bottom and flat near the corner), sorted along it. */
    double *curve = p;
    int half = samples / 2;
    for (int i = 0; i < half; i++) {
        double u = (double)i / (half > 1 ? half - 1 : 1);
        double k1 = bottom + (corner - bottom) * u;
        curve[2 * i] = k1;
        curve[2 * i + 1] = i == 0 ? -1.0 : (i == half - 1 ? corner : nt_plot_debra_delp_lower(k1));
    }
    for (int i = half; i < samples; i++) {
        double u = (double)(i - half + 1) / (samples - half + 1);
        double k3 = -1.0 + (corner + 1.0) * u;
        curve[2 * i] = debra_delp_inverse(k3);
        curve[2 * i + 1] = k3;
    }
    qsort(curve, (size_t)samples, 2 * sizeof(double), by_k1_descending);
    return samples + 3;
}
