/* nutate simulate — the trajectory as CSV (docs/interface.md): rows at t = 0, 1/HZ, ..., duration,
 * each from the integrator's dense output (not a coarse interpolation). */
#include <math.h>
#include <string.h>

#include "cli/cli.h"
#include "nutate/csv.h"
#include "nutate/limits.h"

static void help(void)
{
    printf("usage: nutate simulate [SCENARIO] -o OUT.csv [--rate HZ] [options]\n"
           "\n"
           "Integrates SCENARIO (default: the preset `retrograde`) and writes one CSV row per\n"
           "sample at t = 0, 1/HZ, 2/HZ, ..., duration (both ends included). Default rate 100 Hz.\n"
           "-o - writes to standard output; so do /dev/stdout and a FIFO or character device, in\n"
           "place; a link is written through to its target (docs/output.md).\n"
           "Imbalanced wheels shake the hull at their rate: sample above twice the fastest\n"
           "(5000 rpm: --rate 200 or more) to see the jitter.\n"
           "\n"
           "columns: t, qw, qx, qy, qz, wx, wy, wz, hx, hy, hz, px, py, pz, energy, nutation,\n"
           "         then wheelN_speed, wheelN_angle per wheel, then rx, ry, rz, roll, pitch, yaw\n"
           "         with an orbit. SI units, radians; each number in the shortest form that\n"
           "         reads back to the same double (0.1, not 0.10000000000000001).\n"
           "\n"
           "options: --rate HZ  --set SECTION.KEY=VALUE  --duration S  --quiet\n"
           "         --no-limits  (allow more than 10 000 000 rows)\n");
}

static void progress(long row, double t, double duration, void *user)
{
    (void)user;
    if (row % 1000 == 0)
        fprintf(stderr, "\rsimulating: %5.1f %%", 100.0 * t / duration);
}

int nt_cli_simulate(int argc, char **argv)
{
    nt_cli_common c = { 0 };
    double rate = 100.0;
    for (int i = 1; i < argc; i++) {
        int used = nt_cli_common_arg(&c, argc, argv, &i);
        if (used < 0)
            return 2;
        if (used > 0)
            continue;
        if (strcmp(argv[i], "--rate") == 0 || strncmp(argv[i], "--rate=", 7) == 0) {
            const char *v = argv[i][6] == '=' ? argv[i] + 7 : (i + 1 < argc ? argv[++i] : NULL);
            if (!v || !nt_parse_double(v, &rate) || !(rate > 0.0) || rate > 1.0e6)
                return nt_cli_usage_error("simulate", "--rate: needs a positive number of Hz up to 1e6");
            continue;
        }
        return nt_cli_usage_error("simulate", "unknown option '%s'", argv[i]);
    }
    if (c.help) {
        help();
        return 0;
    }
    if (c.scenario_count > 1)
        return nt_cli_usage_error("simulate", "one scenario at a time (got %d)", c.scenario_count);
    if (!c.output)
        return nt_cli_usage_error("simulate", "-o OUT.csv is required");
    bool to_stdout = strcmp(c.output, "-") == 0;
    if (!to_stdout) {
        int rc0 = nt_cli_check_output(c.output); /* `-o .`: exit 2 before the run, as any directory */
        if (rc0)
            return rc0;
    }
    static nt_scenario sc;
    int rc = nt_cli_load_scenario(&c, c.scenario_count ? c.scenarios[0] : "retrograde", &sc);
    if (rc)
        return rc;
    if (sc.pane_count > 0) {
        fprintf(stderr, "nutate: %s: a composite scenario (panes = ...): simulate one of its panes\n", sc.record.file);
        return 2;
    }
    double rows_d = nt_csv_row_count(sc.physics.duration, rate);
    nt_error err = { 0 };
    if (!c.no_limits && nt_limit_check("the CSV", (long long)fmin(rows_d, 9e18), NT_LIMIT_CSV_ROWS, "rows",
                                       "lower --rate or the duration", &err) != NT_OK)
        return nt_cli_usage_error("simulate", "%s", err.message);
    if (!(rows_d - 1.0 < 1e15))
        return nt_cli_usage_error("simulate", "%.3g rows: too many even without limits", rows_d - 1.0);
    nt_csv_run_def def = nt_csv_run_def_default();
    def.sc = &sc;
    def.rate = rate;
    def.path = to_stdout ? NULL : c.output;
    def.should_stop = nt_cli_interrupted;
    def.progress = !c.quiet && nt_cli_isatty_stderr() ? progress : NULL;
    nt_cli_output_begin();
    nt_result r = nt_csv_write_run(&def, &err);
    nt_cli_output_end();
    if (r == NT_OK && def.progress)
        fprintf(stderr, "\rsimulating: done      \n");
    if (r == NT_OK)
        return 0;
    return nt_cli_interrupted() ? nt_cli_interrupt_fail(to_stdout ? "the CSV" : c.output) : nt_cli_fail(&err);
}
