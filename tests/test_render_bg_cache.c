/* nutate — the renderer's background cache (src/render/renderer.c) must not change a byte:
 * one frame renderer fed frames whose pane layouts change (2 panes, 1, 3, 2 again, 1 again)
 * gives, frame by frame, exactly the bytes of a fresh renderer drawing that frame alone (which
 * clears and draws every background itself). Exact equality: the cache holds the very samples
 * that drawing gave, so any difference is a bug, not rounding. 320 x 180, 4x MSAA: small and
 * fast, yet the same code paths as 1280 x 720. */
#include <string.h>

#include "nt_test.h"
#include "test_render_fixture.h"
#include "nutate/frame.h"
#include "nutate/render.h"
#include "nutate/scene.h"

#define W 320
#define H 180

static nt_scenario sc[3];
static nt_model *model[3];
static nt_trajectory traj[3];

static void test_render_bg_cache_same_bytes_as_fresh_renderer_when_panes_change(void)
{
    const char *names[3] = { "direct", "retrograde", "explorer1" };
    for (int i = 0; i < 3; i++)
        if (!fixture_preset(names[i], 2.0, 30.0, &sc[i], &model[i], &traj[i])) {
            ENSURE(0);
            return;
        }
    nt_pane all[3];
    for (int i = 0; i < 3; i++)
        all[i] = (nt_pane){ &sc[i], model[i], &traj[i] };
    /* pane counts frame by frame: cache built, used, replaced, reused, partly unused */
    const int counts[] = { 2, 2, 1, 3, 3, 2, 2, 1, 2 };
    const int n = (int)(sizeof counts / sizeof counts[0]);
    nt_frame_def def = { .width = W, .height = H, .msaa_samples = 4 };
    nt_error err = { 0 };
    nt_frame_renderer *kept = NULL;
    ENSURE_MSG(nt_frame_renderer_create(&def, &kept, &err) == NT_OK, "%s", err.message);
    if (!kept)
        return;
    for (int k = 0; k < n; k++) {
        double t = 0.1 * k;
        nt_image a = { 0 }, b = { 0 };
        nt_frame_renderer *fresh = NULL;
        ENSURE_MSG(nt_frame_render(kept, all, counts[k], t, &a, &err) == NT_OK, "%s", err.message);
        ENSURE_MSG(nt_frame_renderer_create(&def, &fresh, &err) == NT_OK, "%s", err.message);
        if (fresh)
            ENSURE_MSG(nt_frame_render(fresh, all, counts[k], t, &b, &err) == NT_OK, "%s", err.message);
        ENSURE_MSG(a.pixels && b.pixels && fixture_frames_equal(&a, &b),
                   "frame %d (%d panes) differs from a fresh renderer's", k, counts[k]);
        nt_frame_renderer_destroy(fresh);
        nt_image_destroy(&a);
        nt_image_destroy(&b);
    }
    nt_frame_renderer_destroy(kept);
    for (int i = 0; i < 3; i++) {
        nt_trajectory_destroy(&traj[i]);
        nt_model_destroy(model[i]);
    }
}

/* Draws the given panes (of the left / right halves) with the renderer alone and reads back. */
static int draw_halves(nt_renderer *r, const nt_scene *scene, const int *halves, int n, uint8_t *out)
{
    nt_error err = { 0 };
    if (nt_renderer_begin(r, &err) != NT_OK)
        return 0;
    for (int i = 0; i < n; i++)
        if (nt_renderer_draw(r, scene, halves[i] * (W / 2), 0, W / 2, H, &err) != NT_OK)
            return 0;
    uint8_t *px;
    size_t stride;
    if (nt_renderer_end_bgra(r, &px, &stride, &err) != NT_OK || stride != (size_t)W * 4)
        return 0;
    memcpy(out, px, (size_t)W * H * 4);
    return 1;
}

/* Panes that leave part of the frame undrawn: what the cache holds there must not show (a
 * fresh renderer leaves it at the clear colour). Left + right, then left only, right only,
 * both again, nothing. */
static void test_render_bg_cache_undrawn_panes_stay_clear(void)
{
    nt_scenario s1;
    nt_model *m1 = NULL;
    nt_trajectory t1;
    if (!fixture_preset("direct", 1.0, 30.0, &s1, &m1, &t1)) {
        ENSURE(0);
        return;
    }
    nt_error err = { 0 };
    nt_scene_layout layout;
    nt_scene scene = { 0 };
    ENSURE(nt_scene_layout_compute(&s1, m1, &t1, (double)(W / 2) / H, &layout, &err) == NT_OK);
    ENSURE(nt_scene_build(&layout, &s1, &t1, 0.5, &scene, &err) == NT_OK);
    nt_renderer_def def = { W, H, 4, NULL, NT_GL_AUTO };
    nt_renderer *kept = NULL;
    ENSURE_MSG(nt_renderer_create(&def, &kept, &err) == NT_OK, "%s", err.message);
    static uint8_t a[W * H * 4], b[W * H * 4];
    const int both[2] = { 0, 1 }, left[1] = { 0 }, right[1] = { 1 };
    struct {
        const int *h;
        int n;
    } seq[] = { { both, 2 }, { left, 1 }, { right, 1 }, { both, 2 }, { both, 0 }, { both, 2 } };
    for (int k = 0; kept && k < (int)(sizeof seq / sizeof seq[0]); k++) {
        nt_renderer *fresh = NULL;
        ENSURE(nt_renderer_create(&def, &fresh, &err) == NT_OK);
        int ok = draw_halves(kept, &scene, seq[k].h, seq[k].n, a);
        ok = ok && fresh && draw_halves(fresh, &scene, seq[k].h, seq[k].n, b);
        ENSURE_MSG(ok && memcmp(a, b, sizeof a) == 0, "frame %d (%d panes) differs from a fresh renderer's", k,
                   seq[k].n);
        nt_renderer_destroy(fresh);
    }
    nt_renderer_destroy(kept);
    nt_scene_destroy(&scene);
    nt_trajectory_destroy(&t1);
    nt_model_destroy(m1);
}

/* What a renderer keeps from frame to frame (the background cache, its buffers) must not reach
 * the next frame: frames whose meshes jump about (one pane of each preset in turn, bodies large
 * and small, the orbit view's Earth, the Poinsot ellipsoid, cameras riding with the body) give
 * exactly a fresh renderer's bytes. A sample left with an old depth, say, would hide part of
 * the next frame's meshes. */
static void test_render_kept_state_same_bytes_as_fresh_renderer_when_meshes_move(void)
{
    const char *names[] = { "direct", "gravity-gradient", "dzhanibekov", "explorer1", "retrograde", "dual-spin" };
    enum { N = (int)(sizeof names / sizeof names[0]) };
    static nt_scenario s[N];
    static nt_model *m[N];
    static nt_trajectory tr[N];
    for (int i = 0; i < N; i++)
        if (!fixture_preset(names[i], 3.0, 10.0, &s[i], &m[i], &tr[i])) {
            ENSURE(0);
            return;
        }
    nt_frame_def def = { .width = W, .height = H, .msaa_samples = 4 };
    nt_error err = { 0 };
    nt_frame_renderer *kept = NULL;
    ENSURE_MSG(nt_frame_renderer_create(&def, &kept, &err) == NT_OK, "%s", err.message);
    /* preset index and time, frame by frame: each preset after another and after itself */
    const int order[] = { 0, 1, 1, 2, 0, 3, 4, 2, 5, 1, 0 };
    for (int k = 0; kept && k < (int)(sizeof order / sizeof order[0]); k++) {
        int i = order[k];
        double t = 0.3 * k;
        nt_pane pane = { &s[i], m[i], &tr[i] };
        nt_image a = { 0 }, b = { 0 };
        nt_frame_renderer *fresh = NULL;
        ENSURE_MSG(nt_frame_render(kept, &pane, 1, t, &a, &err) == NT_OK, "%s", err.message);
        ENSURE_MSG(nt_frame_renderer_create(&def, &fresh, &err) == NT_OK, "%s", err.message);
        if (fresh)
            ENSURE_MSG(nt_frame_render(fresh, &pane, 1, t, &b, &err) == NT_OK, "%s", err.message);
        ENSURE_MSG(a.pixels && b.pixels && fixture_frames_equal(&a, &b),
                   "frame %d (%s, t = %g s) differs from a fresh "
                   "renderer's",
                   k, names[i], t);
        nt_frame_renderer_destroy(fresh);
        nt_image_destroy(&a);
        nt_image_destroy(&b);
    }
    nt_frame_renderer_destroy(kept);
    for (int i = 0; i < N; i++) {
        nt_trajectory_destroy(&tr[i]);
        nt_model_destroy(m[i]);
    }
}

int main(void)
{
    RUN(test_render_bg_cache_same_bytes_as_fresh_renderer_when_panes_change);
    RUN(test_render_kept_state_same_bytes_as_fresh_renderer_when_meshes_move);
    RUN(test_render_bg_cache_undrawn_panes_stay_clear);
    return nt_test_finish();
}
