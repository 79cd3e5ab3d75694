/* nutate — the physics' parts: their defaults (what the scenario parser starts from, and what
 * a C user starts from with designated initialisers) and their names (include/nutate/physics.h). */
#include "nutate/physics.h"

nt_body_def nt_body_def_default(void)
{
    return (nt_body_def){ .shape = NT_SHAPE_BOX, .size = { 1.0, 1.0, 1.0 }, .radius = 0.5, .length = 1.0, .mass = 1.0 };
}

nt_wheel_def nt_wheel_def_default(void)
{
    return (nt_wheel_def){ .axis = { 0, 0, 1 }, .mass = 0.119, .axial_inertia = 1.67e-4, .transverse_inertia = 1.0e-4 };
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

const char *nt_shape_name(nt_shape s)
{
    switch (s) {
    case NT_SHAPE_BOX: return "box";
    case NT_SHAPE_CYLINDER: return "cylinder";
    case NT_SHAPE_SHELL: return "shell";
    case NT_SHAPE_SPHERE: return "sphere";
    case NT_SHAPE_AUTO: return "auto";
    }
    return "unknown";
}

const char *nt_method_name(nt_method m)
{
    switch (m) {
    case NT_METHOD_RK4: return "rk4";
    case NT_METHOD_DOPRI5: return "dopri5";
    case NT_METHOD_DOP853: return "dop853";
    }
    return "unknown";
}
