/* nutate — shared by the scene, render and overlay tests: scenarios from presets, trajectories
 * from the simulator or built by hand from the closed-form torque-free axisymmetric motion, and
 * a PNG dump for looking at frames (NUTATE_RENDER_PNG_DIR). */
#ifndef NT_TEST_RENDER_FIXTURE_H
#define NT_TEST_RENDER_FIXTURE_H

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "nutate/png.h"
#include "nutate/scenario.h"
#include "nutate/sim.h"

/* Torque-free axisymmetric motion, closed form: with lambda = (C - A) n / A the body rate
 * circles the symmetry axis, omega_B = (w cos(lambda t), w sin(lambda t), n), and the attitude
 * is q(t) = rot(h_I, |h|/A t) ⊗ q0 ⊗ rot(z_B, -lambda t), q0 taking h_B(0) onto h_I = |h| Z. */
static inline void fixture_axisym_trajectory(double A, double C, double w, double n, double dt, int count,
                                             nt_trajectory *traj)
{
    traj->count = count;
    traj->dt = dt;
    traj->samples = calloc((size_t)count, sizeof *traj->samples);
    nt_vec3 hb0 = { A * w, 0.0, C * n };
    double hn = nt_vec3_norm(hb0);
    nt_vec3 z = { 0, 0, 1 };
    nt_vec3 hb0u = nt_vec3_scale(hb0, 1.0 / hn);
    nt_quat q0 = nt_quat_from_axis_angle(nt_vec3_cross(hb0u, z), nt_vec3_angle(hb0u, z));
    double lambda = (C - A) * n / A, phidot = hn / A;
    for (int k = 0; k < count; k++) {
        double t = k * dt;
        nt_sample *s = &traj->samples[k];
        s->t = t;
        s->q = nt_quat_normalize(nt_quat_mul(nt_quat_from_axis_angle(z, phidot * t),
                                             nt_quat_mul(q0, nt_quat_from_axis_angle(z, -lambda * t))));
        s->omega = (nt_vec3){ w * cos(lambda * t), w * sin(lambda * t), n };
        s->h = (nt_vec3){ 0, 0, hn };
        s->energy = 0.5 * (A * w * w + C * n * n);
    }
}

/* A validated preset, its model and a trajectory at `fps` over `seconds`. */
static inline int fixture_preset(const char *name, double seconds, double fps, nt_scenario *sc, nt_model **model,
                                 nt_trajectory *traj)
{
    nt_error err = { 0 };
    if (nt_scenario_load(sc, name, &err) != NT_OK || nt_scenario_validate(sc, &err) != NT_OK ||
        nt_model_create(&sc->physics, model, &err) != NT_OK) {
        fprintf(stderr, "fixture %s: %s\n", name, err.message);
        return 0;
    }
    int count = (int)(seconds * fps + 0.5) + 1;
    if (nt_trajectory_compute(*model, 1.0 / fps, count, traj, &err) != NT_OK) {
        fprintf(stderr, "fixture %s: %s\n", name, err.message);
        return 0;
    }
    return 1;
}

/* A preset's scenario, model and trajectory, held together for the tests that need all three. */
typedef struct fixture_run {
    nt_scenario sc;
    nt_model *model;
    nt_trajectory traj;
} fixture_run;

/* fixture_preset into r; on failure r->model may be NULL (check the result). */
static inline int fixture_run_open(fixture_run *r, const char *name, double seconds, double fps)
{
    memset(r, 0, sizeof *r);
    return fixture_preset(name, seconds, fps, &r->sc, &r->model, &r->traj);
}

static inline void fixture_run_close(fixture_run *r)
{
    nt_trajectory_destroy(&r->traj);
    nt_model_destroy(r->model);
    r->model = NULL;
}

/* Writes img to $NUTATE_RENDER_PNG_DIR/name when that variable is set (for looking at it). */
static inline void fixture_dump(const nt_image *img, const char *name)
{
    const char *dir = getenv("NUTATE_RENDER_PNG_DIR");
    if (!dir || !dir[0])
        return;
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    nt_error err = { 0 };
    if (nt_png_write(path, img, &err) != NT_OK)
        fprintf(stderr, "dump %s: %s\n", path, err.message);
}

/* Whether two images have the same size and the same bytes (both allocated). */
static inline int fixture_frames_equal(const nt_image *a, const nt_image *b)
{
    if (!a->pixels || !b->pixels || a->width != b->width || a->height != b->height)
        return 0;
    for (int y = 0; y < a->height; y++)
        if (memcmp(nt_image_row(a, y), nt_image_row(b, y), (size_t)a->width * 4) != 0)
            return 0;
    return 1;
}

static inline int fixture_count_colors(const nt_image *img)
{
    /* distinct colours quantised to 4 bits a channel */
    static unsigned char seen[4096];
    memset(seen, 0, sizeof seen);
    int n = 0;
    for (int y = 0; y < img->height; y++) {
        const uint8_t *p = nt_image_row(img, y);
        for (int x = 0; x < img->width; x++, p += 4) {
            int key = (p[0] >> 4) << 8 | (p[1] >> 4) << 4 | (p[2] >> 4);
            if (!seen[key]) {
                seen[key] = 1;
                n++;
            }
        }
    }
    return n;
}

#endif
