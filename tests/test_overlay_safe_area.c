/* nutate — the overlay's header band stays free of the 3-D scene at small sizes: at 320 x 180
 * (the golden stills) the direct and retrograde panes of direct-vs-retrograde (160 px wide each,
 * two-line titles) and gravity-gradient (a two-line title over the roll/pitch/yaw line), framed
 * the way nt_frame_render frames them, put every projected geometry point and every label box
 * below the header's bottom. A negative control shows the check can fail: the old fixed 12 %
 * top band lets geometry into the two-line header. */
#include <math.h>
#include <string.h>

#include "nt_test.h"
#include "nutate/overlay.h"
#include "nutate/scene.h"
#include "test_render_fixture.h"

/* The highest (smallest y, px from the pane top) that any drawn point of the scene projects
 * to: arrow ends, trace, grid and line points, mesh centres. */
static double highest_point(const nt_scene *s, int w, int h)
{
    double top = 1e300, x, y;
    for (int i = 0; i < s->arrow_count; i++) {
        if (nt_camera_project(&s->camera, w, h, s->arrows[i].origin, &x, &y))
            top = fmin(top, y);
        if (nt_camera_project(&s->camera, w, h, s->arrows[i].tip, &x, &y))
            top = fmin(top, y);
    }
    for (int i = 0; i < s->trace_count; i++)
        for (int k = 0; k < s->traces[i].count; k++)
            if (nt_camera_project(&s->camera, w, h, s->traces[i].points[k], &x, &y))
                top = fmin(top, y);
    for (int k = 0; k < s->grid.count; k++)
        if (nt_camera_project(&s->camera, w, h, s->grid.points[k], &x, &y))
            top = fmin(top, y);
    for (int i = 0; i < s->line_count; i++)
        for (int k = 0; k < s->lines[i].count; k++)
            if (nt_camera_project(&s->camera, w, h, s->lines[i].points[k], &x, &y))
                top = fmin(top, y);
    for (int i = 0; i < s->mesh_count; i++)
        if (nt_camera_project(&s->camera, w, h, s->meshes[i].position, &x, &y))
            top = fmin(top, y);
    return top;
}

/* One pane of w x h px at t = 2 s, framed as frame.c frames it; returns the header's bottom
 * (px) and the highest geometry point and label ink (px) with the safe framing, and the highest
 * geometry point with the old fixed 12 % band. */
static void check_pane(nt_overlay *ov, const char *preset, double seconds, double fps, int w, int h, double *header,
                       double *geom, double *label, double *geom_old)
{
    fixture_run r;
    ENSURE(fixture_run_open(&r, preset, seconds, fps));
    if (!r.model)
        return;
    nt_error err = { 0 };
    nt_scene_layout lay0, lay;
    double aspect = (double)w / h;
    double end = r.sc.physics.duration > 0.0 ? r.sc.physics.duration : r.traj.dt * (r.traj.count - 1);
    ENSURE_OK(nt_scene_layout_compute(&r.sc, r.model, &r.traj, aspect, &lay0, &err), &err);
    nt_overlay_pane hp = { 0, 0, w, h, &r.sc, &lay0, NULL, end, end, false };
    *header = nt_overlay_header_bottom(ov, &hp);
    nt_scene_safe_area safe;
    nt_overlay_safe_area(ov, &hp, &safe);
    ENSURE_MSG(safe.top * h >= *header, "%s: safe top %.1f px above the header's %.1f px", preset, safe.top * h,
               *header);
    ENSURE_OK(nt_scene_layout_compute_safe(&r.sc, r.model, &r.traj, aspect, &safe, 0.0, &lay, &err), &err);

    nt_scene s = { 0 }, s0 = { 0 };
    ENSURE_OK(nt_scene_build(&lay, &r.sc, &r.traj, 2.0, &s, &err), &err);
    ENSURE_OK(nt_scene_build(&lay0, &r.sc, &r.traj, 2.0, &s0, &err), &err);
    *geom = highest_point(&s, w, h);
    *geom_old = highest_point(&s0, w, h);
    nt_overlay_pane p = { 0, 0, w, h, &r.sc, &lay, &s, 2.0, end, false };
    /* The header drawn at t = 2 s is no taller than the one measured at the end. */
    ENSURE_MSG(nt_overlay_header_bottom(ov, &p) <= *header + 1e-9, "%s: header grows", preset);
    nt_overlay_box boxes[NT_SCENE_MAX_LABELS];
    int n = nt_overlay_label_boxes(ov, &p, boxes, NT_SCENE_MAX_LABELS);
    ENSURE_MSG(n >= 1, "%s: no labels", preset);
    *label = 1e300;
    for (int i = 0; i < n; i++)
        if (boxes[i].x0 <= boxes[i].x1)
            *label = fmin(*label, boxes[i].y0);
    nt_scene_destroy(&s);
    nt_scene_destroy(&s0);
    fixture_run_close(&r);
}

static void test_header_band_free(void)
{
    nt_overlay *ov = NULL;
    nt_error err = { 0 };
    ENSURE_OK(nt_overlay_create(NULL, &ov, &err), &err);
    struct {
        const char *preset;
        double seconds, fps;
        int w, h;
    } cases[] = {
        { "direct", 20.0, 30.0, 160, 180 }, /* the panes of direct-vs-retrograde at 320 x 180 */
        { "retrograde", 20.0, 30.0, 160, 180 },
        { "gravity-gradient", 12000.0, 0.1, 320, 180 },
        { "direct", 20.0, 30.0, 640, 720 }, /* and at 1280 x 720 */
        { "gravity-gradient", 12000.0, 0.1, 1280, 720 },
    };
    int old_intrudes = 0;
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        double header = 0, geom = 0, label = 0, geom_old = 0;
        check_pane(ov, cases[c].preset, cases[c].seconds, cases[c].fps, cases[c].w, cases[c].h, &header, &geom, &label,
                   &geom_old);
        /* Strictly below: the layout fits points to the band in double precision, and the band's
         * top is the header's bottom plus a gap of 0.35 label sizes (>= 3.5 px); 1 px margin. */
        ENSURE_MSG(geom > header + 1.0, "%s %dx%d: geometry at y = %.1f px in the header (bottom %.1f px)",
                   cases[c].preset, cases[c].w, cases[c].h, geom, header);
        /* Labels are clamped to 1 px below the header's bottom. */
        ENSURE_MSG(label >= header + 1.0 - 1e-9, "%s %dx%d: label ink at y = %.1f px in the header (bottom %.1f px)",
                   cases[c].preset, cases[c].w, cases[c].h, label, header);
        if (cases[c].h == 180 && geom_old < header)
            old_intrudes++;
    }
    /* The negative control: the fixed 12 % band (21.6 px at 180 px) is above the two-line
     * headers (about 38 px), and at least one of the small panes put geometry there. */
    ENSURE_MSG(old_intrudes >= 1, "the old framing never reached the header: the check is vacuous");
    nt_overlay_destroy(ov);
}

int main(void)
{
    RUN(test_header_band_free);
    return nt_test_finish();
}
