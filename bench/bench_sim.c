/* bench_sim — speed of the simulation core (docs/design.md "Speed"):
 *  1. torque-free rigid body: integrator steps per second, RK4 (fixed h) and DOP853 (1e-10);
 *  2. work-precision: rhs evaluations and wall time per method and setting for 100 s of the
 *     torque-free body, with the relative energy error reached (target: 1e-10);
 *  3. the 3-wheel cubesat (paper's Table 1, balanced wheels at 5000 rpm) for 60 s at the default
 *     tolerance, sampled at 100 Hz like `nutate simulate`, with the conservation it reaches;
 *  4. against SciPy: bench/scipy_torque_free.py (solve_ivp DOP853, same model and tolerances);
 *  5. the imbalanced cubesat (Table 1 imbalances on all three wheels at 5000 rpm, the fully
 *     coupled model): work-precision per integrator over 60 s, and per simulated second against
 *     bench/scipy_imbalance.py (the same equations in NumPy, solve_ivp DOP853).
 * Every figure is the median of REPEATS runs. Usage: bench_sim [repeats]. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "nutate/sim.h"
#include "bench_util.h"
#include "../tests/sim_fixture.h"

#ifndef NUTATE_BENCH_SOURCE_DIR
#define NUTATE_BENCH_SOURCE_DIR "."
#endif

static int repeats = 5;

/* The torque-free body of scipy_torque_free.py: a full tensor with products of inertia. */
static void torque_free(nt_scenario *sc, nt_method method, double rtol, double atol, double step)
{
    nt_fixture_torque_free(sc);
    sc->physics.integrator = (nt_integrator_def){ .method = method, .rtol = rtol, .atol = atol, .step = step };
}

typedef struct run_result {
    double wall; /* s, median */
    nt_sim_stats stats;
    double energy_err; /* max relative energy error over the samples */
    double h_err;      /* max relative |h(t) - h(0)| */
} run_result;

/* Runs a scenario for T s, sampled every dt (dt = 0: one sample at T). */
static int run(const nt_scenario *sc, double T, double dt, run_result *res)
{
    nt_error err;
    nt_model *m;
    if (nt_model_create(&sc->physics, &m, &err) != NT_OK) {
        fprintf(stderr, "bench_sim: %s\n", err.message);
        return 1;
    }
    double walls[64];
    int n = repeats > 64 ? 64 : repeats;
    for (int r = 0; r < n; r++) {
        nt_sim *sim;
        nt_sample s0, s;
        double t0 = nt_bench_now();
        if (nt_sim_create(m, &sim, &err) != NT_OK || nt_sim_advance(sim, 0.0, &s0, &err) != NT_OK) {
            fprintf(stderr, "bench_sim: %s\n", err.message);
            return 1;
        }
        double e_err = 0.0, h_err = 0.0;
        int count = dt > 0.0 ? (int)(T / dt + 0.5) : 1;
        for (int k = 1; k <= count; k++) {
            if (nt_sim_advance(sim, dt > 0.0 ? k * dt : T, &s, &err) != NT_OK) {
                fprintf(stderr, "bench_sim: %s\n", err.message);
                return 1;
            }
            e_err = fmax(e_err, fabs(s.energy - s0.energy) / s0.energy);
            h_err = fmax(h_err, nt_vec3_norm(nt_vec3_sub(s.h, s0.h)) / nt_vec3_norm(s0.h));
        }
        walls[r] = nt_bench_now() - t0;
        res->stats = nt_sim_get_stats(sim);
        res->energy_err = e_err;
        res->h_err = h_err;
        nt_sim_destroy(sim);
    }
    res->wall = nt_bench_median(walls, n);
    nt_model_destroy(m);
    return 0;
}

static const char *method_name(nt_method m)
{
    return m == NT_METHOD_RK4 ? "rk4" : (m == NT_METHOD_DOPRI5 ? "dopri5" : "dop853");
}

int main(int argc, char **argv)
{
    if (argc > 1)
        repeats = atoi(argv[1]) > 0 ? atoi(argv[1]) : 5;
    nt_scenario sc;
    run_result r;
    printf("bench_sim: medians of %d runs\n\n", repeats);

    printf("1. torque-free rigid body, steps per second (target > 1e6)\n");
    printf("   %-26s %10s %12s %14s\n", "method", "steps", "wall [s]", "steps/s");
    torque_free(&sc, NT_METHOD_RK4, 0, 0, 1e-3);
    if (run(&sc, 1000.0, 0.0, &r))
        return 1;
    printf("   %-26s %10ld %12.4f %14.3e\n", "rk4, h = 1e-3 s", r.stats.steps, r.wall, (double)r.stats.steps / r.wall);
    torque_free(&sc, NT_METHOD_DOP853, 1e-10, 1e-12, 0.01);
    if (run(&sc, 1000.0, 0.0, &r))
        return 1;
    printf("   %-26s %10ld %12.4f %14.3e\n", "dop853, 1e-10, max 0.01 s", r.stats.steps, r.wall,
           (double)r.stats.steps / r.wall);
    torque_free(&sc, NT_METHOD_DOP853, 1e-10, 1e-12, 0.0);
    if (run(&sc, 1000.0, 0.0, &r))
        return 1;
    printf("   %-26s %10ld %12.4f %14.3e\n", "dop853, 1e-10 (free step)", r.stats.steps, r.wall,
           (double)r.stats.steps / r.wall);

    printf("\n2. work-precision, torque-free body, 100 s, sampled every 1 s\n");
    printf("   %-8s %-12s %8s %10s %12s %12s %s\n", "method", "setting", "steps", "rhs evals", "wall [s]", "max dE/E",
           "");
    struct {
        nt_method m;
        double rtol, step;
    } grid[] = {
        { NT_METHOD_RK4, 0, 1e-2 },     { NT_METHOD_RK4, 0, 3e-3 },     { NT_METHOD_RK4, 0, 1e-3 },
        { NT_METHOD_RK4, 0, 3e-4 },     { NT_METHOD_DOPRI5, 1e-9, 0 },  { NT_METHOD_DOPRI5, 1e-10, 0 },
        { NT_METHOD_DOPRI5, 1e-11, 0 }, { NT_METHOD_DOPRI5, 1e-12, 0 }, { NT_METHOD_DOP853, 1e-9, 0 },
        { NT_METHOD_DOP853, 1e-10, 0 }, { NT_METHOD_DOP853, 1e-11, 0 }, { NT_METHOD_DOP853, 1e-12, 0 },
    };
    bool reached[3] = { false, false, false };
    for (size_t g = 0; g < sizeof grid / sizeof grid[0]; g++) {
        torque_free(&sc, grid[g].m, grid[g].rtol, grid[g].rtol * 1e-2, grid[g].step);
        if (run(&sc, 100.0, 1.0, &r))
            return 1;
        char setting[32];
        if (grid[g].m == NT_METHOD_RK4)
            snprintf(setting, sizeof setting, "h = %.0e", grid[g].step);
        else
            snprintf(setting, sizeof setting, "rtol = %.0e", grid[g].rtol);
        const char *mark = "";
        if (r.energy_err <= 1e-10 && !reached[grid[g].m]) {
            reached[grid[g].m] = true;
            mark = "<- cheapest at 1e-10";
        }
        printf("   %-8s %-12s %8ld %10ld %12.6f %12.2e %s\n", method_name(grid[g].m), setting, r.stats.steps,
               r.stats.rhs_evals, r.wall, r.energy_err, mark);
    }

    printf("\n3. 3-wheel cubesat (balanced wheels at 5000 rpm), 60 s, default integrator (target < 1 s)\n");
    nt_fixture_cubesat(&sc, 5000.0);
    if (run(&sc, 60.0, 0.01, &r))
        return 1;
    printf("   100 Hz samples: wall %.4f s, %ld steps, %ld rhs evals, max |dh|/|h| %.2e, max dE/E %.2e\n", r.wall,
           r.stats.steps, r.stats.rhs_evals, r.h_err, r.energy_err);
    if (run(&sc, 60.0, 0.0, &r))
        return 1;
    printf("   end point only: wall %.6f s, %ld steps, |dh|/|h| %.2e, dE/E %.2e\n", r.wall, r.stats.steps, r.h_err,
           r.energy_err);

    printf("\n4. against SciPy solve_ivp(DOP853), torque-free body, 100 s, rtol 1e-10, atol 1e-12 (target >= 100x)\n");
    torque_free(&sc, NT_METHOD_DOP853, 1e-10, 1e-12, 0.0);
    if (run(&sc, 100.0, 0.0, &r))
        return 1;
    const char *src = getenv("NUTATE_SOURCE_DIR");
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "/usr/bin/python3 %s/bench/scipy_torque_free.py 100 1e-10 1e-12 %d 2>/dev/null",
             src ? src : NUTATE_BENCH_SOURCE_DIR, repeats);
    FILE *p = popen(cmd, "r");
    char line[256] = "";
    bool got = p && fgets(line, sizeof line, p) != NULL;
    int status = p ? pclose(p) : -1;
    double sp_wall = 0.0, sp_err = 0.0;
    long sp_steps = 0, sp_nfev = 0;
    if (got && status == 0 &&
        sscanf(line, "scipy_dop853 %lf %ld %ld %lf", &sp_wall, &sp_steps, &sp_nfev, &sp_err) == 4) {
        printf("   nutate: %.6f s, %ld steps, %ld evals, dE/E %.2e\n", r.wall, r.stats.steps, r.stats.rhs_evals,
               r.energy_err);
        printf("   scipy:  %.6f s, %ld steps, %ld evals, dE/E %.2e\n", sp_wall, sp_steps, sp_nfev, sp_err);
        printf("   ratio:  nutate is %.0fx faster\n", sp_wall / r.wall);
    } else {
        printf("   skipped: /usr/bin/python3 with scipy not available (or the script failed)\n");
    }

    printf("\n4b. the torque-free body over 1000 s at the defaults and around them (target 1e-11 in |h| and E)\n");
    printf("   %-14s %8s %10s %12s %12s %12s\n", "rtol (atol)", "steps", "rhs evals", "wall [s]", "max dh/h",
           "max dE/E");
    double tf_tol[] = { 1e-10, 1e-11, 1e-12, 1e-13, 1e-14 };
    for (size_t g = 0; g < sizeof tf_tol / sizeof tf_tol[0]; g++) {
        torque_free(&sc, NT_METHOD_DOP853, tf_tol[g], tf_tol[g] * 1e-2, 0.0);
        if (run(&sc, 1000.0, 1.0, &r))
            return 1;
        printf("   %-14.0e %8ld %10ld %12.6f %12.2e %12.2e%s\n", tf_tol[g], r.stats.steps, r.stats.rhs_evals, r.wall,
               r.h_err, r.energy_err, tf_tol[g] == 1e-13 ? "  <- default (gyrostat)" : "");
    }
    torque_free(&sc, NT_METHOD_DOP853, 1e-13, 1e-15, 0.0);
    if (run(&sc, 100.0, 0.0, &r))
        return 1;
    snprintf(cmd, sizeof cmd, "/usr/bin/python3 %s/bench/scipy_torque_free.py 100 1e-13 1e-15 %d 2>/dev/null",
             src ? src : NUTATE_BENCH_SOURCE_DIR, repeats);
    p = popen(cmd, "r");
    got = p && fgets(line, sizeof line, p) != NULL;
    status = p ? pclose(p) : -1;
    if (got && status == 0 && sscanf(line, "scipy_dop853 %lf %ld %ld %lf", &sp_wall, &sp_steps, &sp_nfev, &sp_err) == 4)
        printf("   100 s at the default rtol 1e-13: nutate %.6f s (%ld steps), scipy %.6f s (%ld steps): %.0fx\n",
               r.wall, r.stats.steps, sp_wall, sp_steps, sp_wall / r.wall);

    printf("\n5. imbalanced cubesat (Table 1, 3 wheels at 5000 rpm, static + dynamic), 60 s, 100 Hz samples\n");
    printf("   %-8s %-12s %8s %10s %10s %12s %12s\n", "method", "setting", "steps", "rhs evals", "wall [s]", "max dh/h",
           "max dE/E");
    struct {
        nt_method m;
        double rtol, step;
    } grid5[] = {
        { NT_METHOD_RK4, 0, 2e-4 },     { NT_METHOD_RK4, 0, 1e-4 },     { NT_METHOD_DOPRI5, 1e-9, 0 },
        { NT_METHOD_DOPRI5, 1e-10, 0 }, { NT_METHOD_DOPRI5, 1e-11, 0 }, { NT_METHOD_DOP853, 1e-9, 0 },
        { NT_METHOD_DOP853, 1e-10, 0 }, { NT_METHOD_DOP853, 1e-11, 0 }, { NT_METHOD_DOP853, 1e-12, 0 },
    };
    run_result r5 = { 0 };
    for (size_t g = 0; g < sizeof grid5 / sizeof grid5[0]; g++) {
        nt_fixture_imbalanced_cubesat(&sc, 5000.0);
        sc.physics.integrator = (nt_integrator_def){
            .method = grid5[g].m, .rtol = grid5[g].rtol, .atol = grid5[g].rtol * 1e-2, .step = grid5[g].step
        };
        if (run(&sc, 60.0, 0.01, &r))
            return 1;
        char setting[32];
        if (grid5[g].m == NT_METHOD_RK4)
            snprintf(setting, sizeof setting, "h = %.0e", grid5[g].step);
        else
            snprintf(setting, sizeof setting, "rtol = %.0e", grid5[g].rtol);
        printf("   %-8s %-12s %8ld %10ld %10.4f %12.2e %12.2e\n", method_name(grid5[g].m), setting, r.stats.steps,
               r.stats.rhs_evals, r.wall, r.h_err, r.energy_err);
    }
    nt_fixture_imbalanced_cubesat(&sc, 5000.0); /* the default integrator */
    if (run(&sc, 60.0, 0.01, &r5))
        return 1;
    printf("   default: wall %.4f s, %ld steps, %ld evals, max |dh|/|h| %.2e, max dE/E %.2e\n", r5.wall, r5.stats.steps,
           r5.stats.rhs_evals, r5.h_err, r5.energy_err);
    nt_integrator_def in5;
    {
        nt_model *m5;
        nt_error e5;
        if (nt_model_create(&sc.physics, &m5, &e5) != NT_OK)
            return 1;
        in5 = nt_model_integrator(m5);
        nt_model_destroy(m5);
    }
    if (run(&sc, 2.0, 0.0, &r))
        return 1;
    snprintf(cmd, sizeof cmd, "/usr/bin/python3 %s/bench/scipy_imbalance.py 2 %g %g 1 2>/dev/null",
             src ? src : NUTATE_BENCH_SOURCE_DIR, in5.rtol, in5.atol);
    p = popen(cmd, "r");
    got = p && fgets(line, sizeof line, p) != NULL;
    status = p ? pclose(p) : -1;
    double sp_h = 0.0;
    if (got && status == 0 &&
        sscanf(line, "scipy_imbalance %lf %ld %ld %lf %lf", &sp_wall, &sp_steps, &sp_nfev, &sp_h, &sp_err) == 5) {
        printf("   2 s at rtol %g, atol %g: nutate %.5f s (%ld steps, %ld evals, dh/h %.1e), scipy %.3f s (%ld steps, "
               "%ld evals, dh/h %.1e)\n",
               in5.rtol, in5.atol, r.wall, r.stats.steps, r.stats.rhs_evals, r.h_err, sp_wall, sp_steps, sp_nfev, sp_h);
        printf("   ratio per simulated second: nutate is %.0fx faster\n", sp_wall / r.wall);
    } else {
        printf("   scipy comparison skipped: /usr/bin/python3 with scipy not available (or the script failed)\n");
    }
    return 0;
}
