/* nutate — parameter sweeps: a grid or a Latin hypercube over any scenario keys, planned into
 * a directory that GNU parallel, a Slurm job array or nt_sweep_run_local works through, one
 * result file a point, gathered into one table or figure (docs/scale-out.md).
 *
 *   nt_sweep_axis axes[] = { { .key = "wheel.*.speed_rpm", .spec = "1000:6000:6" },
 *                            { .key = "wheel.*.static_imbalance", .spec = "1e-7,1e-6" } };
 *   nt_sweep_def def = nt_sweep_def_default();
 *   def.base = "rw-static-imbalance"; def.axes = axes; def.axis_count = 2;
 *   nt_sweep_plan(&def, "study", &info, &err);           (validates every point first)
 *   nt_sweep_run_local("study", 2, NT_SWEEP_RENDER_DEFAULT, NULL, NULL, &tally, &err);
 *   nt_sweep_gather("study", false, "table.csv", &tally, &err);
 *
 * A directory holds manifest.json, points/NNNNN.ini (each point's resolved scenario),
 * jobs.txt, sweep.sbatch, logs/ and results/NNNNN.json (written atomically as each point ends).
 * Point and task indices count from 0.
 *
 * Threads: the functions keep no state between calls; two threads may run points of the same
 * sweep (each point's files are its own), but nt_sweep_run_local forks and must not be called
 * while other threads of the process hold locks. Owner: the study module. */
#ifndef NUTATE_SWEEP_H
#define NUTATE_SWEEP_H

#include <stdbool.h>

#include "nutate/export.h"
#include "nutate/scenario.h"
#include "nutate/result.h"

#ifdef __cplusplus
extern "C" {
#endif

#define NT_SWEEP_MAX_AXES 8
#define NT_SWEEP_MAX_VALUES 4096   /* values on one axis */
#define NT_SWEEP_MAX_POINTS 100000 /* points of one sweep */

/* What a point draws beside its result: nothing, a still of its last frame (NNNNN.png), or
 * its animation (NNNNN.mp4). DEFAULT: what the manifest says (run) or NONE (plan). */
typedef enum nt_sweep_render {
    NT_SWEEP_RENDER_DEFAULT = -1,
    NT_SWEEP_RENDER_NONE = 0,
    NT_SWEEP_RENDER_STILL,
    NT_SWEEP_RENDER_VIDEO
} nt_sweep_render;

/* "none", "still", "video"; parse returns false for another name. */
NT_API const char *nt_sweep_render_name(nt_sweep_render r);
NT_API bool nt_sweep_render_parse(const char *name, nt_sweep_render *dest);

typedef struct nt_sweep_axis {
    const char *key;  /* "section.key" as --set takes it ("wheel.1.speed_rpm"); "wheel.*.KEY" sets
                       * KEY in every [wheel.N] the base has */
    const char *spec; /* "LO:HI:N": N values from LO to HI, ends included (N = 1: LO); or a list
                       * "v1,v2,...", used as written (words too: "none,lyapunov"); under a Latin
                       * hypercube "LO:HI" (an N is ignored) or a list */
    bool log;         /* LO:HI:N spaced geometrically (LO, HI > 0) */
} nt_sweep_axis;

typedef struct nt_sweep_def {
    const char *base; /* scenario file or preset (one scenario, not a composite) */
    const nt_sweep_axis *axes;
    int axis_count;          /* 1..NT_SWEEP_MAX_AXES */
    int lhs;                 /* > 0: a Latin hypercube of this many points, else the full grid
                                * (the last axis varying fastest) */
    unsigned long long seed; /* the hypercube's (same seed, same points) */
    int max_tasks;           /* the job array's size at most (points are batched beyond it);
                                * 0: 1000 */
    nt_sweep_render render;  /* recorded in the manifest: what each point draws */
    const char *program;     /* the command jobs.txt and sweep.sbatch run; NULL: "nutate" */
} nt_sweep_def;

NT_API nt_sweep_def nt_sweep_def_default(void);

/* What a plan holds. */
typedef struct nt_sweep_info {
    int point_count;
    int task_count;      /* job array tasks, jobs.txt lines */
    int points_per_task; /* task i runs points [i * ppt, (i + 1) * ppt) */
    nt_sweep_render render;
    int key_count;
    char keys[NT_SWEEP_MAX_AXES][NT_NAME_MAX];
    double point_cost; /* s of CPU, the dearest point's estimate (steps x the cost of one) */
    int task_minutes;  /* the time sweep.sbatch asks for each task */
} nt_sweep_info;

/* Validates every point (a key the scenario does not have, or a value it refuses, is
 * NT_ERR_INPUT naming the point, the key and the value) and only then writes the plan into dir
 * (created; a directory that already holds a manifest is refused, NT_ERR_INPUT). info may be
 * NULL. */
NT_API nt_result nt_sweep_plan(const nt_sweep_def *def, const char *dir, nt_sweep_info *info, nt_error *err);
/* Reads dir's manifest (NT_ERR_INPUT when it is not a sweep directory). */
NT_API nt_result nt_sweep_info_read(const char *dir, nt_sweep_info *info, nt_error *err);

/* How points ended in a run or a gather. */
typedef struct nt_sweep_tally {
    int done;      /* ran now and succeeded */
    int skipped;   /* already done before */
    int failed;    /* ran and failed (their result files say why) */
    int missing;   /* gather: no result yet */
    int first_bad; /* the first failed or missing point, -1 when none */
} nt_sweep_tally;

/* Runs task `task` (0 .. task_count - 1): each of its points not yet done. A point that fails
 * writes its message and exit status into its result, and runs again on the next call; the
 * call then returns the first failure's code (tally and err say which). tally may be NULL. */
NT_API nt_result nt_sweep_run_task(const char *dir, int task, nt_sweep_render render, nt_sweep_tally *tally,
                                   nt_error *err);

/* Called in the parent of nt_sweep_run_local about 5 times a second and at the end: points
 * finished (skipped ones included) out of total. Returning false stops the run: the workers get
 * SIGTERM (and stop as their handler and nt_sim_set_cancel make them; a point stopped so writes
 * no result), and the call returns NT_ERR_INTERRUPTED. */
typedef bool (*nt_sweep_progress_fn)(int finished, int total, void *user);

/* Runs every point not yet done in `jobs` processes (fork; <= 0: the online CPUs), each taking
 * the next point as it finishes one. A signal to the whole process group stops the workers
 * through nt_sim_set_cancel within one integrator step; progress may stop them too. */
NT_API nt_result nt_sweep_run_local(const char *dir, int jobs, nt_sweep_render render, nt_sweep_progress_fn progress,
                                    void *user, nt_sweep_tally *tally, nt_error *err);

/* The CSV of every point (docs/interface.md, `nutate gather`): index, the varied keys, the
 * closed-form estimates, the measured figures, the status. A missing or failed point is
 * NT_ERR_IO naming the first of them, and nothing is written, unless `partial`. tally may be
 * NULL. */
NT_API nt_result nt_sweep_gather(const char *dir, bool partial, const char *out, nt_sweep_tally *tally, nt_error *err);

/* A figure (PNG, SVG or PDF by out's extension) of column Y against column X, one line per value
 * of column GROUP: spec "X,Y[,GROUP]" names columns of the gathered table; a Y with both an
 * "est_" and a "sim_" column ("attitude_amp_x") draws the estimate dashed and the simulation
 * solid. */
NT_API nt_result nt_sweep_gather_plot(const char *dir, bool partial, const char *spec, const char *out,
                                      nt_sweep_tally *tally, nt_error *err);

#ifdef __cplusplus
}
#endif

#endif
