/* nutate — scene module internals shared by layout.c and scene.c. */
#ifndef NUTATE_SCENE_INTERNAL_H
#define NUTATE_SCENE_INTERNAL_H

#include "nutate/scene.h"

/* The hull as drawn: a concrete shape, its half extents along the shape axes, and the rotation
 * from the shape axes to the body frame (identity unless drawn as the equivalent shape). */
typedef struct nt_scene_hull {
    nt_shape shape;        /* never NT_SHAPE_AUTO */
    double radius, length; /* m */
    nt_vec3 size;          /* m, box */
    nt_vec3 half_extent;   /* m, shape axes */
    nt_quat axes;          /* shape axes to body */
    double bound_radius;   /* m, about the hull CM */
    double body_size;      /* m, largest dimension */
    nt_vec3 axis_extent;   /* m, support of the hull along body +x, +y, +z */
} nt_scene_hull;

void nt_scene_hull_shape(const nt_body_def *body, nt_scene_hull *dest);
double nt_scene_wheel_radius(const nt_wheel_def *w, double body_size); /* m */

/* Display frame to inertial for a sample: identity, or its LVLH frame when the layout is LVLH. */
nt_quat nt_scene_display_q(const nt_scene_layout *l, const nt_sample *s);
/* Body to display frame: display_q* ⊗ q. */
nt_quat nt_scene_body_pose(const nt_scene_layout *l, const nt_sample *s);

/* The camera's turn at a sample, display frame: identity, or for the body camera the hull's
 * rotation since t = 0 (q(t) q(0)*), so the layout's camera turned by it rides with the hull. */
nt_quat nt_scene_camera_turn(const nt_scene_layout *l, const nt_sample *s);

/* LVLH furniture, along the display frame's axes (+z nadir, +x along-track), in m from the CM:
 * the "to Earth" arrow from z0 to z1, the Earth limb's top, the dashed local vertical's top
 * (negative z, zenith side) and the along-track arrow's height (negative z) and half length. */
typedef struct nt_scene_lvlh_geom {
    double nadir_z0, nadir_z1, limb_z, limb_radius, vertical_top, along_z, along_half;
} nt_scene_lvlh_geom;
static inline nt_scene_lvlh_geom nt_scene_lvlh_geometry(const nt_scene_layout *l)
{
    double d = l->body_size, r = l->reach;
    return (nt_scene_lvlh_geom){ r + 0.12 * d,    r + 0.75 * d,    r + 0.95 * d, 9.0 * d,
                                 -(r + 0.10 * d), -(r + 0.32 * d), 0.35 * d };
}

/* The nutation cone's slant (m): out to the spin-axis tip, whose trace is then its rim, and at
 * least 0.55 h lengths so that it clears a flat hull. */
static inline double nt_scene_nutation_slant(const nt_scene_layout *l)
{
    return fmax(l->spin_length, 0.55 * l->h_length);
}

/* The faint ground: a reference circle below the hull, perpendicular to screen-up. */
static inline double nt_scene_grid_radius(const nt_scene_layout *l)
{
    return 0.62 * fmax(l->h_length, 1.6 * l->body_radius);
}
static inline double nt_scene_grid_drop(const nt_scene_layout *l)
{
    return 1.15 * fmax(l->body_radius, 0.6 * l->body_size);
}

#endif
