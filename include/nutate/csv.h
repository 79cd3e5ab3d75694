/* nutate — the trajectory as CSV (`nutate simulate`, docs/interface.md): one header line, then
 * one row per sample, every number in the shortest form that reads back to the same double
 * (nutate/format.h). Owner: the output module.
 *
 * Columns: t, qw, qx, qy, qz, wx, wy, wz, hx, hy, hz, px, py, pz, energy, nutation, then
 * wheelN_speed, wheelN_angle per wheel, then rx, ry, rz, roll, pitch, yaw with an orbit. SI
 * units, radians (nt_sample's fields, nutate/sim.h). */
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

#ifdef __cplusplus
}
#endif

#endif
