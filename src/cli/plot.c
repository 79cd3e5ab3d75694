/* nutate plot — time-series figures of simulated scenarios, and the gravity-gradient k1-k3
 * stability map with scenarios marked. The figures themselves are src/plot's; this file picks
 * the quantities, runs the simulations and styles the series. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cli/cli.h"
#include "nutate/analytic.h"
#include "nutate/attitude.h"
#include "nutate/atomic_file.h"
#include "nutate/limits.h"
#include "nutate/massprops.h"
#include "nutate/plot.h"
#include "nutate/plot_panels.h"
#include "nutate/sim.h"


static void usage(void)
{
    printf("usage: nutate plot [SCENARIO ...] [-o FIG.png|FIG.svg|FIG.pdf] [options]\n"
           "       nutate plot --stability-map [SCENARIO ...] [-o FIG] [options]\n"
           "\n"
           "Time-series figure: stacked panels sharing the time axis (s). Several scenarios (or a\n"
           "composite such as direct-vs-retrograde) overlay in the same panels, one colour each, with\n"
           "a legend of their titles; components are then told apart by line style.\n"
           "\n"
           "Stability map: the k1-k3 diagram of linear gravity-gradient theory, k1 = (I2 - I3)/I1,\n"
           "k3 = (I2 - I1)/I3, with the Lagrange and DeBra-Delp regions, the condition curves and each\n"
           "scenario marked. I1, I2, I3 are the whole system's moments about body axes x, y, z taken\n"
           "along LVLH (1 along-track, 2 negative orbit normal, 3 nadir): the equilibrium the linear\n"
           "theory is about, for a scenario with or without an [orbit].\n"
           "\n"
           "The extension of FIG picks the format: .png (pixels), .svg or .pdf (vector, sizes in pt).\n"
           "Default FIG: NAME.png (the first scenario's name; stability-map.png for the map).\n"
           "With no SCENARIO: the preset retrograde.\n"
           "\n"
           "options:\n"
           "  -o, --output FIG     the figure to write (written whole or not at all)\n"
           "  --panels LIST        comma-separated panels, top to bottom, of:\n"
           "                         omega      angular velocity, body frame (rad/s)\n"
           "                         nutation   angle between h and the spin axis (deg)\n"
           "                         drift      |h| and energy, relative change from t = 0\n"
           "                         momentum   |h| (N m s)\n"
           "                         energy     kinetic energy (J)\n"
           "                         wheels     wheel speeds relative to the hull (rpm)\n"
           "                         attitude   roll, pitch, yaw from LVLH (deg; needs [orbit]); or rpy\n"
           "                         jitter     three panels, one per omega component (rad/s):\n"
           "                                    the simulation, the closed-form linear\n"
           "                                    approximation over it, and the estimated bound\n"
           "                                    (+-, horizontal lines); needs an imbalanced wheel\n"
           "                         attitude-jitter  the same for the small rotation from the\n"
           "                                    nominal attitude (rad, body axes)\n"
           "                       default: omega,nutation,drift, then wheels and attitude where\n"
           "                       a scenario has wheels or an orbit\n"
           "  --rate HZ            samples per simulated second (default: from the fastest rate\n"
           "                       in the scenario, 24 samples a period, 1001..60001 samples)\n"
           "  --title TEXT         the figure's title (default: the scenario's, or the composite's)\n"
           "  --width N, --height N  size in px (PNG) or pt (SVG, PDF); default 1600 x 1000 px\n"
           "                       (800 x 500 pt), taller beyond four panels\n"
           "  --stability-map      draw the k1-k3 diagram instead\n"
           "  --as-flown           (map) k1, k3 from the system inertia in LVLH axes at the attitude\n"
           "                       flown at t = 0, as `nutate info` reports them\n"
           "  --bare               (map) the diagram alone, no scenario marked\n"
           "  --no-limits          (PNG) allow more than 4096 x 4096 px\n"
           "  --set SECTION.KEY=VALUE, --duration S, --quiet   as for every verb\n"
           "FIG may be a character device, FIFO or /dev/stdout (written in place) or a link\n"
           "(written through to its target); see docs/output.md.\n");
}

/* ---- Options ------------------------------------------------------------------------------ */

typedef struct options {
    nt_cli_common c;
    bool map, as_flown, bare;
    const char *title;
    double rate;               /* Hz, 0 = auto */
    nt_plot_kind panels[8];
    int panel_count;           /* 0 = default */
} options;

static int parse_panels(options *o, const char *list)
{
    o->panel_count = 0;
    const char *p = list;
    while (*p) {
        size_t n = strcspn(p, ",");
        int q = nt_plot_kind_find(p, n);
        if (q < 0)
            return nt_cli_usage_error("plot", "--panels: unknown panel '%.*s' (%s)", (int)n, p, nt_plot_kind_list());
        if (o->panel_count == 8)
            return nt_cli_usage_error("plot", "--panels: at most 8 panels");
        o->panels[o->panel_count++] = (nt_plot_kind)q;
        p += n;
        if (*p == ',')
            p++;
    }
    if (o->panel_count == 0)
        return nt_cli_usage_error("plot", "--panels: needs at least one panel");
    return 0;
}

static int parse_args(options *o, int argc, char **argv)
{
    for (int i = 1; i < argc; i++) {
        int r = nt_cli_common_arg(&o->c, argc, argv, &i);
        if (r < 0)
            return 2;
        if (r == 1)
            continue;
        const char *a = argv[i];
        const char *eq = strchr(a, '=');
        size_t name_len = eq ? (size_t)(eq - a) : strlen(a);
        const char *value = eq ? eq + 1 : (i + 1 < argc ? argv[i + 1] : NULL);
#define IS(name) (strlen(name) == name_len && strncmp(a, name, name_len) == 0)
#define TAKE()                                                                   \
        do {                                                                     \
            if (!value)                                                          \
                return nt_cli_usage_error("plot", "%s: needs a value", a);       \
            if (!eq)                                                             \
                i++;                                                             \
        } while (0)
        if (IS("--stability-map") && !eq)
            o->map = true;
        else if (IS("--as-flown") && !eq)
            o->as_flown = true;
        else if (IS("--bare") && !eq)
            o->bare = true;
        else if (IS("--title")) {
            TAKE();
            o->title = value;
        } else if (IS("--panels")) {
            TAKE();
            int rc = parse_panels(o, value);
            if (rc)
                return rc;
        } else if (IS("--rate")) {
            TAKE();
            if (!nt_cli_parse_double(value, &o->rate) || !(o->rate > 0.0))
                return nt_cli_usage_error("plot", "--rate: needs a positive number of samples per second (got '%s')",
                                          value);
        } else
            return nt_cli_usage_error("plot", "unknown option '%s'", a);
#undef IS
#undef TAKE
    }
    return 0;
}

/* Fails early (exit 2, nothing left behind) for a bad extension or an unwritable place, before
 * any simulation runs. */
static int check_output(const char *path)
{
    nt_error err = { 0 };
    nt_plot_format f;
    if (nt_plot_format_from_path(path, &f, &err) != NT_OK)
        return nt_cli_fail(&err);
    /* Resolved, not opened: opening a FIFO to probe it would hand its reader an empty file. */
    return nt_cli_check_output(path);
}

/* ---- Stability map ------------------------------------------------------------------------ */

/* The body's attitude relative to LVLH at t = 0 as the model flies it (info's convention). */
static int flown_attitude(const nt_scenario *sc, nt_quat *body_to_lvlh)
{
    *body_to_lvlh = nt_quat_identity();
    if (!sc->orbit.enabled)
        return 0;
    nt_error err = { 0 };
    nt_model *model = NULL;
    nt_sim *sim = NULL;
    nt_sample s;
    int rc = 0;
    if (nt_model_create(sc, &model, &err) != NT_OK || nt_sim_create(model, &sim, &err) != NT_OK ||
        nt_sim_advance(sim, 0.0, &s, &err) != NT_OK)
        rc = nt_cli_fail(&err);
    else {
        nt_euler_seq seq;
        nt_euler_seq_parse(123, &seq);
        *body_to_lvlh = nt_euler_to_quat(seq, s.rpy); /* rpy: 1-2-3 from LVLH to body */
    }
    nt_sim_destroy(sim);
    nt_model_destroy(model);
    return rc;
}

static int stability_map(const options *o, const nt_scenario *panes, int n, const char *out)
{
    nt_plot_map_point pts[NT_CLI_MAX_SCENARIOS * 8];
    int count = 0;
    for (int i = 0; i < n && !o->bare; i++) {
        nt_mass_props mp;
        nt_system_mass_props(&panes[i], &mp);
        nt_quat q = nt_quat_identity();
        if (o->as_flown) {
            int rc = flown_attitude(&panes[i], &q);
            if (rc)
                return rc;
        }
        nt_gg_analysis g;
        nt_gg_analyze(mp.inertia, q, &panes[i].orbit, &g);
        pts[count++] = (nt_plot_map_point){ panes[i].name, g.k1, g.k3 };
        if (!o->c.quiet)
            printf("%s: k1 = %.6g, k3 = %.6g (%s)\n", panes[i].name, g.k1, g.k3, nt_gg_region_name(g.region));
    }
    nt_plot_stability_map_def def = nt_plot_stability_map_def_default();
    def.title = o->title;
    def.points = pts;
    def.point_count = count;
    def.width = o->c.width;
    def.height = o->c.height;
    nt_error err = { 0 };
    nt_cli_output_begin(); /* a signal now waits for the figure to be whole (or removed) */
    nt_result r = nt_plot_stability_map_write(&def, out, &err);
    nt_cli_output_end();
    return r == NT_OK ? 0 : nt_cli_fail(&err);
}

/* ---- Time series -------------------------------------------------------------------------- */

/* Samples enough for the fastest motion: 24 a period of |omega|, each wheel's speed (its
 * imbalance shakes the hull at it) and the orbit, within 1001..60001. */
static int sample_count(const nt_scenario *sc, double rate)
{
    double d = sc->duration;
    double n;
    if (rate > 0.0)
        n = d * rate + 1.0;
    else {
        double w = nt_vec3_norm(sc->initial.omega);
        for (int k = 0; k < sc->wheel_count; k++)
            w = fmax(w, fabs(sc->wheels[k].speed) + nt_vec3_norm(sc->initial.omega));
        if (sc->orbit.enabled && sc->orbit.radius > 0.0)
            w = fmax(w, sqrt(sc->orbit.mu / pow(sc->orbit.radius, 3.0)));
        n = d * w / (2.0 * NT_PI) * 24.0 + 1.0;
        n = fmax(1001.0, fmin(60001.0, n));
    }
    return n > 2e6 ? 2000001 : (n < 2.0 ? 2 : (int)ceil(n));
}

static int simulate(const nt_scenario *sc, double rate, nt_plot_data *r)
{
    memset(r, 0, sizeof *r);
    int n = sample_count(sc, rate);
    double dt = sc->duration / (n - 1);
    nt_error err = { 0 };
    nt_model *model = NULL;
    nt_trajectory traj = { 0 };
    if (nt_model_create(sc, &model, &err) != NT_OK || nt_trajectory_compute(model, dt, n, &traj, &err) != NT_OK ||
        nt_plot_data_compute(sc, &traj, r, &err) != NT_OK) {
        nt_model_destroy(model);
        nt_trajectory_destroy(&traj);
        nt_error_prefix(&err, "%s", sc->name);
        return nt_cli_fail(&err);
    }
    nt_model_destroy(model);
    nt_trajectory_destroy(&traj);
    return 0;
}

static void default_panels(options *o, const nt_scenario *panes, int n)
{
    bool wheels = false, orbit = false;
    for (int i = 0; i < n; i++) {
        wheels = wheels || panes[i].wheel_count > 0;
        orbit = orbit || panes[i].orbit.enabled;
    }
    o->panel_count = 0;
    o->panels[o->panel_count++] = NT_PLOT_OMEGA;
    o->panels[o->panel_count++] = NT_PLOT_NUTATION;
    o->panels[o->panel_count++] = NT_PLOT_DRIFT;
    if (wheels)
        o->panels[o->panel_count++] = NT_PLOT_WHEELS;
    if (orbit)
        o->panels[o->panel_count++] = NT_PLOT_ATTITUDE;
}

/* "retrograde · 100 kg · moments 28, 28, 50 kg m² · ω₀ = (0.3, 0, 2) rad/s · dop853" */
static void subtitle(const nt_scenario *sc, char *buf, size_t size)
{
    nt_mass_props mp;
    nt_system_mass_props(sc, &mp);
    nt_vec3 m = mp.principal_moments, w = sc->initial.omega;
    snprintf(buf, size,
             "%s  \xc2\xb7  %.4g kg  \xc2\xb7  principal moments %.4g, %.4g, %.4g kg m^2  \xc2\xb7  "
             "\xcf\x89_0 = (%.4g, %.4g, %.4g) rad/s%s  \xc2\xb7  %s",
             sc->name, mp.mass, m.x, m.y, m.z, w.x, w.y, w.z, sc->initial.frame == NT_FRAME_LVLH ? " from LVLH" : "",
             nt_method_name(sc->integrator.method));
}

static int time_series(options *o, const nt_scenario *panes, int n, const char *composite_title, const char *out)
{
    if (o->panel_count == 0)
        default_panels(o, panes, n);
    for (int i = 0; i < o->panel_count; i++) {
        bool any = false;
        for (int k = 0; k < n; k++)
            any = any || nt_plot_kind_applies(o->panels[i], &panes[k]);
        if (!any)
            return nt_cli_usage_error("plot", "--panels: %s: no scenario has %s", nt_plot_kind_name(o->panels[i]),
                                      o->panels[i] == NT_PLOT_WHEELS       ? "wheels"
                                      : o->panels[i] == NT_PLOT_ATTITUDE ? "an [orbit]"
                                                                          : "an imbalanced wheel");
    }
    nt_plot_data *runs = calloc((size_t)n, sizeof *runs);
    nt_plot_panel_set *b = calloc(1, sizeof *b);
    if (!runs || !b) {
        free(runs);
        free(b);
        fprintf(stderr, "nutate: out of memory\n");
        return 3;
    }
    int rc = 0;
    for (int i = 0; i < n && !rc; i++)
        rc = simulate(&panes[i], o->rate, &runs[i]);
    if (!rc) {
        nt_plot_panel_set_build(b, o->panels, o->panel_count, runs, n);
        nt_plot_legend_entry legend[NT_CLI_MAX_SCENARIOS * 8];
        for (int i = 0; i < n && n > 1; i++)
            legend[i] = (nt_plot_legend_entry){ panes[i].title[0] ? panes[i].title : panes[i].name, nt_plot_palette(i),
                                                NT_PLOT_SOLID };
        char sub[512] = "", joined[512] = "";
        if (n == 1)
            subtitle(&panes[0], sub, sizeof sub);
        else {
            for (int i = 0; i < n; i++)
                snprintf(joined + strlen(joined), sizeof joined - strlen(joined), "%s%s", i ? " vs " : "",
                         panes[i].name);
        }
        nt_plot_figure_def def = nt_plot_figure_def_default();
        /* The figure follows view.theme where a scenario sets it (else white, for print). */
        for (int i = 0; i < n; i++)
            for (int k = 0; k < panes[i].key_count; k++)
                if (strcmp(panes[i].keys[k].key, "view.theme") == 0)
                    def.theme = panes[i].view.theme == NT_THEME_DARK ? NT_PLOT_THEME_DARK : NT_PLOT_THEME_LIGHT;
        def.title = o->title                ? o->title
                    : composite_title && *composite_title ? composite_title
                    : n == 1 && panes[0].title[0] ? panes[0].title
                    : n == 1 ? panes[0].name
                             : joined;
        def.subtitle = sub;
        def.panels = b->panels;
        def.panel_count = b->panel_count;
        def.legend = legend;
        def.legend_count = n > 1 ? n : 0;
        double tall = b->panel_count > 4 ? 1.0 + 0.18 * (b->panel_count - 4) : 1.0;
        nt_plot_format f = NT_PLOT_FORMAT_PNG;
        nt_plot_format_from_path(out, &f, NULL);
        double unit = f == NT_PLOT_FORMAT_PNG ? 1.0 : 0.5;
        def.width = o->c.width > 0 ? o->c.width : (o->c.height > 0 ? o->c.height * 1.6 / tall : 1600.0 * unit);
        def.height = o->c.height > 0 ? o->c.height : def.width * 0.625 * tall;
        nt_error err = { 0 };
        nt_cli_output_begin();
        if (nt_plot_figure_write(&def, out, &err) != NT_OK)
            rc = nt_cli_fail(&err);
        nt_cli_output_end();
    }
    for (int i = 0; i < n; i++)
        nt_plot_data_free(&runs[i]);
    free(runs);
    free(b);
    return rc;
}

int nt_cli_plot(int argc, char **argv)
{
    options o;
    memset(&o, 0, sizeof o);
    int rc = parse_args(&o, argc, argv);
    if (rc)
        return rc;
    if (o.c.help) {
        usage();
        return 0;
    }
    const char *names[NT_CLI_MAX_SCENARIOS];
    int count = o.c.scenario_count;
    for (int i = 0; i < count; i++)
        names[i] = o.c.scenarios[i];
    if (count == 0) {
        names[0] = "retrograde";
        count = 1;
    }
    char out[NT_PATH_MAX];
    if (o.c.output)
        snprintf(out, sizeof out, "%s", o.c.output);
    else if (o.map)
        snprintf(out, sizeof out, "stability-map.png");
    else {
        /* NAME.png from the first scenario's file or preset name. */
        const char *base = strrchr(names[0], '/');
        base = base ? base + 1 : names[0];
        size_t k = strcspn(base, ".");
        snprintf(out, sizeof out, "%.*s.png", (int)k, base);
    }
    rc = check_output(out);
    if (rc)
        return rc;
    size_t out_len = strlen(out);
    nt_error lerr = { 0 };
    /* The figure's pixels: a side not given follows the other at 16:10 (at least; taller
     * beyond four panels). */
    long long fig_w = o.c.width > 0 ? o.c.width : (long long)(o.c.height * 1.6);
    long long fig_h = o.c.height > 0 ? o.c.height : (long long)(o.c.width * 0.625);
    if (!o.c.no_limits && out_len >= 4 && strcasecmp(out + out_len - 4, ".png") == 0 &&
        nt_limit_check("--width x --height", fig_w * fig_h, NT_LIMIT_FRAME_PIXELS, "pixels",
                       "a smaller figure, or .svg / .pdf", &lerr) != NT_OK)
        return nt_cli_usage_error("plot", "%s", lerr.message);
    nt_scenario *panes = NULL;
    int n = 0;
    char title[NT_TEXT_MAX];
    rc = nt_cli_load_panes(&o.c, names, count, &panes, &n, title, sizeof title);
    if (rc)
        return rc;
    rc = o.map ? stability_map(&o, panes, n, out) : time_series(&o, panes, n, title, out);
    free(panes);
    if (!rc && !o.c.quiet && nt_cli_isatty_stderr())
        fprintf(stderr, "nutate plot: wrote %s\n", out);
    return rc;
}
