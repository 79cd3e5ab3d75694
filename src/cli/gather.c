/* nutate gather — a sweep's results as one table or one figure (nutate/sweep.h). */
#include <string.h>

#include "cli/cli.h"
#include "nutate/sweep.h"

int nt_cli_gather(int argc, char **argv)
{
    const char *dir = NULL, *out = NULL, *plot = NULL;
    bool partial = false;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            printf("usage: nutate gather DIR -o TABLE.csv [--partial]\n"
                   "       nutate gather DIR --plot X,Y[,GROUP] -o FIG.png|.svg|.pdf [--partial]\n"
                   "\nOne row per point of the sweep in DIR: index, the varied keys, the closed-form estimates\n"
                   "(est_*), the figures measured from the run (sim_*), status. A missing or failed point is\n"
                   "exit 3, naming it, unless --partial. --plot draws Y against X, a line per value of GROUP;\n"
                   "a Y such as attitude_amp_x draws est_ (dashed) and sim_ (solid) together.\n");
            return 0;
        } else if (strcmp(argv[i], "--partial") == 0) {
            partial = true;
        } else if ((strcmp(argv[i], "-o") == 0 || strcmp(argv[i], "--plot") == 0) && i + 1 < argc) {
            *(argv[i][1] == 'o' ? &out : &plot) = argv[i + 1];
            i++;
        } else if (argv[i][0] != '-' && !dir) {
            dir = argv[i];
        } else {
            return nt_cli_usage_error("gather", "unexpected argument '%s'", argv[i]);
        }
    }
    if (!dir || !out)
        return nt_cli_usage_error("gather", "needs a sweep DIR and -o OUT");
    nt_error err = { 0 };
    nt_sweep_tally t;
    nt_result r = plot ? nt_sweep_gather_plot(dir, partial, plot, out, &t, &err)
                       : nt_sweep_gather(dir, partial, out, &t, &err);
    if (r == NT_OK && partial && t.first_bad >= 0)
        nt_cli_warn("gather", "%d point%s missing, %d failed (the first: point %d)", t.missing,
                    t.missing == 1 ? "" : "s", t.failed, t.first_bad);
    return r == NT_OK ? 0 : nt_cli_fail(&err);
}
