/* nutate — the label placer: every label of a pane clear of the others, of the arrow shafts, of
 * the overlay's boxes and of the frame's edges, and as clear as it can be of the cones' lines
 * and the traces. Plain geometry in canvas px; overlay.c measures the text and draws it. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "overlay_internal.h"

static bool seg_add(nt_ov_obstacles *o, double x0, double y0, double x1, double y1, double pad, nt_ov_seg_kind kind)
{
    if (o->n == o->cap) {
        int cap = o->cap ? 2 * o->cap : 256;
        nt_ov_seg *s = realloc(o->seg, (size_t)cap * sizeof *s);
        if (!s)
            return false;
        o->seg = s;
        o->cap = cap;
    }
    o->seg[o->n++] = (nt_ov_seg){ x0, y0, x1, y1, pad, kind };
    return true;
}

void nt_ov_obstacles_free(nt_ov_obstacles *o)
{
    if (!o)
        return;
    free(o->seg);
    memset(o, 0, sizeof *o);
}

void nt_ov_obstacles_add_box(nt_ov_obstacles *o, nt_overlay_box b)
{
    if (o && o->box_count < NT_OV_MAX_BOXES && b.x0 < b.x1 && b.y0 < b.y1)
        o->boxes[o->box_count++] = b;
}

typedef struct projector {
    const nt_camera *cam;
    double w, h, ox, oy; /* px: the pane's size and its corner in the canvas */
} projector;

static bool project(const projector *pr, nt_vec3 p, double *x, double *y)
{
    if (!nt_camera_project(pr->cam, pr->w, pr->h, p, x, y))
        return false;
    *x += pr->ox;
    *y += pr->oy;
    return isfinite(*x) && isfinite(*y);
}

/* px that a length of r metres across the line of sight at p covers on screen. */
static double px_across(const projector *pr, nt_vec3 p, double r)
{
    nt_vec3 view = nt_vec3_normalize(nt_vec3_sub(pr->cam->target, pr->cam->eye));
    nt_vec3 side = nt_vec3_normalize(nt_vec3_cross(view, pr->cam->up));
    double x0, y0, x1, y1;
    if (!project(pr, p, &x0, &y0) || !project(pr, nt_vec3_madd(p, side, r), &x1, &y1))
        return 0.0;
    return hypot(x1 - x0, y1 - y0);
}

static bool polyline(nt_ov_obstacles *o, const projector *pr, const nt_vec3 *pts, int count, bool pairs, double pad,
                     nt_ov_seg_kind kind)
{
    /* Pairs: independent segments (a line set); else a polyline, thinned to about 240 pieces. */
    int step = pairs ? 2 : (count > 240 ? count / 240 : 1);
    for (int i = 0; i + 1 < count; i += step) {
        int j = pairs ? i + 1 : (i + step < count ? i + step : count - 1);
        double x0, y0, x1, y1;
        if (!project(pr, pts[i], &x0, &y0) || !project(pr, pts[j], &x1, &y1))
            continue;
        if (!seg_add(o, x0, y0, x1, y1, pad, kind))
            return false;
        if (!pairs && j == count - 1)
            break;
    }
    return true;
}

bool nt_ov_obstacles_of_scene(const nt_overlay_pane *p, nt_ov_obstacles *o)
{
    if (!p || !o)
        return false;
    const nt_scene *s = p->scene;
    if (!s)
        return true;
    projector pr = { &s->camera, p->width, p->height, p->x, p->y };
    double k = p->height / 720.0;
    bool ok = true;
    for (int a = 0; a < s->arrow_count && ok; a++) {
        const nt_scene_arrow *ar = &s->arrows[a];
        double x0, y0, x1, y1;
        if (!project(&pr, ar->origin, &x0, &y0) || !project(&pr, ar->tip, &x1, &y1))
            continue;
        double len = nt_vec3_norm(nt_vec3_sub(ar->tip, ar->origin));
        if (!(len > 0.0))
            continue;
        double head = nt_scene_arrow_head_length(len, ar->radius);
        nt_vec3 base = nt_vec3_madd(ar->tip, nt_vec3_sub(ar->origin, ar->tip), head / len);
        double r_px = px_across(&pr, base, ar->radius);
        double bx, by;
        if (!project(&pr, base, &bx, &by)) {
            bx = x1;
            by = y1;
        }
        ok = seg_add(o, x0, y0, bx, by, r_px + fmax(1.5, 2.0 * k), NT_OV_SEG_ARROW) &&
             seg_add(o, bx, by, x1, y1, NT_SCENE_ARROW_HEAD_WIDTH * r_px + 1.0, NT_OV_SEG_ARROW);
    }
    double line_pad = fmax(1.5, 2.5 * k);
    for (int l = 0; l < s->line_count && ok; l++)
        ok = polyline(o, &pr, s->lines[l].points, s->lines[l].count, true, line_pad, NT_OV_SEG_LINE);
    for (int t = 0; t < s->trace_count && ok; t++)
        ok = polyline(o, &pr, s->traces[t].points, s->traces[t].count, false, line_pad, NT_OV_SEG_TRACE);
    if (!ok) {
        free(o->seg);
        o->seg = NULL;
        o->n = o->cap = 0;
    }
    return ok;
}

/* Does the segment pass through the box grown by pad (Liang-Barsky clip)? */
static bool seg_meets(const nt_ov_seg *s, nt_overlay_box b)
{
    double x0 = b.x0 - s->pad, y0 = b.y0 - s->pad, x1 = b.x1 + s->pad, y1 = b.y1 + s->pad;
    double dx = s->x1 - s->x0, dy = s->y1 - s->y0, t0 = 0.0, t1 = 1.0;
    double p[4] = { -dx, dx, -dy, dy }, q[4] = { s->x0 - x0, x1 - s->x0, s->y0 - y0, y1 - s->y0 };
    for (int i = 0; i < 4; i++) {
        if (p[i] == 0.0) {
            if (q[i] < 0.0)
                return false;
            continue;
        }
        double r = q[i] / p[i];
        if (p[i] < 0.0)
            t0 = fmax(t0, r);
        else
            t1 = fmin(t1, r);
        if (t0 > t1)
            return false;
    }
    return true;
}

static bool boxes_meet(nt_overlay_box a, nt_overlay_box b, double pad)
{
    return a.x0 < b.x1 + pad && b.x0 < a.x1 + pad && a.y0 < b.y1 + pad && b.y0 < a.y1 + pad;
}

/* How far (px) the box reaches outside the area. */
static double outside(nt_overlay_box b, nt_overlay_box area)
{
    return fmax(0.0, area.x0 - b.x0) + fmax(0.0, b.x1 - area.x1) + fmax(0.0, area.y0 - b.y0) +
           fmax(0.0, b.y1 - area.y1);
}

#define DIRECTIONS 16
#define RINGS 7
static const double ring_em[RINGS] = { 0.35, 0.9, 1.6, 2.4, 3.4, 4.6, 6.0 }; /* font sizes from the anchor */

/* The cost of a spot: hard faults (another label, an arrow, an overlay box, the area's edge)
 * cost 1e6 each, lines and traces crossed 60 and 25 each, other labels' anchors covered 400,
 * then the distance and the direction (up-right first). */
static double spot_cost(const nt_ov_obstacles *o, const nt_ov_seg *const *near, int near_n, const nt_ov_label_in *in,
                        int self, int n, const nt_ov_label_out *placed, nt_overlay_box b, int ring, int dir,
                        int *arrows)
{
    double cost = 0.0, gap = 0.12 * in[self].size;
    nt_overlay_box g = { b.x0 - gap, b.y0 - gap, b.x1 + gap, b.y1 + gap };
    cost += 1e6 * (outside(b, o->area) > 0.0) + 1e3 * outside(b, o->area);
    for (int j = 0; j < self; j++)
        if (boxes_meet(b, placed[j].box, 0.2 * in[self].size))
            cost += 1e6;
    for (int j = 0; j < o->box_count; j++)
        if (boxes_meet(b, o->boxes[j], 0.2 * in[self].size))
            cost += 1e6;
    int crossed = 0;
    for (int j = 0; j < near_n; j++) {
        const nt_ov_seg *s = near[j];
        if (!seg_meets(s, s->kind == NT_OV_SEG_ARROW ? b : g))
            continue;
        if (s->kind == NT_OV_SEG_ARROW)
            crossed++;
        else
            cost += s->kind == NT_OV_SEG_LINE ? 60.0 : 25.0;
    }
    cost += 1e6 * crossed;
    for (int j = self + 1; j < n; j++)
        if (in[j].ax > b.x0 && in[j].ax < b.x1 && in[j].ay > b.y0 && in[j].ay < b.y1)
            cost += 400.0;
    double dx = fmax(0.0, fmax(b.x0 - in[self].ax, in[self].ax - b.x1));
    double dy = fmax(0.0, fmax(b.y0 - in[self].ay, in[self].ay - b.y1));
    cost += 30.0 * fmax(ring_em[ring], hypot(dx, dy) / in[self].size) + 1.0 * dir;
    *arrows = crossed;
    return cost;
}

void nt_ov_place_labels(const nt_ov_obstacles *o, const nt_ov_label_in *in, int n, nt_ov_label_out *out)
{
    const nt_ov_seg **near = o->n > 0 ? malloc((size_t)o->n * sizeof(const nt_ov_seg *)) : NULL;
    for (int i = 0; i < n; i++) {
        const nt_ov_label_in *l = &in[i];
        double fs = l->size, w = l->ink_w, h = l->ink_h;
        /* The segments that any spot of this label could meet. */
        double reach = ring_em[RINGS - 1] * fs + w + h + 8.0;
        int near_n = 0;
        for (int j = 0; near && j < o->n; j++) {
            const nt_ov_seg *s = &o->seg[j];
            double pad = s->pad + reach;
            if (fmax(s->x0, s->x1) < l->ax - pad || fmin(s->x0, s->x1) > l->ax + pad ||
                fmax(s->y0, s->y1) < l->ay - pad || fmin(s->y0, s->y1) > l->ay + pad)
                continue;
            near[near_n++] = s;
        }
        double best = INFINITY;
        int best_arrows = 0;
        bool best_far = false;
        nt_overlay_box best_box = { l->ax, l->ay - h, l->ax + w, l->ay };
        for (int r = l->stand_off ? 3 : 0; r < RINGS; r++)
            for (int d = 0; d < DIRECTIONS; d++) {
                /* Directions from up-right (the rule so far) around clockwise on screen: the box's
                 * point facing the anchor sits at the ring's radius in that direction. */
                double a = -NT_PI / 4.0 + d * 2.0 * NT_PI / DIRECTIONS;
                double cx = cos(a), cy = sin(a); /* y down: a = -45 degrees is up-right */
                double rad = ring_em[r] * fs;
                double px = l->ax + rad * cx, py = l->ay + rad * cy;
                /* Squarish placement: the corner or edge midpoint of the box facing the anchor. */
                double ux = cx > 0.38 ? 0.0 : cx < -0.38 ? 1.0 : 0.5, uy = cy > 0.38 ? 0.0 : cy < -0.38 ? 1.0 : 0.5;
                nt_overlay_box b = { px - ux * w, py - uy * h, px - ux * w + w, py - uy * h + h };
                /* Slid into the area where it fits (an anchor near or past an edge). */
                double dx = fmax(0.0, o->area.x0 - b.x0) - fmax(0.0, b.x1 - o->area.x1);
                double dy = fmax(0.0, o->area.y0 - b.y0) - fmax(0.0, b.y1 - o->area.y1);
                b = (nt_overlay_box){ b.x0 + dx, b.y0 + dy, b.x1 + dx, b.y1 + dy };
                int arrows;
                double c = spot_cost(o, near, near_n, in, i, n, out, b, r, d, &arrows);
                if (c < best) {
                    double ex = fmax(0.0, fmax(b.x0 - l->ax, l->ax - b.x1)),
                           ey = fmax(0.0, fmax(b.y0 - l->ay, l->ay - b.y1));
                    best = c;
                    best_box = b;
                    best_arrows = arrows;
                    best_far = r >= 2 || hypot(ex, ey) > 1.3 * fs;
                }
            }
        nt_ov_label_out *q = &out[i];
        q->box = best_box;
        q->x = best_box.x0 - l->ink_x;
        q->y = best_box.y0 - l->ink_y;
        q->crossings = best_arrows;
        q->leader = l->stand_off || best_far;
    }
    free(near);
}
