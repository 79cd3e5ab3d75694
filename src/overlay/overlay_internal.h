/* nutate — overlay internals shared by overlay.c and the label placer (overlay_labels.c). */
#ifndef NUTATE_OVERLAY_INTERNAL_H
#define NUTATE_OVERLAY_INTERNAL_H

#include <stdbool.h>

#include "nutate/overlay.h"

/* What a label must keep clear of, in canvas px (y down). */
typedef enum nt_ov_seg_kind {
    NT_OV_SEG_ARROW, /* an arrow's shaft, origin to tip: never crossed */
    NT_OV_SEG_LINE,  /* a cone's rim or generator, an angle arc, a curve: crossed only at a cost */
    NT_OV_SEG_TRACE  /* a trace's polyline: crossed at a smaller cost */
} nt_ov_seg_kind;

typedef struct nt_ov_seg {
    double x0, y0, x1, y1; /* px */
    double pad;            /* px: half the drawn width, plus a margin */
    nt_ov_seg_kind kind;
} nt_ov_seg;

#define NT_OV_MAX_BOXES 16
typedef struct nt_ov_obstacles {
    nt_ov_seg *seg; /* owned */
    int n, cap;
    nt_overlay_box area;                   /* px: labels stay inside (the pane below its header) */
    nt_overlay_box boxes[NT_OV_MAX_BOXES]; /* px: overlay text (legend, parameter box, readouts) */
    int box_count;
} nt_ov_obstacles;

/* The screen-space segments of everything the pane's scene draws that a label could hide:
 * arrow shafts, the line sets (cone rims and generators, arcs, curves; not the ground grid) and
 * the traces, projected with the scene's camera into the pane. Returns false out of memory
 * (then no segments). */
bool nt_ov_obstacles_of_scene(const nt_overlay_pane *p, nt_ov_obstacles *dest);
void nt_ov_obstacles_free(nt_ov_obstacles *o);
void nt_ov_obstacles_add_box(nt_ov_obstacles *o, nt_overlay_box b);

/* One label to place: its anchor and its ink box relative to the baseline's left end. */
typedef struct nt_ov_label_in {
    double ax, ay;       /* px: the point it names */
    double ink_x, ink_y; /* px: ink box's top-left from the baseline start (cairo bearings) */
    double ink_w, ink_h; /* px */
    double size;         /* px: font size */
    bool stand_off;      /* an annotation: always on a leader, set off from its point */
} nt_ov_label_in;

typedef struct nt_ov_label_out {
    double x, y;        /* px: baseline start */
    nt_overlay_box box; /* px: ink box */
    bool leader;        /* set off from its anchor: drawn with a line to it */
    int crossings;      /* arrow shafts the box still crosses (0 unless no place was clear) */
} nt_ov_label_out;

/* Places the labels in order, each at the best of candidate spots around its anchor (rings of
 * 16 directions, nearest first): never over an earlier label, an arrow shaft, an overlay box
 * or outside the area when any spot allows it; among those, the fewest line and trace
 * crossings, near its anchor, up and to the right as a tie-break. Deterministic. */
void nt_ov_place_labels(const nt_ov_obstacles *o, const nt_ov_label_in *in, int n, nt_ov_label_out *out);

#endif
