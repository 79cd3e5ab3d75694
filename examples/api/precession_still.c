/* nutate C API example: load a preset, check the simulation against the closed form, and render
 * one frame to a PNG.
 *
 *   example_precession_still [PRESET] [OUT.png]     (defaults: retrograde, precession.png)
 *
 * Prints the body-frame rate at which omega circles the symmetry axis, from the closed form
 * lambda = (C - A)/A n and from the simulation, and exits non-zero when they disagree by more
 * than 1e-6 relative. */
#include <stdio.h>

#include "nutate/nutate.h"

static int fail(const nt_error *err)
{
    fprintf(stderr, "example: %s\n", err->message);
    return 1;
}

int main(int argc, char **argv)
{
    const char *preset = argc > 1 ? argv[1] : "retrograde";
    const char *out = argc > 2 ? argv[2] : "precession.png";
    nt_error err = { 0 };

    static nt_scenario sc; /* a scenario is a few tens of kB: keep it off the stack */
    if (nt_scenario_load(&sc, preset, &err) != NT_OK || nt_scenario_validate(&sc, &err) != NT_OK)
        return fail(&err);

    nt_model *model = NULL;
    nt_trajectory traj = { 0 };
    double dt = 1.0 / 60.0; /* s between samples: 60 a second keeps the traces smooth */
    if (nt_model_create(&sc.physics, &model, &err) != NT_OK ||
        nt_trajectory_compute(model, dt, (int)(3.0 / dt) + 2, &traj, &err) != NT_OK)
        return fail(&err);

    /* Closed form for the axisymmetric body. */
    nt_spin_analysis spin;
    nt_spin_analyze(nt_model_mass_props(model), sc.physics.initial.omega, nt_vec3_zero(), &spin);
    /* Simulated: the phase of omega_x + i omega_y after one sample, against the first. */
    const nt_sample *s0 = &traj.samples[0], *s1 = &traj.samples[1];
    double phase = atan2(s1->omega.y, s1->omega.x) - atan2(s0->omega.y, s0->omega.x);
    double simulated = phase / dt;
    printf("%s: %s precession, C/A = %.4f\n", sc.title, nt_precession_name(spin.precession), spin.ratio);
    printf("  omega circles the axis at %.9f rad/s (closed form %.9f rad/s)\n", simulated, spin.body_rate);

    nt_frame_renderer *fr = NULL;
    nt_image img = { 0 };
    nt_pane pane = { &sc, model, &traj };
    nt_frame_def def = { .width = 640, .height = 360 };
    if (nt_frame_renderer_create(&def, &fr, &err) != NT_OK || nt_frame_render(fr, &pane, 1, 3.0, &img, &err) != NT_OK ||
        nt_png_write(out, &img, &err) != NT_OK)
        return fail(&err);
    printf("  wrote %s (%dx%d, t = 3 s)\n", out, img.width, img.height);

    nt_image_destroy(&img);
    nt_frame_renderer_destroy(fr);
    nt_trajectory_destroy(&traj);
    nt_model_destroy(model);
    return fabs(simulated - spin.body_rate) <= 1e-6 * fabs(spin.body_rate) ? 0 : 1;
}
