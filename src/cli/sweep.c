/* nutate sweep — plans a sweep (BASE --vary ... -o DIR), runs one task of it (DIR --task I), or
 * runs what is missing locally (DIR --jobs N): the work is nutate/sweep.h's. */
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli/cli.h"
#include "nutate/sweep.h"

static bool progress(int finished, int total, void *user)
{
    if (*(bool *)user)
        fprintf(stderr, "\rsweep: %d/%d points%s", finished, total, finished == total ? "\n" : " ");
    return !nt_cli_interrupted();
}

int nt_cli_sweep(int argc, char **argv)
{
    nt_sweep_axis axes[NT_SWEEP_MAX_AXES];
    nt_sweep_def def = nt_sweep_def_default();
    const char *operand = NULL, *out = NULL, *v;
    int task = -1, jobs = 0, n;
    bool quiet = false;
    nt_sweep_render render = NT_SWEEP_RENDER_DEFAULT;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            printf("usage: nutate sweep BASE --vary KEY=LO:HI:N [--log] --vary KEY=v1,v2,... [--lhs N --seed S]\n"
                   "                    [--max-tasks N] [--render still|video] -o DIR   plan\n"
                   "       nutate sweep DIR --task I [--render still|video]   run task I (an array task, a job line)\n"
                   "       nutate sweep DIR [--jobs N] [--render still|video]  run what is missing, N processes\n"
                   "\nKEY is SECTION.KEY as --set takes it; wheel.*.KEY sets every wheel. Writes DIR/manifest.json,\n"
                   "points/NNNNN.ini, jobs.txt (GNU parallel), sweep.sbatch (Slurm); results/NNNNN.json per point.\n"
                   "Then `nutate gather DIR -o table.csv`. See docs/scale-out.md.\n");
            return 0;
        } else if (strcmp(a, "--log") == 0 && def.axis_count > 0) {
            axes[def.axis_count - 1].log = true;
        } else if (strcmp(a, "--quiet") == 0) {
            quiet = true;
        } else if (strcmp(a, "--vary") == 0 && (v = (i + 1 < argc ? argv[++i] : NULL)) && strchr(v, '=')) {
            if (def.axis_count == NT_SWEEP_MAX_AXES)
                return nt_cli_usage_error("sweep", "at most %d --vary", NT_SWEEP_MAX_AXES);
            char *eq = strchr(argv[i], '=');
            *eq = 0;
            axes[def.axis_count++] = (nt_sweep_axis){ .key = argv[i], .spec = eq + 1 };
        } else if (strcmp(a, "-o") == 0 && (v = (i + 1 < argc ? argv[++i] : NULL))) {
            out = v;
        } else if (strcmp(a, "--render") == 0 && (v = (i + 1 < argc ? argv[++i] : NULL)) && nt_sweep_render_parse(v, &render)) {
        } else if ((strcmp(a, "--lhs") == 0 || strcmp(a, "--seed") == 0 || strcmp(a, "--max-tasks") == 0 ||
                    strcmp(a, "--task") == 0 || strcmp(a, "--jobs") == 0) &&
                   (v = (i + 1 < argc ? argv[++i] : NULL)) && nt_parse_int(v, &n) && n >= 0) {
            *(a[2] == 'l' ? &def.lhs : a[2] == 'm' ? &def.max_tasks : a[2] == 't' ? &task : a[2] == 'j' ? &jobs : &n) = n;
            if (a[2] == 's')
                def.seed = (unsigned long long)n;
        } else if (a[0] != '-' && !operand) {
            operand = a;
        } else {
            return nt_cli_usage_error("sweep", "'%s'%s", a, a[0] == '-' ? ": unknown option or a bad value" : ": one operand");
        }
    }
    if (!operand)
        return nt_cli_usage_error("sweep", "a BASE scenario to plan, or a sweep DIR to run");
    nt_error err = { 0 };
    nt_sweep_tally t;
    if (out || def.axis_count > 0) {
        char self[PATH_MAX] = "";
        ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
        def = (nt_sweep_def){ .base = operand, .axes = axes, .axis_count = def.axis_count, .lhs = def.lhs, .seed = def.seed,
                              .max_tasks = def.max_tasks, .render = render, .program = len > 0 ? self : NULL };
        nt_sweep_info info;
        if (!out)
            return nt_cli_usage_error("sweep", "-o DIR: where to write the plan");
        if (nt_sweep_plan(&def, out, &info, &err) != NT_OK)
            return nt_cli_fail(&err);
        if (!quiet)
            fprintf(stderr, "planned %s: %d points in %d tasks (%d a task), about %.2f s of CPU a point, %d min a task\n",
                    out, info.point_count, info.task_count, info.points_per_task, info.point_cost, info.task_minutes);
        return 0;
    }
    nt_cli_output_begin();
    bool show = !quiet && nt_cli_isatty_stderr();
    nt_result r = task >= 0 ? nt_sweep_run_task(operand, task, render, &t, &err)
                            : nt_sweep_run_local(operand, jobs, render, progress, &show, &t, &err);
    nt_cli_output_end();
    if (!quiet && r != NT_ERR_INPUT)
        fprintf(stderr, "sweep %s: %d done, %d already done, %d failed\n", operand, t.done, t.skipped, t.failed);
    return r == NT_OK ? 0 : nt_cli_fail(&err);
}
