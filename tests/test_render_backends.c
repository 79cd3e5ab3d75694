/* nutate — the GL backends through the C API (render.h, frame.h): a renderer reports the backend
 * its definition asked for; an OSMesa and an EGL frame renderer alive in one process, drawing in
 * turn, give byte-identical frames on llvmpipe (the same rasteriser behind two context APIs, so
 * the expected difference is zero: any byte would be a context attribute or state of ours), and
 * each keeps giving its own bytes after the other drew (the two share Mesa's per-thread GL
 * dispatch, which each make-current must take back); an EGL renderer still draws in its own
 * context after an OSMesa renderer made after it drew and was destroyed; the names and NUTATE_GL
 * parse as docs/rendering.md says. Exits 77 (skipped) where either backend gives no llvmpipe
 * context. */
#include <stdlib.h>
#include <string.h>

#include "nt_test.h"
#include "test_render_fixture.h"
#include "nutate/frame.h"
#include "nutate/render.h"

#define W 320
#define H 180

static void test_render_backends_names_and_env(void)
{
    nt_gl_backend b = NT_GL_EGL;
    ENSURE(nt_gl_backend_parse("auto", &b) && b == NT_GL_AUTO);
    ENSURE(nt_gl_backend_parse("osmesa", &b) && b == NT_GL_OSMESA);
    ENSURE(nt_gl_backend_parse("egl", &b) && b == NT_GL_EGL);
    ENSURE(!nt_gl_backend_parse("EGL", &b) && !nt_gl_backend_parse("", &b) && !nt_gl_backend_parse(NULL, &b));
    ENSURE(strcmp(nt_gl_backend_name(NT_GL_OSMESA), "osmesa") == 0);
    nt_error err = { 0 };
    setenv("NUTATE_GL", "osmesa", 1);
    ENSURE(nt_gl_backend_from_env(&b, &err) == NT_OK && b == NT_GL_OSMESA);
    setenv("NUTATE_GL", "", 1);
    ENSURE(nt_gl_backend_from_env(&b, &err) == NT_OK && b == NT_GL_AUTO);
    setenv("NUTATE_GL", "bogus", 1);
    ENSURE(nt_gl_backend_from_env(&b, &err) == NT_ERR_INPUT && strstr(err.message, "NUTATE_GL"));
    unsetenv("NUTATE_GL");
    ENSURE(nt_gl_backend_from_env(&b, &err) == NT_OK && b == NT_GL_AUTO);
}

/* Whether backend b gives an llvmpipe context here, and that the renderer reports b. */
static int llvmpipe_backend(nt_gl_backend b)
{
    nt_renderer_def def = nt_renderer_def_default();
    def.width = def.height = 16;
    def.backend = b;
    nt_renderer *r = NULL;
    nt_error err = { 0 };
    if (nt_renderer_create(&def, &r, &err) != NT_OK) {
        fprintf(stderr, "no %s context: %s\n", nt_gl_backend_name(b), err.message);
        return 0;
    }
    ENSURE(nt_renderer_backend(r) == b);
    int soft = strstr(nt_renderer_gl_renderer(r), "llvmpipe") != NULL;
    ENSURE(strstr(nt_renderer_info(r), nt_renderer_gl_version(r)) != NULL);
    nt_renderer_destroy(r);
    return soft;
}

static void test_render_backends_interleaved_same_bytes(void)
{
    nt_scenario sc[2];
    nt_model *model[2] = { 0 };
    nt_trajectory traj[2] = { 0 };
    const char *names[2] = { "direct", "dzhanibekov" };
    for (int i = 0; i < 2; i++)
        if (!fixture_preset(names[i], 3.0, 30.0, &sc[i], &model[i], &traj[i])) {
            ENSURE(0);
            return;
        }
    nt_pane panes[2] = { { &sc[0], model[0], &traj[0] }, { &sc[1], model[1], &traj[1] } };
    nt_frame_def def = { .width = W, .height = H, .msaa_samples = 4, .gl_backend = NT_GL_OSMESA };
    nt_frame_renderer *osm = NULL, *egl = NULL;
    nt_error err = { 0 };
    ENSURE_MSG(nt_frame_renderer_create(&def, &osm, &err) == NT_OK, "%s", err.message);
    def.gl_backend = NT_GL_EGL;
    ENSURE_MSG(nt_frame_renderer_create(&def, &egl, &err) == NT_OK, "%s", err.message);
    if (osm && egl) {
        ENSURE(nt_frame_renderer_backend(osm) == NT_GL_OSMESA && nt_frame_renderer_backend(egl) == NT_GL_EGL);
        nt_image first = { 0 };
        for (int k = 0; k < 6; k++) {
            double t = 0.5 * k;
            nt_image a = { 0 }, b = { 0 };
            /* Alternate which draws first, so each backend follows the other at least once. */
            nt_frame_renderer *p = k % 2 ? egl : osm, *q = k % 2 ? osm : egl;
            ENSURE_MSG(nt_frame_render(p, panes, 2, t, &a, &err) == NT_OK, "%s", err.message);
            ENSURE_MSG(nt_frame_render(q, panes, 2, t, &b, &err) == NT_OK, "%s", err.message);
            ENSURE_MSG(fixture_frames_equal(&a, &b), "t = %g s: osmesa and egl frames differ", t);
            if (k == 0)
                first = a;
            else
                nt_image_destroy(&a);
            nt_image_destroy(&b);
        }
        /* The frames do change with t: the equality above compares something. */
        nt_image last = { 0 };
        ENSURE(nt_frame_render(egl, panes, 2, 2.5, &last, &err) == NT_OK);
        ENSURE_MSG(!fixture_frames_equal(&first, &last), "frames at t = 0 and 2.5 s are the same");
        nt_image_destroy(&first);
        nt_image_destroy(&last);
    }
    nt_frame_renderer_destroy(osm);
    nt_frame_renderer_destroy(egl);
    for (int i = 0; i < 2; i++) {
        nt_trajectory_destroy(&traj[i]);
        nt_model_destroy(model[i]);
    }
}

/* Where libglvnd's EGL kept reporting its context as current after OSMesa's make-current
 * (src/render/gl_current.c), the EGL renderer's calls ran in the OSMesa context, and once that
 * was destroyed, in none: every GL call a no-op, no GL error, and the frame came back undrawn
 * (the read-back buffer's previous frame under this frame's overlay). Its frames before, between
 * and after must be a fresh EGL renderer's bytes. */
static void test_render_backends_egl_keeps_its_context_after_osmesa(void)
{
    fixture_run run;
    if (!fixture_run_open(&run, "direct", 2.0, 30.0)) {
        ENSURE(0);
        fixture_run_close(&run);
        return;
    }
    nt_pane pane = { &run.sc, run.model, &run.traj };
    nt_frame_def def = { .width = W, .height = H, .msaa_samples = 4, .gl_backend = NT_GL_EGL };
    nt_error err = { 0 };
    nt_image want[2] = { { 0 } };
    for (int k = 0; k < 2; k++) {
        nt_frame_renderer *fresh = NULL;
        ENSURE_MSG(nt_frame_renderer_create(&def, &fresh, &err) == NT_OK, "%s", err.message);
        if (fresh)
            ENSURE_MSG(nt_frame_render(fresh, &pane, 1, 0.5 + k, &want[k], &err) == NT_OK, "%s", err.message);
        nt_frame_renderer_destroy(fresh);
    }
    nt_frame_renderer *egl = NULL, *osm = NULL;
    ENSURE_MSG(nt_frame_renderer_create(&def, &egl, &err) == NT_OK, "%s", err.message);
    def.gl_backend = NT_GL_OSMESA;
    ENSURE_MSG(nt_frame_renderer_create(&def, &osm, &err) == NT_OK, "%s", err.message);
    if (egl && osm && want[0].pixels && want[1].pixels) {
        /* EGL after OSMesa's creation; OSMesa; EGL after OSMesa's frame; EGL after its destruction. */
        const int order[4] = { 0, 1, 0, 0 };
        const double times[4] = { 0.5, 0.5, 1.5, 0.5 };
        for (int k = 0; k < 4; k++) {
            if (k == 3) {
                nt_frame_renderer_destroy(osm);
                osm = NULL;
            }
            nt_image got = { 0 };
            ENSURE_MSG(nt_frame_render(order[k] ? osm : egl, &pane, 1, times[k], &got, &err) == NT_OK, "%s",
                       err.message);
            ENSURE_MSG(got.pixels && fixture_frames_equal(&got, &want[times[k] > 1.0]),
                       "step %d (%s, t = %g s) differs from a fresh EGL renderer's", k, order[k] ? "osmesa" : "egl",
                       times[k]);
            nt_image_destroy(&got);
        }
    }
    nt_frame_renderer_destroy(osm);
    nt_frame_renderer_destroy(egl);
    nt_image_destroy(&want[0]);
    nt_image_destroy(&want[1]);
    fixture_run_close(&run);
}

int main(void)
{
    RUN(test_render_backends_names_and_env);
    /* Mesa's EGL stays on llvmpipe where a GPU is present (docs/rendering.md). */
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
    if (!llvmpipe_backend(NT_GL_OSMESA) || !llvmpipe_backend(NT_GL_EGL)) {
        fprintf(stderr, "skipped: both backends on llvmpipe are needed to compare them\n");
        return nt_test_failures ? nt_test_finish() : 77;
    }
    RUN(test_render_backends_interleaved_same_bytes);
    RUN(test_render_backends_egl_keeps_its_context_after_osmesa);
    return nt_test_finish();
}
