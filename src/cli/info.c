/* nutate info — a scenario's mass properties and closed-form analysis: the system's mass and
 * inertia, principal moments and axes, the spin analysis (direct or retrograde, nutation, the
 * two precession rates), the torque-free elliptic period, the gravity-gradient stability of the
 * body as flown, the wheels. Readable text, or one JSON object (docs/interface.md, `info --json`). */
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "nutate/analysis.h"

static void help(void)
{
    printf("usage: nutate info [SCENARIO] [--json] [options]\n"
           "\n"
           "Prints SCENARIO's mass properties and closed-form analysis (default: the preset\n"
           "`retrograde`): the whole system's mass, inertia about its centre of mass, principal\n"
           "moments and axes; the spin analysis (spin axis, axial and transverse moments,\n"
           "direct or retrograde precession, nutation angle, body and inertial precession\n"
           "rates); the torque-free period of a rigid body; the gravity-gradient stability of\n"
           "the body as flown in LVLH when there is an orbit; the wheels. A composite scenario\n"
           "(panes = ...) is analysed pane by pane.\n"
           "\n"
           "  --json   one JSON object (SI units, radians except the *_deg fields; numbers\n"
           "           %%.17g, null where a value does not exist, e.g. an infinite period),\n"
           "           with the video a render would make: frames, fps, video_duration\n"
           "  --fps N  frames per second of that video (default 30)\n"
           "\n"
           "options: --set SECTION.KEY=VALUE  --duration S\n"
           "\n"
           "nutate info --gl [auto|osmesa|egl] [--json]\n"
           "  the GL backend, GL_RENDERER and GL_VERSION a render would use (default: $NUTATE_GL,\n"
           "  else auto: EGL, then OSMesa); exit 3, naming why, when it gives no context\n");
}

int nt_cli_info(int argc, char **argv)
{
    nt_cli_common c = { 0 };
    bool as_json = false, gl_report = false;
    const char *gl_value = NULL;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--json") == 0) {
            as_json = true;
            continue;
        }
        /* --gl [auto|osmesa|egl] (a following word that names no backend is left alone, so
         * `info --gl retrograde` is the usage error below, not a backend named retrograde),
         * or --gl=NAME. */
        if (strcmp(argv[i], "--gl") == 0 || strncmp(argv[i], "--gl=", 5) == 0) {
            nt_gl_backend ignored;
            gl_report = true;
            if (argv[i][4] == '=')
                gl_value = argv[i] + 5;
            else if (i + 1 < argc && nt_gl_backend_parse(argv[i + 1], &ignored))
                gl_value = argv[++i];
            continue;
        }
        int used = nt_cli_common_arg(&c, argc, argv, &i);
        if (used < 0)
            return 2;
        if (used > 0)
            continue;
        return nt_cli_usage_error("info", "unknown option '%s'", argv[i]);
    }
    if (c.help) {
        help();
        return 0;
    }
    if (c.scenario_count > 1)
        return nt_cli_usage_error("info", "one scenario at a time (got %d)", c.scenario_count);
    if (c.output)
        return nt_cli_usage_error("info", "info writes to standard output; -o is not used");
    if (gl_report) {
        if (c.scenario_count || c.set_count)
            return nt_cli_usage_error("info", "--gl reports the GL backend only: no scenario or --set with it");
        nt_gl_backend want;
        int gl_rc = nt_cli_gl_backend(gl_value, "info", &want);
        return gl_rc ? gl_rc : nt_cli_gl_report(want, as_json);
    }

    const char *name = c.scenario_count ? c.scenarios[0] : "retrograde";
    nt_scenario *panes = NULL;
    int count = 0;
    char title[NT_TEXT_MAX];
    int rc = nt_cli_load_panes(&c, &name, 1, &panes, &count, title, sizeof title);
    if (rc)
        return rc;
    nt_analysis *an = calloc((size_t)(count > 0 ? count : 1), sizeof *an);
    if (!an) {
        free(panes);
        fprintf(stderr, "nutate: out of memory\n");
        return 3;
    }
    nt_error err = { 0 };
    for (int p = 0; p < count && rc == 0; p++)
        if (nt_analysis_compute(&panes[p], as_json, &an[p], &err) != NT_OK)
            rc = nt_cli_fail(&err);
    if (rc == 0 && nt_analysis_write_report(stdout, an, count, title, c.fps, as_json, &err) != NT_OK)
        rc = nt_cli_fail(&err);
    for (int p = 0; p < count; p++)
        nt_analysis_destroy(&an[p]);
    free(an);
    free(panes);
    return rc;
}
