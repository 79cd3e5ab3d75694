/* nutate — mass properties: shapes, parallel-axis theorem, principal axes, the whole system's
 * mass and inertia about its centre of mass. Double precision, SI units, body frame.
 * Owner: the sim module.
 * Threads: any thread, no shared state: each call works on what it is given. */
#ifndef NUTATE_MASSPROPS_H
#define NUTATE_MASSPROPS_H

#include <stdbool.h>

#include "nutate/export.h"
#include "nutate/result.h"
#include "nutate/physics.h"
#include "nutate/vecmath.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct nt_mass_props {
    double mass;               /* kg */
    nt_vec3 cm;                /* m, from the hull CM, body frame */
    nt_mat3 inertia;           /* kg m^2, about `cm`, body axes */
    nt_vec3 principal_moments; /* kg m^2, ascending */
    nt_mat3 principal_axes;    /* rows: unit axes (body frame) matching the moments, right-handed */
} nt_mass_props;

/* Inertia of a homogeneous shape about its own CM, axis of revolution along z, kg m^2. */
NT_API nt_mat3 nt_inertia_box(double mass, nt_vec3 size);
NT_API nt_mat3 nt_inertia_cylinder(double mass, double radius, double length);
NT_API nt_mat3 nt_inertia_shell(double mass, double radius, double length);
NT_API nt_mat3 nt_inertia_sphere(double mass, double radius);

/* Parallel-axis theorem: inertia about a point displaced by d from the CM, of mass m. */
NT_API nt_mat3 nt_inertia_shift(nt_mat3 inertia_cm, double mass, nt_vec3 d);

/* The wheel frame's x axis a and y axis b = e x a at wheel angle 0 for a unit axis e (body
 * frame): a is the body axis least aligned with e (the first of equals), made normal to e. At
 * wheel angle theta the frame's x axis is cos(theta) a + sin(theta) b: the direction of the
 * static imbalance's offset (src/sim/imbalanced.c), and the renderer's wheel mark. */
NT_API void nt_wheel_frame(nt_vec3 e, nt_vec3 *a, nt_vec3 *b);

/* Symmetric eigen-decomposition: moments ascending, axes as rows, right-handed (det = +1). */
NT_API void nt_inertia_principal(nt_mat3 inertia, nt_vec3 *moments, nt_mat3 *axes);

/* Checks symmetry, positive definiteness and the triangle inequality of principal moments;
 * on failure writes the reason ("not positive definite", ...) to `why` and returns false. */
NT_API bool nt_inertia_check(nt_mat3 inertia, char *why, size_t why_size);

/* The hull's inertia about its CM from the scenario: the explicit tensor or the shape's. */
NT_API nt_mat3 nt_body_inertia(const nt_body_def *body);

/* Whole system (hull, wheels, damper sphere) about the system CM. */
NT_API void nt_system_mass_props(const nt_physics_def *p, nt_mass_props *dest);

/* The shape a hull given only by its inertia is drawn as: a box with those principal moments
 * (or a solid cylinder when two moments are equal), with the dimensions in m and the
 * orientation of its principal axes. */
typedef struct nt_equivalent_shape {
    nt_shape shape; /* NT_SHAPE_BOX or NT_SHAPE_CYLINDER (or the given shape) */
    nt_vec3 size;   /* m, box extents along the shape axes */
    double radius;  /* m */
    double length;  /* m */
    nt_mat3 axes;   /* rows: the shape's x, y, z axes in the body frame */
} nt_equivalent_shape;
NT_API void nt_body_equivalent_shape(const nt_body_def *body, nt_equivalent_shape *dest);

#ifdef __cplusplus
}
#endif

#endif
