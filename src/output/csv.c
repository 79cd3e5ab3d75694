/* nutate — the trajectory as CSV (see nutate/csv.h). */
#include "nutate/csv.h"

#include <float.h>
#include <math.h>

#include "nutate/format.h"

void nt_csv_write_header(FILE *f, const nt_scenario *sc)
{
    if (!f || !sc)
        return;
    fputs("t,qw,qx,qy,qz,wx,wy,wz,hx,hy,hz,px,py,pz,energy,nutation", f);
    for (int k = 0; k < sc->physics.wheel_count; k++)
        fprintf(f, ",wheel%d_speed,wheel%d_angle", k + 1, k + 1);
    if (sc->physics.orbit.enabled)
        fputs(",rx,ry,rz,roll,pitch,yaw", f);
    fputc('\n', f);
}

void nt_csv_write_row(FILE *f, const nt_sample *s)
{
    if (!f || !s)
        return;
    double v[16 + 2 * NT_MAX_WHEELS + 6] = {
        s->t,   s->q.w, s->q.x, s->q.y, s->q.z, s->omega.x, s->omega.y, s->omega.z,
        s->h.x, s->h.y, s->h.z, s->p.x, s->p.y, s->p.z,     s->energy,  s->nutation
    };
    int n = 16;
    for (int k = 0; k < s->wheel_count; k++) {
        v[n++] = s->wheel_speed[k];
        v[n++] = s->wheel_angle[k];
    }
    if (s->has_orbit) {
        const double o[6] = { s->r.x, s->r.y, s->r.z, s->rpy.x, s->rpy.y, s->rpy.z };
        for (int k = 0; k < 6; k++)
            v[n++] = o[k];
    }
    /* One fwrite a row: a row is a few hundred bytes, and stdio's per-call locking costs more
     * than the formatting. */
    char line[sizeof v / sizeof v[0] * NT_FORMAT_DOUBLE_MAX];
    size_t len = 0;
    for (int k = 0; k < n; k++) {
        if (k)
            line[len++] = ',';
        len += (size_t)nt_format_double(line + len, sizeof line - len, v[k]);
    }
    line[len++] = '\n';
    fwrite(line, 1, len, f);
}

/* How close, in rows, the last grid row k / rate may come to the duration and still be the end
 * row: 1e-9 of a row, or the rounding of duration * rate itself when that is larger. */
static double end_tolerance(double duration, double rate)
{
    return fmax(1e-9, 4.0 * DBL_EPSILON * duration * rate);
}

double nt_csv_row_count(double duration, double rate)
{
    return floor(duration * rate + end_tolerance(duration, rate)) + 1.0;
}

bool nt_csv_needs_end_row(long rows, double duration, double rate)
{
    /* t = 0 is never the end: a run shorter than a row's spacing still has its end row */
    return rows <= 1 || fabs((double)(rows - 1) - duration * rate) > end_tolerance(duration, rate);
}

double nt_csv_row_time(long k, long rows, double duration, double rate)
{
    /* The last row is at the duration exactly, whether it is the grid's last or one more. */
    if (k >= rows || (k == rows - 1 && !nt_csv_needs_end_row(rows, duration, rate)))
        return duration;
    return (double)k / rate;
}
