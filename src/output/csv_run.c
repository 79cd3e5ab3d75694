/* nutate — a whole run as CSV (nutate/csv.h): the model, the integrator's dense output at every
 * row's time, the rows written as they come. */
#include <errno.h>
#include <math.h>
#include <string.h>

#include "nutate/atomic_file.h"
#include "nutate/csv.h"

nt_csv_run_def nt_csv_run_def_default(void)
{
    return (nt_csv_run_def){ .rate = 100.0 };
}

nt_result nt_csv_write_run(const nt_csv_run_def *def, nt_error *err)
{
    nt_error scratch = { 0 }; /* err may be NULL: a message for this function to read back */
    if (!err)
        err = &scratch;
    if (!def || !def->sc)
        return nt_error_set(err, NT_ERR_INPUT, "nt_csv_write_run: %s is NULL", !def ? "def" : "def->sc");
    const nt_scenario *sc = def->sc;
    double rows_d = nt_csv_row_count(sc->physics.duration, def->rate);
    if (!(def->rate > 0.0) || !(rows_d - 1.0 < 1e15))
        return nt_error_set(err, NT_ERR_INPUT, "nt_csv_write_run: rate %g Hz over %g s: no run to write", def->rate,
                            sc->physics.duration);
    long rows = (long)rows_d; /* t = k / rate, k = 0 .. rows-1 */
    bool extra_end = nt_csv_needs_end_row(rows, sc->physics.duration, def->rate);
    nt_model *model = NULL;
    nt_sim *sim = NULL;
    nt_atomic_file out = { 0 };
    FILE *f = def->stream ? def->stream : stdout;
    nt_result r = nt_model_create(&sc->physics, &model, err);
    if (r == NT_OK)
        r = nt_sim_create(model, &sim, err);
    if (r == NT_OK && def->path && (r = nt_atomic_file_open(&out, def->path, err)) == NT_OK)
        f = out.fp;
    if (r == NT_OK)
        nt_csv_write_header(f, sc);
    nt_sample s;
    for (long k = 0; r == NT_OK && k < rows + (extra_end ? 1 : 0); k++) {
        double t = nt_csv_row_time(k, rows, sc->physics.duration, def->rate);
        if ((r = nt_sim_advance(sim, t, &s, err)) != NT_OK)
            break;
        nt_csv_write_row(f, &s);
        if (ferror(f)) /* a full disk or a closed pipe: no point integrating on */
            r = nt_error_set(err, NT_ERR_IO, "%s: write failed: %s", def->path ? def->path : "standard output",
                             strerror(errno ? errno : EIO));
        else if (def->should_stop && def->should_stop())
            r = nt_error_set(err, NT_ERR_INTERRUPTED, "interrupted");
        else if (def->progress)
            def->progress(k, t, sc->physics.duration, def->user);
    }
    if (r == NT_OK && def->path)
        r = nt_atomic_file_commit(&out, err);
    if (r != NT_OK)
        nt_atomic_file_abort(&out);
    nt_sim_destroy(sim);
    nt_model_destroy(model);
    return r;
}
