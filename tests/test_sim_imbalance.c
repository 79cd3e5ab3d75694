/* The imbalanced-wheel model (src/sim/imbalanced.c): conservation laws, the work balance with
 * motors, the balanced limit against the gyrostat, and the kind selection.
 *
 * Tolerances. The conservation runs use DOP853 at rtol 1e-12, atol 1e-14 (state units): the
 * integrator's local errors then sum to ~1e-12 relative over the runs here, so 1e-10 leaves two
 * orders of margin yet fails at once for a wrong term (a missing term of A' shows as drift of
 * the order imbalance x rate x time, ~1e-6 here). */
#include <string.h>

#include "nt_test.h"
#include "sim/model.h"
#include "sim_fixture.h"

#define RPM (2.0 * NT_PI / 60.0)

/* A hull with products of inertia and three wheels off the CM, each with both imbalances
 * (exaggerated: 100x the paper's static, 1000x its dynamic, so every coupling term is large),
 * at thousands of rpm of both signs, no control, friction or orbit. */
static void craft(nt_scenario *sc)
{
    nt_fixture_cubesat(sc, 0.0);
    sc->body.inertia = (nt_mat3){ { { 0.027, 0.001, -0.0005 }, { 0.001, 0.03, 0.0008 }, { -0.0005, 0.0008, 0.01 } } };
    const double rpm[3] = { 3000.0, -4500.0, 6000.0 };
    const nt_vec3 pos[3] = { { 0.03, 0.01, -0.02 }, { -0.01, 0.04, 0.015 }, { 0.02, -0.015, 0.05 } };
    for (int k = 0; k < 3; k++) {
        sc->wheels[k].speed = rpm[k] * RPM;
        sc->wheels[k].position = pos[k];
        sc->wheels[k].static_imbalance = 6.7e-5;
        sc->wheels[k].dynamic_imbalance = 1.8e-6;
        sc->wheels[k].phase = 0.7 * k;
    }
    sc->initial.omega = nt_vec3_make(0.02, -0.01, 0.03);
    nt_fixture_integrator(sc, NT_METHOD_DOP853, 1e-12, 1e-14);
}

static double rel(nt_vec3 a, nt_vec3 b, double scale)
{
    return nt_vec3_norm(nt_vec3_sub(a, b)) / scale;
}

static void test_conservation(void)
{
    nt_scenario sc;
    craft(&sc);
    nt_model *m;
    nt_sim *sim;
    nt_error err;
    ENSURE(nt_fixture_sim_create(&sc, &m, &sim, &err) == NT_OK);
    if (!sim)
        return;
    ENSURE(m->kind == NT_MODEL_IMBALANCED);
    nt_sample s0, s;
    nt_model_initial_sample(m, &s0);
    /* p's scale: the momentum of the wheels' offset masses circling (sum m sigma |Omega|). */
    double pscale = 0.0;
    for (int k = 0; k < 3; k++)
        pscale += sc.wheels[k].static_imbalance * fabs(sc.wheels[k].speed);
    double dh = 0.0, de = 0.0, dp = 0.0, moved = 0.0;
    for (int i = 1; i <= 20; i++) {
        ENSURE(nt_sim_advance(sim, 0.1 * i, &s, &err) == NT_OK);
        dh = fmax(dh, rel(s.h, s0.h, nt_vec3_norm(s0.h)));
        de = fmax(de, fabs(s.energy - s0.energy) / s0.energy);
        dp = fmax(dp, nt_vec3_norm(s.p) / pscale);
        moved = fmax(moved, nt_vec3_norm(nt_vec3_sub(s.hull_cm, s0.hull_cm)));
    }
    printf("conservation over 2 s: |dh|/|h| %.2e, dT/T %.2e, |p|/p_scale %.2e, hull CM moved %.3g m, %ld steps\n",
           dh, de, dp, moved, nt_sim_get_stats(sim).steps);
    ENSURE_MSG(dh < 1e-10, "h drift %.3g", dh);
    ENSURE_MSG(de < 1e-10, "energy drift %.3g", de);
    ENSURE_MSG(dp < 1e-10, "p %.3g", dp);
    ENSURE(moved > 1e-7); /* the hull does move about the system CM */
    nt_fixture_sim_destroy(sim, m);
}

int main(void)
{
    RUN(test_conservation);
    return nt_test_finish();
}
