/* nutate plot — time-series figures of simulated scenarios, and the gravity-gradient k1-k3
 * stability map with scenarios marked: the options, then the library's figures
 * (nutate/figure.h, src/study/figure.c). */
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "nutate/analytic.h"
#include "nutate/atomic_file.h"
#include "nutate/figure.h"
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
           "                                    (+-, horizontal lines, with an imbalanced wheel);\n"
           "                                    needs wheels\n"
           "                         attitude-jitter  the same for the small rotation from the\n"
           "                                    nominal attitude (rad, body axes); needs an\n"
           "                                    imbalanced wheel\n"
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
    double rate; /* Hz, 0 = auto */
    nt_plot_kind panels[8];
    int panel_count; /* 0 = default */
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
#define TAKE()                                                                                                         \
    do {                                                                                                               \
        if (!value)                                                                                                    \
            return nt_cli_usage_error("plot", "%s: needs a value", a);                                                 \
        if (!eq)                                                                                                       \
            i++;                                                                                                       \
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
            if (!nt_parse_double(value, &o->rate) || !(o->rate > 0.0))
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

static int stability_map(const options *o, const nt_scenario *panes, int n, const char *out)
{
    nt_plot_map_point pts[NT_FIGURE_MAX_SCENARIOS];
    int count = 0;
    for (int i = 0; i < n && !o->bare; i++) {
        nt_gg_analysis g;
        nt_error gerr = { 0 };
        if (nt_figure_map_point(&panes[i], o->as_flown, &g, &gerr) != NT_OK)
            return nt_cli_fail(&gerr);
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

static int time_series(options *o, const nt_scenario *panes, int n, const char *composite_title, const char *out)
{
    nt_figure_def def = nt_figure_def_default();
    def.scenarios = panes;
    def.scenario_count = n;
    def.panels = o->panels;
    def.panel_count = o->panel_count;
    def.rate = o->rate;
    def.title = o->title;
    def.composite_title = composite_title;
    def.width = o->c.width;
    def.height = o->c.height;
    int missing = nt_figure_missing_panel(&def);
    if (missing >= 0) {
        nt_plot_kind k = o->panel_count ? o->panels[missing] : NT_PLOT_OMEGA;
        return nt_cli_usage_error("plot", "--panels: %s: no scenario has %s", nt_plot_kind_name(k),
                                  k == NT_PLOT_WHEELS     ? "wheels"
                                  : k == NT_PLOT_ATTITUDE ? "an [orbit]"
                                                          : "an imbalanced wheel");
    }
    nt_figure *fig = NULL;
    nt_error err = { 0 };
    if (nt_figure_create(&def, &fig, &err) != NT_OK)
        return nt_cli_fail(&err);
    int rc = 0;
    nt_cli_output_begin(); /* a signal now waits for the figure to be whole (or removed) */
    if (nt_figure_write(fig, out, &err) != NT_OK)
        rc = nt_cli_fail(&err);
    nt_cli_output_end();
    nt_figure_destroy(fig);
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
    if (count <= 0) {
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
    nt_error lerr = { 0 };
    if (!o.c.no_limits && nt_figure_check_pixels(out, o.c.width, o.c.height, &lerr) != NT_OK)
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
