/* nutate — scene module internals shared by layout.c and scene.c. */
#ifndef NUTATE_SCENE_INTERNAL_H
#define NUTATE_SCENE_INTERNAL_H

#include "nutate/scene.h"

/* The hull as drawn: a concrete shape, its half extents along the shape axes, and the rotation
 * from the shape axes to the body frame (identity unless drawn as the equivalent shape). */
typedef struct nt_scene_hull {
    nt_shape shape;          /* never NT_SHAPE_AUTO */
    double radius, length;   /* m */
    nt_vec3 size;            /* m, box */
    nt_vec3 half_extent;     /* m, shape axes */
    nt_quat axes;            /* shape axes to body */
    double bound_radius;     /* m, about the hull CM */
    double body_size;        /* m, largest dimension */
    nt_vec3 axis_extent;     /* m, support of the hull along body +x, +y, +z */
} nt_scene_hull;

void nt_scene_hull_shape(const nt_body_def *body, nt_scene_hull *dest);
double nt_scene_wheel_radius(const nt_wheel_def *w, double body_size);  /* m */

/* The faint ground: a reference circle below the hull, perpendicular to screen-up. */
static inline double nt_scene_grid_radius(const nt_scene_layout *l) { return 0.62 * fmax(l->h_length, 1.6 * l->body_radius); }
static inline double nt_scene_grid_drop(const nt_scene_layout *l) { return 1.15 * fmax(l->body_radius, 0.6 * l->body_size); }

#endif
