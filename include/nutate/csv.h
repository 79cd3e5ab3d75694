/* nutate — the trajectory as CSV (`nutate simulate`, docs/interface.md): one header line, then
 * one row per sample, every number in the shortest form that reads back to the same double
 * (nutate/format.h). Owner: the output module.
 *
 * Columns: t, qw, qx, qy, qz, wx, wy, wz, hx, hy, hz, px, py, pz, energy, nutation, then
 * wheelN_speed, wheelN_angle per wheel, then rx, ry, rz, roll, pitch, yaw with an orbit. SI
 * units, radians (nt_sample's fields, nutate/sim.h).
 * Threads: any thread, one at a time per FILE. */
#ifndef NUTATE_CSV_H
#define NUTATE_CSV_H

#include <stdbool.h>
#include <stdio.h>

#include "nutate/export.h"
#include "nutate/scenario.h"
#include "nutate/sim.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Writes the header line for a run of `sc` (its wheel count and whether it has an orbit). */
NT_API void nt_csv_write_header(FILE *f, const nt_scenario *sc);
/* Writes one row for sample s (s->wheel_count wheels, orbit columns when s->has_orbit). */
NT_API void nt_csv_write_row(FILE *f, const nt_sample *s);

/* The rows of a run of `duration` s sampled at `rate` Hz, t = k / rate for k = 0 .. rows - 1:
 * floor(duration * rate) + 1, a double so that callers can check limits before converting.
 * needs_end_row is true when the last of them falls short of the duration: one more row at
 * t = duration follows (both ends are always included, however short the run). A last grid
 * row within 1e-9 of a row's spacing of the duration is the end row itself. */
NT_API double nt_csv_row_count(double duration, double rate);
NT_API bool nt_csv_needs_end_row(long rows, double duration, double rate);
/* The time of row k (s) of a run with `rows` rows at `rate` Hz: k / rate, and exactly the
 * duration for the last row (the extra end row k == rows, or the grid's last when it is the end). */
NT_API double nt_csv_row_time(long k, long rows, double duration, double rate);

/* A whole run written as CSV (`nutate simulate`, src/output/csv_run.c). */
typedef struct nt_csv_run_def {
    const nt_scenario *sc;    /* validated, not a composite */
    double rate;              /* Hz: rows at t = k / rate, and at the duration */
    const char *path;         /* written whole or not at all (nutate/atomic_file.h);
                                     * NULL: to `stream` as the rows come */
    FILE *stream;             /* with path NULL; default stdout */
    int (*should_stop)(void); /* NULL: never; nonzero after a row: NT_ERR_INTERRUPTED */
    void (*progress)(long row, double t, double duration, void *user); /* NULL: none; every row */
    void *user;
} nt_csv_run_def;

/* rate 100 Hz, to stdout. */
NT_API nt_csv_run_def nt_csv_run_def_default(void);

/* Integrates def->sc from t = 0 and writes the header and every row (nt_csv_row_count,
 * nt_csv_row_time), each from the integrator's dense output. A failed write (a full disk, a
 * closed pipe) stops the run: NT_ERR_IO naming the path or "standard output"; nothing is left
 * at def->path on any failure. */
NT_API nt_result nt_csv_write_run(const nt_csv_run_def *def, nt_error *err);

#ifdef __cplusplus
}
#endif

#endif
