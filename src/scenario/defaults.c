/* nutate — the defaults of a scenario and of its parts: what the parser starts from, and what a
 * C user starts from with designated initialisers (include/nutate/scenario.h). */
#include <stdio.h>
#include <string.h>

#include "nutate/scenario.h"

nt_body_def nt_body_def_default(void)
{
    return (nt_body_def){ .shape = NT_SHAPE_BOX, .size = { 1.0, 1.0, 1.0 }, .radius = 0.5, .length = 1.0,
                          .mass = 1.0 };
}

nt_wheel_def nt_wheel_def_default(void)
{
    return (nt_wheel_def){ .axis = { 0, 0, 1 }, .mass = 0.119, .axial_inertia = 1.67e-4,
                           .transverse_inertia = 1.0e-4 };
}

nt_view_def nt_view_def_default(void)
{
    return (nt_view_def){ .show_h = true, .show_omega = true, .show_axes = true, .show_cones = false,
                          .show_trace = true, .show_labels = true, .magnify = 1.0, .trace_seconds = 0.0,
                          .elevation = 20.0 * NT_PI / 180.0, .azimuth = 30.0 * NT_PI / 180.0 };
}

nt_initial_def nt_initial_def_default(void)
{
    return (nt_initial_def){ .attitude = nt_quat_identity(), .frame = NT_FRAME_INERTIAL, .euler_sequence = 313 };
}

nt_damper_def nt_damper_def_default(void)
{
    return (nt_damper_def){ .enabled = false, .inertia = 0.2, .damping = 0.05 };
}

nt_control_def nt_control_def_default(void)
{
    return (nt_control_def){ .law = NT_CONTROL_NONE, .k_omega = 0.01, .k_q = 0.001, .target = nt_quat_identity() };
}

nt_orbit_def nt_orbit_def_default(void)
{
    return (nt_orbit_def){ .enabled = false, .radius = 7.0e6, .mu = 3.986004418e14, .gravity_gradient = true };
}

nt_integrator_def nt_integrator_def_default(void)
{
    /* rtol, atol 0: the model kind's (nt_model_integrator) */
    return (nt_integrator_def){ .method = NT_METHOD_DOP853, .rtol = 0.0, .atol = 0.0, .step = 0.0 };
}

nt_caption_def nt_caption_def_default(void)
{
    return (nt_caption_def){ .t = 0.0, .duration = 0.0, .position = NT_CAPTION_BOTTOM, .text = "" };
}

nt_physics_def nt_physics_def_default(void)
{
    nt_physics_def p = {
        .duration = 20.0,
        .body = nt_body_def_default(),
        .initial = nt_initial_def_default(),
        .damper = nt_damper_def_default(),
        .control = nt_control_def_default(),
        .orbit = nt_orbit_def_default(),
        .integrator = nt_integrator_def_default(),
    };
    for (int i = 0; i < NT_MAX_WHEELS; i++)
        p.wheels[i] = nt_wheel_def_default();
    return p;
}

void nt_scenario_default(nt_scenario *sc)
{
    memset(sc, 0, sizeof *sc);
    snprintf(sc->name, sizeof sc->name, "scenario");
    snprintf(sc->record.file, sizeof sc->record.file, "(defaults)");
    sc->physics = nt_physics_def_default();
    sc->view = nt_view_def_default();
}
