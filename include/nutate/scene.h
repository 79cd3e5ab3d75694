/* nutate — the scene of one pane at one instant, as plain data: meshes with poses, arrows,
 * cones, traces, labels with 3-D anchors and a camera. No GL: the renderer draws it, the overlay
 * labels it, tests check it with numbers.
 *
 * Display frame. Everything is given in the display frame (m): the inertial frame, or, for a
 * scenario with an orbit, the LVLH frame at the scene's instant (layout.lvlh; see below).
 *
 * Inertial display. The camera is built so that the
 * initial angular momentum h(0) points up on screen, the way precession diagrams are drawn: the
 * cones and traces then circle a vertical axis. When h(0) is (nearly) zero, inertial z is up.
 * The horizontal reference e1 is inertial x projected on the plane perpendicular to up (inertial
 * y when x is nearly along up); view.azimuth turns the camera's position from e1 towards
 * e2 = up x e1, view.elevation lifts it above that plane. The camera looks at the centre of
 * the sphere holding everything the run draws, from a distance that fits that sphere in the
 * pane (view.camera_distance overrides the distance).
 *
 * LVLH display (orbit scenarios). The gravity-gradient libration is a swing about the local
 * vertical, invisible in inertial space (the body turns once per orbit there), so the scene is
 * drawn in LVLH (docs/interface.md: 3 nadir, 2 negative orbit normal, 1 = 2 x 3): the body's pose is
 * q_LVLH_inertial* ⊗ q, the camera is fixed in LVLH with nadir (+3) straight down the screen and
 * along-track (+1) to the right, looking from the negative orbit normal side (8 degrees ahead,
 * 10 degrees above the orbit plane, whatever view.azimuth and view.elevation say), so pitch
 * swings read as a pendulum. A "to Earth" arrow and an Earth limb sit below the body, the local
 * vertical is a dashed line and an along-track arrow is labelled. h and omega are not drawn
 * (see scene.c), the trace follows the body axis nearest nadir at t = 0.
 *
 * Cameras (view.camera). inertial: as above. momentum: the inertial camera at elevation 90
 * degrees, looking straight down h(0). body: screen-up is the spin axis at t = 0, and every
 * frame turns the camera about the CM by the hull's rotation since t = 0 (q(t) q(0)*): the hull
 * and the body cone stand still while h and omega circle them; the (inertial) ground is not
 * drawn. lvlh: the LVLH display below, for scenarios with an orbit (the default there).
 * orbit (scenarios with an orbit): inertial, metres, the Earth's centre at the origin: the
 * Earth (a lit sphere with a latitude-longitude grid), the Kepler ellipse of the orbit, the
 * hull drawn 0.14 |r| / body size times its size at r(t) with its body axes, and the LVLH
 * triad there; the camera looks at the Earth from 75 degrees above the orbit plane.
 *
 * Scales. Arrows are drawn to the body's size, not in physical units: h is 1.5 x the largest
 * body dimension; omega is 1.2 x that dimension at the largest |omega| of the run, proportional
 * to |omega| otherwise; the body axes stick out 0.3 x the dimension beyond the hull.
 *
 * Owner: the scene module.
 * Threads: any thread, one at a time per nt_scene; the colours are constants. */
#ifndef NUTATE_SCENE_H
#define NUTATE_SCENE_H

#include <stdbool.h>

#include "nutate/analytic.h"
#include "nutate/export.h"
#include "nutate/result.h"
#include "nutate/scenario.h"
#include "nutate/sim.h"
#include "nutate/vecmath.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Unit meshes the renderer builds once; a scene mesh scales one of them. */
typedef enum nt_mesh_kind {
    NT_MESH_BOX,      /* cube [-0.5, 0.5]^3: scale = box extents */
    NT_MESH_CYLINDER, /* solid, radius 1, z in [-0.5, 0.5]: scale = (r, r, length) */
    NT_MESH_TUBE,     /* open tube, radius 1, z in [-0.5, 0.5], both faces drawn */
    NT_MESH_DISC,     /* flat disc, radius 1, at z = 0, both faces drawn (the shell's faint ends) */
    NT_MESH_SPHERE,   /* radius 1 */
    NT_MESH_CONE,     /* open cone, apex at the origin, base radius 1 at z = 1, both faces */
    NT_MESH_KIND_COUNT
} nt_mesh_kind;

/* Surface patterns, drawn from the unit mesh's coordinates so the spin is visible. */
typedef enum nt_pattern {
    NT_PATTERN_NONE,
    NT_PATTERN_HULL,  /* panels around z in two shades, one bright stripe, a belt at z = 0 */
    NT_PATTERN_WHEEL, /* a spoke mark, so the wheel's own rotation shows */
    NT_PATTERN_PANELS /* a box: two-tone panels, seams, an orange band over the +x half */
} nt_pattern;

typedef struct nt_color {
    float r, g, b, a;
} nt_color; /* sRGB, alpha straight */

typedef struct nt_scene_mesh {
    nt_mesh_kind kind;
    nt_vec3 position; /* m, display frame */
    nt_quat rotation; /* unit mesh axes to the display frame */
    nt_vec3 scale;    /* m, along the unit mesh's axes */
    nt_color color;
    nt_pattern pattern;
    bool translucent; /* drawn after opaque geometry, blended, no depth writes */
    char name[32];    /* what it is, stable from frame to frame ("hull", "wheel.1", "cone.body",
                         * docs/export.md); "" for parts without a name of their own */
} nt_scene_mesh;

typedef struct nt_scene_arrow {
    nt_vec3 origin; /* m, display frame */
    nt_vec3 tip;    /* m, display frame: the point of the head */
    double radius;  /* m, of the shaft; the head is 2.4 x wider */
    nt_color color;
    double lift;   /* m: drawn this much nearer the camera (a sub-pixel parallax), so that
                         * it shows over a coaxial arrow it would otherwise sit inside */
    bool outline;  /* a dark rim around it, so it reads over an arrow of another colour */
    char name[32]; /* "h", "omega", "axis.x", ... (docs/export.md), "" when unnamed */
} nt_scene_arrow;

/* A polyline, oldest point first; alpha fades from 0 at the oldest to color.a at the newest. */
typedef struct nt_scene_trace {
    int count;
    nt_vec3 *points; /* m, display frame (owned by the scene) */
    nt_color color;
} nt_scene_trace;

typedef struct nt_scene_line_set { /* independent segments: 2 points each (ground grid) */
    int count;                     /* points, even */
    nt_vec3 *points;               /* m, display frame (owned by the scene) */
    nt_color color;
    bool bold; /* drawn as wide as the traces (cone outlines), else 1 px */
} nt_scene_line_set;

/* The cones of torque-free axisymmetric motion (Poinsot's construction), apex at the CM:
 *   body cone      axis the spin axis e_s (fixed in the body), half-angle gamma, omega on it;
 *   space cone     axis h (fixed in space), half-angle |gamma - theta|, omega on it; the body
 *                  cone rolls on it, outside it for direct precession (theta > gamma: omega
 *                  lies between e_s and h), around it for retrograde (gamma > theta: h lies
 *                  between e_s and omega);
 *   nutation cone  axis h, half-angle theta, the spin axis on it (its rim is the spin-axis
 *                  tip's circle).
 * theta (h to e_s) and gamma (omega to e_s) are nt_axisym_analyze's, for the state drawn. */
typedef enum nt_cone_kind { NT_CONE_BODY, NT_CONE_SPACE, NT_CONE_NUTATION, NT_CONE_COUNT } nt_cone_kind;

typedef struct nt_scene_cone {
    bool shown;
    nt_vec3 axis;      /* unit, display frame */
    double half_angle; /* rad */
    double slant;      /* m, apex to rim along a generator */
    nt_color color;    /* of its outline; the fill is this at a low alpha */
} nt_scene_cone;

typedef struct nt_scene_label {
    char text[96];  /* UTF-8 (an annotation's cut at a character boundary) */
    nt_vec3 anchor; /* m, display frame: the point the label names */
    nt_color color;
    bool leader; /* an annotation: set off from its anchor, with a line to it */
} nt_scene_label;

typedef struct nt_camera {
    nt_vec3 eye;                  /* m, display frame */
    nt_vec3 target;               /* m, display frame */
    nt_vec3 up;                   /* unit, display frame: what reads as screen-up */
    double fov_y;                 /* rad, vertical field of view */
    double near_plane, far_plane; /* m */
} nt_camera;

#define NT_SCENE_MAX_MESHES 64
#define NT_SCENE_MAX_ARROWS 16
#define NT_SCENE_MAX_TRACES 4
#define NT_SCENE_MAX_LABELS 12
#define NT_SCENE_MAX_LINE_SETS 12

/* What stays the same for every frame of one pane: sizes, scales and the camera. Computed once
 * from the whole trajectory so the framing does not breathe from frame to frame. */
typedef struct nt_scene_layout {
    double body_size;         /* m, the largest dimension of the drawn hull */
    double body_radius;       /* m, radius of a sphere about the hull CM holding the hull */
    double h_length;          /* m, drawn length of h */
    double omega_length;      /* m, drawn length of omega at omega_max */
    double omega_max;         /* rad/s, largest |omega| of the trajectory */
    double trace_seconds;     /* s of trace kept */
    nt_vec3 up;               /* unit, display frame: screen-up (h(0), inertial z, or LVLH zenith -3) */
    nt_vec3 h_dir0;           /* unit, inertial: h(0) direction (zero when h(0) = 0) */
    nt_vec3 spin_axis;        /* unit, body frame */
    double spin_length;       /* m, from the CM to the spin-axis tip that the trace follows */
    nt_precession precession; /* of the spin axis, from nt_spin_analyze */
    double ratio;             /* C/A: axial over transverse moment (0 when not axisymmetric) */
    bool axisymmetric;
    nt_camera camera;
    nt_vec3 frame_center; /* m, display frame: centre of the sphere that holds all geometry */
    double frame_radius;  /* m */
    bool lvlh;            /* display frame is LVLH (the scenario has an orbit) */
    double orbit_period;  /* s, 2 pi sqrt(a^3 / mu); 0 without an orbit */
    nt_vec3 trace_axis;   /* unit, body frame: the axis whose tip is traced (spin axis, or in
                             * LVLH the principal axis nearest nadir at t = 0) */
    double trace_length;  /* m, from the CM to that tip */
    double reach;         /* m, radius about the CM that the body and its axes sweep (LVLH) */
    double time_scale;    /* simulated s per video s: view.time_scale, or the CLI's auto rule
                             * (1 up to 60 s, else duration / 20) */
    /* rad/s of simulated time at which each wheel's mark is drawn turning relative to the hull:
     * its true speed while that reads (under 1.5 turns per video second), else a fixed
     * apparent 0.75 turn per video second in the same sense, so a 12000 rpm wheel does not
     * alias into a crawl or a backwards turn; the overlay prints the true speed. */
    double wheel_mark_rate[NT_MAX_WHEELS];
    bool wheel_mark_true[NT_MAX_WHEELS]; /* the mark follows the wheel's true angle */
    /* Torque-free axisymmetric closed forms at t = 0 (nt_axisym_analyze with A the transverse
     * and C the axial moment of the system, kg m^2), for the cones and the parameter box. */
    bool has_motion;
    double moment_transverse, moment_axial; /* A, C: kg m^2 */
    nt_axisym_motion motion;
    nt_theme theme;
    nt_view_camera camera_kind; /* resolved: never AUTO */
    nt_quat q0;                 /* body to inertial at t = 0 (the body camera's reference) */
    /* Poinsot's construction (view.show_ellipsoid): the energy ellipsoid omega^T I omega = 2T
     * in the body frame, drawn at the omega arrows' scale (omega_length / omega_max m per
     * rad/s), so omega's tip lies on it; it touches the invariable plane (normal h, at
     * 2T / |h| rad/s from the CM) at omega's tip. */
    nt_vec3 moments;        /* kg m^2, principal, ascending */
    nt_mat3 principal_axes; /* rows: unit principal axes, body frame */
    double two_t;           /* 2T, J, at t = 0 */
    /* view.magnify: the hull (and its wheels) is drawn at q_n exp(magnify log(q_n* q)), q_n the
     * controller's target (body to inertial): the deviation's axis kept, its angle times
     * magnify. 1 (or no controller): the attitude as it is. */
    double magnify;
    nt_quat nominal;   /* body to inertial: the attitude the deviation is measured from */
    bool nominal_lvlh; /* control.target_frame = lvlh: the deviation is measured from
                                  * the target in each sample's LVLH frame (nominal is then the
                                  * target, body to LVLH) */
} nt_scene_layout;

typedef struct nt_scene {
    double t;         /* s */
    nt_sample sample; /* the state drawn (interpolated at t) */
    int mesh_count;
    nt_scene_mesh meshes[NT_SCENE_MAX_MESHES];
    int arrow_count;
    nt_scene_arrow arrows[NT_SCENE_MAX_ARROWS];
    int trace_count;
    nt_scene_trace traces[NT_SCENE_MAX_TRACES];
    nt_scene_line_set grid;
    int line_count; /* more independent-segment sets (LVLH: local vertical, Earth limb) */
    nt_scene_line_set lines[NT_SCENE_MAX_LINE_SETS];
    int label_count;
    nt_scene_label labels[NT_SCENE_MAX_LABELS];
    nt_camera camera;
    int h_arrow;       /* index in arrows of h, -1 when not shown */
    int omega_arrow;   /* index in arrows of omega, -1 when not shown */
    int nadir_arrow;   /* index in arrows of the "to Earth" arrow (LVLH), -1 otherwise */
    int along_arrow;   /* index in arrows of the along-track arrow (LVLH), -1 otherwise */
    nt_quat display_q; /* display frame to inertial at t: identity, or LVLH to inertial */
    nt_scene_cone cones[NT_CONE_COUNT];
    nt_vec3 contact;                            /* unit, display frame: the body and space cones' line of contact */
    nt_color background_top, background_bottom; /* the pane's vertical gradient, sRGB */
    /* storage for traces and grid, reused between frames */
    nt_vec3 *storage;
    int storage_capacity; /* points */
} nt_scene;

/* omega whose tip lies within NT_SCENE_OMEGA_HIDDEN hull sizes of h's axis (inside h's shaft:
 * a flat spin, a pure spin) is drawn beside that shaft, NT_SCENE_OMEGA_BESIDE hull sizes across
 * the line of sight, so that both arrows read; the damper is a ball of NT_SCENE_DAMPER_RADIUS of
 * the hull's smallest half extent at its CM. */
#define NT_SCENE_OMEGA_HIDDEN 0.05
#define NT_SCENE_OMEGA_BESIDE 0.09
#define NT_SCENE_DAMPER_RADIUS 0.55

/* The camera at time t (s) under the scenario's [camera.N] keyframes (scenario.h): from the
 * view's own at t = 0 to each keyframe's azimuth, elevation, distance and target in turn, eased
 * in and out (smoothstep in time), held after the last. The layout's camera as it is when there
 * are no keyframes or the camera is not inertial or momentum (body, lvlh and orbit cameras
 * have their own rules). NT_ERR_INPUT for NULLs. */
NT_API nt_result nt_scene_camera_at(const nt_scene_layout *l, const nt_scenario *sc, const nt_sample *smp, double t,
                                    nt_camera *dest, nt_error *err);

/* The colours of one theme, shared by the scene, the renderer, the overlay and the plots. */
#define NT_PALETTE_SERIES 6
typedef struct nt_palette {
    nt_color h, omega, axis[3], hull, wheel, trace_omega, trace_spin;
    nt_color cone[NT_CONE_COUNT]; /* body, space, nutation: outlines (fills at low alpha) */
    nt_color grid, background_top, background_bottom;
    nt_color text, text_dim, halo;      /* overlay text, its secondary lines, the halo behind it */
    nt_color panel, panel_edge;         /* the parameter box */
    nt_color imbalance;                 /* the wheels' imbalance marks */
    nt_color series[NT_PALETTE_SERIES]; /* the plots' series, in order (the same in both themes) */
    nt_color plot_background;           /* a figure's page */
} nt_palette;
NT_API const nt_palette *nt_palette_of(nt_theme theme);

/* One element of a palette with a meaning of its own, for `nutate palette` and the colour-vision
 * check (docs/rendering.md, "Colour"): the elements of one group are shown together, and
 * each must stay apart from the others and from the group's backgrounds under simulated
 * deuteranopia, protanopia and tritanopia. An element given another's colour on purpose names it
 * in same_as and counts as that one. */
typedef struct nt_palette_entry {
    const char *name;    /* "h", "omega", "axis.1", "cone.body", "trace.omega", "series.1", "background.top" */
    const char *what;    /* what it is, in words */
    const char *group;   /* "scene" or "plot": shown together */
    const char *role;    /* "element" or "background" */
    const char *same_as; /* NULL, or the element whose colour it shares on purpose */
    nt_color color;      /* sRGB 0..1, alpha as drawn */
} nt_palette_entry;
#define NT_PALETTE_MAX_ENTRIES 32
/* The elements of a theme's palette (at most max of them into dest; *count is how many there
 * are). NT_ERR_INPUT for NULL dest or count. */
NT_API nt_result nt_palette_entries(nt_theme theme, nt_palette_entry *dest, int max, int *count, nt_error *err);

/* Colours of the dark theme, shared by the renderer and the overlay's legend. */
NT_API extern const nt_color nt_color_h;       /* gold */
NT_API extern const nt_color nt_color_omega;   /* cyan */
NT_API extern const nt_color nt_color_axis[3]; /* red, green, blue */
NT_API extern const nt_color nt_color_hull;
NT_API extern const nt_color nt_color_wheel;
NT_API extern const nt_color nt_color_trace_omega;
NT_API extern const nt_color nt_color_trace_spin;

/* The bands at the top and bottom of a pane that the overlay's text takes (fractions of the
 * pane height): the camera fits all geometry between them. */
typedef struct nt_scene_safe_area {
    double top, bottom; /* fractions of the pane height, 0 <= top + bottom < 0.9 */
} nt_scene_safe_area;

/* As nt_scene_layout_compute, with the geometry fitted into the safe area's band (NULL: 12 %
 * top and bottom, what nt_scene_layout_compute keeps), and the clock of the panes shown with
 * it: time_scale, simulated s per video s (nt_video_clock_of; 0: the pane's own,
 * nt_video_time_scale of its duration and view). The camera is shifted along screen-up so that
 * the band, not the pane, is what the framing centres on. */
NT_API nt_result nt_scene_layout_compute_safe(const nt_scenario *sc, const nt_model *model, const nt_trajectory *traj,
                                              double aspect, const nt_scene_safe_area *safe, double time_scale,
                                              nt_scene_layout *dest, nt_error *err);

/* Computes the layout of a pane; model may be NULL (then the inertia comes from the scenario
 * and the spin axis is the principal axis nearest the initial omega). */
NT_API nt_result nt_scene_layout_compute(const nt_scenario *sc, const nt_model *model, const nt_trajectory *traj,
                                         double aspect, nt_scene_layout *dest, nt_error *err);

/* The imbalance marks (src/scene/scene.c): the static offset mass is drawn on the wheel's face
 * NT_SCENE_MARK_RADIUS wheel radii off the axis along the wheel frame's x axis
 * (nt_wheel_frame turned by the mark angle), the dynamically tilted principal axis
 * NT_SCENE_TILT_DRAWN rad from the spin axis (both exaggerated: the truth is micrometres and
 * micro-radians). */
#define NT_SCENE_MARK_RADIUS 0.9
#define NT_SCENE_TILT_DRAWN (18.0 * 3.14159265358979323846 / 180.0)

/* The angle (rad) at which wheel w's mark is drawn at the sample: its true angle while that
 * reads, else layout->wheel_mark_rate times t from its phase. */
NT_API double nt_scene_wheel_mark_angle(const nt_scene_layout *layout, const nt_scenario *sc, const nt_sample *s,
                                        int w);

/* The attitude drawn for the true attitude q (both body to inertial): q itself, or with
 * layout->magnify != 1 the deviation from layout->nominal magnified (see nt_scene_layout). */
NT_API nt_quat nt_scene_drawn_attitude(const nt_scene_layout *layout, nt_quat q);

/* Builds the scene at time t. `scene` must be zeroed before the first call, and is reused. */
NT_API nt_result nt_scene_build(const nt_scene_layout *layout, const nt_scenario *sc, const nt_trajectory *traj,
                                double t, nt_scene *scene, nt_error *err);
NT_API void nt_scene_destroy(nt_scene *scene);

/* An arrow's head (m) as drawn: its length for an arrow of length len and shaft radius radius
 * (m), min(0.35 len, 6.5 radius); its base radius is NT_SCENE_ARROW_HEAD_WIDTH x radius. */
NT_API double nt_scene_arrow_head_length(double len, double radius);
#define NT_SCENE_ARROW_HEAD_WIDTH 2.4

/* Column-major 4x4 view and projection matrices (OpenGL conventions, clip z in [-1, 1]). */
NT_API void nt_camera_view_matrix(const nt_camera *cam, double dest[16]);
NT_API void nt_camera_projection_matrix(const nt_camera *cam, double aspect, double dest[16]);
/* Projects a display-frame point into a viewport of w x h px: (x, y) px with y down from the top;
 * returns false when the point is behind the camera. */
NT_API bool nt_camera_project(const nt_camera *cam, double w, double h, nt_vec3 p, double *x, double *y);

#ifdef __cplusplus
}
#endif
#endif
