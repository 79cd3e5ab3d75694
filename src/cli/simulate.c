/* nutate simulate — the trajectory as CSV (docs/interface.md): rows at t = 0, 1/HZ, ..., duration,
 * each from the integrator's dense output (not a coarse interpolation). */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "nutate/atomic_file.h"
#include "nutate/limits.h"
#include "nutate/csv.h"
#include "nutate/sim.h"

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
    long rows = (long)rows_d; /* t = k / rate, k = 0 .. rows-1 */
    bool extra_end = nt_csv_needs_end_row(rows, sc.physics.duration, rate);

    nt_model *model = NULL;
    nt_sim *sim = NULL;
    nt_atomic_file out = { 0 };
    FILE *f = stdout;
    if (nt_model_create(&sc.physics, &model, &err) != NT_OK || nt_sim_create(model, &sim, &err) != NT_OK)
        goto fail;
    nt_cli_output_begin();
    if (!to_stdout) {
        if (nt_atomic_file_open(&out, c.output, &err) != NT_OK)
            goto fail;
        f = out.fp;
    }
    nt_csv_write_header(f, &sc);
    nt_sample s;
    for (long k = 0; k < rows + (extra_end ? 1 : 0); k++) {
        double t = nt_csv_row_time(k, rows, sc.physics.duration, rate);
        if (nt_sim_advance(sim, t, &s, &err) != NT_OK)
            goto fail;
        nt_csv_write_row(f, &s);
        if (ferror(f)) { /* a full disk or a closed pipe: no point integrating on */
            nt_error_set(&err, NT_ERR_IO, "%s: write failed: %s", to_stdout ? "standard output" : c.output,
                         strerror(errno ? errno : EIO));
            goto fail;
        }
        if (nt_cli_interrupted())
            goto fail;
        if (!c.quiet && nt_cli_isatty_stderr() && (k % 1000 == 0))
            fprintf(stderr, "\rsimulating: %5.1f %%", 100.0 * t / sc.physics.duration);
    }
    if (!c.quiet && nt_cli_isatty_stderr())
        fprintf(stderr, "\rsimulating: done      \n");
    if (!to_stdout && nt_atomic_file_commit(&out, &err) != NT_OK)
        goto fail;
    nt_cli_output_end();
    nt_sim_destroy(sim);
    nt_model_destroy(model);
    return 0;
fail:
    nt_atomic_file_abort(&out);
    nt_cli_output_end();
    nt_sim_destroy(sim);
    nt_model_destroy(model);
    return nt_cli_interrupted() ? nt_cli_interrupt_fail(to_stdout ? "the CSV" : c.output) : nt_cli_fail(&err);
}
