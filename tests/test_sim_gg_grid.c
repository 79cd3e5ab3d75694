/* Gravity-gradient stability over a grid of the k1-k3 diagram: a body at rest in LVLH, started
 * 0.5 deg off in roll, pitch and yaw, stays within 10 deg for 20 orbits exactly where the
 * linearised tests (docs/physics.md) call it stable, and leaves that bound where they do not.
 *
 * The grid is k1, k3 in {-0.9, -0.7, ..., 0.9} (plus points inside the narrow DeBra-Delp
 * region), each turned into principal moments with I2 = 1: k3 = (I2 - I1)/I3 and
 * k1 = (I2 - I3)/I1 give I1 = (1 - k3)/(1 - k1 k3), I3 = 1 - k1 I1 (axis 1 along-track,
 * 2 negative orbit normal, 3 nadir). Points that are not bodies (triangle inequality) are
 * skipped, and so are points within 0.05 of a stability boundary in any of the four
 * conditions: there the linear growth rate is so small that 20 orbits cannot tell, and the
 * gyroscopic DeBra-Delp region is known to lose stability to nonlinear coupling near its edge.
 * Bounds: 10 deg is 20x the start and far below the tumbling an unstable case reaches. */
#include <stdio.h>

#include "nt_test.h"
#include "nutate/analytic.h"
#include "nutate/attitude.h"
#include "nutate/massprops.h"
#include "nutate/sim.h"
#include "sim_fixture.h"

static const double deg = NT_PI / 180.0;

typedef struct gg_point {
    double k1, k3;
} gg_point;

/* The four roll-yaw conditions and the pitch condition as margins: all > 0 means stable. */
static double margin(double k1, double k3, double i1, double i3)
{
    double b = 1.0 + 3.0 * k1 + k1 * k3;
    double m[5] = { (i1 - i3) / i1, k1 - k3, k1 * k3, b, b * b - 16.0 * k1 * k3 };
    double worst = m[0];
    for (int i = 1; i < 5; i++)
        worst = fmin(worst, m[i]);
    return worst;
}

static double max_angle(double i1, double i3, int orbits, long *steps)
{
    nt_scenario sc;
    nt_scenario_default(&sc);
    sc.physics.body.has_inertia = true;
    sc.physics.body.inertia = nt_mat3_diag(i1, 1.0, i3);
    sc.physics.body.shape = NT_SHAPE_AUTO;
    sc.physics.orbit.enabled = true;
    sc.physics.orbit.radius = 7.0e6;
    sc.physics.initial.frame = NT_FRAME_LVLH;
    nt_euler_seq seq = { 0, 1, 2 };
    sc.physics.initial.attitude = nt_euler_to_quat(seq, nt_vec3_make(0.5 * deg, 0.5 * deg, 0.5 * deg));
    sc.physics.integrator.rtol = 1e-9;
    sc.physics.integrator.atol = 1e-12;
    nt_error err = { 0 };
    nt_model *m = NULL;
    nt_sim *sim = NULL;
    ENSURE_OK(nt_fixture_sim_create(&sc, &m, &sim, &err), &err);
    double period = 2.0 * NT_PI * sqrt(pow(sc.physics.orbit.radius, 3) / sc.physics.orbit.mu);
    double worst = 0.0;
    nt_sample s;
    for (int k = 0; k <= 50 * orbits && worst < 90.0 * deg; k++) {
        if (nt_sim_advance(sim, period * k / 50.0, &s, &err) != NT_OK)
            break;
        worst = fmax(worst, fmax(fabs(s.rpy.x), fmax(fabs(s.rpy.y), fabs(s.rpy.z))));
    }
    *steps = nt_sim_get_stats(sim).steps;
    nt_fixture_sim_destroy(sim, m);
    return worst;
}

static void test_gg_grid_bounded_exactly_where_linear_theory_says_stable(void)
{
    gg_point pts[128];
    int n = 0;
    for (int a = 0; a < 10; a++)
        for (int b = 0; b < 10; b++)
            pts[n++] = (gg_point){ -0.9 + 0.2 * a, -0.9 + 0.2 * b };
    /* The DeBra-Delp region (k1 < 0, k3 < k1, thin in k1): points inside it. */
    pts[n++] = (gg_point){ -0.03, -0.7 };
    pts[n++] = (gg_point){ -0.02, -0.5 };
    pts[n++] = (gg_point){ -0.04, -0.8 };
    int tested = 0, stable = 0, unstable = 0, skipped_body = 0, skipped_edge = 0;
    for (int p = 0; p < n; p++) {
        double k1 = pts[p].k1, k3 = pts[p].k3;
        double i1 = (1.0 - k3) / (1.0 - k1 * k3), i3 = 1.0 - k1 * i1;
        char why[128];
        if (!(i1 > 0.0 && i3 > 0.0) || !nt_inertia_check(nt_mat3_diag(i1, 1.0, i3), why, sizeof why)) {
            skipped_body++;
            continue;
        }
        double mg = margin(k1, k3, i1, i3);
        if (fabs(mg) < 0.05 && !(k1 < 0.0 && k3 < 0.0 && mg > 0.005)) {
            skipped_edge++;
            continue;
        }
        /* The library's classification agrees with the conditions written out above. */
        bool linear = mg > 0.0;
        ENSURE_MSG((nt_gg_classify(k1, k3, NULL) != NT_GG_UNSTABLE) == linear, "nt_gg_classify at k1 = %g, k3 = %g", k1,
                   k3);
        long steps = 0;
        double worst = max_angle(i1, i3, 20, &steps);
        bool bounded = worst < 10.0 * deg;
        ENSURE_MSG(bounded == linear, "k1 = %5.2f k3 = %5.2f: linear %s but max angle %.2f deg", k1, k3,
                   linear ? "stable" : "unstable", worst / deg);
        if (getenv("NT_VERBOSE"))
            printf("  k1 %5.2f k3 %5.2f margin %6.3f %s max %.2f deg, %ld steps\n", k1, k3, mg,
                   linear ? "stable  " : "unstable", worst / deg, steps);
        tested++;
        if (linear)
            stable++;
        else
            unstable++;
    }
    printf("  %d grid points simulated (%d stable, %d unstable), %d not bodies, %d on an edge\n", tested, stable,
           unstable, skipped_body, skipped_edge);
    ENSURE(stable >= 8 && unstable >= 8);
}

int main(void)
{
    RUN(test_gg_grid_bounded_exactly_where_linear_theory_says_stable);
    return nt_test_finish();
}
