/* nutate — figures of simulated scenarios (see nutate/figure.h). */
#include "nutate/figure.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "nutate/analysis.h"
#include "nutate/limits.h"
#include "nutate/massprops.h"
#include "nutate/orbit.h"
#include "nutate/sim.h"

struct nt_figure {
    nt_plot_data runs[NT_FIGURE_MAX_SCENARIOS];
    int run_count;
    nt_plot_panel_set set;
    nt_plot_legend_entry legend[NT_FIGURE_MAX_SCENARIOS];
    char legend_text[NT_FIGURE_MAX_SCENARIOS][NT_TEXT_MAX];
    char title[NT_TEXT_MAX + NT_FIGURE_MAX_SCENARIOS * (NT_NAME_MAX + 4)];
    char subtitle[512];
    nt_plot_figure_def def; /* all but the size */
    double width, height;   /* as given (0: automatic) */
    double tall;            /* height factor beyond four panels */
};

nt_figure_def nt_figure_def_default(void)
{
    return (nt_figure_def){ 0 };
}

int nt_figure_sample_count(const nt_scenario *sc, double rate)
{
    if (!sc)
        return 0;
    double d = sc->physics.duration;
    double n;
    if (rate > 0.0)
        n = d * rate + 1.0;
    else {
        double w = nt_vec3_norm(sc->physics.initial.omega);
        for (int k = 0; k < sc->physics.wheel_count; k++)
            w = fmax(w, fabs(sc->physics.wheels[k].speed) + nt_vec3_norm(sc->physics.initial.omega));
        if (sc->physics.orbit.enabled)
            w = fmax(w, nt_orbit_mean_motion(&sc->physics.orbit));
        n = d * w / (2.0 * NT_PI) * 24.0 + 1.0;
        n = fmax(1001.0, fmin(60001.0, n));
    }
    return n > 2e6 ? 2000001 : (n < 2.0 ? 2 : (int)ceil(n));
}

nt_result nt_figure_run(const nt_scenario *sc, double rate, nt_plot_data *r, nt_error *err)
{
    nt_error scratch = { 0 }; /* err may be NULL: a message for this function to read back */
    if (!err)
        err = &scratch;
    if (!sc || !r)
        return nt_error_set(err, NT_ERR_INPUT, "nt_figure_run: %s is NULL", !sc ? "sc" : "r");
    memset(r, 0, sizeof *r);
    int n = nt_figure_sample_count(sc, rate);
    double dt = sc->physics.duration / (n - 1);
    nt_model *model = NULL;
    nt_trajectory traj = { 0 };
    nt_result res = NT_OK;
    if (nt_model_create(&sc->physics, &model, err) != NT_OK ||
        nt_trajectory_compute(model, dt, n, &traj, err) != NT_OK || nt_plot_data_compute(sc, &traj, r, err) != NT_OK) {
        nt_error_prefix(err, "%s", sc->name);
        res = err->code;
    }
    nt_model_destroy(model);
    nt_trajectory_destroy(&traj);
    return res;
}

int nt_figure_default_panels(const nt_scenario *panes, int n, nt_plot_kind *dest)
{
    if (!panes || !dest)
        return 0;
    bool wheels = false, orbit = false;
    for (int i = 0; i < n; i++) {
        wheels = wheels || panes[i].physics.wheel_count > 0;
        orbit = orbit || panes[i].physics.orbit.enabled;
    }
    int count = 0;
    dest[count++] = NT_PLOT_OMEGA;
    dest[count++] = NT_PLOT_NUTATION;
    dest[count++] = NT_PLOT_DRIFT;
    if (wheels)
        dest[count++] = NT_PLOT_WHEELS;
    if (orbit)
        dest[count++] = NT_PLOT_ATTITUDE;
    return count;
}

/* def's panels, or the default ones. */
static int panels_of(const nt_figure_def *def, nt_plot_kind *dest)
{
    if (!def->panels || def->panel_count <= 0)
        return nt_figure_default_panels(def->scenarios, def->scenario_count, dest);
    int n = def->panel_count < NT_PLOT_MAX_PANELS ? def->panel_count : NT_PLOT_MAX_PANELS;
    memcpy(dest, def->panels, (size_t)n * sizeof *dest);
    return n;
}

int nt_figure_missing_panel(const nt_figure_def *def)
{
    if (!def)
        return 0;
    nt_plot_kind kinds[NT_PLOT_MAX_PANELS];
    int nk = panels_of(def, kinds);
    for (int i = 0; i < nk; i++) {
        bool any = false;
        for (int k = 0; k < def->scenario_count; k++)
            any = any || nt_plot_kind_applies(kinds[i], &def->scenarios[k].physics);
        if (!any)
            return i;
    }
    return -1;
}

nt_result nt_figure_check_pixels(const char *path, int width, int height, nt_error *err)
{
    if (!path)
        return nt_error_set(err, NT_ERR_INPUT, "nt_figure_check_pixels: path is NULL");
    size_t len = strlen(path);
    if (len < 4 || strcasecmp(path + len - 4, ".png") != 0)
        return NT_OK;
    long long w = width > 0 ? width : (long long)(height * 1.6);
    long long h = height > 0 ? height : (long long)(width * 0.625);
    return nt_limit_check("--width x --height", w * h, NT_LIMIT_FRAME_PIXELS, "pixels",
                          "a smaller figure, or .svg / .pdf", err);
}

/* "retrograde · 100 kg · moments 28, 28, 50 kg m² · ω₀ = (0.3, 0, 2) rad/s · dop853" */
void nt_figure_subtitle(const nt_scenario *sc, char *buf, size_t size)
{
    if (!sc || !buf)
        return;
    nt_mass_props mp;
    nt_system_mass_props(&sc->physics, &mp);
    nt_vec3 m = mp.principal_moments, w = sc->physics.initial.omega;
    snprintf(buf, size,
             "%s  \xc2\xb7  %.4g kg  \xc2\xb7  principal moments %.4g, %.4g, %.4g kg m^2  \xc2\xb7  "
             "\xcf\x89_0 = (%.4g, %.4g, %.4g) rad/s%s  \xc2\xb7  %s",
             sc->name, mp.mass, m.x, m.y, m.z, w.x, w.y, w.z,
             sc->physics.initial.frame == NT_FRAME_LVLH ? " from LVLH" : "",
             nt_method_name(sc->physics.integrator.method));
}

nt_result nt_figure_create(const nt_figure_def *d, nt_figure **out, nt_error *err)
{
    if (!d || !out)
        return nt_error_set(err, NT_ERR_INPUT, "nt_figure_create: %s is NULL", !d ? "d" : "out");
    *out = NULL;
    int n = d->scenario_count;
    if (n < 1 || n > NT_FIGURE_MAX_SCENARIOS)
        return nt_error_set(err, NT_ERR_INPUT, "a figure of %d scenarios: 1 to %d", n, NT_FIGURE_MAX_SCENARIOS);
    nt_figure *fig = calloc(1, sizeof *fig);
    if (!fig)
        return nt_error_set(err, NT_ERR_NOMEM, "out of memory");
    const nt_scenario *panes = d->scenarios;
    for (int i = 0; i < n; i++) {
        nt_result r = nt_figure_run(&panes[i], d->rate, &fig->runs[i], err);
        fig->run_count = i + 1;
        if (r != NT_OK) {
            nt_figure_destroy(fig);
            return r;
        }
    }
    nt_plot_kind kinds[NT_PLOT_MAX_PANELS];
    int nk = panels_of(d, kinds);
    nt_plot_panel_set_build(&fig->set, kinds, nk, fig->runs, n);
    for (int i = 0; i < n && n > 1; i++) {
        snprintf(fig->legend_text[i], sizeof fig->legend_text[i], "%s",
                 panes[i].title[0] ? panes[i].title : panes[i].name);
        fig->legend[i] = (nt_plot_legend_entry){ fig->legend_text[i], nt_plot_palette(i), NT_PLOT_SOLID };
    }
    char joined[512] = "";
    if (n == 1)
        nt_figure_subtitle(&panes[0], fig->subtitle, sizeof fig->subtitle);
    else {
        for (int i = 0; i < n; i++)
            snprintf(joined + strlen(joined), sizeof joined - strlen(joined), "%s%s", i ? " vs " : "", panes[i].name);
    }
    nt_plot_figure_def def = nt_plot_figure_def_default();
    /* The figure follows view.theme where a scenario sets it (else white, for print). */
    for (int i = 0; i < n; i++)
        if (nt_scenario_key_given(&panes[i], "view.theme"))
            def.theme = panes[i].view.theme == NT_THEME_DARK ? NT_PLOT_THEME_DARK : NT_PLOT_THEME_LIGHT;
    snprintf(fig->title, sizeof fig->title, "%s",
             d->title                                    ? d->title
             : d->composite_title && *d->composite_title ? d->composite_title
             : n == 1 && panes[0].title[0]               ? panes[0].title
             : n == 1                                    ? panes[0].name
                                                         : joined);
    def.title = fig->title;
    def.subtitle = fig->subtitle;
    def.panels = fig->set.panels;
    def.panel_count = fig->set.panel_count;
    def.legend = fig->legend;
    def.legend_count = n > 1 ? n : 0;
    /* Beyond four panels the figure grows 18 % a panel, so that panels keep their height. */
    fig->tall = fig->set.panel_count > 4 ? 1.0 + 0.18 * (fig->set.panel_count - 4) : 1.0;
    fig->width = d->width;
    fig->height = d->height;
    fig->def = def;
    *out = fig;
    return NT_OK;
}

nt_result nt_figure_write(const nt_figure *fig, const char *path, nt_error *err)
{
    if (!fig || !path)
        return nt_error_set(err, NT_ERR_INPUT, "nt_figure_write: %s is NULL", !fig ? "fig" : "path");
    nt_plot_figure_def def = fig->def;
    /* The default is 1600 px wide, or 800 pt for vector formats (the same figure on a page);
     * a side not given follows the other at 16:10. */
    nt_plot_format f = NT_PLOT_FORMAT_PNG;
    nt_plot_format_from_path(path, &f, NULL);
    double unit = f == NT_PLOT_FORMAT_PNG ? 1.0 : 0.5;
    def.width = fig->width > 0 ? fig->width : (fig->height > 0 ? fig->height * 1.6 / fig->tall : 1600.0 * unit);
    def.height = fig->height > 0 ? fig->height : def.width * 0.625 * fig->tall;
    return nt_plot_figure_write(&def, path, err);
}

void nt_figure_destroy(nt_figure *fig)
{
    if (!fig)
        return;
    for (int i = 0; i < fig->run_count; i++)
        nt_plot_data_destroy(&fig->runs[i]);
    free(fig);
}

nt_result nt_figure_map_point(const nt_scenario *sc, bool as_flown, nt_gg_analysis *dest, nt_error *err)
{
    nt_error scratch = { 0 }; /* err may be NULL: a message for this function to read back */
    if (!err)
        err = &scratch;
    if (!sc || !dest)
        return nt_error_set(err, NT_ERR_INPUT, "nt_figure_map_point: %s is NULL", !sc ? "sc" : "dest");
    nt_mass_props mp;
    nt_system_mass_props(&sc->physics, &mp);
    nt_quat q = nt_quat_identity();
    nt_vec3 omega;
    if (as_flown && nt_analysis_flown_state(sc, &omega, &q, err) != NT_OK)
        return err->code;
    nt_gg_analyze(mp.inertia, q, &sc->physics.orbit, dest);
    return NT_OK;
}
