/* nutate — the figure layer (src/study/figure.c) from C: the sample-rate rule, default and
 * missing panels, a figure written, and the stability map's point as flown (the same k1, k3 as
 * the analysis behind `info`) and along LVLH. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "nt_test.h"
#include "nt_test_study.h"
#include "nutate/analysis.h"
#include "nutate/figure.h"
#include "nutate/massprops.h"
#include "nutate/orbit.h"
#include "nutate/study.h"

/* A given rate: duration * rate + 1 samples. Automatic: 24 a period of the fastest rate,
 * clamped to 1001..60001 (retrograde's 20 s at a few rad/s is under 1001). */
static void test_sample_count(void)
{
    nt_scenario *sc = load("retrograde");
    ENSURE(nt_figure_sample_count(sc, 50.0) == (int)ceil(sc->physics.duration * 50.0 + 1.0));
    int n = nt_figure_sample_count(sc, 0.0);
    double w = nt_vec3_norm(sc->physics.initial.omega);
    double want = fmax(1001.0, fmin(60001.0, sc->physics.duration * w / (2.0 * NT_PI) * 24.0 + 1.0));
    ENSURE(n == (int)ceil(want));
    /* An orbit alone at 500 km (mean motion ~1.1e-3 rad/s) over a long run: its rate counts. */
    nt_scenario *gg = load("gravity-gradient");
    double nmot = nt_orbit_mean_motion(&gg->physics.orbit);
    ENSURE_REL(nmot, sqrt(gg->physics.orbit.mu / pow(gg->physics.orbit.radius, 3.0)), 1e-14); /* circular: a = r */
    ENSURE(nt_figure_sample_count(gg, 0.0) >= 1001);
}

static void test_panels(void)
{
    nt_plot_kind k[NT_PLOT_MAX_PANELS];
    ENSURE(nt_figure_default_panels(load("retrograde"), 1, k) == 3);
    ENSURE(k[0] == NT_PLOT_OMEGA && k[1] == NT_PLOT_NUTATION && k[2] == NT_PLOT_DRIFT);
    ENSURE(nt_figure_default_panels(load("rw-balanced"), 1, k) == 5);
    ENSURE(k[3] == NT_PLOT_WHEELS && k[4] == NT_PLOT_ATTITUDE);
    nt_figure_def def = nt_figure_def_default();
    nt_plot_kind want[] = { NT_PLOT_OMEGA, NT_PLOT_WHEELS };
    def.scenarios = load("direct");
    def.scenario_count = 1;
    def.panels = want;
    def.panel_count = 2;
    ENSURE(nt_figure_missing_panel(&def) == 1); /* direct has no wheels */
    def.panel_count = 1;
    ENSURE(nt_figure_missing_panel(&def) == -1);
}

/* Two scenarios overlaid into an SVG: the file is whole and names both in its legend. */
static void test_write(void)
{
    nt_scenario two[2];
    two[0] = *load("direct");
    two[1] = *load("retrograde");
    two[0].physics.duration = two[1].physics.duration = 2.0;
    nt_figure_def def = nt_figure_def_default();
    def.scenarios = two;
    def.scenario_count = 2;
    nt_figure *fig = NULL;
    nt_error err = { 0 };
    ENSURE_OK(nt_figure_create(&def, &fig, &err), &err);
    char path[] = "test_study_figure.svg";
    ENSURE_OK(nt_figure_write(fig, path, &err), &err);
    nt_figure_destroy(fig);
    FILE *f = fopen(path, "rb");
    ENSURE(f != NULL);
    if (f) {
        static char buf[1 << 22];
        size_t n = fread(buf, 1, sizeof buf - 1, f);
        buf[n] = 0;
        fclose(f);
        ENSURE(n > 1000 && strstr(buf, "</svg>") != NULL);
        ENSURE(strstr(buf, "width=\"800pt\"") != NULL || strstr(buf, "width=\"800\"") != NULL);
    }
    unlink(path);
    def.scenario_count = 0;
    ENSURE(nt_figure_create(&def, &fig, &err) == NT_ERR_INPUT && fig == NULL);
    nt_figure_destroy(NULL);
}

/* As flown, the map point is info's gravity-gradient analysis exactly (one source); along LVLH
 * it is k1 = (I2 - I3)/I1, k3 = (I2 - I1)/I3 of the body-axes inertia (to rounding). */
static void test_map_point(void)
{
    nt_scenario *sc = load("gravity-gradient");
    nt_gg_analysis flown, lvlh;
    nt_analysis a;
    nt_error err = { 0 };
    ENSURE_OK(nt_figure_map_point(sc, true, &flown, &err), &err);
    ENSURE_OK(nt_figure_map_point(sc, false, &lvlh, &err), &err);
    ENSURE_OK(nt_analysis_compute(sc, false, &a, &err), &err);
    ENSURE(flown.k1 == a.gg.k1 && flown.k3 == a.gg.k3);
    nt_mass_props mp;
    nt_system_mass_props(&sc->physics, &mp);
    double i1 = mp.inertia.m[0][0], i2 = mp.inertia.m[1][1], i3 = mp.inertia.m[2][2];
    ENSURE_NEAR(lvlh.k1, (i2 - i3) / i1, 1e-12);
    ENSURE_NEAR(lvlh.k3, (i2 - i1) / i3, 1e-12);
    ENSURE(fabs(lvlh.k3 - flown.k3) > 1e-3); /* the preset is flown off LVLH */
    nt_analysis_destroy(&a);
}

int main(void)
{
    RUN(test_sample_count);
    RUN(test_panels);
    RUN(test_write);
    RUN(test_map_point);
    return nt_test_finish();
}
